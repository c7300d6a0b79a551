// Keys left out of a file take the defaults that scenario.hpp documents.
#include <gtest/gtest.h>

#include "scenario_test_support.hpp"

namespace inundate::scenarios {
namespace {

using testing::minimal_2d;

TEST(Defaults, MinimalTwoDimensionalScenarioGetsEveryDefault) {
  const Scenario scenario = parse_scenario(minimal_2d(), "minimal.yaml");
  EXPECT_EQ(scenario.name, "minimal");
  EXPECT_EQ(scenario.source_file, "minimal.yaml");
  EXPECT_EQ(scenario.dimension, 2);
  EXPECT_EQ(scenario.dx, 0.01);
  EXPECT_EQ(scenario.duration, 1.0);
  EXPECT_EQ(scenario.gravity, (Vec{0, -9.81, 0}));

  const FluidSettings fluid;
  EXPECT_EQ(scenario.fluid.density, fluid.density);
  EXPECT_EQ(scenario.fluid.kinematic_viscosity, fluid.kinematic_viscosity);

  const SolverSettings solver;
  EXPECT_EQ(scenario.solver.kernel, KernelType::WendlandC2);
  EXPECT_EQ(scenario.solver.h_over_dx, solver.h_over_dx);
  EXPECT_EQ(scenario.solver.cfl, solver.cfl);
  EXPECT_EQ(scenario.solver.alpha, solver.alpha);
  EXPECT_EQ(scenario.solver.free_surface_beta, solver.free_surface_beta);
  EXPECT_EQ(scenario.solver.ppe_tolerance, solver.ppe_tolerance);
  EXPECT_EQ(scenario.solver.ppe_max_iterations, solver.ppe_max_iterations);
  EXPECT_EQ(scenario.solver.shifting, solver.shifting);
  EXPECT_EQ(scenario.solver.shifting_coefficient, solver.shifting_coefficient);
  EXPECT_EQ(scenario.solver.shifting_scale, ShiftingScale::Flow);
  EXPECT_EQ(scenario.solver.smagorinsky, solver.smagorinsky);
  EXPECT_EQ(scenario.solver.smagorinsky_cs, solver.smagorinsky_cs);
  EXPECT_EQ(scenario.solver.free_surface_pressure, FreeSurfacePressure::HalfSpacing);
  EXPECT_EQ(scenario.solver.wall_friction, WallFriction::None);
  EXPECT_EQ(scenario.solver.wall_roughness, solver.wall_roughness);
  EXPECT_EQ(scenario.solver.kernel_gradient_correction, solver.kernel_gradient_correction);
  EXPECT_EQ(scenario.solver.collision_distance, 0.0);
  EXPECT_FALSE(scenario.solver.hydrostatic_surface);
  EXPECT_FALSE(scenario.solver.thin_layers);
  EXPECT_EQ(scenario.solver.numerical_viscosity, 0.0);
  EXPECT_EQ(scenario.solver.dt_max, solver.dt_max);
  EXPECT_EQ(scenario.solver.dt_initial, solver.dt_initial);
  EXPECT_EQ(scenario.solver.reorder_interval, solver.reorder_interval);

  const OutputSettings outputs;
  EXPECT_EQ(scenario.outputs.snapshot_interval, outputs.snapshot_interval);
  EXPECT_EQ(scenario.outputs.checkpoint_interval, outputs.checkpoint_interval);
  EXPECT_EQ(scenario.outputs.gauge_interval, outputs.gauge_interval);
  EXPECT_TRUE(scenario.outputs.gauges.empty());

  ASSERT_EQ(scenario.scene.size(), 1u);
  const SceneNode& pool = scenario.scene[0];
  EXPECT_EQ(pool.type, NodeType::Water);
  EXPECT_EQ(pool.name, "pool");
  EXPECT_EQ(pool.transform.translation, (Vec{0, 0, 0}));
  EXPECT_EQ(pool.transform.rotation_deg, (Vec{0, 0, 0}));
  EXPECT_EQ(pool.water.min, (Vec{0, 0, 0}));
  EXPECT_EQ(pool.water.max, (Vec{1, 0.5, 0}));
  EXPECT_EQ(pool.water.velocity, (Vec{0, 0, 0}));
  EXPECT_EQ(pool.source_line, 6);
}

TEST(Defaults, ThreeDimensionalGravityPointsDownZ) {
  const Scenario scenario = parse_scenario(
      "name: cube\ndimension: 3\ndx: 0.1\nduration: 1\n"
      "scene:\n  - {type: water, min: [0, 0, 0], max: [1, 1, 1]}\n",
      "cube.yaml");
  EXPECT_EQ(scenario.gravity, (Vec{0, 0, -9.81}));
  EXPECT_EQ(scenario.scene[0].water.max, (Vec{1, 1, 1}));
}

TEST(Defaults, EmptySectionsMeanDefaults) {
  const Scenario scenario = parse_scenario(minimal_2d("fluid:\nsolver: {}\noutputs:\n"), "empty.yaml");
  EXPECT_EQ(scenario.fluid.density, 1000.0);
  EXPECT_EQ(scenario.solver.cfl, 0.2);
  EXPECT_EQ(scenario.outputs.checkpoint_interval, 200);
}

TEST(Defaults, BoxIsSolidUnlessHollow) {
  const Scenario scenario = parse_scenario(testing::with_scene_2d("scene:\n"
                                                                  "  - {type: water, min: [0, 0], max: [1, 1]}\n"
                                                                  "  - {type: box, min: [1, 0], max: [2, 1]}\n"),
                                           "box.yaml");
  const SceneNode& box = scenario.scene[1];
  EXPECT_EQ(box.type, NodeType::Box);
  EXPECT_FALSE(box.box.hollow);
  EXPECT_TRUE(box.box.open_faces.empty());
  EXPECT_TRUE(box.name.empty());
}

TEST(Defaults, GaugeAxisAndDirectionDefaults) {
  const Scenario scenario = parse_scenario(
      minimal_2d("outputs:\n  gauges:\n    - {name: level, type: water_level, position: [0.5, 0]}\n"), "g.yaml");
  ASSERT_EQ(scenario.outputs.gauges.size(), 1u);
  const GaugeSpec& gauge = scenario.outputs.gauges[0];
  EXPECT_EQ(gauge.name, "level");
  EXPECT_EQ(gauge.type, GaugeType::WaterLevel);
  EXPECT_EQ(gauge.position, (Vec{0.5, 0, 0}));
  EXPECT_EQ(gauge.axis, 0);
  EXPECT_EQ(gauge.direction, 1.0);
  EXPECT_EQ(gauge.source_line, 7);
}

TEST(Defaults, NumbersInSeveralSpellings) {
  const Scenario scenario = parse_scenario(
      minimal_2d("fluid: {density: +1.025e3, kinematic_viscosity: .5e-6}\ngravity: [0, -10]\n"), "n.yaml");
  EXPECT_EQ(scenario.fluid.density, 1025.0);
  EXPECT_EQ(scenario.fluid.kinematic_viscosity, 0.5e-6);
  EXPECT_EQ(scenario.gravity, (Vec{0, -10, 0}));
}

}  // namespace
}  // namespace inundate::scenarios
