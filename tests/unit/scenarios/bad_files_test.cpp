// Each malformed file in tests/data/scenarios/bad/ fails with a message naming what is wrong, at the
// right line.
#include <gtest/gtest.h>

#include "scenario_test_support.hpp"

namespace inundate::scenarios {
namespace {

using testing::error_from;
using testing::scenario_data;

struct BadFile {
  const char* file;
  int line;
  const char* key;  // ScenarioError::key()
  const char* fragment;
};

void PrintTo(const BadFile& bad, std::ostream* out) { *out << bad.file; }

class BadScenarioFile : public ::testing::TestWithParam<BadFile> {};

TEST_P(BadScenarioFile, FailsWithMessageKeyAndLine) {
  const BadFile& bad = GetParam();
  const std::string path = scenario_data(std::string("bad/") + bad.file);
  const auto error = error_from([&] { load_scenario(path); });
  ASSERT_TRUE(error.has_value()) << "no error for " << bad.file;
  const std::string message = error->what();
  EXPECT_NE(message.find(bad.fragment), std::string::npos) << message;
  EXPECT_EQ(error->line(), bad.line) << message;
  EXPECT_EQ(error->key(), bad.key) << message;
  EXPECT_EQ(error->file(), path);
  const std::string location = path + ":" + std::to_string(bad.line) + ":" + std::to_string(error->column()) + ": ";
  EXPECT_EQ(message.rfind(location, 0), 0u) << message;
  EXPECT_GE(error->column(), 1);
}

INSTANTIATE_TEST_SUITE_P(
    Files, BadScenarioFile,
    ::testing::Values(
        BadFile{"syntax_error.yaml", 6, "", "invalid YAML: end of sequence flow not found"},
        BadFile{"unknown_top_level_key.yaml", 4, "durration",
                "unknown key 'durration' at the top level; did you mean 'duration'?"},
        BadFile{"unknown_nested_key.yaml", 7, "solver.clf", "unknown key 'clf' in solver; did you mean 'cfl'?"},
        BadFile{"wrong_type.yaml", 3, "dx", "dx: expected a number, got 'abc'"},
        BadFile{"dx_not_positive.yaml", 3, "dx", "0 is out of range; allowed: dx > 0"},
        BadFile{"dx_larger_than_domain.yaml", 3, "dx",
                "0.5 is larger than the domain: the bounding box of the scene is 0.3 m along y; expected dx <= 0.3"},
        BadFile{"cfl_too_large.yaml", 6, "solver.cfl", "1.5 is out of range; allowed: 0 < cfl <= 1"},
        BadFile{"alpha_out_of_range.yaml", 7, "solver.alpha", "-0.1 is out of range; allowed: 0 <= alpha <= 1"},
        BadFile{"missing_required_key.yaml", 2, "duration", "missing required key 'duration' at the top level"},
        BadFile{"missing_node_key.yaml", 7, "scene.wall.max", "missing required key 'max' in box node scene.wall"},
        BadFile{"unknown_node_type.yaml", 7, "scene.1.type", "unknown node type 'bx'; did you mean 'box'?"},
        BadFile{"polygon_in_3d.yaml", 7, "scene.1.type",
                "polygon nodes exist only in 2D and this scenario has dimension 3"},
        BadFile{"duplicate_names.yaml", 11, "scene.pool.name", "duplicate node name 'pool' (also on line 6)"},
        BadFile{"bad_vector_length.yaml", 5, "gravity",
                "expected a list of 2 numbers (one per dimension), got a list of 3"},
        BadFile{"no_water.yaml", 6, "scene", "the scene has no water node"},
        BadFile{"empty_scene.yaml", 5, "scene", "the scene is empty"},
        BadFile{"bad_dimension.yaml", 2, "dimension", "4 is not allowed; expected dimension 2 or 3"},
        BadFile{"min_not_below_max.yaml", 8, "scene.0.max.1", "min y (0.5) is not below max y (0.2)"},
        BadFile{"open_faces_without_hollow.yaml", 10, "scene.1.open_faces", "open_faces applies only to hollow boxes"},
        BadFile{"degenerate_polygon.yaml", 8, "scene.1.vertices", "the polygon has no area"},
        BadFile{"duplicate_key.yaml", 5, "dx", "the key 'dx' appears twice at the top level (first on line 3)"},
        BadFile{"rotation_about_x_in_2d.yaml", 8, "scene.0.transform.rotation.0",
                "a 2D scenario can only rotate about z"},
        BadFile{"nested_child_error.yaml", 14, "scene.site.wall.hollw",
                "unknown key 'hollw' in box node scene.site.wall; did you mean 'hollow'?"},
        BadFile{"gauge_error.yaml", 8, "outputs.gauges.p2.type", "unknown type 'presure'; did you mean 'pressure'?"}));

TEST(BadScenarioFile, UnreadableFileIsNamed) {
  const auto error = error_from([] { load_scenario(scenario_data("bad/does_not_exist.yaml")); });
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(error->line(), 0);
  EXPECT_NE(std::string(error->what()).find("does_not_exist.yaml: cannot open the scenario file"), std::string::npos)
      << error->what();
}

}  // namespace
}  // namespace inundate::scenarios
