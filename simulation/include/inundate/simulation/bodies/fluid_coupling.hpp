#pragma once
// Two-way coupling of rigid bodies and the ISPH fluid at the fluid's Δt (seed; Asai, Li, Chandra & Takase
// 2021, CMAME 377:113681): body particles are moving walls for the fluid (velocity v + ω × r, in the PPE
// through their mirror pressure); the fluid's force and torque on a body are the reactions of the pair
// forces its particles exerted on the fluid in that step (IsphSolver::body_particle_forces), so momentum is
// exchanged in equal and opposite amounts; then one BodySystem step (Newton–Euler + ETI contacts) with
// that force, and the body particles follow their bodies.
//
// Staggering: the fluid step sees the bodies at tⁿ (poses and velocities); the bodies integrate with the
// fluid force of [tⁿ, tⁿ⁺¹] (semi-implicit Euler: kick, contacts, drift), as the seed does.
//
// Added-mass stabilisation: that explicit exchange is unstable for bodies lighter than the fluid they
// accelerate (the fluid answers a velocity change δv of the body with −m_a δv/Δt one step later, so δv
// grows by −m_a/m per step; measured: a box of density 500 heaving at the surface blew up in 5 steps). The
// body is therefore given an artificial added mass μ = ρ0 V (the displaced fluid's mass; inertia scaled
// alike) whose force μ a_{n−1} is added back from the previous step's acceleration (fictitious-mass
// partitioned scheme, Baek & Karniadakis 2012, J. Comput. Phys. 231:629):
//   (m + μ) aⁿ = F + m g + μ aⁿ⁻¹,
// which leaves every steady or uniformly accelerated motion unchanged (aⁿ = aⁿ⁻¹ ⇒ m a = F + m g) and damps
// the loop's amplification to (μ − m_a)/(m + μ). aⁿ⁻¹ is the acceleration of the previous kick (fluid and
// gravity, not contact impulses); it is state, kept in AddedMassState and in checkpoints.
#include <cstdint>
#include <span>
#include <vector>

#include "inundate/simulation/bodies/body_particles.hpp"
#include "inundate/simulation/bodies/body_system.hpp"
#include "inundate/simulation/bodies/drag_coupling.hpp"
#include "inundate/simulation/isph/isph_solver.hpp"

namespace inundate::sim {

struct BodyFluidLoads {
  std::vector<Vec3> force;   // per body, N (per metre in 2D)
  std::vector<Vec3> torque;  // per body, about its centre of mass, N m
};

// F_b = Σ_{s ∈ b} f_s, τ_b = Σ_{s ∈ b} (x_s − c_b) × f_s over the body particles of each body.
BodyFluidLoads sum_fluid_loads(const Particles& p, const std::vector<Vec3>& particle_force,
                               const std::vector<RigidBody>& bodies);

// Contact impulse on each body over its last step (Σ over its contacts of λ_n n + λ_t, with the sign of
// the side it is on), N s.
std::vector<Vec3> contact_impulse_per_body(const BodySystem& bodies);

struct AddedMassState {
  std::vector<double> ratio;               // μ/m = ρ0/ρ_body per body (0: none)
  std::vector<Vec3> acceleration;          // of the last kick, per body
  std::vector<Vec3> angular_acceleration;  // of the last kick, per body (world)
};

struct CoupledStepReport {
  StepReport fluid;
  BodyStepReport bodies;
  BodyFluidLoads loads;
  std::vector<Vec3> contact_impulse;  // per body, N s
};

// Keeps fluid particles out of the solids: a fluid particle whose new position lies closer than `clearance`
// to a body's surface (its body-frame signed distance) or to a static (the walls' grid distance) is moved out
// along the surface normal to that distance, and an approaching normal velocity relative to the surface is
// removed (inelastic: it never adds energy). Without it a fluid particle squeezed into the sub-spacing gap
// under a body resting on the floor is isolated from the other fluid, its pressure is pinned to 0, and the
// body's motion ejects it through the wall (measured in eti_dam_break). Returns the number moved.
std::int64_t keep_fluid_out_of_solids(const Particles& p, const std::vector<RigidBody>& bodies,
                                      std::span<const StaticDistance* const> statics, double clearance,
                                      std::span<Vec3> x, std::vector<Vec3>& u);

// Largest Δt of the fluid's limits with the bodies' surface speeds in the CFL condition as well
// (Δt ≤ cfl h / max|v + ω × r| over the body particles).
double coupled_time_step(const IsphSolver& solver, const Particles& p);

// One coupled step of Δt: fluid step → loads (the sub-resolution bodies in `drag`: drag and buoyancy of the
// flow after the fluid step, drag_coupling.hpp) → bodies.step(Δt, statics) → body particles moved. On a
// SimulationFailure of the fluid step nothing has changed (bodies untouched).
CoupledStepReport coupled_step(IsphSolver& solver, Particles& p, BodySystem& bodies, const BodyParticleFrames& frames,
                               std::span<const StaticDistance* const> statics, AddedMassState& added_mass,
                               std::span<const DragBody> drag, double dt, std::int64_t step_index, PhaseTimes& times);

}  // namespace inundate::sim
