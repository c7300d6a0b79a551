#pragma once
// The field tables of the scenario's maps other than scene nodes: top level, fluid, solver, outputs,
// gauges and transforms.
#include <vector>

#include "fields.hpp"
#include "inundate/scenarios/scenario.hpp"

namespace inundate::scenarios {

const Section<Scenario>& scenario_section();
const Section<FluidSettings>& fluid_section();
const Section<SolverSettings>& solver_section();
const Section<OutputSettings>& outputs_section();
const Section<GaugeSpec>& gauge_section();
const Section<Transform>& transform_section();

// (0, -9.81) in 2D, (0, 0, -9.81) in 3D.
std::vector<double> default_gravity(int dimension);

// 2 or 3, for reading before everything whose shape depends on it.
int read_dimension(const Value& value);

}  // namespace inundate::scenarios
