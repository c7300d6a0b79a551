#include "steps.hpp"

namespace inundate::sim::isph {

void apply_pressure_gradient(const Particles& p, std::span<const double> pressure, std::span<Mat3> L, bool L_given,
                             const std::vector<std::uint8_t>& surface, bool corrected_interior, double dt,
                             const StepContext& c, std::vector<Vec3>& u) {
  const auto N = static_cast<std::int64_t>(p.size());
  const int d = c.config.dimension;
  const Mat3 identity = Mat3::identity();
  const double scale = dt / c.config.density;
  // The symmetric form p_j + p_i is consistent at the free surface only with p = 0 there: it takes the pressures
  // relative to the surface particles' value.
  const double surface_pair = 2.0 * c.surface_pressure;
  const bool hydrostatic = c.config.hydrostatic_surface;
#pragma omp parallel for schedule(dynamic, 1024)
  for (std::int64_t i = 0; i < N; ++i) {
    if (p.kind[i] != Kind::Fluid) {
      if (!L_given) L[i] = identity;
      continue;
    }
    Vec3 s{};
    const double pi = pressure[i];
    const bool free_surface = surface[i] & 1;
    const bool corrected = corrected_interior || free_surface;
    const bool sum_bracket = corrected && !L_given;
    CorrectionBracket bracket;
    for (const std::uint32_t j : c.list.row(i)) {
      const Vec3 xij = p.position[i] - p.position[j];
      const double f = c.kernel.gradient_factor(norm(xij));
      if (sum_bracket && !omitted_from_correction(p, surface, hydrostatic, static_cast<std::size_t>(i), j))
        bracket.add(xij, f, c.volume, d == 3);
      if (p.kind[j] == Kind::Body) {  // the normal deceleration along the body's normal (body_pair_pressure_term)
        const MirrorTerms m = mirror_terms(p, static_cast<std::size_t>(i), j, u[i], dt, c.config);
        const double rho0 = c.config.density;
        s += body_pair_pressure_term(xij, p.normal[j], f,
                                     corrected_interior ? rho0 * m.hydrostatic
                                                        : 2.0 * pi + rho0 * m.hydrostatic - surface_pair,
                                     rho0 * m.deceleration);
        continue;
      }
      const double pj = p.is_water(j)
                            ? pressure[j]  // fluid, or an open-boundary particle's prescribed (Dirichlet) pressure
                            : pi + solid_pressure_offset(p, static_cast<std::size_t>(i), j, u[i], dt, c.config);
      s += xij * (f * (corrected_interior ? pj - pi : pj + pi - surface_pair));
    }
    s *= c.volume;
    if (!corrected) s *= c.gradient_scale;
    if (!L_given)
      L[i] = corrected ? bounded_inverse(bracket.matrix(), d, correction_floor(surface, hydrostatic, static_cast<std::size_t>(i)))
                       : identity;
    if (corrected) {
      const Mat3& m = L[i];
      s = Vec3{m[0] * s.x + m[1] * s.y + m[2] * s.z, m[3] * s.x + m[4] * s.y + m[5] * s.z,
               m[6] * s.x + m[7] * s.y + m[8] * s.z};
    }
    u[i] -= s * scale;  // after the loop: the offsets above read u*_i
  }
}

}  // namespace inundate::sim::isph
