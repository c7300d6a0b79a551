#pragma once
// Scene graph → particles on the lattice x = (i + ½) Δx: fluid in water regions (at least Δx/2 from any
// solid), solid particles in `layers` layers inside every solid — the first layer `wall` (in the PPE),
// deeper ones `dummy` (pressure from their nearest wall particle), with outward normals.
#include "inundate/scenarios/scenario.hpp"
#include "inundate/simulation/particles.hpp"

namespace inundate::geometry {

// Solid layers needed to fill the kernel support 2h: ceil(2 h/Δx).
int solid_layers(double h_over_dx);

struct SeedResult {
  sim::Particles particles;
  sim::Vec3 bounds_min, bounds_max;  // of all particles
};

// Throws std::runtime_error (naming the node) when a node yields no particles.
SeedResult seed_particles(const scenarios::Scenario& scenario);

}  // namespace inundate::geometry
