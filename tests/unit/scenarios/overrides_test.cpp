// --set PATH=VALUE: paths into the file, into keys the file lacks, and the errors for bad ones.
#include <gtest/gtest.h>

#include "scenario_test_support.hpp"

namespace inundate::scenarios {
namespace {

using testing::minimal_2d;
using testing::scenario_data;

Scenario load_2d(const std::vector<std::string>& settings) {
  std::vector<Override> overrides;
  for (const std::string& setting : settings) overrides.push_back(parse_override(setting));
  return load_scenario(scenario_data("good/dam_break_2d.yaml"), overrides);
}

std::optional<ScenarioError> override_error(const std::string& setting) {
  return testing::error_from([&] { load_2d({setting}); });
}

TEST(ParseOverride, SplitsAtTheFirstEquals) {
  const Override parsed = parse_override("name=a=b");
  EXPECT_EQ(parsed.path, "name");
  EXPECT_EQ(parsed.value, "a=b");
  EXPECT_EQ(parse_override("dx=").value, "");
}

TEST(ParseOverride, RejectsTextWithoutPath) {
  const auto missing = testing::error_from([] { parse_override("solver.cfl"); });
  ASSERT_TRUE(missing.has_value());
  EXPECT_EQ(missing->line(), 0);
  EXPECT_EQ(std::string(missing->what()),
            "--set solver.cfl: no '=' in the override; expected PATH=VALUE, e.g. solver.cfl=0.1");
  EXPECT_TRUE(testing::error_from([] { parse_override("=3"); }).has_value());
}

TEST(Overrides, SetValuesPresentInTheFile) {
  const Scenario scenario =
      load_2d({"dx=0.02", "solver.cfl=0.1", "fluid.density=1025", "solver.kernel=wendland_c2",
               "outputs.gauges.toe.position.0=0.4", "outputs.gauges.1.position.1=0.2", "name=renamed"});
  EXPECT_EQ(scenario.dx, 0.02);
  EXPECT_EQ(scenario.solver.cfl, 0.1);
  EXPECT_EQ(scenario.fluid.density, 1025.0);
  EXPECT_EQ(scenario.solver.kernel, KernelType::WendlandC2);
  EXPECT_EQ(scenario.outputs.gauges[0].position, (Vec{0.4, 0, 0}));
  EXPECT_EQ(scenario.outputs.gauges[1].position, (Vec{3.2, 0.2, 0}));
  EXPECT_EQ(scenario.name, "renamed");
}

TEST(Overrides, SceneNodesByNameOrIndexWithChildrenImplicitOrExplicit) {
  const Scenario scenario = load_2d({"scene.basin.tank.max.0=4", "scene.0.children.0.max.1=1.5",
                                     "scene.0.0.column.max.1=0.25", "scene.basin.ramp.vertices.2.1=0.4",
                                     "scene.basin.tank.open_faces.0=xmax", "scene.basin.transform.translation.1=0.5"});
  const SceneNode& basin = scenario.scene[0];
  const SceneNode& tank = basin.children[0];
  EXPECT_EQ(tank.box.max, (Vec{4, 1.5, 0}));
  EXPECT_EQ(tank.box.open_faces, std::vector<std::string>{"xmax"});
  EXPECT_EQ(tank.children[0].water.max, (Vec{0.6, 0.25, 0}));
  EXPECT_EQ(basin.children[1].polygon.vertices[2][1], 0.4);
  EXPECT_EQ(basin.transform.translation, (Vec{0.1, 0.5, 0}));
}

TEST(Overrides, TypeNameMayPrecedeTheNodesOwnKeys) {
  const Scenario scenario = load_2d({"scene.basin.tank.box.max.1=0.8", "scene.basin.tank.column.water.max.0=0.7"});
  EXPECT_EQ(scenario.scene[0].children[0].box.max, (Vec{3.2, 0.8, 0}));
  EXPECT_EQ(scenario.scene[0].children[0].children[0].water.max, (Vec{0.7, 0.5, 0}));
  const auto error = override_error("scene.basin.tank.box.hollw=true");
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(std::string(error->what()),
            "--set scene.basin.tank.box.hollw: unknown key 'hollw' in box node scene.basin.tank; did you mean "
            "'hollow'?");
}

TEST(Overrides, CreateSchemaKeysMissingFromTheFile) {
  const std::vector<Override> overrides{{"solver.cfl", "0.3"},
                                        {"gravity.0", "1.5"},
                                        {"scene.pool.transform.rotation", "45"},
                                        {"scene.pool.velocity.0", "2"},
                                        {"outputs.gauge_interval", "0.1"},
                                        {"fluid.kinematic_viscosity", "0"}};
  const Scenario scenario = parse_scenario(minimal_2d(), "m.yaml", overrides);
  EXPECT_EQ(scenario.solver.cfl, 0.3);
  EXPECT_EQ(scenario.solver.alpha, SolverSettings{}.alpha);
  EXPECT_EQ(scenario.gravity, (Vec{1.5, -9.81, 0}));
  EXPECT_EQ(scenario.scene[0].transform.rotation_deg, (Vec{0, 0, 45}));
  EXPECT_EQ(scenario.scene[0].water.velocity, (Vec{2, 0, 0}));
  EXPECT_EQ(scenario.outputs.gauge_interval, 0.1);
  EXPECT_EQ(scenario.fluid.kinematic_viscosity, 0.0);
}

TEST(Overrides, ComponentOfASingleNumberRotation) {
  const Scenario scenario = parse_scenario(
      testing::with_scene_2d("scene:\n  - {type: water, min: [0, 0], max: [1, 1], transform: {rotation: 30}}\n"),
      "r.yaml", {{"scene.0.transform.rotation.2", "60"}});
  EXPECT_EQ(scenario.scene[0].transform.rotation_deg, (Vec{0, 0, 60}));
}

TEST(Overrides, LaterOverridesWin) { EXPECT_EQ(load_2d({"dx=0.5", "dx=0.03"}).dx, 0.03); }

TEST(Overrides, UnknownKeySuggestsTheClosest) {
  const auto error = override_error("solver.clf=0.1");
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(std::string(error->what()), "--set solver.clf: unknown key 'clf' in solver; did you mean 'cfl'?");
  EXPECT_EQ(error->line(), 0);
  EXPECT_EQ(error->key(), "solver.clf");
}

TEST(Overrides, UnknownPathsElsewhere) {
  struct Case {
    const char* setting;
    const char* message;
  };
  const Case cases[] = {
      {"durration=3", "--set durration: unknown key 'durration' at the top level; did you mean 'duration'?"},
      {"scene.basin.tank.mx.0=1",
       "--set scene.basin.tank.mx.0: no key or child node 'mx' in box node scene.basin.tank; did you mean 'max'?"},
      {"scene.pool.max.0=1", "--set scene.pool.max.0: no node named 'pool' in scene; names: basin"},
      {"scene.3.max.0=1", "--set scene.3.max.0: '3' is not an index into scene; expected 0 to 0"},
      {"gravity.2=0", "--set gravity.2: '2' is not an index into gravity; expected 0 to 1"},
      {"outputs.gauges.tow.position.0=1",
       "--set outputs.gauges.tow.position.0: no entry named 'tow' in outputs.gauges; did you mean 'toe'?"},
      {"scene.bsin.tank.max.0=1", "--set scene.bsin.tank.max.0: no node named 'bsin' in scene; did you mean 'basin'?"},
      {"outputs.gauges.toe.pos.0=1",
       "--set outputs.gauges.toe.pos.0: unknown key 'pos' in outputs.gauges.toe; did you mean 'position'?"},
      {"solver..cfl=1",
       "--set solver..cfl: the path has an empty part; expected keys separated by single dots, "
       "e.g. solver.cfl"},
  };
  for (const Case& c : cases) {
    const auto error = override_error(c.setting);
    ASSERT_TRUE(error.has_value()) << c.setting;
    EXPECT_EQ(std::string(error->what()), c.message);
    EXPECT_EQ(error->line(), 0);
  }
}

TEST(Overrides, PathMustEndAtASingleValue) {
  struct Case {
    const char* setting;
    const char* message;
  };
  const Case cases[] = {
      {"solver=3",
       "--set solver: 'solver' is a map, not a single value; expected a path to one value in it, e.g. "
       "solver.kernel"},
      {"gravity=1",
       "--set gravity: 'gravity' is a list of numbers, not a single value; expected a path to one value "
       "in it, e.g. gravity.0"},
      {"dx.0=1", "--set dx.0: 'dx' is a single value; expected the path to end there"},
      {"scene.basin=1",
       "--set scene.basin: 'scene.basin' is a scene node, not a single value; expected a path to "
       "one of its values, e.g. scene.basin.name"},
  };
  for (const Case& c : cases) {
    const auto error = override_error(c.setting);
    ASSERT_TRUE(error.has_value()) << c.setting;
    EXPECT_EQ(std::string(error->what()), c.message);
  }
}

TEST(Overrides, ValuesAreCheckedLikeTheFile) {
  struct Case {
    const char* setting;
    const char* message;
  };
  const Case cases[] = {
      {"dx=abc", "--set dx: expected a number, got 'abc'"},
      {"solver.cfl=2", "--set solver.cfl: 2 is out of range; allowed: 0 < cfl <= 1"},
      {"solver.shifting=1", "--set solver.shifting: expected true or false, got '1'"},
      {"solver.ppe_max_iterations=many", "--set solver.ppe_max_iterations: expected an integer, got 'many'"},
      {"scene.basin.tank.max.1=-1",
       "--set scene.basin.tank.max.1: min y (0) is not below max y (-1); expected min < "
       "max in every component"},
      {"scene.basin.ramp.type=circle",
       "--set scene.basin.ramp.type: unknown node type 'circle'; expected one of: group, box, polygon, water, "
       "domain, terrain, buildings, mesh, sea, bore, debris, gauge, clip, wave_maker, inflow, outflow"},
      {"scene.basin.ramp.name=tank",
       "--set scene.basin.ramp.name: duplicate node name 'tank' (also on line 26); expected unique names among "
       "sibling nodes"},
      {"dx=2",
       "--set dx: 2 is larger than the domain: the bounding box of the scene is 1 m along y; expected dx "
       "<= 1"},
  };
  for (const Case& c : cases) {
    const auto error = override_error(c.setting);
    ASSERT_TRUE(error.has_value()) << c.setting;
    EXPECT_EQ(std::string(error->what()), c.message);
    EXPECT_EQ(error->line(), 0);
  }
}

TEST(Overrides, CreatedValuesAreCheckedToo) {
  const auto error = testing::parse_error(minimal_2d(), {{"solver.alpha", "3"}});
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(std::string(error->what()), "--set solver.alpha: 3 is out of range; allowed: 0 <= alpha <= 1");
}

TEST(Overrides, ListsCanBeChangedButNotExtended) {
  const auto error = testing::parse_error(minimal_2d(), {{"outputs.gauges.0.name", "x"}});
  ASSERT_TRUE(error.has_value());
  EXPECT_NE(std::string(error->what()).find("--set outputs.gauges.0.name: 'outputs.gauges' is not in the file"),
            std::string::npos)
      << error->what();
}

}  // namespace
}  // namespace inundate::scenarios
