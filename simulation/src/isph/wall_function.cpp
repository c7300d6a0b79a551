// Bed friction by the log law of the wall (solver.wall_friction: log_law). See steps.hpp, wall_shear.
#include <algorithm>
#include <cmath>

#include "inundate/simulation/isph/wall_function.hpp"
#include "steps.hpp"

namespace inundate::sim::isph {

namespace {
constexpr double kKarman = 0.41;       // von Kármán constant κ
constexpr double kSmoothE = 9.793;     // smooth-wall constant E: u⁺ = (1/κ) ln(E y⁺) (B = 5.56)
constexpr double kRoughness = 0.3;     // C_s in ln(E y⁺ / (1 + C_s k_s⁺)); fully rough: (1/κ) ln(32.6 y/k_s)
}  // namespace

// Solves u_t/u* = (1/κ) ln(E y⁺ / (1 + C_s k_s⁺)), y⁺ = y u*/ν, k_s⁺ = k_s u*/ν, for u* by fixed-point iteration
// (the logarithm makes it contract fast), and takes the viscous sublayer u*² = ν u_t / y where that is larger:
// the two branches cross at y⁺ ≈ 11 on a smooth wall, so max() is the usual two-layer wall function. With
// C_s = 0.3 the fully rough limit is Nikuradse's u⁺ = (1/κ) ln(y/k_s) + 8.5 (E/C_s = 32.6 = e^{8.5κ}).
double log_law_friction_velocity(double u_t, double y, double nu, double ks) {
  if (u_t <= 0.0 || y <= 0.0) return 0.0;
  const double laminar = std::sqrt(nu * u_t / y);
  double us = std::max(laminar, 1e-3 * u_t);
  for (int k = 0; k < 30; ++k) {
    const double arg = kSmoothE * y * us / nu / (1.0 + kRoughness * ks * us / nu);
    if (arg <= std::exp(kKarman)) return laminar;  // u⁺ below 1: far inside the sublayer
    const double next = kKarman * u_t / std::log(arg);
    if (std::abs(next - us) <= 1e-10 * us) {
      us = next;
      break;
    }
    us = next;
  }
  return std::max(laminar, us);
}

void wall_shear(const Particles& p, const StepContext& c, double dt, std::vector<Vec3>& accel,
                std::vector<std::uint8_t>& in_band) {
  const auto N = static_cast<std::int64_t>(p.size());
  accel.assign(p.size(), Vec3{});
  in_band.assign(p.size(), 0);
  const double dx = c.config.dx;
  const double nu = c.config.viscosity;
  const double ks = c.config.wall_roughness;
#pragma omp parallel for schedule(dynamic, 1024)
  for (std::int64_t i = 0; i < N; ++i) {
    if (p.kind[i] != Kind::Fluid) continue;
    // The nearest wall particle gives the wall: its tangent plane lies Δx/2 beyond its centre.
    std::int64_t s = -1;
    double best = 1e300;
    for (const std::uint32_t j : c.list.row(i)) {
      if (p.kind[j] != Kind::Wall) continue;
      const double r2 = norm2(p.position[i] - p.position[j]);
      if (r2 < best) best = r2, s = j;
    }
    if (s < 0) continue;
    const Vec3& n = p.normal[s];
    const double y = std::max(dot(p.position[i] - p.position[s], n) - 0.5 * dx, 0.25 * dx);
    if (y >= dx) continue;
    const Vec3 du = p.velocity[i] - p.velocity[s];
    const Vec3 ut = du - n * dot(du, n);
    const double u_t = norm(ut);
    in_band[i] = 1;
    if (u_t <= 0.0) continue;
    const double us = log_law_friction_velocity(u_t, y, nu, ks);
    // τ_w/ρ = u*² on the band of thickness Δx next to the wall: per particle u*²/Δx, along −t. Held so that one
    // step never reverses the tangential velocity (an explicit drag stronger than that would oscillate).
    const double a = std::min(us * us / dx, u_t / dt);
    accel[i] = ut * (-a / u_t);
  }
}

}  // namespace inundate::sim::isph
