#pragma once
// One step of stabilized ISPH: predictor (viscosity, gravity) → PPE with the blended source →
// corrector → particle shifting. Asai, Aly, Sonoda & Sakai (2012), J. Appl. Math. 2012:139583.
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "inundate/simulation/isph/config.hpp"
#include "inundate/simulation/isph/symmetric_matrix.hpp"
#include "inundate/simulation/isph/wall_layer.hpp"
#include "inundate/simulation/kernels.hpp"
#include "inundate/simulation/neighbours.hpp"
#include "inundate/simulation/particles.hpp"
#include "inundate/simulation/pressure_solver.hpp"
#include "inundate/simulation/run_state.hpp"

namespace inundate::sim {

struct StepReport {
  double dt = 0.0;
  int ppe_iterations = 0;
  double ppe_residual = 0.0;
  std::int64_t ppe_unknowns = 0;
  std::int64_t free_surface = 0;    // fluid particles flagged free surface
  double volume_error = 0.0;        // max |n_i/n0 - 1| over interior fluid particles
  double volume_error_mean = 0.0;   // mean |n_i/n0 - 1| over interior fluid particles
  // |Σ n0/n_i − N| / N over the N interior fluid particles: the error of the volume they fill, each particle's
  // volume estimated as V n0/n_i, against their nominal volume N V. volume_error_mean also counts the scatter of
  // n_i about n0 that a disordered arrangement of the same volume shows.
  double interior_volume_error = 0.0;
  double max_speed = 0.0;           // fluid, after the step
  std::int64_t collided = 0;        // fluid particles in a close-pair collision (config.collision_distance > 0)
};

// A step that cannot be completed. The solver leaves the particles as they were before the step.
class SimulationFailure : public std::runtime_error {
 public:
  SimulationFailure(const std::string& message, std::vector<std::size_t> offending)
      : std::runtime_error(message), offending_(std::move(offending)) {}
  const std::vector<std::size_t>& offending() const { return offending_; }

 private:
  std::vector<std::size_t> offending_;
};

class IsphSolver {
 public:
  explicit IsphSolver(IsphConfig config, std::unique_ptr<PressureSolver> pressure_solver = nullptr);
  ~IsphSolver();

  const IsphConfig& config() const { return config_; }
  const Kernel& kernel() const { return kernel_; }
  double reference_number_density() const { return n0_; }

  // Δt from the CFL, viscous and body-force limits (METHODS.md, "Time step"), capped by dt_max.
  double stable_time_step(const Particles& p) const;

  // Advances the particles by dt. `step_index` decides when particles are reordered by cell.
  // Throws SimulationFailure (particles unchanged) on NaN/Inf, a particle leaving the domain or a
  // PPE that does not converge. Phase times are added to `times`.
  StepReport step(Particles& p, double dt, std::int64_t step_index, PhaseTimes& times);

  // Neighbour list of the particle positions at the start of the last step (for gauges); dummy particles have
  // empty rows (they appear in their neighbours' rows).
  const NeighbourList& neighbours() const { return list_; }
  // The pressure Poisson system of the last step (rows: the unknown fluid particles in particle order): its rows'
  // structure only, since the entries' block holds the arrays of the steps after the solve (post_solve_arrays).
  const PoissonSystem& pressure_system() const { return system_; }
  // Fluid particles flagged free surface in the last step (1/0 per particle).
  const std::vector<std::uint8_t>& free_surface() const { return surface_; }
  // Force of the fluid on each Kind::Body particle in the last step (N; per metre in 2D), zero for the
  // others, indexed like the particles after that step: the reaction of the pressure and viscous pair terms
  // the fluid's momentum equation used (isph/solid_reaction.cpp). Sum it per body for the body's force.
  const std::vector<Vec3>& body_particle_forces() const { return body_force_; }  // empty without body particles
  // Called in each step after the corrector and shifting, before the failure checks, with the fluid's new
  // positions and velocities (all particles' arrays; change fluid entries only): a constraint that keeps fluid
  // out of moving solids (fluid_coupling.hpp). Empty: none.
  using PositionConstraint = std::function<void(const Particles&, std::span<Vec3> x, std::vector<Vec3>& u)>;
  void set_position_constraint(PositionConstraint c) { constraint_ = std::move(c); }

 private:
  IsphConfig config_;
  Kernel kernel_;
  double n0_;
  std::unique_ptr<PressureSolver> pressure_solver_;
  NeighbourList list_;
  std::vector<std::uint8_t> owners_;  // rows of list_: 0 none (dummies), 1 full (water), 2 water neighbours only
  // work arrays, reused between steps
  std::vector<double> number_density_;
  std::vector<std::uint8_t> surface_;
  std::vector<double> surface_value_;  // hydrostatic_surface: the free-surface particles' prescribed pressure
  std::vector<isph::WallLayer> wall_layers_;  // config.thin_layers (56 bytes a particle), else empty
  std::vector<Vec3> u_star_;
  std::vector<std::int32_t> unknown_;
  std::vector<double> solution_;
  std::vector<double> eddy_viscosity_;
  std::vector<Vec3> wall_accel_;        // log-law bed friction (config.wall_function), else empty
  std::vector<std::uint8_t> in_band_;
  std::vector<Vec3> body_force_;
  std::vector<std::uint8_t> bad_;
  PositionConstraint constraint_;
  PoissonSystem system_;

  // The arrays that only the steps after the pressure solve use, in the spent system's block (so the peak holds
  // the larger of the system and these, not both; at 10^6 particles 104 bytes a particle): the new pressures, the
  // correction matrices, the new positions, the shifts and their velocity steps (the collisions' too; empty when
  // off). Valid until the next step's neighbour search.
  struct PostSolveArrays {
    std::span<double> pressure;
    std::span<isph::SymmetricMatrix3> L;
    std::span<Vec3> x_new;
    std::span<Vec3f> shift, du;
  };
  PostSolveArrays post_solve_arrays(std::size_t n);
};

}  // namespace inundate::sim
