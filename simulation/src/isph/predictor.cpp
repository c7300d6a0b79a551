#include <cmath>

#include "steps.hpp"

namespace inundate::sim::isph {

void smagorinsky_viscosity(const Particles& p, const StepContext& c, std::vector<double>& nu_t) {
  const auto N = static_cast<std::int64_t>(p.size());
  nu_t.assign(p.size(), 0.0);
  const double l = c.config.smagorinsky_cs * c.config.dx;
#pragma omp parallel for schedule(dynamic, 1024)
  for (std::int64_t i = 0; i < N; ++i) {
    if (p.kind[i] != Kind::Fluid) continue;
    double g[3][3] = {};  // ∂u_a/∂x_b = Σ_j V (u_j − u_i)_a (∇W)_b
    for (const std::uint32_t j : c.list.row(i)) {
      const Vec3 xij = p.position[i] - p.position[j];
      const Vec3 gw = c.kernel.gradient(xij, norm(xij)) * c.volume;
      const Vec3 du = p.velocity[j] - p.velocity[i];
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) g[a][b] += du[a] * gw[b];
    }
    double ss = 0.0;  // S:S with S = (∇u + ∇uᵀ)/2
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        const double s = 0.5 * (g[a][b] + g[b][a]);
        ss += s * s;
      }
    nu_t[i] = l * l * std::sqrt(2.0 * ss);
  }
}

void predict_velocity(const Particles& p, const StepContext& c, double dt, const std::vector<double>& nu_t,
                      const std::vector<Vec3>& wall_accel, const std::vector<std::uint8_t>& in_band,
                      std::vector<Vec3>& u_star) {
  const auto N = static_cast<std::int64_t>(p.size());
  u_star.resize(p.size());
  const double nu = c.config.viscosity, nu_num = c.config.numerical_viscosity;
  const bool eddy = !nu_t.empty();
  const bool friction = !wall_accel.empty();
  const Vec3 g = c.config.gravity;
#pragma omp parallel for schedule(dynamic, 1024)
  for (std::int64_t i = 0; i < N; ++i) {
    if (p.kind[i] != Kind::Fluid) {
      u_star[i] = p.velocity[i];
      continue;
    }
    Vec3 lap{};
    const bool log_law = friction && in_band[i] != 0;
    for (const std::uint32_t j : c.list.row(i)) {
      if (log_law && (p.kind[j] == Kind::Wall || p.kind[j] == Kind::Dummy)) continue;
      const Vec3 xij = p.position[i] - p.position[j];
      const double r2 = norm2(xij);
      const double a = 2.0 * c.laplacian_scale * c.volume * c.kernel.gradient_factor(std::sqrt(r2)) * r2 / (r2 + c.eta2);
      // The numerical viscosity between fluid particles only: at the bed it would add a no-slip shear ν_num u/Δx.
      const bool fluid_pair = p.kind[j] == Kind::Fluid;
      const double nu_ij = nu + (fluid_pair ? nu_num : 0.0) + (eddy ? 0.5 * (nu_t[i] + (fluid_pair ? nu_t[j] : nu_t[i])) : 0.0);
      lap += (p.velocity[i] - p.velocity[j]) * (a * nu_ij);
    }
    u_star[i] = p.velocity[i] + (lap + g + (friction ? wall_accel[i] : Vec3{})) * dt;
  }
}

}  // namespace inundate::sim::isph
