// outputs.transects: keys, round trip, overrides by name and bad values with their line.
#include <gtest/gtest.h>

#include "scenario_test_support.hpp"

namespace inundate::scenarios {
namespace {

using testing::expect_same_scenario;
using testing::parse_error;

std::string with_outputs(const std::string& outputs) {
  return "name: t\ndimension: 3\ndx: 0.5\nduration: 1\noutputs:\n" + outputs +
         "scene:\n  - {type: water, min: [0, 0, 0], max: [10, 10, 1]}\n";
}

TEST(Transects, AreReadWrittenAndOverridden) {
  const std::string text = with_outputs(
      "  gauges:\n    - {name: g, type: water_level, position: [1, 1, 0]}\n"
      "  transects:\n    - {name: shore, from: [0, 5, 0], to: [10, 5, 0], points: 11}\n"
      "    - {name: street, from: [2, 0, 0], to: [2, 10, 0]}\n");
  const Scenario s = parse_scenario(text, "t.yaml", {parse_override("outputs.transects.shore.points=21")});
  ASSERT_EQ(s.outputs.transects.size(), 2u);
  EXPECT_EQ(s.outputs.transects[0].name, "shore");
  EXPECT_EQ(s.outputs.transects[0].points, 21);
  EXPECT_EQ(s.outputs.transects[1].points, 0);
  EXPECT_EQ(s.outputs.transects[1].to[1], 10.0);
  const std::string yaml = to_yaml(s);
  const Scenario again = parse_scenario(yaml, s.source_file);
  ASSERT_EQ(again.outputs.transects.size(), 2u);
  EXPECT_EQ(again.outputs.transects[0].points, 21);
  EXPECT_EQ(to_yaml(again), yaml);
}

TEST(Transects, BadOnesAreRejectedWithTheLine) {
  struct Bad {
    std::string transects;
    std::string message;
  };
  const std::vector<Bad> bad{
      {"    - {name: a, from: [0, 0, 0], to: [0, 0, 5]}\n", "to is the same horizontal point as from"},
      {"    - {name: a, from: [0, 0, 0], to: [1, 0, 0], points: 1}\n", "1 point is not a line"},
      {"    - {name: a, from: [0, 0, 0]}\n", "missing required key 'to'"},
      {"    - {name: a, from: [0, 0, 0], to: [1, 0, 0]}\n    - {name: a, from: [0, 0, 0], to: [2, 0, 0]}\n",
       "duplicate transect name 'a'"},
      {"    - {name: g, from: [0, 0, 0], to: [1, 0, 0]}\n", "transect name 'g' is also a gauge's"},
      {"    - {name: a, from: [0, 0, 0], to: [1, 0, 0], step: 2}\n", "unknown key 'step'"},
  };
  for (const Bad& b : bad) {
    SCOPED_TRACE(b.transects);
    const auto error = parse_error(
        with_outputs("  gauges:\n    - {name: g, type: water_level, position: [1, 1, 0]}\n  transects:\n" + b.transects));
    ASSERT_TRUE(error.has_value());
    EXPECT_NE(std::string(error->what()).find(b.message), std::string::npos) << error->what();
    EXPECT_GE(error->line(), 8);
  }
}

}  // namespace
}  // namespace inundate::scenarios
