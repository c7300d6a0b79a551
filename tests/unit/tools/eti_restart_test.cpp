// A run with a debris body: bodies.csv, body meshes and run.h5 body state are written, and a run resumed
// from its checkpoint ends bit for bit where the straight run ends (bodies included).
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>

#include "inundate/geometry/seed_particles.hpp"
#include "inundate/tools/debris_setup.hpp"
#include "inundate/simulation/io/checkpoint.hpp"
#include "tools_test_support.hpp"

namespace inundate::tools {
namespace {

namespace fs = std::filesystem;
using testing::quiet_options;
using testing::read_dataset_bytes;
using testing::read_text;
using testing::same_bytes;
using testing::TempDir;

scenarios::Scenario with_body(const std::vector<std::string>& sets = {}) {
  std::string text = testing::kTinyDamBreak;
  // A resolved crate (2 dx high: resolved on request) and a sub-resolution can moved by the flow's drag.
  text += "      - {type: debris, name: crate, min: [0.3, 0], max: [0.38, 0.04], density: 600, velocity: [0.1, 0], coupling: resolved}\n";
  text += "      - {type: debris, name: can, min: [0.1, 0.1], max: [0.12, 0.12], density: 300, coupling: drag}\n";
  std::vector<scenarios::Override> overrides;
  for (const auto& s : sets) overrides.push_back(scenarios::parse_override(s));
  return scenarios::parse_scenario(text, "tiny_body.yaml", overrides);
}

TEST(eti_run, BodyOutputsAndBitwiseResume) {
  TempDir full, split;
  const auto r = run_scenario(with_body(), quiet_options(full.path()));
  ASSERT_EQ(r.exit_code, 0) << r.message;
  const std::string csv = read_text(full / "bodies.csv");
  ASSERT_FALSE(csv.empty());
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "time,body,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz,fx,fy,fz,jx,jy,jz");
  EXPECT_TRUE(fs::exists(full / "bodies" / "bodies_000000.ply"));
  EXPECT_FALSE(read_dataset_bytes(full / "run.h5", "/snapshots/000001/bodies").empty());
  EXPECT_FALSE(read_dataset_bytes(full / "run.h5", "/snapshots/000001/body").empty());

  const auto half = run_scenario(with_body({"duration=0.025", "outputs.checkpoint_interval=3"}), quiet_options(split.path()));
  ASSERT_EQ(half.exit_code, 0) << half.message;
  auto o = quiet_options(split.path());
  o.resume = true;
  const auto resumed = run_scenario(with_body(), o);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.message;
  EXPECT_TRUE(resumed.summary.resumed);

  const auto x = sim::io::read_checkpoint(full / "checkpoint.h5");
  const auto y = sim::io::read_checkpoint(split / "checkpoint.h5");
  EXPECT_EQ(x.state.step, y.state.step);
  EXPECT_TRUE(same_bytes(x.particles.position, y.particles.position)) << "position";
  EXPECT_TRUE(same_bytes(x.particles.velocity, y.particles.velocity)) << "velocity";
  ASSERT_TRUE(x.bodies && y.bodies);
  EXPECT_TRUE(same_bytes(x.bodies->state, y.bodies->state)) << "body state";
  EXPECT_TRUE(same_bytes(x.bodies->contact_memory, y.bodies->contact_memory)) << "contact memory";
  EXPECT_EQ(read_text(split / "bodies.csv"), csv);
  // The body moved (it was pushed at 0.1 m/s and sits on the floor under gravity).
  const sim::Vec3 start{0.34, 0.02, 0};
  EXPECT_GT(std::abs(x.bodies->state[0] - start.x), 1e-4);
  // The can, released inside the collapsing column, is carried by it (state: 13 numbers per body).
  ASSERT_EQ(x.bodies->state.size(), 26u);
  const double can_moved = std::hypot(x.bodies->state[13] - 0.11, x.bodies->state[14] - 0.11);
  std::printf("[eti_run] the sub-resolution can moved %.4f m with the water (threshold > 0.005 m)\n", can_moved);
  EXPECT_GT(can_moved, 0.005);
}

// The scenario's contact materials reach the bodies' material table: the named pair (the crate's `default`
// against the case's `walls`) and the default for every other pair; the walls' distance carries `walls`. A drag
// body's buoyant fraction scales the volume its buoyancy counts.
TEST(eti_run, ContactMaterialsAndBuoyantFractionFromTheScenario) {
  std::string text = testing::kTinyDamBreak;
  text += "      - {type: debris, name: crate, min: [0.3, 0], max: [0.38, 0.04], density: 600, coupling: resolved}\n"
          "      - {type: debris, name: can, min: [0.5, 0], max: [0.52, 0.02], density: 300, material: tin, buoyant_fraction: 0.5}\n"
          "contacts:\n  restitution: 0.7\n  static_friction: 0.8\n  kinetic_friction: 0.3\n  pairs:\n"
          "    - {name: crate_floor, materials: [default, walls], restitution: 0.2, static_friction: 0.9, kinetic_friction: 0.6}\n";
  const scenarios::Scenario s = scenarios::parse_scenario(text, "materials.yaml");
  const auto seed = geometry::seed_particles(s);
  const DebrisSetup debris = make_debris_setup(s, seed.particles);
  ASSERT_EQ(debris.statics.size(), 1u);
  EXPECT_EQ(debris.statics[0]->material, "walls");
  sim::MaterialTable& m = debris.system->materials();
  const int walls = m.find("walls"), crate = debris.system->bodies()[0].material, can = debris.system->bodies()[1].material;
  ASSERT_GE(walls, 0);
  EXPECT_EQ(m.name(can), "tin");
  const sim::ContactMaterial& pair = m.get(crate, walls);
  EXPECT_EQ(pair.restitution, 0.2);
  EXPECT_EQ(pair.static_friction, 0.9);
  EXPECT_EQ(pair.kinetic_friction, 0.6);
  const sim::ContactMaterial& other = m.get(can, walls);
  EXPECT_EQ(other.restitution, 0.7);
  EXPECT_EQ(other.static_friction, 0.8);
  EXPECT_EQ(other.kinetic_friction, 0.3);
  EXPECT_FALSE(debris.system->bodies()[1].resolved);
  // The can displaces half its volume (2D: 0.02 × 0.02 m² per metre).
  ASSERT_EQ(debris.drag.size(), 1u);
  EXPECT_EQ(debris.drag[0].body, 1);
  EXPECT_NEAR(debris.drag[0].volume, 0.5 * 0.02 * 0.02, 1e-15);
  EXPECT_TRUE(debris.system->bodies()[0].resolved);
}

}  // namespace
}  // namespace inundate::tools
