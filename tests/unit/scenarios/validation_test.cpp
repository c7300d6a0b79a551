// Range, type and consistency checks on values, one key at a time, from text.
#include <gtest/gtest.h>

#include "scenario_test_support.hpp"

namespace inundate::scenarios {
namespace {

using testing::minimal_2d;
using testing::parse_error;

struct BadValue {
  const char* extra;  // lines inserted into the minimal scenario (or the scene), starting on line 5
  int line;
  const char* message;  // the whole what()
};

void PrintTo(const BadValue& bad, std::ostream* out) { *out << bad.extra; }

class BadSetting : public ::testing::TestWithParam<BadValue> {};

TEST_P(BadSetting, IsRejectedWithTheAllowedRange) {
  const auto error = parse_error(minimal_2d(GetParam().extra));
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(std::string(error->what()), GetParam().message);
  EXPECT_EQ(error->line(), GetParam().line);
}

INSTANTIATE_TEST_SUITE_P(
    Ranges, BadSetting,
    ::testing::Values(
        BadValue{"solver:\n  h_over_dx: 2.5\n", 6,
                 "test.yaml:6:14: solver.h_over_dx: 2.5 is out of range; allowed: 1 <= h_over_dx <= 2"},
        BadValue{"solver: {h_over_dx: 0.9}\n", 5,
                 "test.yaml:5:21: solver.h_over_dx: 0.9 is out of range; allowed: 1 <= h_over_dx <= 2"},
        BadValue{"solver: {cfl: 0}\n", 5, "test.yaml:5:15: solver.cfl: 0 is out of range; allowed: 0 < cfl <= 1"},
        BadValue{"solver: {alpha: 1.01}\n", 5,
                 "test.yaml:5:17: solver.alpha: 1.01 is out of range; allowed: 0 <= alpha <= 1"},
        BadValue{"solver: {free_surface_beta: 1}\n", 5,
                 "test.yaml:5:29: solver.free_surface_beta: 1 is out of range; allowed: 0 < free_surface_beta < 1"},
        BadValue{"solver: {ppe_max_iterations: 0}\n", 5,
                 "test.yaml:5:30: solver.ppe_max_iterations: 0 is out of range; allowed: ppe_max_iterations >= 1"},
        BadValue{"solver: {ppe_max_iterations: 2.5}\n", 5,
                 "test.yaml:5:30: solver.ppe_max_iterations: expected an integer, got '2.5'"},
        BadValue{"solver: {shifting: maybe}\n", 5,
                 "test.yaml:5:20: solver.shifting: expected true or false, got 'maybe'"},
        BadValue{"solver: {kernel: wendland}\n", 5,
                 "test.yaml:5:18: solver.kernel: unknown kernel 'wendland'; did you mean 'wendland_c2'?"},
        BadValue{"solver: {kernel: gauss}\n", 5,
                 "test.yaml:5:18: solver.kernel: unknown kernel 'gauss'; expected one of: wendland_c2, cubic_spline"},
        BadValue{"solver: {dt_max: 0.001, dt_initial: 0.01}\n", 5,
                 "test.yaml:5:37: solver.dt_initial: dt_initial (0.01) is larger than dt_max (0.001); expected 0 <= "
                 "dt_initial <= dt_max"},
        BadValue{"solver: {thin_layers: true}\n", 5,
                 "test.yaml:5:23: solver.thin_layers: thin_layers needs hydrostatic_surface: true (it changes that "
                 "option's free surface)"},
        BadValue{"solver: {reorder_interval: 0}\n", 5,
                 "test.yaml:5:28: solver.reorder_interval: 0 is out of range; allowed: reorder_interval >= 1"},
        BadValue{"fluid: {kinematic_viscosity: -1e-6}\n", 5,
                 "test.yaml:5:30: fluid.kinematic_viscosity: -1e-6 is out of range; allowed: kinematic_viscosity >= 0"},
        BadValue{"fluid: {density: 0}\n", 5, "test.yaml:5:18: fluid.density: 0 is out of range; allowed: density > 0"},
        BadValue{"outputs: {snapshot_interval: -1}\n", 5,
                 "test.yaml:5:30: outputs.snapshot_interval: -1 is out of range; allowed: snapshot_interval >= 0"},
        BadValue{"outputs: {checkpoint_interval: -5}\n", 5,
                 "test.yaml:5:32: outputs.checkpoint_interval: -5 is out of range; allowed: checkpoint_interval >= 0"},
        BadValue{"outputs: {gauge_interval: -0.5}\n", 5,
                 "test.yaml:5:27: outputs.gauge_interval: -0.5 is out of range; allowed: gauge_interval >= 0"},
        BadValue{"duration: 0\n", 5,
                 "test.yaml:5:1: duration: the key 'duration' appears twice at the top level (first on line 4); "
                 "expected each key once"},
        BadValue{"solver:\n  cfl: 0.1\n  cfll: 0.2\n", 7,
                 "test.yaml:7:3: solver.cfll: unknown key 'cfll' in solver; did you mean 'cfl'?"},
        BadValue{"solver:\n  zzz: 1\n", 6,
                 "test.yaml:6:3: solver.zzz: unknown key 'zzz' in solver; allowed keys: kernel, h_over_dx, cfl, "
                 "alpha, free_surface_beta, free_surface_pressure, ppe_tolerance, ppe_max_iterations, shifting, shifting_coefficient, "
                 "shifting_scale, smagorinsky, smagorinsky_cs, wall_friction, wall_roughness, kernel_gradient_correction, collision_distance, hydrostatic_surface, thin_layers, numerical_viscosity, dt_max, dt_initial, reorder_interval"},
        BadValue{"solver: 3\n", 5,
                 "test.yaml:5:9: solver: expected a map (keys: kernel, h_over_dx, cfl, alpha, "
                 "free_surface_beta, free_surface_pressure, ppe_tolerance, ppe_max_iterations, shifting, "
                 "shifting_coefficient, shifting_scale, smagorinsky, smagorinsky_cs, wall_friction, wall_roughness, kernel_gradient_correction, collision_distance, "
                 "hydrostatic_surface, thin_layers, numerical_viscosity, dt_max, dt_initial, reorder_interval), got '3'"},
        BadValue{"gravity: [0, down]\n", 5, "test.yaml:5:14: gravity.1: expected a number, got 'down'"},
        BadValue{"gravity: -9.81\n", 5,
                 "test.yaml:5:10: gravity: expected a list of 2 numbers (one per dimension), got '-9.81'"}));

INSTANTIATE_TEST_SUITE_P(
    Gauges, BadSetting,
    ::testing::Values(
        BadValue{"outputs:\n  gauges:\n    - {name: a, type: front, position: [0, 0], axis: z}\n", 7,
                 "test.yaml:7:54: outputs.gauges.a.axis: axis z does not exist in 2D; expected x or y"},
        BadValue{"outputs:\n  gauges:\n    - {name: a, type: front, position: [0, 0], direction: 0}\n", 7,
                 "test.yaml:7:59: outputs.gauges.a.direction: 0 is not a direction; expected +1 (largest coordinate) "
                 "or -1 (smallest)"},
        BadValue{"outputs:\n  gauges:\n    - {name: a, type: pressure}\n", 7,
                 "test.yaml:7:7: outputs.gauges.a.position: missing required key 'position' in gauge "
                 "outputs.gauges.a; expected position: a list of one number per dimension"},
        BadValue{"outputs:\n  gauges:\n    - {name: a, type: pressure, position: [0, 0]}\n"
                 "    - {name: a, type: front, position: [0, 0]}\n",
                 8,
                 "test.yaml:8:14: outputs.gauges.a.name: duplicate gauge name 'a' (also on line 7); expected unique "
                 "gauge names"}));

class BadNode : public ::testing::TestWithParam<BadValue> {};

TEST_P(BadNode, IsRejectedWithTheReason) {
  const auto error = parse_error(testing::with_scene_2d(GetParam().extra));
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(std::string(error->what()), GetParam().message);
  EXPECT_EQ(error->line(), GetParam().line);
}

INSTANTIATE_TEST_SUITE_P(
    Nodes, BadNode,
    ::testing::Values(
        BadValue{"scene:\n  - {type: box, name: a.b, min: [0, 0], max: [1, 1]}\n", 6,
                 "test.yaml:6:23: scene.0.name: the name 'a.b' contains '.' or '='; expected a name without them "
                 "(they separate the parts of --set paths)"},
        BadValue{"scene:\n  - {type: box, name: 7, min: [0, 0], max: [1, 1]}\n", 6,
                 "test.yaml:6:23: scene.0.name: the name '7' is a number; expected a name with a letter in it "
                 "(numbers select by index in --set paths)"},
        BadValue{"scene:\n  - {type: box, min: [0, 0], max: [1, 1], hollow: true, open_faces: [zmax]}\n", 6,
                 "test.yaml:6:70: scene.0.open_faces.0: face 'zmax' does not exist in 2D; expected one of xmin, "
                 "xmax, ymin, ymax"},
        BadValue{"scene:\n  - {type: box, min: [0, 0], max: [1, 1], hollow: true, open_faces: [top]}\n", 6,
                 "test.yaml:6:70: scene.0.open_faces.0: unknown face 'top'; expected one of: xmin, xmax, ymin, ymax"},
        BadValue{"scene:\n  - {min: [0, 0], max: [1, 1]}\n", 6,
                 "test.yaml:6:5: scene.0.type: missing required key 'type' in scene node scene.0; expected type: one "
                 "of group, box, polygon, water, domain, terrain, buildings, mesh, sea, bore, debris, gauge, clip, "
                 "wave_maker, inflow, outflow"},
        BadValue{"scene:\n  - {type: box, min: [0, 0], max: [1, 1], vertices: [[0, 0], [1, 0], [0, 1]]}\n", 6,
                 "test.yaml:6:43: scene.0.vertices: unknown key 'vertices' in box node scene.0; allowed keys: type, "
                 "name, transform, children, min, max, hollow, open_faces"},
        BadValue{"scene:\n  - {type: polygon, vertices: [[0, 0], [1, 0]]}\n", 6,
                 "test.yaml:6:31: scene.0.vertices: expected a list of at least 3 vertices [[x, y], ...], got a list "
                 "of 2"},
        BadValue{"scene:\n  - {type: polygon, vertices: [[0, 0], [1, 0, 0], [0, 1]]}\n", 6,
                 "test.yaml:6:40: scene.0.vertices.1: expected a list of 2 numbers (a vertex [x, y]), got a list of 3"},
        BadValue{"scene:\n  - {type: water, min: [0, 0], max: [1, 1], transform: {rotation: [0, 45]}}\n", 6,
                 "test.yaml:6:67: scene.0.transform.rotation: expected a single number (degrees about z) or a list "
                 "of 3 numbers with x and y 0, got a list of 2"},
        BadValue{"scene:\n  - type: group\n    children: 3\n", 7,
                 "test.yaml:7:15: scene.0.children: expected a list of scene nodes, got '3'"},
        BadValue{"scene: {type: water}\n", 5, "test.yaml:5:8: scene: expected a list of scene nodes, got a map"}));

TEST(BadText, EmptyFile) {
  const auto error = parse_error("# nothing here\n");
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(error->line(), 1);
  EXPECT_NE(std::string(error->what()).find("the file has no scenario in it"), std::string::npos);
}

TEST(BadText, TopLevelList) {
  const auto error = parse_error("\n- a\n- b\n");
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(error->line(), 2);
  EXPECT_NE(std::string(error->what()).find("the top level is not a map"), std::string::npos);
}

TEST(BadText, MissingKeyInEmptyValue) {
  const auto error = parse_error(minimal_2d("gravity:\n"));
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(std::string(error->what()),
            "test.yaml:5:1: gravity: expected a list of 2 numbers (one per dimension), got nothing");
}

TEST(BadText, DxJustFittingTheDomainIsAccepted) {
  // The pool is 1 x 0.5; dx = 0.5 fits, dx = 0.51 does not.
  std::string text = minimal_2d();
  EXPECT_NO_THROW(parse_scenario(text.replace(text.find("dx: 0.01"), 8, "dx: 0.5"), "test.yaml"));
  text = minimal_2d();
  const auto error = parse_error(text.replace(text.find("dx: 0.01"), 8, "dx: 0.51"));
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(error->line(), 3);
}

TEST(BadText, ColumnPointsAtTheValue) {
  const auto error = parse_error(minimal_2d("solver:\n  cfl:   7\n"));
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(error->line(), 6);
  EXPECT_EQ(error->column(), 10);
  EXPECT_EQ(error->key(), "solver.cfl");
  EXPECT_EQ(error->file(), "test.yaml");
}

}  // namespace
}  // namespace inundate::scenarios
