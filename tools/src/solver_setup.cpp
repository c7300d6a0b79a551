#include "inundate/tools/solver_setup.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace inundate::tools {

double free_surface_pressure(const scenarios::Scenario& s) {
  if (s.solver.free_surface_pressure == scenarios::FreeSurfacePressure::Zero) return 0.0;
  const double g = std::sqrt(s.gravity[0] * s.gravity[0] + s.gravity[1] * s.gravity[1] +
                             (s.dimension == 3 ? s.gravity[2] * s.gravity[2] : 0.0));
  return s.fluid.density * g * 0.5 * s.dx;
}

sim::IsphConfig make_isph_config(const scenarios::Scenario& s, const geometry::SeedResult& seed) {
  sim::IsphConfig c;
  c.dimension = s.dimension;
  c.dx = s.dx;
  c.h = s.solver.h_over_dx * s.dx;
  c.kernel = s.solver.kernel == scenarios::KernelType::CubicSpline ? sim::KernelType::CubicSpline
                                                                   : sim::KernelType::WendlandC2;
  c.density = s.fluid.density;
  c.viscosity = s.fluid.kinematic_viscosity;
  c.gravity = {s.gravity[0], s.gravity[1], s.dimension == 3 ? s.gravity[2] : 0.0};
  c.cfl = s.solver.cfl;
  c.alpha = s.solver.alpha;
  c.beta = s.solver.free_surface_beta;
  c.surface_pressure = free_surface_pressure(s);
  c.ppe_tolerance = s.solver.ppe_tolerance;
  c.ppe_max_iterations = s.solver.ppe_max_iterations;
  c.shifting = s.solver.shifting;
  c.shifting_coefficient = s.solver.shifting_coefficient;
  c.shifting_scaled_by_flow = s.solver.shifting_scale == scenarios::ShiftingScale::Flow;
  c.smagorinsky = s.solver.smagorinsky;
  c.smagorinsky_cs = s.solver.smagorinsky_cs;
  c.wall_function = s.solver.wall_friction == scenarios::WallFriction::LogLaw;
  c.wall_roughness = s.solver.wall_roughness;
  c.kernel_gradient_correction = s.solver.kernel_gradient_correction;
  c.collision_distance = s.solver.collision_distance;
  c.hydrostatic_surface = s.solver.hydrostatic_surface;
  c.thin_layers = s.solver.thin_layers;
  c.numerical_viscosity = s.solver.numerical_viscosity;
  c.dt_max = s.solver.dt_max;
  c.reorder_interval = s.solver.reorder_interval;
  double top = -1e300, bottom = 1e300;
  const auto& P = seed.particles;
  const int vertical = s.dimension - 1;
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.kind[i] == sim::Kind::Fluid) {
      top = std::max(top, P.position[i][vertical]);
      bottom = std::min(bottom, P.position[i][vertical]);
    }
  if (top >= bottom) c.reference_speed = std::sqrt(2.0 * sim::norm(c.gravity) * (top - bottom + s.dx));
  double extent = 0.0;
  for (int d = 0; d < s.dimension; ++d) extent = std::max(extent, seed.bounds_max[d] - seed.bounds_min[d]);
  for (int d = 0; d < s.dimension; ++d) {
    // Upwards a full extent: a run-up jet along a wall can climb well above an open tank.
    c.domain_min[d] = seed.bounds_min[d] - 0.5 * extent;
    c.domain_max[d] = seed.bounds_max[d] + (d == s.dimension - 1 ? 1.0 : 0.5) * extent;
  }
  return c;
}

std::vector<sim::GaugeDefinition> make_gauges(const scenarios::Scenario& s) {
  std::vector<sim::GaugeDefinition> out;
  for (const auto& g : s.outputs.gauges) {
    sim::GaugeDefinition d;
    d.name = g.name;
    switch (g.type) {
      case scenarios::GaugeType::Front: d.kind = sim::GaugeKind::Front; break;
      case scenarios::GaugeType::WaterLevel: d.kind = sim::GaugeKind::WaterLevel; break;
      case scenarios::GaugeType::Pressure: d.kind = sim::GaugeKind::Pressure; break;
      case scenarios::GaugeType::Depth: d.kind = sim::GaugeKind::Depth; break;
      case scenarios::GaugeType::Velocity: d.kind = sim::GaugeKind::Velocity; break;
    }
    d.position = {g.position[0], g.position[1], g.position[2]};
    d.axis = g.axis;
    d.direction = g.direction;
    out.push_back(d);
  }
  // Transects: water-level gauges NAME.000 ... evenly along the line, both ends included.
  const int horizontal = s.dimension - 1;
  for (const auto& t : s.outputs.transects) {
    double length2 = 0.0;
    for (int a = 0; a < horizontal; ++a) length2 += (t.to[a] - t.from[a]) * (t.to[a] - t.from[a]);
    const int n = t.points > 0 ? t.points : std::max(2, 1 + static_cast<int>(std::ceil(std::sqrt(length2) / (2.0 * s.dx) - 1e-9)));
    for (int k = 0; k < n; ++k) {
      const double w = static_cast<double>(k) / (n - 1);
      sim::GaugeDefinition d;
      char suffix[16];
      std::snprintf(suffix, sizeof suffix, ".%03d", k);
      d.name = t.name + suffix;
      d.kind = sim::GaugeKind::WaterLevel;
      for (int a = 0; a < horizontal; ++a) d.position[a] = t.from[a] + w * (t.to[a] - t.from[a]);
      out.push_back(d);
    }
  }
  return out;
}

}  // namespace inundate::tools
