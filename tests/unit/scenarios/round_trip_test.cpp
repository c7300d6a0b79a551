// to_yaml writes the resolved scenario; reading it back gives the same scenario.
#include <gtest/gtest.h>

#include <cmath>

#include "scenario_test_support.hpp"

namespace inundate::scenarios {
namespace {

using testing::expect_same_scenario;
using testing::scenario_data;

void expect_round_trip(const Scenario& scenario) {
  const std::string text = to_yaml(scenario);
  SCOPED_TRACE(text);
  const Scenario again = parse_scenario(text, scenario.source_file);
  expect_same_scenario(scenario, again);
  EXPECT_EQ(to_yaml(again), text);
}

TEST(RoundTrip, GoodFiles) {
  for (const char* file : {"good/dam_break_2d.yaml", "good/harbour_3d.yaml"}) {
    SCOPED_TRACE(file);
    expect_round_trip(load_scenario(scenario_data(file)));
  }
}

TEST(RoundTrip, WithOverrides) {
  expect_round_trip(load_scenario(scenario_data("good/dam_break_2d.yaml"),
                                  {{"solver.cfl", "0.123456789"}, {"scene.basin.tank.max.0", "3.3"}}));
}

TEST(RoundTrip, OutputHasEveryDefault) {
  const std::string text = to_yaml(parse_scenario(testing::minimal_2d(), "m.yaml"));
  for (const char* key :
       {"gravity: [0, -9.81]", "density: 1000", "kinematic_viscosity: 1e-06", "kernel: wendland_c2", "h_over_dx: 1.3",
        "ppe_max_iterations: 1000", "shifting: true", "reorder_interval: 20", "snapshot_interval: 0.05",
        "checkpoint_interval: 200", "gauge_interval: 0", "velocity: [0, 0]", "translation: [0, 0]", "rotation: 0"}) {
    EXPECT_NE(text.find(key), std::string::npos) << key << " not in\n" << text;
  }
}

// Numbers that only survive with full precision, and values that need quoting.
TEST(RoundTrip, ExactDoublesAndAwkwardStrings) {
  Scenario scenario;
  scenario.name = "true: or # not";
  scenario.source_file = "made.yaml";
  scenario.dimension = 3;
  scenario.dx = 0.1 + 0.2;
  scenario.duration = 1.0 / 3.0;
  scenario.gravity = {1e-300, -0.0, -9.80665};
  scenario.solver.ppe_tolerance = std::nextafter(1e-8, 1.0);
  scenario.solver.dt_initial = 5e-324;
  scenario.outputs.gauges.push_back(GaugeSpec{"front probe", GaugeType::Front, {0.1, 0.2, 0.3}, 2, -1.0, 0});

  SceneNode water;
  water.type = NodeType::Water;
  water.name = "sea";
  water.water.min = {0, 0, 0};
  water.water.max = {2.0 / 3.0, 1, 1};
  water.water.velocity = {0.1, -0.7, 1e10};
  SceneNode box;
  box.type = NodeType::Box;
  box.box.min = {-1, -1, -1};
  box.box.max = {3, 3, 3};
  box.box.hollow = true;
  box.box.open_faces = {"zmax", "ymin"};
  box.transform.rotation_deg = {1, 2, 3};
  box.transform.translation = {0.5, 0.25, 0.125};
  box.children.push_back(water);
  scenario.scene.push_back(box);
  expect_round_trip(scenario);
}

TEST(RoundTrip, TwoDimensionalPolygonAndGroups) {
  Scenario scenario;
  scenario.name = "flat";
  scenario.dimension = 2;
  scenario.dx = 0.05;
  scenario.duration = 3;
  scenario.gravity = {0, -9.81, 0};
  SceneNode polygon;
  polygon.type = NodeType::Polygon;
  polygon.name = "reef";
  polygon.polygon.vertices = {{0, 0}, {1, 0.1}, {0.5, 0.7}, {0.1, 0.3}};
  polygon.transform.rotation_deg = {0, 0, 12.5};
  SceneNode water;
  water.type = NodeType::Water;
  water.water.max = {1, 1, 0};
  SceneNode group;
  group.type = NodeType::Group;
  group.name = "site";
  group.children = {polygon, water};
  scenario.scene = {group};
  expect_round_trip(scenario);
}

}  // namespace
}  // namespace inundate::scenarios
