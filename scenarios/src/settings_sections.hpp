#pragma once
// The field tables of the scenario's maps other than scene nodes: top level, fluid, solver, outputs,
// gauges, gauge nodes and transforms.
#include <vector>

#include "fields.hpp"
#include "inundate/scenarios/scenario.hpp"

namespace inundate::scenarios {

const Section<Scenario>& scenario_section();
const Section<FluidSettings>& fluid_section();
const Section<SolverSettings>& solver_section();
const Section<OutputSettings>& outputs_section();
const Section<MapSettings>& maps_section();
const Section<GaugeSpec>& gauge_section();
const Section<TransectSpec>& transect_section();
const Section<Transform>& transform_section();
// The keys of a gauge node besides name (kind, coordinates, position, axis, direction).
const Section<GaugeNode>& gauge_node_section();

// Three components about x, y and z (rotation, angular velocity); in 2D one number (the z component) or
// three with x and y 0. `words` phrase the messages: {"degrees", "rotate", "angle"}.
struct AxesWords {
  const char* unit;
  const char* verb;
  const char* noun;
};
Vec read_about_axes(const Value& value, const AxesWords& words);
void write_about_axes(YAML::Emitter& out, const Vec& components, int dimension);
std::vector<double> three_zeros(int dimension);

// (0, -9.81) in 2D, (0, 0, -9.81) in 3D.
std::vector<double> default_gravity(int dimension);

// 2 or 3, for reading before everything whose shape depends on it.
int read_dimension(const Value& value);

}  // namespace inundate::scenarios
