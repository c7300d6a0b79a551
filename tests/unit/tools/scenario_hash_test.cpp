// The physics fingerprint: FNV-1a 64 of the resolved scenario without duration and outputs.
#include "inundate/tools/scenario_hash.hpp"

#include <gtest/gtest.h>

#include "tools_test_support.hpp"

namespace inundate::tools {
namespace {

using testing::tiny_scenario;

TEST(ScenarioHash, Fnv1a64ReferenceValues) {
  EXPECT_EQ(fnv1a_64(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(fnv1a_64("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(fnv1a_64("foobar"), 0x85944171f73967e8ull);
}

TEST(ScenarioHash, SixteenHexDigits) {
  const std::string h = scenario_hash(tiny_scenario());
  EXPECT_EQ(h.size(), 16u);
  EXPECT_EQ(h.find_first_not_of("0123456789abcdef"), std::string::npos) << h;
}

TEST(ScenarioHash, IgnoresDurationAndOutputs) {
  const std::string h = scenario_hash(tiny_scenario());
  EXPECT_EQ(scenario_hash(tiny_scenario({"duration=3"})), h);
  EXPECT_EQ(scenario_hash(tiny_scenario({"outputs.snapshot_interval=0", "outputs.checkpoint_interval=7",
                                         "outputs.gauge_interval=0.5", "outputs.gauges.toe.position.0=0.3"})),
            h);
}

TEST(ScenarioHash, ChangesWithThePhysics) {
  const std::string h = scenario_hash(tiny_scenario());
  for (const char* set : {"dx=0.025", "solver.cfl=0.3", "fluid.density=1025", "gravity.1=-9.8",
                          "scene.tank.column.max.1=0.3", "solver.shifting=false"})
    EXPECT_NE(scenario_hash(tiny_scenario({set})), h) << set;
}

}  // namespace
}  // namespace inundate::tools
