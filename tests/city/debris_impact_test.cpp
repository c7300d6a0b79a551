// Debris impacts on buildings (impacts.csv, exposure.csv's debris columns): a 2 × 2 × 1 m crate of 2000 kg dropped
// from 1 m above the flat roof of a box building (8 m tall, from a GeoJSON footprint) bounces with e = 0.5 and comes
// to rest on it. Over the run the roof gives the crate all the momentum gravity takes from it, Σ|J| = m g T (the
// crate starts and ends at rest, nothing else touches it); at rest the force on the building is the crate's
// weight; the first contact comes at the free fall's √(2 h / g). A run stopped at 1 s and resumed writes the same
// impacts.csv, byte for byte.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include "inundate/scenarios/scenario_loader.hpp"
#include "inundate/tools/building_impacts.hpp"
#include "inundate/tools/gauge_log.hpp"
#include "inundate/tools/products.hpp"
#include "inundate/tools/run_scenario.hpp"

using namespace inundate;
namespace fs = std::filesystem;

namespace {

constexpr double kE0 = -8600.0, kN0 = -82100.0;  // local origin in EPSG:6677 (easting, northing)

void write_text(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(DebrisImpact, CrateDroppedOnARoofGivesItsMomentumAndThenItsWeight) {
  const fs::path dir = fs::temp_directory_path() / ("inundate_city_impact_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  char ring[512];
  std::snprintf(ring, sizeof ring, "[[%.3f,%.3f],[%.3f,%.3f],[%.3f,%.3f],[%.3f,%.3f],[%.3f,%.3f]]", kE0 + 10, kN0 + 10,
                kE0 + 30, kN0 + 10, kE0 + 30, kN0 + 20, kE0 + 10, kN0 + 20, kE0 + 10, kN0 + 10);
  write_text(dir / "box.geojson", std::string(R"({"type":"FeatureCollection","features":[{"type":"Feature",)") +
                                      R"("properties":{"id":"box","height":8.0},"geometry":{"type":"Polygon","coordinates":[)" +
                                      ring + "]}}]}");
  const double duration = 2.0, mass = 2000.0, g = 9.81, drop = 1.0;
  write_text(dir / "scenario.yaml", R"(name: roof_drop
dimension: 3
dx: 0.5
duration: 2.0
crs: EPSG:6677
origin: [-8600, -82100]
outputs: {gauge_interval: 0.05}
scene:
  - {type: terrain, name: flat, source: plane, elevation: 0}
  - {type: buildings, name: box, file: box.geojson, source_crs: "EPSG:6677", height: {rule: attribute, attribute: height}, id_attribute: id}
  - {type: sea, name: sea, level: 1}
  - {type: domain, name: site, min: [0, 0, -2], max: [40, 30, 12]}
  - {type: debris, name: crate, min: [0, 0, 0], max: [2, 2, 1], density: 500, coupling: resolved, transform: {translation: [19, 14, 9]}}
)");
  const scenarios::Scenario s = scenarios::load_scenario(dir / "scenario.yaml");
  tools::RunOptions options;
  options.out_dir = dir / "out";
  options.progress_bar = false;
  options.log = [](std::string) {};
  const tools::RunResult r = tools::run_scenario(s, options);
  ASSERT_EQ(r.exit_code, tools::kExitCompleted) << r.message;

  const tools::GaugeTable t = tools::read_gauge_table(dir / "out" / "impacts.csv");
  ASSERT_EQ(t.names, tools::impact_columns());
  ASSERT_FALSE(t.rows.empty());
  double impulse = 0.0, first = t.rows.front()[0], resting = 0.0;
  int resting_rows = 0;
  for (const auto& row : t.rows) {
    EXPECT_EQ(row[1], 0.0);  // the one building
    EXPECT_EQ(row[2], 0.0);  // the one body
    impulse += row[6];
    if (row[0] > duration - 0.3) {
      resting += -row[5];  // the force on the roof points down
      ++resting_rows;
    }
  }
  ASSERT_GT(resting_rows, 3);
  resting /= resting_rows;
  const double fall = std::sqrt(2.0 * drop / g);
  const double impulse_error = std::abs(impulse / (mass * g * duration) - 1.0);
  const double weight_error = std::abs(resting / (mass * g) - 1.0);
  std::printf("[debris impact] first contact at t = %.3f s (free fall %.3f s); total impulse %.0f N s vs m g T = %.0f "
              "(error %.2f%%, threshold 3%%); force at rest %.0f N vs m g = %.0f N (error %.2f%%, threshold 2%%); %zu "
              "rows\n",
              first, fall, impulse, mass * g * duration, 100 * impulse_error, resting, mass * g, 100 * weight_error,
              t.rows.size());
  EXPECT_NEAR(first, fall, 0.06);  // within a time step or two
  EXPECT_LT(impulse_error, 0.03);
  EXPECT_LT(weight_error, 0.02);

  // exposure.csv carries the totals for the building.
  const std::string exposure = read_text(dir / "out" / "exposure.csv");
  EXPECT_NE(exposure.find("debris_force_max,debris_impulse\n"), std::string::npos) << exposure;
  const std::size_t row = exposure.find("\nbox,");
  ASSERT_NE(row, std::string::npos) << exposure;
  const std::string line = exposure.substr(row + 1, exposure.find('\n', row + 1) - row - 1);
  const std::size_t last = line.rfind(','), before = line.rfind(',', last - 1);
  const double force_max = std::stod(line.substr(before + 1, last - before - 1)), total = std::stod(line.substr(last + 1));
  std::printf("[debris impact] exposure.csv: debris_force_max %.0f N, debris_impulse %.0f N s\n", force_max, total);
  EXPECT_GE(force_max, resting);
  EXPECT_NEAR(total, impulse, 1e-6 * impulse);
  // `inundate products` reads the same totals back from the run's folder.
  const tools::ProductInputs again = tools::read_product_inputs(dir / "out");
  ASSERT_EQ(again.debris_impulse.size(), 1u);
  EXPECT_NEAR(again.debris_impulse[0], impulse, 1e-9 * impulse);
  EXPECT_NEAR(again.debris_force_max[0], force_max, 1e-6 * force_max);

  // Stopped at 1 s (mid-bounce) and resumed to 2 s: the same file.
  tools::RunOptions half = options;
  half.out_dir = dir / "half";
  ASSERT_EQ(tools::run_scenario(scenarios::load_scenario(dir / "scenario.yaml", {{"duration", "1.0"}}), half).exit_code,
            tools::kExitCompleted);
  half.resume = true;
  const tools::RunResult resumed = tools::run_scenario(s, half);
  ASSERT_EQ(resumed.exit_code, tools::kExitCompleted) << resumed.message;
  EXPECT_EQ(read_text(dir / "half" / "impacts.csv"), read_text(dir / "out" / "impacts.csv"));
  fs::remove_all(dir);
}
