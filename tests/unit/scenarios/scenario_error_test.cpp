// The message format of ScenarioError.
#include <gtest/gtest.h>

#include "inundate/scenarios/scenario_loader.hpp"

namespace inundate::scenarios {
namespace {

TEST(ScenarioError, FilePositionKeyAndMessage) {
  const ScenarioError error("dam.yaml", 12, 5, "solver.cfl", "1.5 is out of range; allowed: 0 < cfl <= 1");
  EXPECT_STREQ(error.what(), "dam.yaml:12:5: solver.cfl: 1.5 is out of range; allowed: 0 < cfl <= 1");
  EXPECT_EQ(error.file(), "dam.yaml");
  EXPECT_EQ(error.line(), 12);
  EXPECT_EQ(error.column(), 5);
  EXPECT_EQ(error.key(), "solver.cfl");
}

TEST(ScenarioError, WithoutKey) {
  EXPECT_STREQ(ScenarioError("dam.yaml", 3, 1, "", "invalid YAML").what(), "dam.yaml:3:1: invalid YAML");
}

TEST(ScenarioError, OverrideHasNoLine) {
  EXPECT_STREQ(ScenarioError("dam.yaml", 0, 0, "solver.cfl", "2 is out of range").what(),
               "--set solver.cfl: 2 is out of range");
}

TEST(ScenarioError, WholeFile) {
  EXPECT_STREQ(ScenarioError("dam.yaml", 0, 0, "", "cannot open").what(), "dam.yaml: cannot open");
}

}  // namespace
}  // namespace inundate::scenarios
