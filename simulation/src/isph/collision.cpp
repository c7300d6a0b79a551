#include "steps.hpp"

namespace inundate::sim::isph {

std::int64_t collide_close_pairs(const Particles& p, std::span<Vec3> x, std::vector<Vec3>& u, const StepContext& c,
                                 double dt, std::span<Vec3f> du) {
  const auto N = static_cast<std::int64_t>(p.size());
  const double reach = c.config.collision_distance * c.config.dx;
  const double reach2 = reach * reach;
  const double share = 0.5 * (1.0 + kCollisionRestitution);
  std::int64_t collided = 0;
#pragma omp parallel for schedule(dynamic, 1024) reduction(+ : collided)
  for (std::int64_t i = 0; i < N; ++i) {
    du[i] = Vec3f{};
    if (p.kind[i] != Kind::Fluid) continue;
    Vec3 d{};
    for (const std::uint32_t j : c.list.row(i)) {
      if (p.kind[j] != Kind::Fluid) continue;
      const Vec3 xij = x[i] - x[j];
      const double r2 = norm2(xij);
      if (r2 >= reach2 || r2 == 0.0) continue;
      const double approach = dot(u[i] - u[j], xij);  // < 0: closing
      if (approach >= 0.0) continue;
      d -= xij * (share * approach / r2);
    }
    du[i] = Vec3f(d);
    collided += (d.x != 0.0 || d.y != 0.0 || d.z != 0.0);
  }
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < N; ++i) {
    if (p.kind[i] != Kind::Fluid) continue;
    const Vec3 d = du[i].to_vec3();
    u[i] += d;
    x[i] += d * dt;
  }
  return collided;
}

}  // namespace inundate::sim::isph
