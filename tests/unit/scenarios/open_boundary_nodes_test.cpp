// The inflow and outflow node types: keys, round trip, --set overrides and bad values with their line.
#include <gtest/gtest.h>

#include "scenario_test_support.hpp"

namespace inundate::scenarios {
namespace {

using testing::expect_same_scenario;
using testing::parse_error;
using testing::with_scene_2d;

const std::string kChannel = with_scene_2d(R"(scene:
  - {type: domain, name: channel, min: [0, 0], max: [4, 0.6], walls: [ymin]}
  - {type: water, name: flow, min: [0, 0], max: [4, 0.2], velocity: [0.5, 0]}
  - {type: inflow, name: upstream, face: xmin, level: 0.2, velocity: 0.5}
  - {type: outflow, name: downstream, face: xmax, width: 0.1}
)");

Scenario parse(const std::string& text, const std::vector<std::string>& settings = {}) {
  std::vector<Override> overrides;
  for (const std::string& setting : settings) overrides.push_back(parse_override(setting));
  return parse_scenario(text, "/data/channel/channel.yaml", overrides);
}

TEST(OpenBoundaryNodes, KeysAreRead) {
  const Scenario s = parse(kChannel);
  ASSERT_EQ(s.scene.size(), 4u);
  const SceneNode& in = s.scene[2];
  EXPECT_EQ(in.type, NodeType::Inflow);
  EXPECT_EQ(in.open_boundary.face, "xmin");
  ASSERT_TRUE(in.open_boundary.level.has_value());
  EXPECT_EQ(*in.open_boundary.level, 0.2);
  EXPECT_EQ(in.open_boundary.velocity, 0.5);
  EXPECT_EQ(in.open_boundary.width, 0.0);
  const SceneNode& out = s.scene[3];
  EXPECT_EQ(out.type, NodeType::Outflow);
  EXPECT_EQ(out.open_boundary.face, "xmax");
  EXPECT_FALSE(out.open_boundary.level.has_value());
  EXPECT_EQ(out.open_boundary.width, 0.1);
}

TEST(OpenBoundaryNodes, RoundTripAndOverrides) {
  const Scenario s = parse(kChannel, {"scene.upstream.velocity=1.5", "scene.upstream.level=0.3"});
  EXPECT_EQ(s.scene[2].open_boundary.velocity, 1.5);
  EXPECT_EQ(*s.scene[2].open_boundary.level, 0.3);
  const std::string text = to_yaml(s);
  const Scenario again = parse_scenario(text, s.source_file);
  expect_same_scenario(s, again);
  EXPECT_EQ(to_yaml(again), text);
}

TEST(OpenBoundaryNodes, InflowFromAFile) {
  const Scenario s = parse(with_scene_2d("scene:\n  - {type: water, min: [0, 0], max: [1, 1]}\n  - {type: inflow, face: xmax, file: boundary.csv}\n"));
  EXPECT_EQ(s.scene[1].open_boundary.file, "boundary.csv");
  EXPECT_FALSE(s.scene[1].open_boundary.level.has_value());
  const std::string text = to_yaml(s);
  expect_same_scenario(s, parse_scenario(text, s.source_file));
}

struct BadOpen {
  std::string node;  // one scene line, on line 6
  std::string message;
};
void PrintTo(const BadOpen& bad, std::ostream* out) { *out << bad.node; }
class BadOpenBoundaryInput : public ::testing::TestWithParam<BadOpen> {};

TEST_P(BadOpenBoundaryInput, IsRejectedWithTheReasonAndLine) {
  const auto error = parse_error(with_scene_2d("scene:\n" + GetParam().node + "\n"));
  ASSERT_TRUE(error.has_value());
  EXPECT_NE(std::string(error->what()).find(GetParam().message), std::string::npos) << error->what();
  EXPECT_EQ(error->line(), 6);
}

INSTANTIATE_TEST_SUITE_P(
    OpenBoundaries, BadOpenBoundaryInput,
    ::testing::Values(
        BadOpen{"  - {type: inflow, face: ymin, level: 0.2, velocity: 0.5}",
                "face 'ymin' is horizontal; an open boundary is a vertical face"},
        BadOpen{"  - {type: inflow, face: left, level: 0.2, velocity: 0.5}", "unknown face 'left'"},
        BadOpen{"  - {type: inflow, level: 0.2, velocity: 0.5}", "missing required key 'face'"},
        BadOpen{"  - {type: inflow, face: xmin, velocity: 0.5}", "missing required key 'level'"},
        BadOpen{"  - {type: inflow, face: xmin, level: 0.2}", "missing required key 'velocity'"},
        BadOpen{"  - {type: inflow, face: xmin, file: b.csv, level: 0.2}",
                "level comes from the file with file: ...; expected no level beside file"},
        BadOpen{"  - {type: inflow, face: xmin, level: 0.2, velocity: 0.5, tangential_velocity: 1}",
                "tangential_velocity is 3D only"},
        BadOpen{"  - {type: outflow, face: xmax, velocity: 0.5}", "velocity"},
        BadOpen{"  - {type: outflow, face: xmax, width: -1}", "width >= 0"},
        BadOpen{"  - {type: outflow, face: xmax, transform: {translation: [1, 0]}}",
                "lies on a face of the domain; expected no transform"}));

}  // namespace
}  // namespace inundate::scenarios
