#include <algorithm>

#include "steps.hpp"

namespace inundate::sim::isph {

namespace {

// config.thin_layers: a free-surface particle with no interior fluid neighbour (a film one or two particles thick
// on a wall) is held along the wall by the hydrostatic part of its wall mirror, which balances all of gravity, the
// component along the wall included: still water at a shoreline stays still, but a runup tongue's tip was carried up
// the beach past the measured runup (README, "The shoreline"). The mirror's along-wall part, r_full along
// t = −g_t/|g_t|, is therefore applied as a reaction that can hold the film against draining but not carry it up:
// r = clamp(−u_rest·t, 0, r_full), with u_rest the velocity without it. A film moving up the wall decelerates at
// g_t, the free shoreline of the shallow-water equations where the tongue's surface is parallel to the bed; one at
// rest, or draining, is held as before. The reaction never adds energy along t.
Vec3 hold_thin_layer_against_draining(const Vec3& u_rest_with_mirror, const Vec3& mirror_du, const Vec3& wall_normal,
                                      const Vec3& g) {
  const double nn = norm(wall_normal);
  if (nn <= 0.0) return u_rest_with_mirror;
  const Vec3 n = wall_normal / nn;
  const Vec3 g_t = g - n * dot(g, n);
  const double gt = norm(g_t);
  if (gt <= 1e-12 * norm(g)) return u_rest_with_mirror;  // a horizontal bed: gravity has no along-wall part
  const Vec3 t = g_t / (-gt);                                 // up the wall
  const double r_full = dot(mirror_du, t);
  if (r_full <= 0.0) return u_rest_with_mirror;  // the mirror does not hold this particle up the wall
  const Vec3 u_rest = u_rest_with_mirror - t * r_full;
  return u_rest + t * std::clamp(-dot(u_rest, t), 0.0, r_full);
}

}  // namespace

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
    // thin_layers, free-surface particles: the walls' hydrostatic mirror part and whether an interior fluid particle
    // is in the support (hold_thin_layer_against_draining).
    const bool thin_layer_candidate = hydrostatic && c.config.thin_layers && free_surface;
    Vec3 s_mirror{};
    bool interior_neighbour = false;
    for (const std::uint32_t j : c.list.row(i)) {
      const Vec3 xij = p.position[i] - p.position[j];
      const double f = c.kernel.gradient_factor(norm(xij));
      // Omitted from L, omitted from the sum: their prescribed pressure is particle i's own (zero difference).
      if (omitted_from_correction(p, surface, c, static_cast<std::size_t>(i), j)) continue;
      if (sum_bracket) bracket.add(xij, f, c.volume, d == 3);
      if (p.kind[j] == Kind::Body) {  // the normal deceleration along the body's normal (body_pair_pressure_term)
        const MirrorTerms m = mirror_terms(p, static_cast<std::size_t>(i), j, u[i], dt, c.config);
        const double rho0 = c.config.density;
        s += body_pair_pressure_term(xij, p.normal[j], f,
                                     corrected_interior ? rho0 * m.hydrostatic
                                                        : 2.0 * pi + rho0 * m.hydrostatic - surface_pair,
                                     rho0 * m.deceleration);
        continue;
      }
      if (thin_layer_candidate) {
        if (p.kind[j] == Kind::Fluid && !(surface[j] & 1)) interior_neighbour = true;
        if (!p.is_water(j)) {
          s_mirror += xij * (f * c.config.density *
                             mirror_terms(p, static_cast<std::size_t>(i), j, u[i], dt, c.config).hydrostatic);
        }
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
    const Mat3& m = L[i];
    const auto times_L = [&m](const Vec3& v) {
      return Vec3{m[0] * v.x + m[1] * v.y + m[2] * v.z, m[3] * v.x + m[4] * v.y + m[5] * v.z,
                  m[6] * v.x + m[7] * v.y + m[8] * v.z};
    };
    if (corrected) s = times_L(s);
    u[i] -= s * scale;  // after the loop: the offsets above read u*_i
    if (thin_layer_candidate && !interior_neighbour)
      u[i] = hold_thin_layer_against_draining(u[i], times_L(s_mirror * c.volume) * (-scale),
                                              c.wall_layers[i].normal, c.config.gravity);
  }
}

}  // namespace inundate::sim::isph
