#pragma once
// Scenario (scenarios/) → solver settings and gauges (simulation/).
#include "inundate/geometry/seed_particles.hpp"
#include "inundate/scenarios/scenario.hpp"
#include "inundate/simulation/gauges.hpp"
#include "inundate/simulation/isph/config.hpp"

namespace inundate::tools {

// The computational domain is the box of all seeded particles grown by half its largest extent on every
// side and by a full extent upwards (room for splash); a particle beyond it stops the run.
// The pressure of the free-surface particles (solver.free_surface_pressure): ρ0|g|Δx/2, or 0.
double free_surface_pressure(const scenarios::Scenario& s);

sim::IsphConfig make_isph_config(const scenarios::Scenario& s, const geometry::SeedResult& seed);
std::vector<sim::GaugeDefinition> make_gauges(const scenarios::Scenario& s);

}  // namespace inundate::tools
