// Transects become water-level gauges NAME.000 ... evenly along the line, both ends included.
#include <gtest/gtest.h>

#include "inundate/scenarios/scenario_loader.hpp"
#include "inundate/tools/solver_setup.hpp"

namespace inundate::tools {
namespace {

TEST(TransectGauges, EvenlySpacedWaterLevelGaugesNamedByIndex) {
  const std::string text =
      "name: t\ndimension: 3\ndx: 0.5\nduration: 1\noutputs:\n"
      "  gauges:\n    - {name: g, type: pressure, position: [1, 1, 0.2]}\n"
      "  transects:\n    - {name: shore, from: [0, 5, 0], to: [10, 5, 0], points: 11}\n"
      "    - {name: street, from: [2, 0, 0], to: [2, 3, 0]}\n"
      "scene:\n  - {type: water, min: [0, 0, 0], max: [10, 10, 1]}\n";
  const scenarios::Scenario s = scenarios::parse_scenario(text, "t.yaml");
  const std::vector<sim::GaugeDefinition> g = make_gauges(s);
  // 1 gauge + 11 + street: 3 m at one point every 2 dx = 1 m, both ends: 4.
  ASSERT_EQ(g.size(), 1u + 11u + 4u);
  EXPECT_EQ(g[1].name, "shore.000");
  EXPECT_EQ(g[11].name, "shore.010");
  EXPECT_EQ(g[1].kind, sim::GaugeKind::WaterLevel);
  EXPECT_DOUBLE_EQ(g[6].position.x, 5.0);
  EXPECT_DOUBLE_EQ(g[6].position.y, 5.0);
  EXPECT_EQ(g[15].name, "street.003");
  EXPECT_DOUBLE_EQ(g[13].position.y, 1.0);
  EXPECT_DOUBLE_EQ(g[15].position.y, 3.0);
}

}  // namespace
}  // namespace inundate::tools
