// A box building of known size, read from a GeoJSON footprint in EPSG:6677, on flat ground by a sea: its
// wall layers, positions and normals are exact, and the sea's volume is Δx³ (Δx² in 2D) × the fluid count.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <tuple>
#include <unistd.h>

#include "inundate/scenarios/scenario_loader.hpp"
#include "inundate/tools/build_case.hpp"

using namespace inundate;
namespace fs = std::filesystem;

namespace {

constexpr double kE0 = -8600.0, kN0 = -82100.0;  // local origin in EPSG:6677 (easting, northing)

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("inundate_city_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write_text(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

// The building occupies local [10, 30] × [10, 20], 8 m tall.
void write_footprint(const fs::path& path) {
  char ring[512];
  std::snprintf(ring, sizeof ring, "[[%.3f,%.3f],[%.3f,%.3f],[%.3f,%.3f],[%.3f,%.3f],[%.3f,%.3f]]", kE0 + 10, kN0 + 10,
                kE0 + 30, kN0 + 10, kE0 + 30, kN0 + 20, kE0 + 10, kN0 + 20, kE0 + 10, kN0 + 10);
  write_text(path, std::string(R"({"type":"FeatureCollection","features":[{"type":"Feature",)") +
                       R"("properties":{"id":"box","height":8.0},"geometry":{"type":"Polygon","coordinates":[)" + ring +
                       "]}}]}");
}

tools::PreparedCase build(const fs::path& dir, const std::string& yaml) {
  write_text(dir / "scenario.yaml", yaml);
  const scenarios::Scenario s = scenarios::load_scenario(dir / "scenario.yaml");
  tools::CaseBuildOptions options;
  options.preview = false;
  options.log = [](std::string) {};
  return tools::prepare_case(s, dir / "out", options);
}

const char* kScene = R"(
crs: EPSG:6677
origin: [-8600, -82100]
scene:
  - {type: terrain, name: flat, source: plane, elevation: 0}
  - {type: buildings, name: box, file: box.geojson, source_crs: "EPSG:6677", height: {rule: attribute, attribute: height}, id_attribute: id}
  - {type: sea, name: sea, level: 3}
)";

}  // namespace

TEST(BoxBuilding, WallLayersPositionsAndNormalsAreExactAndSeaVolume) {
  const fs::path dir = fresh_dir("box3d");
  write_footprint(dir / "box.geojson");
  const double dx = 0.5;
  const tools::PreparedCase c = build(dir, std::string(R"(name: box3d
dimension: 3
dx: 0.5
duration: 1
)") + kScene + "  - {type: domain, name: site, min: [0, 0, -2], max: [40, 30, 12]}\n");
  const sim::Particles& p = c.seed.particles;
  const double thickness = 3 * dx;  // h/Δx = 1.3 → 3 layers
  ASSERT_EQ(c.seed.buildings.size(), 1u);
  EXPECT_EQ(c.seed.buildings[0].id, "box");

  // Every lattice point inside the building above the ground, no deeper than the layer thickness, holds
  // a solid particle: wall in the first layer, dummy below; nothing deeper; and nothing else is there.
  std::set<std::tuple<long, long, long>> expected, found;
  std::size_t wrong_kind = 0, wrong_normal = 0, walls = 0;
  auto depth_in_building = [](double x, double y, double z) {
    return std::min({x - 10, 30 - x, y - 10, 20 - y, 8 - z});
  };
  for (long i = 0; i < 80; ++i)
    for (long j = 0; j < 60; ++j)
      for (long k = 0; k < 16; ++k) {
        const double x = (i + 0.5) * dx, y = (j + 0.5) * dx, z = (k + 0.5) * dx;
        const double d = depth_in_building(x, y, z);
        if (d > 0 && d <= thickness) expected.insert({i, j, k});
      }
  for (std::size_t q = 0; q < p.size(); ++q) {
    const auto& x = p.position[q];
    if (!(x.x > 10 && x.x < 30 && x.y > 10 && x.y < 20 && x.z > 0 && x.z < 8)) continue;
    const long i = std::lround(x.x / dx - 0.5), j = std::lround(x.y / dx - 0.5), k = std::lround(x.z / dx - 0.5);
    EXPECT_NEAR(x.x, (i + 0.5) * dx, 1e-12);
    found.insert({i, j, k});
    const double d = depth_in_building(x.x, x.y, x.z);
    const sim::Kind want = d < dx ? sim::Kind::Wall : sim::Kind::Dummy;
    if (p.kind[q] != want) ++wrong_kind;
    if (p.kind[q] != sim::Kind::Wall) continue;
    ++walls;
    // The face it belongs to, where only one face is within Δx.
    const double faces[5] = {x.x - 10, 30 - x.x, x.y - 10, 20 - x.y, 8 - x.z};
    const sim::Vec3 normals[5] = {{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, 1}};
    int near = 0, face = -1;
    for (int f = 0; f < 5; ++f)
      if (faces[f] < dx) { ++near; face = f; }
    if (near == 1 && sim::dot(p.normal[q], normals[face]) < 0.999) ++wrong_normal;
  }
  std::printf("[box building] %zu lattice points expected in the wall layers, %zu found, %zu of them of the wrong "
              "kind, %zu wall normals off their face (threshold 0 each)\n",
              expected.size(), found.size(), wrong_kind, wrong_normal);
  EXPECT_EQ(found, expected);
  EXPECT_EQ(wrong_kind, 0u);
  EXPECT_EQ(wrong_normal, 0u);
  EXPECT_GT(walls, 0u);
  EXPECT_EQ(c.seed.buildings[0].wall_particles, walls) << "wall particles counted per building";

  // The sea: 3 m deep over the domain outside the building.
  std::size_t fluid = 0, misplaced = 0;
  for (std::size_t q = 0; q < p.size(); ++q) {
    if (p.kind[q] != sim::Kind::Fluid) continue;
    ++fluid;
    const auto& x = p.position[q];
    if (x.z < 0.5 * dx - 1e-9 || x.z > 3 || (x.x > 10 && x.x < 30 && x.y > 10 && x.y < 20)) ++misplaced;
  }
  const double volume = static_cast<double>(fluid) * dx * dx * dx, exact = (40.0 * 30.0 - 20.0 * 10.0) * 3.0;
  const double error = std::abs(volume - exact) / exact;
  std::printf("[box building] sea volume dx^3 x %zu = %.2f m^3 vs %.2f m^3: error %.4f (threshold 0.01); %zu fluid "
              "particles in the building or the ground (threshold 0)\n",
              fluid, volume, exact, error, misplaced);
  EXPECT_LT(error, 0.01);
  EXPECT_EQ(misplaced, 0u);

  // The ground's first layer: walls at z = −Δx/2 with normals straight up, away from the building.
  std::size_t ground_walls = 0, ground_off = 0;
  for (std::size_t q = 0; q < p.size(); ++q) {
    const auto& x = p.position[q];
    if (p.kind[q] != sim::Kind::Wall || std::abs(x.z + 0.5 * dx) > 1e-9) continue;
    if (x.x < 2 || x.x > 38 || x.y < 2 || x.y > 28 || (x.x > 9 && x.x < 31 && x.y > 9 && x.y < 21)) continue;
    ++ground_walls;
    if (p.normal[q].z < 0.999) ++ground_off;
  }
  EXPECT_EQ(ground_walls, 72u * 52u - 44u * 24u);  // the region checked, less the building's surroundings
  EXPECT_EQ(ground_off, 0u);
  fs::remove_all(dir);
}

TEST(BoxBuilding, VerticalSectionGivesTheTwoDimensionalCase) {
  // The same data cut along y = 15 (through the building): a 2D case of s along the line and height.
  const fs::path dir = fresh_dir("box2d");
  write_footprint(dir / "box.geojson");
  const double dx = 0.25;
  const tools::PreparedCase c = build(dir, std::string(R"(name: box2d
dimension: 2
dx: 0.25
duration: 1
section: {from: [0, 15], to: [40, 15]}
)") + kScene + "  - {type: domain, name: site, min: [0, -2], max: [40, 12]}\n");
  const sim::Particles& p = c.seed.particles;
  ASSERT_EQ(p.dimension, 2);
  std::size_t fluid = 0, building_walls = 0, misplaced = 0;
  for (std::size_t q = 0; q < p.size(); ++q) {
    const auto& x = p.position[q];
    if (p.kind[q] == sim::Kind::Fluid) {
      ++fluid;
      if (x.y < 0 || x.y > 3 || (x.x > 10 && x.x < 30)) ++misplaced;
    } else if (p.kind[q] == sim::Kind::Wall && x.y > 0 && x.y < 8 && x.x > 10 && x.x < 30) {
      ++building_walls;
      const bool side = x.x - 10 < dx || 30 - x.x < dx, roof = 8 - x.y < dx;
      EXPECT_TRUE(side || roof) << "a wall particle inside the building at s=" << x.x << " y=" << x.y;
    }
  }
  const double area = static_cast<double>(fluid) * dx * dx, exact = (40.0 - 20.0) * 3.0;
  const double error = std::abs(area - exact) / exact;
  std::printf("[box building, 2D section] sea area dx^2 x %zu = %.3f m^2 vs %.3f: error %.4f (threshold 0.01); "
              "%zu building wall particles (2 sides x %d + roof %d expected)\n",
              fluid, area, exact, error, building_walls, 32, 80);
  EXPECT_LT(error, 0.01);
  EXPECT_EQ(misplaced, 0u);
  EXPECT_EQ(building_walls, 2u * 32u + 80u - 2u);  // the roof's two end particles are side particles too
  ASSERT_EQ(c.seed.ground.ny, 1);
  EXPECT_EQ(c.seed.ground.nx, 160);
  fs::remove_all(dir);
}
