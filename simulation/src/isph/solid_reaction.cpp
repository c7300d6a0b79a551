#include "steps.hpp"

namespace inundate::sim::isph {

// The pressure term of pressure_gradient for one fluid–solid pair, as fluid particle i sees it:
//   g_is = M_i V x_is W'(r)/r (p_s − p_i or p_s + p_i),  M_i = L_i (corrected) or the lattice scale,
// and the fluid's acceleration from it is −g_is/ρ0. The force on particle i is therefore −V g_is
// (m_i = ρ0 V) and its reaction on solid particle s is +V g_is.
// The viscous term of predict_velocity for the same pair, ρ0 V A_is ν_is (u_i − u_s), likewise.
void solid_reaction_forces(const Particles& p, std::span<const double> pressure, std::span<const Mat3> L,
                           const std::vector<std::uint8_t>& surface, bool corrected_interior,
                           const std::vector<Vec3>& u_star, const std::vector<double>& nu_t, double dt,
                           const StepContext& c, std::vector<Vec3>& force) {
  const auto N = static_cast<std::int64_t>(p.size());
  force.assign(p.size(), Vec3{});
  const double V = c.volume;
  const double rho0 = c.config.density;
  const double nu = c.config.viscosity;
  const bool eddy = !nu_t.empty();
#pragma omp parallel for schedule(dynamic, 1024)
  for (std::int64_t s = 0; s < N; ++s) {
    if (p.kind[s] != Kind::Body) continue;
    Vec3 f{};
    for (const std::uint32_t i : c.list.row(s)) {
      if (p.kind[i] != Kind::Fluid) continue;
      const Vec3 xis = p.position[i] - p.position[s];
      const double r = norm(xis);
      const double w = c.kernel.gradient_factor(r);
      // Pressure: the pair term of apply_pressure_gradient (body_pair_pressure_term, the deceleration along n_s).
      const double pi = pressure[i];
      const MirrorTerms m =
          mirror_terms(p, static_cast<std::size_t>(i), static_cast<std::size_t>(s), u_star[i], dt, c.config);
      // The symmetric form: the fluid's term when the fluid uses it (kernel_gradient_correction off; free-surface
      // particles with their L_i), but of the pressures themselves where the fluid takes them relative to the
      // free-surface value (pressure_gradient): the body's wetted part carries the surface pressure ρ0|g|Δx/2
      // (config.surface_pressure) that the fluid's own surface does not feel. With the corrected difference form
      // on, the fluid's term depends on p_s − p_i only and its reaction would not be the surface pressure force
      // (a submerged body would be pushed down by hydrostatics); the body then takes the symmetric form of the
      // same pressures, Σ_i V² (p_i + p_s) ∇W_is, the SPH estimate of ∮ p n dA, and the exchange is equal and
      // opposite only to the accuracy of the two forms' agreement.
      const bool corrected = !corrected_interior && (surface[i] & 1);
      Vec3 g = body_pair_pressure_term(xis, p.normal[s], w, 2.0 * pi + rho0 * m.hydrostatic, rho0 * m.deceleration) * V;
      if (!corrected) g *= c.gradient_scale;
      if (corrected) {
        const Mat3& m = L[i];
        g = Vec3{m[0] * g.x + m[1] * g.y + m[2] * g.z, m[3] * g.x + m[4] * g.y + m[5] * g.z,
                 m[6] * g.x + m[7] * g.y + m[8] * g.z};
      }
      f += g * V;
      // Viscous (Morris form of predict_velocity): the fluid gains ρ0 V A_is ν_is (u_i − u_s); the solid loses it.
      const double r2 = r * r;
      const double a = 2.0 * c.laplacian_scale * V * w * r2 / (r2 + c.eta2);
      const double nu_is = nu + (eddy ? nu_t[i] : 0.0);
      f -= (p.velocity[i] - p.velocity[s]) * (rho0 * V * a * nu_is);
    }
    force[s] = f;
  }
}

}  // namespace inundate::sim::isph
