#pragma once
// The equations of one ISPH step, each a free function over the particle arrays and the step's
// neighbour list (private to simulation/). V_j = dx^d for every particle (incompressible, ρ = ρ0).
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "inundate/simulation/isph/config.hpp"
#include "inundate/simulation/isph/symmetric_matrix.hpp"
#include "inundate/simulation/isph/wall_layer.hpp"
#include "inundate/simulation/kernels.hpp"
#include "inundate/simulation/neighbours.hpp"
#include "inundate/simulation/particles.hpp"
#include "inundate/simulation/pressure_solver.hpp"

namespace inundate::sim::isph {

struct StepContext {
  const IsphConfig& config;
  const Kernel& kernel;
  const NeighbourList& list;
  double volume;  // V = dx^d
  double n0;      // reference number density
  double eta2;    // 0.01 h², regularises 1/|r|² in the Laplacians
  // Lattice normalisation: with h = 1.2Δx the lattice sums of the kernel moments miss their integrals by a
  // few per cent (Σ_j V ∇W_ij ⊗ x_ji = 0.964 I in 2D); these scalars make the gradient and the Laplacian
  // exact for linear and quadratic fields on the initial lattice, so that a still tank is in equilibrium
  // at the hydrostatic pressure. Scalars keep the symmetric gradient momentum-conserving.
  double gradient_scale = 1.0;
  double laplacian_scale = 1.0;
  // |Σ_j V ∇W_ij| of a particle in the top row of a half-filled lattice: the asymmetry of a flat free surface.
  double surface_asymmetry = 1.0;
  double surface_pressure = 0.0;  // config.surface_pressure: the pressure of the free-surface particles
  // Per particle, where not empty (config.thin_layers): the free-surface particles' prescribed pressure,
  // surface_pressure plus the film's hydrostatic pressure in thin layers (thin_layer_pressures).
  std::span<const double> surface_value{};
  double surface_pressure_of(std::size_t i) const { return surface_value.empty() ? surface_pressure : surface_value[i]; }
  // Per particle, where not empty (config.thin_layers): wall_layer at the step's positions, from kernel_sums.
  std::span<const WallLayer> wall_layers{};
};
WallLayer wall_layer(const Particles& p, const StepContext& c, std::size_t i);

// |Σ_j V ∇W_ij| for a particle on the flat top of a lattice of spacing dx.
double lattice_surface_asymmetry(const Kernel& kernel, double dx);

// The two scalars above for a kernel on a lattice of spacing dx in `dimension` dimensions.
void lattice_operator_scales(const Kernel& kernel, double dx, double eta2, double& gradient_scale,
                             double& laplacian_scale);

using Mat3 = SymmetricMatrix3;

// One pass over every particle's neighbours at the step's positions (three passes before, one per quantity):
//  - for fluid particles n_i = Σ_j W_ij, self included, over neighbours of every kind (other kinds get W(0):
//    no equation uses their number density);
//  - the free surface (bit 1 of `surface`): a fluid particle with n_i < β n0 whose neighbourhood is also
//    lopsided, |Σ_j V ∇W_ij| > 0.25 of a flat surface's value — so that fluid which merely expanded a little in
//    the bulk does not switch to p = 0 — or with n_i < 0.8 n0 whatever its neighbourhood (spray, thin films);
//  - with config.thin_layers (and hydrostatic_surface), every fluid particle's wall_layer in `layers` (emptied
//    otherwise), and the particles of thin layers flagged free surface too.
// Returns the count of fluid particles flagged free surface.
std::int64_t kernel_sums(const Particles& p, const StepContext& c, std::vector<double>& n,
                         std::vector<std::uint8_t>& surface, std::vector<WallLayer>& layers);

// The rest of the free surface after kernel_sums: every connected group of interior fluid must touch it (else its
// sparsest particle is anchored at p = 0), and fluid particles with a free-surface neighbour get bit 2 ("near the
// surface", for shifting). Returns the count of anchored particles.
std::int64_t complete_free_surface(const Particles& p, const std::vector<double>& n, const StepContext& c,
                                   std::vector<std::uint8_t>& surface);

// The bracket of Bonet & Lok's (1999) correction, M_i = Σ_j V ∇W_ij ⊗ (x_j − x_i) = −V Σ_j F(r_ij) x_ij ⊗ x_ij,
// summed pair by pair as its upper triangle (it is symmetric), in one order wherever it is summed.
struct CorrectionBracket {
  double xx = 0, xy = 0, xz = 0, yy = 0, yz = 0, zz = 0;
  void add(const Vec3& xij, double f, double volume, bool three_d) {
    const Vec3 gv = xij * (f * volume);
    xx -= gv.x * xij.x;
    xy -= gv.x * xij.y;
    yy -= gv.y * xij.y;
    if (three_d) {
      xz -= gv.x * xij.z;
      yz -= gv.y * xij.z;
      zz -= gv.z * xij.z;
    }
  }
  Mat3 matrix() const { return Mat3{xx, xy, xz, xy, yy, yz, xz, yz, zz}; }
};

// L = M⁻¹ with the eigenvalues of M held at or above kCorrectionFloor, so that sparse supports (spray, corners) are
// not amplified without bound (the d×d block of M; identity beyond it).
inline constexpr double kCorrectionFloor = 0.4;
Mat3 bounded_inverse(const Mat3& m, int d, double floor);

// With config.hydrostatic_surface a free-surface particle's correction matrix omits its free-surface fluid
// neighbours (their pressure equals its own, so they add nothing to Σ_j (p_j − p_i) ∇W_ij, but through L they
// made each surface particle's force depend on where its surface neighbours stood: an antisymmetric coupling
// along a sloping surface that grew at 2–5 1/s, README "The shoreline"). What remains (walls, interior fluid) is a
// sparser support: its eigenvalues are floored at kSurfaceCorrectionFloor, low enough that gravity stays balanced.
inline constexpr double kSurfaceCorrectionFloor = 0.1;
inline bool omitted_from_correction(const Particles& p, const std::vector<std::uint8_t>& surface, const StepContext& c,
                                    std::size_t i, std::size_t j) {
  // In a thin layer (config.thin_layers) prescribed pressures differ by the film's hydrostatic part: those pairs stay.
  return c.config.hydrostatic_surface && (surface[i] & 1) && p.kind[j] == Kind::Fluid && (surface[j] & 1) &&
         c.surface_pressure_of(i) == c.surface_pressure_of(j);
}
inline double correction_floor(const std::vector<std::uint8_t>& surface, bool hydrostatic, std::size_t i) {
  return hydrostatic && (surface[i] & 1) ? kSurfaceCorrectionFloor : kCorrectionFloor;
}

// A layer this many rows thick or less: its pressure (≤ ρ0 g 2Δx) is not resolved by the kernel, and its
// particles are free-surface (Dirichlet) particles under config.thin_layers.
inline constexpr double kThinLayerRows = 2.5;
// Whether a particle's wall layer is thin (no wall in its support: not in a layer).
inline bool thin_layer_column(const WallLayer& w, double dx) {
  return norm(w.normal) > 0.0 && w.thickness <= kThinLayerRows * dx;
}
// The prescribed pressure of each free-surface fluid particle (others: c.surface_pressure) under config.thin_layers:
// c.surface_pressure, plus in a thin layer the hydrostatic pressure ρ0 g·(x_i − x_top) under the top of its column,
// so that the pressure differences in the film and to the water next to it are those of a resolved layer.
// `layers`: kernel_sums' wall layers.
void thin_layer_pressures(const Particles& p, const StepContext& c, const std::vector<std::uint8_t>& surface,
                          std::span<const WallLayer> layers, std::vector<double>& value);

// Bonet & Lok (1999) correction matrices L_i = bounded_inverse(M_i), for fluid particles with `select[i] & 1` (all
// fluid when `select` is empty); identity elsewhere; `surface`: the free-surface flags (omitted_from_correction). Only the steps after the pressure solve use L: computed then,
// it lives in the spent system's block. (Without bodies the corrector computes L itself, in its own pair loop.)
void correction_matrices(const Particles& p, const StepContext& c, const std::vector<std::uint8_t>& select,
                         const std::vector<std::uint8_t>& surface, std::span<Mat3> L);

// Smagorinsky eddy viscosity ν_t = (C_s Δx)² √(2 S:S) (METHODS.md, "Turbulence").
void smagorinsky_viscosity(const Particles& p, const StepContext& c, std::vector<double>& nu_t);

// Bed friction (config.wall_function): for a fluid particle within Δx of a wall — its distance y from the tangent
// plane of the nearest Kind::Wall particle, which lies Δx/2 beyond that particle's centre — the wall shear stress
// of the log law, τ_w/ρ = u*² (log_law_friction_velocity at y and the tangential speed relative to the wall), as
// the acceleration −u*²/Δx along the relative tangential velocity: the band of thickness Δx next to the wall
// carries the stress, one particle per Δx of wall on the lattice. `in_band[i]` marks those particles; their
// molecular viscous coupling to solid particles is dropped, since the log law already holds the viscous
// sublayer. The drag is held so that one step never reverses the tangential velocity.
void wall_shear(const Particles& p, const StepContext& c, double dt, std::vector<Vec3>& accel,
                std::vector<std::uint8_t>& in_band);

// Predictor (Asai et al. 2012, step 1): u* = uⁿ + Δt [(ν + ν_t) ∇²uⁿ + g + a_w] for fluid, with the
// Laplacian ⟨∇²u⟩_i = Σ_j 2V (x_ij·∇W_ij)/(|x_ij|² + η²) (u_i − u_j) (Morris et al. 1997 form) and a_w the
// wall shear of wall_shear (empty: none). Solid particles keep their own (wall) velocity.
void predict_velocity(const Particles& p, const StepContext& c, double dt, const std::vector<double>& nu_t,
                      const std::vector<Vec3>& wall_accel, const std::vector<std::uint8_t>& in_band,
                      std::vector<Vec3>& u_star);

// The pressure a solid particle s shows fluid particle i: p_i + ρ0 c_is with
//   c_is = g·x_si + ((u*_i − u_s)/Δt − g)·n_s (x_si·n_s),  x_si = x_s − x_i,
// i.e. the pressure continued into the solid along the Neumann condition of the projection,
// ∂p/∂n = ρ0 [g + ((u*_i − u_s)/Δt − g)·n n]·n: hydrostatic for still water (Adami, Hu & Adams 2012, eq. 27,
// written per fluid particle like a mirror particle), plus the normal deceleration that stops fluid which
// approaches the wall within the step. Per fluid particle, so that one particle's impact does not show up as
// a pressure gradient along the wall to its neighbours.
// The two parts of c_is: the hydrostatic g·x_si and the normal deceleration ((u*_i − u_s)/Δt − g)·n_s (x_si·n_s).
struct MirrorTerms {
  double hydrostatic = 0.0;
  double deceleration = 0.0;
};
inline MirrorTerms mirror_terms(const Particles& p, std::size_t i, std::size_t s, const Vec3& u_star_i, double dt,
                                const IsphConfig& config) {
  const Vec3 xsi = p.position[s] - p.position[i];
  const Vec3& n = p.normal[s];
  const Vec3& g = config.gravity;
  const double an = dot((u_star_i - p.velocity[s]) / dt - g, n);
  return {dot(g, xsi), an * dot(xsi, n)};
}
inline double solid_pressure_offset(const Particles& p, std::size_t i, std::size_t s, const Vec3& u_star_i,
                                    double dt, const IsphConfig& config) {
  const MirrorTerms m = mirror_terms(p, i, s, u_star_i, dt, config);
  return config.density * (m.hydrostatic + m.deceleration);
}

// The pair term of a body particle s in the pressure gradient of fluid particle i, Σ-ready (times F(r_is); V and the
// lattice scale applied by the caller): the hydrostatic part of the mirror pressure along x_is as any pair's, the
// normal deceleration along the body's normal n_s only, x_is ↦ n_s (n_s·x_is). A flat face's particles give a normal
// force either way; at a body's corners, where a fluid particle sees the particles of one face on one side only,
// the deceleration along x_is pushed it along the face: a dam-break front climbing a box's face left its top corner at
// 4.4 m/s (the front ran at 1.2 m/s), the energy of the fluid and bodies rose by 3.6% of what the column can release,
// and a floating box's heave grew instead of decaying (eti_dam_break, eti_buoyancy). Static walls keep the pair
// direction: normal-only on them, Buchner's run failed (a jet along the wall left the domain at 5.1 m).
// `base` is the pressure part that the pair's form takes of p_i and the hydrostatic mirror value
// (p_s − p_i = hydrostatic in the difference form; p_s + p_i − 2 p_surface in the symmetric form).
inline Vec3 body_pair_pressure_term(const Vec3& x_is, const Vec3& n_s, double F, double base, double deceleration) {
  return x_is * (F * base) + n_s * (dot(n_s, x_is) * F * deceleration);
}

// PPE (Asai et al. 2012, step 2): ∇²p_i = (ρ0/Δt) ∇·u*_i + α (ρ0 − ρ*_i)/Δt², with
// ρ*_i = ρⁿ_i (1 − Δt ∇·u*_i) (linearised continuity), on the fluid particles that are not on the free
// surface (p = config.surface_pressure there). Solid neighbours enter with their mirror value (solid_pressure_offset), open-boundary
// neighbours with their prescribed pressure (Dirichlet), both known terms: the unknowns are fluid pressures
// only. `unknown[i]` is the row of particle i or -1. Rows are scaled so that the diagonal is positive.
// ∇·u*_i = Σ_j V (u*_j − u*_i)·∇W_ij over fluid and open-boundary neighbours, summed in the same pass; the walls
// enter the projection through their Neumann condition (solid_pressure_offset), not through this source.
void assemble_pressure_poisson(const Particles& p, const std::vector<double>& n,
                               const std::vector<std::uint8_t>& surface, const std::vector<Vec3>& u_star,
                               const StepContext& c, double dt, std::vector<std::int32_t>& unknown,
                               PoissonSystem& system);

// Scatters the solution to the fluid (config.surface_pressure on the free surface) and gives each wall and body particle next to
// fluid the Shepard average of its neighbours' mirror values, each dummy its wall particle's (for output and
// gauges only).
void scatter_pressure(const Particles& p, const std::vector<std::int32_t>& unknown,
                      const std::vector<double>& solution, const std::vector<Vec3>& u_star, const StepContext& c,
                      double dt, std::span<double> pressure);

// ∇p_i: symmetric form Σ_j V (p_i + p_j) ∇W_ij (momentum conserving, always repulsive), scaled to the
// lattice; with kernel gradient correction on, the first-order-exact difference form L_i Σ_j V (p_j − p_i) ∇W_ij.
// The symmetric form takes the pressures relative to the free-surface value (config.surface_pressure), with which
// it is consistent. Free-surface particles (where both forms then agree) always get L_i: their support is
// truncated, and uncorrected they would feel about half the hydrostatic gradient and sink into the layer below.
// Solid neighbours take their mirror value p_i + ρ0 c_is (solid_pressure_offset), with the particle's own u*.
// Applied at once (Asai et al. 2012, step 3): u ← u* − (Δt/ρ0) ∇pⁿ⁺¹ for the fluid particles, `u` holding u* on
// entry (each particle reads only its own u*, so the update is in place and no array holds ∇p).
// With `L_given` false the correction matrices are summed in the same pair loop and written to L (as
// correction_matrices would, bit for bit), sparing a pass over the pairs.
void apply_pressure_gradient(const Particles& p, std::span<const double> pressure, std::span<Mat3> L, bool L_given,
                             const std::vector<std::uint8_t>& surface, bool corrected_interior, double dt,
                             const StepContext& c, std::vector<Vec3>& u);

// Fluid → body: the reaction on every Kind::Body particle s of the pair forces it exerts on its fluid
// neighbours in this step's momentum equation, F_s = −Σ_i (force of s on i) = Σ_i [V g_is − ρ0 V A_is ν_is (u_i − u_s)],
// g_is the pressure term of pressure_gradient with the solid's mirror pressure and A_is ν_is the viscous
// weight of predict_velocity. With the symmetric pressure gradient (kernel_gradient_correction off) exactly
// equal and opposite to what the fluid received, pair by pair; with the corrected difference form the pressure
// part is the symmetric form of the same pressures (see solid_reaction.cpp). N; per metre of thickness in 2D.
// Zero for every other particle.
void solid_reaction_forces(const Particles& p, std::span<const double> pressure, std::span<const Mat3> L,
                           const std::vector<std::uint8_t>& surface, bool corrected_interior,
                           const std::vector<Vec3>& u_star, const std::vector<double>& nu_t, double dt,
                           const StepContext& c, std::vector<Vec3>& force);

// Particle shifting (Xu et al. 2009; Lind et al. 2012): δr = −C h² ∇C, |δr| ≤ 0.2h, tangential only near
// the free surface; velocities follow by the Taylor step u' = u + (δr·∇)u. Acts on fluid particles.
// C = C_shift, or with config.shifting_scaled_by_flow C_shift × shifting_flow_factor(u, Δt), after Xu et al.
// (2009), who scale the shift by U_max Δt, the distance the fastest particle moves in the step. At rest the
// constant form keeps shifting the particles off the lattice that the pressure holds them on: a still tank
// (2D, 20 layers) reaches 3.8e-3 m/s by 3 s, 0.36 m/s by 5 s and leaves the tank at 8.5 s (measured
// 2026-12-17); scaled, it stays under 1.7e-3 m/s for 14 s.
// L empty: uncorrected gradients. `shift` and `du` are work arrays of one entry per particle (in single precision:
// see Vec3f).
void shift_particles(const Particles& p, std::span<Vec3> x, std::vector<Vec3>& u,
                     const std::vector<std::uint8_t>& surface, std::span<const Mat3> L, const StepContext& c,
                     double dt, std::span<Vec3f> shift, std::span<Vec3f> du);

// min(1, |u|max Δt / (ε cfl h)) over the fluid particles, ε = kShiftingRestFraction: full strength once the
// fastest particle covers ε of the CFL distance in a step, fading to none as the water comes to rest. With
// ε = 1 (Xu's U_max Δt as it stands) Buchner's sensor level moved from 0.523 to 0.80 (0.53 on one thread: that
// case is chaotic in its level), with ε = 0.1 to 0.61, with a per-particle |u_i| and ε = 0.01 to 0.72; global
// with ε = 0.01 it stays 0.523 and the dam breaks are unchanged after their first steps.
inline constexpr double kShiftingRestFraction = 0.01;
double shifting_flow_factor(const Particles& p, const std::vector<Vec3>& u, double dt, const StepContext& c);

// Collision of close fluid pairs (config.collision_distance > 0; the collision model of Koshizuka & Oka's MPS,
// 1996, as MPS codes use it): every pair of fluid particles closer than collision_distance·Δx at the new positions
// x that still approach each other exchanges the part (1 + e)/2 of their approach velocity along the line between
// them, e = kCollisionRestitution, each particle summing its pairs at once (Jacobi). Equal masses: momentum is
// conserved pair by pair, and a pair's kinetic energy only falls. Positions follow by Δt times the velocity change.
// `du` is a work array of one entry per particle. Returns the number of fluid particles that collided.
inline constexpr double kCollisionRestitution = 0.2;
std::int64_t collide_close_pairs(const Particles& p, std::span<Vec3> x, std::vector<Vec3>& u, const StepContext& c,
                                 double dt, std::span<Vec3f> du);

}  // namespace inundate::sim::isph
