#pragma once
// Settings of the stabilized ISPH solver (Asai, Aly, Sonoda & Sakai 2012), in the solver's own terms.
#include "inundate/simulation/kernels.hpp"
#include "inundate/simulation/vec3.hpp"

namespace inundate::sim {

struct IsphConfig {
  int dimension = 2;
  double dx = 0.0;          // initial particle spacing
  double h = 0.0;           // smoothing length
  KernelType kernel = KernelType::WendlandC2;
  double density = 1000.0;  // ρ0
  double viscosity = 1e-6;  // ν
  Vec3 gravity{0, -9.81, 0};

  double cfl = 0.2;
  double alpha = 0.01;   // PPE source blend (density-invariance weight)
  double beta = 0.97;    // free surface when n_i < β n0
  // The Dirichlet value of the free-surface particles. p = 0 holds at the surface the particles fill, which lies
  // half a spacing beyond their centres: there the hydrostatic ρ0|g|Δx/2 (tools: solver.free_surface_pressure).
  // A constant: the corrected difference form of the gradient does not see it, only the pressures do (gauges,
  // loads on bodies, the wall pressure).
  double surface_pressure = 0.0;
  double ppe_tolerance = 1e-6;
  int ppe_max_iterations = 1000;

  bool shifting = true;
  double shifting_coefficient = 0.2;
  // C_shift × min(1, |u|max Δt/(0.01 cfl h)) instead of C_shift (scenario solver.shifting_scale: flow).
  bool shifting_scaled_by_flow = true;
  bool smagorinsky = false;
  double smagorinsky_cs = 0.12;
  bool kernel_gradient_correction = true;
  // Fluid pairs closer than this many spacings collide inelastically (isph/collision.cpp); 0: off.
  double collision_distance = 0.0;
  // A free surface consistent with still water (solver.hydrostatic_surface; README, "The shoreline"). The PPE rows
  // next to the free surface take the Laplacian of p − ρ0 g·x: the hydrostatic part, which their truncated support
  // does not reproduce, moves to the source, and those rows drop the α density term (the missing row above them is
  // no density deficit). A free-surface particle's correction matrix omits its free-surface neighbours, whose
  // pressure difference to it is zero by construction. Still water at a shoreline then stays still; violent
  // impacts need the collisions with it (Buchner's tank loses a spray particle without them).
  bool hydrostatic_surface = false;
  // With hydrostatic_surface (solver.thin_layers; README, "The shoreline"): fluid in a layer on a wall no more than
  // kThinLayerRows (2.5) rows thick, which the kernel cannot resolve a pressure in, is free-surface with a
  // prescribed hydrostatic pressure under the top of its column (isph/number_density.cpp), and the wall mirror's
  // along-wall part holds such a film against draining but does not carry it up the wall (isph/corrector.cpp).
  bool thin_layers = false;
  // Added to ν in the viscous term between fluid particles (m²/s; solver.numerical_viscosity): the simplest form
  // of SPH's artificial viscosity. Not at walls and bodies, where it would add a no-slip shear ν u/(Δx/2) that
  // stops a thin runup tongue. With hydrostatic_surface, 2e-4 at Δx = 0.01 m damps the last growing mode of a
  // thin layer on a slope (tests/bench/shoreline_jacobian_probe.cpp).
  double numerical_viscosity = 0.0;
  // Bed friction: the log law of the wall on fluid next to Kind::Wall particles (isph/wall_function.hpp), with
  // equivalent sand roughness k_s (m; 0 = smooth). Off: the molecular no-slip viscous term alone.
  bool wall_function = false;
  double wall_roughness = 0.0;

  double dt_max = 1e-2;
  // Speed scale for the CFL limit while the flow is still slow: Δt ≤ cfl·h / max(|u|max, u_ref). With the
  // small α of the blended PPE source, a still tank with a long Δt drifts into its walls; √(2 g H) of the
  // initial water column is the speed any free-surface flow of that depth can reach.
  double reference_speed = 0.0;
  int reorder_interval = 20;

  // A particle outside this box is a failure (it left the computational domain).
  Vec3 domain_min{-1e30, -1e30, -1e30};
  Vec3 domain_max{1e30, 1e30, 1e30};
};

}  // namespace inundate::sim
