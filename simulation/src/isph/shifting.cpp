#include <algorithm>
#include <cmath>

#include "steps.hpp"

namespace inundate::sim::isph {

double shifting_flow_factor(const Particles& p, const std::vector<Vec3>& u, double dt, const StepContext& c) {
  const auto N = static_cast<std::int64_t>(p.size());
  double umax2 = 0.0;
#pragma omp parallel for schedule(static) reduction(max : umax2)
  for (std::int64_t i = 0; i < N; ++i)
    if (p.kind[i] == Kind::Fluid) umax2 = std::max(umax2, norm2(u[i]));
  return std::min(1.0, std::sqrt(umax2) * dt / (kShiftingRestFraction * c.config.cfl * c.kernel.h()));
}

void shift_particles(const Particles& p, std::span<Vec3> x, std::vector<Vec3>& u,
                     const std::vector<std::uint8_t>& surface, std::span<const Mat3> L, const StepContext& c,
                     double dt, std::span<Vec3f> shift, std::span<Vec3f> du) {
  const auto N = static_cast<std::int64_t>(p.size());
  const double h = c.kernel.h();
  const double scale = c.config.shifting_scaled_by_flow ? shifting_flow_factor(p, u, dt, c) : 1.0;
  if (scale == 0.0) return;
  const double coefficient = c.config.shifting_coefficient * scale * h * h;
  const double max_shift = 0.2 * h;
  // One pass over each particle's neighbours (cache-warm for the second loop): the shift from ∇C_i, then the
  // Taylor step of its velocity, both at the unshifted positions; applied to every particle afterwards.
#pragma omp parallel for schedule(dynamic, 1024)
  for (std::int64_t i = 0; i < N; ++i) {
    shift[i] = Vec3f{};
    du[i] = Vec3f{};
    if (p.kind[i] != Kind::Fluid) continue;
    Vec3 grad_c{};  // ∇C_i = Σ_j V ∇W_ij over every neighbour (solids count as full)
    for (const std::uint32_t j : c.list.row(i)) {
      const Vec3 xij = x[i] - x[j];
      grad_c += c.kernel.gradient(xij, norm(xij));
    }
    grad_c *= c.volume;
    Vec3 dr = grad_c * (-coefficient);
    if (surface[i] != 0) {
      // Lind et al. (2012): near the free surface keep only the part tangential to it; the normal is −∇C/|∇C|.
      const double gn = norm(grad_c);
      if (gn > 0.0) {
        const Vec3 nrm = grad_c / gn;
        dr -= nrm * dot(dr, nrm);
      }
    }
    const double len = norm(dr);
    if (len > max_shift) dr *= max_shift / len;
    shift[i] = Vec3f(dr);
    if (dr.x == 0.0 && dr.y == 0.0 && dr.z == 0.0) continue;
    // Taylor step of the velocity, u' = u + (δr·∇)u: Σ_j V (u_j − u_i) (∇W_ij·δr), with ∇u at the unshifted positions.
    Vec3 dir_derivative{};
    Vec3 drl = dr;
    if (!L.empty()) {  // (L∇W)·δr = ∇W·(Lᵀδr)
      const Mat3& m = L[i];
      drl = Vec3{m[0] * dr.x + m[3] * dr.y + m[6] * dr.z, m[1] * dr.x + m[4] * dr.y + m[7] * dr.z,
                 m[2] * dr.x + m[5] * dr.y + m[8] * dr.z};
    }
    for (const std::uint32_t j : c.list.row(i)) {
      const Vec3 xij = x[i] - x[j];
      dir_derivative += (u[j] - u[i]) * dot(c.kernel.gradient(xij, norm(xij)), drl);
    }
    du[i] = Vec3f(dir_derivative * c.volume);
  }
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < N; ++i) {
    if (p.kind[i] != Kind::Fluid) continue;
    x[i] += shift[i].to_vec3();
    u[i] += du[i].to_vec3();
  }
}

}  // namespace inundate::sim::isph
