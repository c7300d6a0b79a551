// A 3D run with outputs.surface_meshes writes a PLY + OBJ + georeference per snapshot.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "inundate/scenarios/scenario_loader.hpp"
#include "inundate/tools/run_scenario.hpp"
#include "tools_test_support.hpp"

using namespace inundate;
using namespace inundate::tools::testing;

TEST(SurfaceMeshes, EverySnapshotGetsPlyObjAndGeoreference) {
  const scenarios::Scenario s = scenarios::parse_scenario(R"(name: box3d
dimension: 3
dx: 0.05
duration: 0.02
outputs: {snapshot_interval: 0.01, checkpoint_interval: 0, surface_meshes: true}
scene:
  - {type: box, name: tank, min: [0, 0, 0], max: [0.4, 0.3, 0.4], hollow: true, open_faces: [zmax]}
  - {type: water, name: block, min: [0, 0, 0], max: [0.2, 0.3, 0.2]}
)", "box3d.yaml");
  TempDir dir;
  const tools::RunResult r = tools::run_scenario(s, quiet_options(dir.path()));
  ASSERT_EQ(r.exit_code, tools::kExitCompleted) << r.message;
  int snapshots = 0;
  for (int k = 0; k < 4; ++k) {
    const auto stem = dir / ("surface/surface_00000" + std::to_string(k));
    if (!std::filesystem::exists(stem.string() + ".ply")) continue;
    ++snapshots;
    EXPECT_TRUE(std::filesystem::exists(stem.string() + ".obj"));
    EXPECT_TRUE(std::filesystem::exists(stem.string() + ".georef.json"));
    std::ifstream ply(stem.string() + ".ply", std::ios::binary);
    std::string magic, format, encoding;
    ply >> magic >> format >> encoding;
    EXPECT_EQ(magic, "ply");
    EXPECT_EQ(encoding, "binary_little_endian");
    const std::string text = read_text(stem.string() + ".obj");
    EXPECT_NE(text.find("\nv "), std::string::npos);
    EXPECT_NE(text.find("\nf "), std::string::npos);
  }
  EXPECT_GE(snapshots, 2);  // t = 0 and the end at least
}
