// Scene trees: node types, children, transforms, and the domain check through composed transforms.
#include <gtest/gtest.h>

#include "scenario_test_support.hpp"

namespace inundate::scenarios {
namespace {

using testing::scenario_data;
using testing::with_scene_2d;

TEST(Scene, TwoDimensionalFileWithGroupsChildrenAndTransforms) {
  const Scenario scenario = load_scenario(scenario_data("good/dam_break_2d.yaml"));
  EXPECT_EQ(scenario.name, "dam_break_2d");
  EXPECT_EQ(scenario.source_file, scenario_data("good/dam_break_2d.yaml"));
  EXPECT_EQ(scenario.fluid.density, 998.2);
  EXPECT_EQ(scenario.solver.kernel, KernelType::CubicSpline);
  EXPECT_EQ(scenario.solver.cfl, 0.25);
  EXPECT_FALSE(scenario.solver.shifting);
  EXPECT_EQ(scenario.outputs.snapshot_interval, 0.02);

  ASSERT_EQ(scenario.scene.size(), 1u);
  const SceneNode& basin = scenario.scene[0];
  EXPECT_EQ(basin.type, NodeType::Group);
  EXPECT_EQ(basin.name, "basin");
  EXPECT_EQ(basin.source_line, 22);
  EXPECT_EQ(basin.transform.translation, (Vec{0.1, 0, 0}));
  ASSERT_EQ(basin.children.size(), 2u);

  const SceneNode& tank = basin.children[0];
  EXPECT_EQ(tank.type, NodeType::Box);
  EXPECT_EQ(tank.name, "tank");
  EXPECT_EQ(tank.source_line, 26);
  EXPECT_EQ(tank.box.min, (Vec{0, 0, 0}));
  EXPECT_EQ(tank.box.max, (Vec{3.2, 1.0, 0}));
  EXPECT_TRUE(tank.box.hollow);
  EXPECT_EQ(tank.box.open_faces, std::vector<std::string>{"ymax"});
  ASSERT_EQ(tank.children.size(), 1u);
  EXPECT_EQ(tank.children[0].type, NodeType::Water);
  EXPECT_EQ(tank.children[0].name, "column");
  EXPECT_EQ(tank.children[0].water.max, (Vec{0.6, 0.5, 0}));
  EXPECT_EQ(tank.children[0].source_line, 33);

  const SceneNode& ramp = basin.children[1];
  EXPECT_EQ(ramp.type, NodeType::Polygon);
  EXPECT_EQ(ramp.transform.translation, (Vec{2.0, 0, 0}));
  EXPECT_EQ(ramp.transform.rotation_deg, (Vec{0, 0, 0}));
  const std::vector<std::array<double, 2>> vertices{{0, 0}, {1.2, 0}, {1.2, 0.3}};
  EXPECT_EQ(ramp.polygon.vertices, vertices);

  ASSERT_EQ(scenario.outputs.gauges.size(), 2u);
  const GaugeSpec& toe = scenario.outputs.gauges[0];
  EXPECT_EQ(toe.name, "toe");
  EXPECT_EQ(toe.type, GaugeType::Front);
  EXPECT_EQ(toe.axis, 0);
  EXPECT_EQ(toe.direction, 1.0);
  EXPECT_EQ(toe.source_line, 15);
  EXPECT_EQ(scenario.outputs.gauges[1].type, GaugeType::Pressure);
  EXPECT_EQ(scenario.outputs.gauges[1].position, (Vec{3.2, 0.05, 0}));
}

TEST(Scene, ThreeDimensionalFile) {
  const Scenario scenario = load_scenario(scenario_data("good/harbour_3d.yaml"));
  EXPECT_EQ(scenario.dimension, 3);
  EXPECT_EQ(scenario.gravity, (Vec{0, 0, -9.8}));
  EXPECT_EQ(scenario.solver.h_over_dx, 1.5);
  EXPECT_TRUE(scenario.solver.smagorinsky);
  ASSERT_EQ(scenario.scene.size(), 3u);
  EXPECT_EQ(scenario.scene[0].box.open_faces, (std::vector<std::string>{"zmax", "xmax"}));
  EXPECT_EQ(scenario.scene[1].water.velocity, (Vec{0.5, 0, 0}));
  EXPECT_EQ(scenario.scene[2].transform.translation, (Vec{3, 0.3, 0}));
  EXPECT_EQ(scenario.scene[2].transform.rotation_deg, (Vec{0, 0, 30}));
  EXPECT_EQ(scenario.outputs.gauges[0].type, GaugeType::WaterLevel);
}

TEST(Scene, TwoDimensionalRotationIsOneNumberOrThreeWithXAndYZero) {
  const Scenario scenario = parse_scenario(with_scene_2d("scene:\n"
                                                         "  - {type: water, min: [0, 0], max: [1, 1], "
                                                         "transform: {rotation: 15}}\n"
                                                         "  - {type: water, min: [0, 0], max: [1, 1], "
                                                         "transform: {rotation: [0, 0, -20]}}\n"),
                                           "r.yaml");
  EXPECT_EQ(scenario.scene[0].transform.rotation_deg, (Vec{0, 0, 15}));
  EXPECT_EQ(scenario.scene[1].transform.rotation_deg, (Vec{0, 0, -20}));
}

TEST(Scene, SameNamesInDifferentParentsAreAllowed) {
  EXPECT_NO_THROW(parse_scenario(with_scene_2d("scene:\n"
                                               "  - {type: group, name: a, children: [{type: water, name: w, "
                                               "min: [0, 0], max: [1, 1]}]}\n"
                                               "  - {type: group, name: b, children: [{type: water, name: w, "
                                               "min: [0, 0], max: [1, 1]}]}\n"),
                                 "names.yaml"));
}

TEST(Scene, WaterInsideChildrenCounts) {
  const Scenario scenario = parse_scenario(
      with_scene_2d("scene:\n  - type: group\n    children:\n      - {type: water, min: [0, 0], max: [1, 1]}\n"),
      "deep.yaml");
  EXPECT_EQ(scenario.scene[0].children[0].source_line, 8);
}

// The domain check sees nodes where their composed transforms put them: a thin water layer is too
// small for dx = 0.5 on its own, but a second layer translated 1 m up (through its parent group)
// makes the bounding box 1.2 m tall.
TEST(Scene, DomainCheckComposesTransforms) {
  const std::string layer = "{type: water, min: [0, 0], max: [2, 0.2]}";
  const std::string alone = "name: t\ndimension: 2\ndx: 0.5\nduration: 1\nscene:\n  - " + layer + "\n";
  EXPECT_TRUE(testing::parse_error(alone).has_value());
  const std::string stacked = alone + "  - type: group\n    transform: {translation: [0, 0.5]}\n" +
                              "    children:\n      - type: group\n        transform: {translation: [0, 0.5]}\n" +
                              "        children: [" + layer + "]\n";
  EXPECT_NO_THROW(parse_scenario(stacked, "stacked.yaml"));
}

TEST(Scene, DomainCheckAppliesRotation) {
  // Rotated by 90 degrees, the 2 x 0.3 box stands 2 m tall at -0.3 <= x <= 0; with the water the scene
  // spans 1.3 x 2, so dx = 0.9 fits. Unrotated, the scene is only 0.3 m tall.
  const std::string text =
      "name: t\ndimension: 2\ndx: 0.9\nduration: 1\nscene:\n"
      "  - {type: water, min: [0, 0], max: [1, 0.3]}\n"
      "  - {type: box, min: [0, 0], max: [2, 0.3], transform: {rotation: 90}}\n";
  EXPECT_NO_THROW(parse_scenario(text, "rotated.yaml"));
  std::string unrotated = text;
  unrotated.replace(unrotated.find(", transform: {rotation: 90}"), 27, "");
  const auto error = testing::parse_error(unrotated);
  ASSERT_TRUE(error.has_value());
  EXPECT_NE(std::string(error->what()).find("0.3 m along y"), std::string::npos) << error->what();
}

}  // namespace
}  // namespace inundate::scenarios
