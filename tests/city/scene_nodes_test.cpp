// The other city node types through the pipeline: a mesh structure, debris bodies, a clip region, gauges
// given in lon/lat and in CRS coordinates, and the Hilo DEM scenario (a raster without CRS, 0–360°).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "inundate/scenarios/scenario_loader.hpp"
#include "inundate/tools/build_case.hpp"

using namespace inundate;
namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("inundate_nodes_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write_text(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

struct Built {
  tools::PreparedCase prepared;
  std::string warnings;
};

Built build(const fs::path& dir, const std::string& yaml) {
  write_text(dir / "scenario.yaml", yaml);
  const scenarios::Scenario s = scenarios::load_scenario(dir / "scenario.yaml");
  Built b;
  tools::CaseBuildOptions options;
  options.preview = false;
  options.log = [&b](std::string line) {
    if (line.rfind("warning: ", 0) == 0) b.warnings += line + "\n";
  };
  b.prepared = tools::prepare_case(s, dir / "out", options);
  return b;
}

// A unit cube as OFF, outward faces.
const char* kCube = R"(OFF
8 6 0
0 0 0
1 0 0
1 1 0
0 1 0
0 0 1
1 0 1
1 1 1
0 1 1
4 0 3 2 1
4 4 5 6 7
4 0 1 5 4
4 1 2 6 5
4 2 3 7 6
4 3 0 4 7
)";

std::size_t count(const sim::Particles& p, sim::Kind kind) {
  std::size_t n = 0;
  for (sim::Kind k : p.kind) n += k == kind;
  return n;
}

}  // namespace

TEST(SceneNodes, MeshStructureDebrisBodiesAndGauges) {
  const fs::path dir = fresh_dir("mesh_debris");
  write_text(dir / "cube.off", kCube);
  // A 4 m cube pier (the OFF scaled by 4) standing in a 1.5 m deep sea, two debris boxes floating.
  const Built b = build(dir, R"(name: nodes
dimension: 3
dx: 0.25
duration: 1
scene:
  - {type: domain, name: basin, min: [0, 0, 0], max: [12, 8, 4]}
  - {type: mesh, name: pier, file: cube.off, scale: 4, transform: {translation: [6, 2, -1]}}
  - {type: sea, name: sea, level: 1.5}
  - {type: debris, name: crate, min: [0, 0, 0], max: [1, 1, 0.5], density: 500, coupling: resolved, transform: {translation: [1, 1, 1.25]}}
  - {type: debris, name: drum, min: [0, 0, 0], max: [0.5, 0.5, 0.5], mass: 60, coupling: resolved, transform: {translation: [3, 5, 1.25]}}
  - {type: debris, name: can, min: [0, 0, 0], max: [0.5, 0.5, 0.5], mass: 10, transform: {translation: [1, 5, 2.5]}}
  - {type: gauge, name: at_pier, kind: water_level, position: [5.5, 4, 0]}
)");
  const sim::Particles& p = b.prepared.seed.particles;
  const double dx = 0.25;
  // Debris: every lattice point inside a resolved body is a body particle with that body's id, in node order;
  // the can (2 dx across, coupling auto) is a sub-resolution body: an id, no particles.
  std::size_t body0 = 0, body1 = 0, other = 0;
  for (std::size_t q = 0; q < p.size(); ++q) {
    if (p.kind[q] != sim::Kind::Body) {
      if (p.body[q] != -1) ++other;
      continue;
    }
    (p.body[q] == 0 ? body0 : p.body[q] == 1 ? body1 : other)++;
  }
  std::printf("[scene nodes] debris: %zu and %zu body particles (expected %d and %d), %zu mislabelled\n", body0,
              body1, 4 * 4 * 2, 2 * 2 * 2, other);
  EXPECT_EQ(body0, 32u);  // 1 × 1 × 0.5 m at Δx = 0.25
  EXPECT_EQ(body1, 8u);
  EXPECT_EQ(other, 0u);
  EXPECT_EQ(b.prepared.seed.debris_bodies, 3u);
  // The pier: its wall layer where the cube [6, 10] × [2, 6] × [−1, 3] is inside the domain; no fluid in it.
  std::size_t pier_walls = 0, fluid_in_pier = 0, fluid_in_bodies = 0;
  for (std::size_t q = 0; q < p.size(); ++q) {
    const auto& x = p.position[q];
    const bool in_pier = x.x > 6 && x.x < 10 && x.y > 2 && x.y < 6 && x.z < 3;
    if (p.kind[q] == sim::Kind::Wall && in_pier && x.z > 0) ++pier_walls;
    if (p.kind[q] == sim::Kind::Fluid && in_pier) ++fluid_in_pier;
    // closer than Δx/2 to a body: inside the bodies grown by Δx/2
    const double m = 0.5 * dx - 1e-6;
    if (p.kind[q] == sim::Kind::Fluid &&
        ((x.x > 1 - m && x.x < 2 + m && x.y > 1 - m && x.y < 2 + m && x.z > 1.25 - m && x.z < 1.75 + m) ||
         (x.x > 3 - m && x.x < 3.5 + m && x.y > 5 - m && x.y < 5.5 + m && x.z > 1.25 - m && x.z < 1.75 + m)))
      ++fluid_in_bodies;
  }
  // Wall layer of the pier above the floor: 11 levels (z = 0.125 .. 2.625) of the 60-point ring of a 16 × 16
  // footprint, and the full 16 × 16 top at z = 2.875.
  const std::size_t expected = 11 * 60 + 16 * 16;
  std::printf("[scene nodes] pier wall particles above the floor %zu (expected %zu), fluid in the pier %zu, fluid "
              "closer than dx/2 to a body %zu\n", pier_walls, expected, fluid_in_pier, fluid_in_bodies);
  EXPECT_EQ(pier_walls, expected);
  EXPECT_EQ(fluid_in_pier, 0u);
  EXPECT_EQ(fluid_in_bodies, 0u);
  // Sea: 1.5 m deep over the basin less the pier and the bodies' submerged parts (±1%).
  const double volume = static_cast<double>(count(p, sim::Kind::Fluid)) * dx * dx * dx;
  const double exact = 12.0 * 8.0 * 1.5 - 4.0 * 4.0 * 1.5 - 1.0 * 1.0 * 0.25 - 0.5 * 0.5 * 0.25;
  std::printf("[scene nodes] sea volume %.3f vs %.3f m^3 (threshold 1%%)\n", volume, exact);
  EXPECT_LT(std::abs(volume - exact) / exact, 0.01);
  ASSERT_EQ(b.prepared.seed.gauges.size(), 1u);
  EXPECT_EQ(b.prepared.seed.gauges[0].name, "at_pier");
  fs::remove_all(dir);
}

TEST(SceneNodes, ClipKeepsOnlyTheBuildingsInsideItsRegion) {
  const fs::path dir = fresh_dir("clip");
  // Two 4 × 4 m houses, 8 m apart, footprints in EPSG:6677 around the origin (−8600, −82100).
  auto square = [](double x, double y) {
    char ring[400];
    std::snprintf(ring, sizeof ring, "[[%.1f,%.1f],[%.1f,%.1f],[%.1f,%.1f],[%.1f,%.1f],[%.1f,%.1f]]", -8600 + x,
                  -82100 + y, -8596 + x, -82100 + y, -8596 + x, -82096 + y, -8600 + x, -82096 + y, -8600 + x,
                  -82100 + y);
    return std::string(ring);
  };
  write_text(dir / "houses.geojson",
             R"({"type":"FeatureCollection","features":[)"
             R"({"type":"Feature","properties":{"id":"west","h":5},"geometry":{"type":"Polygon","coordinates":[)" +
                 square(4, 4) + "]}}," +
                 R"({"type":"Feature","properties":{"id":"east","h":5},"geometry":{"type":"Polygon","coordinates":[)" +
                 square(16, 4) + "]}}]}");
  const Built b = build(dir, R"(name: clip
dimension: 3
dx: 0.5
duration: 1
crs: EPSG:6677
origin: [-8600, -82100]
scene:
  - {type: domain, name: site, min: [0, 0, -1], max: [24, 12, 8]}
  - {type: terrain, name: flat, source: plane, elevation: 0}
  - type: clip
    name: west_half
    region: {min: [0, 0], max: [12, 12]}
    children:
      - {type: buildings, name: houses, file: houses.geojson, source_crs: "EPSG:6677", height: {attribute: h}, id_attribute: id}
  - {type: sea, name: sea, level: 1, region: {min: [0, 0], max: [24, 2]}}
)");
  ASSERT_EQ(b.prepared.seed.buildings.size(), 1u);
  EXPECT_EQ(b.prepared.seed.buildings[0].id, "west");
  std::size_t east_walls = 0;
  for (std::size_t q = 0; q < b.prepared.seed.particles.size(); ++q) {
    const auto& x = b.prepared.seed.particles.position[q];
    if (b.prepared.seed.particles.kind[q] == sim::Kind::Wall && x.z > 0.5 && x.x > 16 && x.x < 20 && x.y > 4 &&
        x.y < 8)
      ++east_walls;
  }
  EXPECT_EQ(east_walls, 0u);
  fs::remove_all(dir);
}

TEST(SceneNodes, HiloDemWithoutCrsAndLonLatGauges) {
  const fs::path scenario = fs::path(INUNDATE_SOURCE_DIR) / "scenarios" / "hilo" / "hilo.yaml";
  // A third of the bundled domain keeps the test short.
  const scenarios::Scenario s = scenarios::load_scenario(
      scenario, {{"scene.harbour.domain.min.0", "-500"}, {"scene.harbour.domain.max.0", "500"},
                 {"scene.harbour.domain.min.1", "-500"}, {"scene.harbour.domain.max.1", "500"}});
  const fs::path out = fresh_dir("hilo");
  std::string warnings;
  tools::CaseBuildOptions options;
  options.preview = false;
  options.log = [&warnings](std::string line) {
    if (line.rfind("warning: ", 0) == 0) warnings += line + "\n";
  };
  const tools::PreparedCase c = tools::prepare_case(s, out, options);
  EXPECT_NE(warnings.find("0–360"), std::string::npos) << warnings;
  const auto& g = c.seed.ground;
  ASSERT_GT(g.nx, 0);
  // Fluid only below the still level 0 and above the ground under it.
  std::size_t fluid = 0, misplaced = 0;
  const auto& p = c.seed.particles;
  for (std::size_t q = 0; q < p.size(); ++q) {
    if (p.kind[q] != sim::Kind::Fluid) continue;
    ++fluid;
    const auto& x = p.position[q];
    const int i = static_cast<int>(std::lround((x.x - g.x0) / g.cell)), j = static_cast<int>(std::lround((x.y - g.y0) / g.cell));
    const double ground = g.z[static_cast<std::size_t>(j) * g.nx + i];
    if (x.z > 0 || x.z < ground) ++misplaced;
  }
  std::printf("[hilo] %zu particles, %zu fluid, %zu above the still level or below the ground under them "
              "(threshold 0)\n", p.size(), fluid, misplaced);
  EXPECT_GT(fluid, 1000u);
  EXPECT_EQ(misplaced, 0u);
  // ptha gauge 4 (lon −155.07, lat 19.7417) in UTM 5N is (283079.51, 2184222.23) by PROJ (gdaltransform -s_srs
  // EPSG:4326 -t_srs EPSG:32605), i.e. local (−314.89, −29.37) from the scenario's origin.
  ASSERT_EQ(c.seed.gauges.size(), 2u);
  EXPECT_EQ(c.seed.gauges[1].name, "ptha_gauge_4");
  EXPECT_NEAR(c.seed.gauges[1].position[0], 283079.51 - 283394.4, 0.1);
  EXPECT_NEAR(c.seed.gauges[1].position[1], 2184222.23 - 2184251.6, 0.1);
  fs::remove_all(out);
}

TEST(SceneNodes, BoreStandsAboveTheSeaInItsRegion) {
  const fs::path dir = fresh_dir("bore");
  // A flat basin 20 × 4 m: a sea 1 m deep everywhere, and a bore 3 m high over x in [14, 20].
  const Built b = build(dir, R"(name: bore
dimension: 3
dx: 0.25
duration: 1
scene:
  - {type: domain, name: basin, min: [0, 0, 0], max: [20, 4, 5]}
  - {type: sea, name: sea, level: 1}
  - {type: bore, name: wave, level: 3, region: {min: [14, 0], max: [20, 4]}, velocity: [-1, 0, 0]}
)");
  const sim::Particles& p = b.prepared.seed.particles;
  std::size_t in_bore = 0, in_sea = 0, wrong = 0;
  for (std::size_t q = 0; q < p.size(); ++q) {
    if (p.kind[q] != sim::Kind::Fluid) continue;
    const auto& x = p.position[q];
    if (x.x > 14) {
      ++in_bore;
      if (x.z > 3 || p.velocity[q].x != -1.0) ++wrong;
    } else {
      ++in_sea;
      if (x.z > 1 || p.velocity[q].x != 0.0) ++wrong;
    }
  }
  // Lattice counts: the bore 24 × 16 columns × 12 layers, the sea 56 × 16 columns × 4 layers.
  EXPECT_EQ(in_bore, 24u * 16u * 12u);
  EXPECT_EQ(in_sea, 56u * 16u * 4u);
  EXPECT_EQ(wrong, 0u);
  fs::remove_all(dir);
}
