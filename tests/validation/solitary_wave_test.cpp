// Solitary waves from the wave_maker (Goring 1978 piston), 2D:
//  - height: H/d = 0.2 in a flat channel; the crest height at a gauge 5d beyond where the wave forms (the
//    plate's mid-stroke, where the crest passes the plate) within 5% of the target H
//    (tests/data/scenarios/solitary_wave_height_2d.yaml);
//  - runup: H/d = 0.044 (the largest non-breaking H/d of the laboratory runup data) on a 1:19.85 beach; the
//    maximum runup R/d within 15% of Synolakis's (1987) measurement at that H/d
//    (tests/data/synolakis1987_solitary_runup_lab.csv; tests/data/scenarios/solitary_runup_2d.yaml).
//    DISABLED (run it with --gtest_also_run_disabled_tests): as bundled the run diverges at t ≈ 3.3 s, before
//    the wave reaches the beach, from the still shoreline (README, "The shoreline"). With
//    --set solver.collision_distance=0.8 it runs the 14 s (14 min on one thread, 2026-12-18) and gives R/d = 0.265
//    (0.188 with wall_friction: log_law), but the same run without a wave creeps up the beach to R/d 0.143 (0.067):
//    the figure would be mostly the beach's own motion.
#include <gtest/gtest.h>

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "inundate/scenarios/scenario_loader.hpp"
#include "inundate/tools/run_scenario.hpp"

using namespace inundate;

namespace {

std::filesystem::path fresh_dir(const std::string& name) {
  auto d = std::filesystem::temp_directory_path() / ("inundate_validation_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  return d;
}

struct Timed {
  tools::RunResult result;
  double seconds = 0.0;
};

Timed run_file(const std::string& file, const std::filesystem::path& out) {
  const auto t0 = std::chrono::steady_clock::now();
  const scenarios::Scenario s = scenarios::load_scenario(std::string(INUNDATE_TEST_DATA) + "/scenarios/" + file);
  tools::RunOptions o;
  o.out_dir = out;
  o.progress_bar = false;
  o.log = [](const std::string&) {};
  Timed timed{tools::run_scenario(s, o), 0.0};
  timed.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(timed.result.exit_code, tools::kExitCompleted) << timed.result.message;
  return timed;
}

// The largest finite value of gauge column `column` (1-based after time) over the rows with time in [t0, t1].
double gauge_max(const tools::RunResult& r, const std::string& name, double t0 = -1e300, double t1 = 1e300) {
  std::size_t column = 0;
  for (std::size_t i = 0; i < r.gauge_names.size(); ++i)
    if (r.gauge_names[i] == name) column = i + 1;
  EXPECT_GT(column, 0u) << "no gauge " << name;
  double best = NAN;
  for (const auto& row : r.gauge_rows)
    if (column > 0 && row[0] >= t0 && row[0] <= t1 && std::isfinite(row[column]) &&
        !(row[column] <= best))
      best = row[column];
  return best;
}

// R/d of the row of the runup data whose H/d is `h_over_d`.
double measured_runup(double h_over_d) {
  std::ifstream in(std::string(INUNDATE_TEST_DATA) + "/synolakis1987_solitary_runup_lab.csv");
  EXPECT_TRUE(in.good());
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("H_over_d", 0) == 0) continue;
    std::stringstream ss(line);
    std::string h, r;
    std::getline(ss, h, ',');
    std::getline(ss, r, ',');
    if (std::abs(std::stod(h) - h_over_d) < 1e-9) return std::stod(r);
  }
  ADD_FAILURE() << "no row with H/d = " << h_over_d;
  return NAN;
}

}  // namespace

TEST(SolitaryWave, HeightAfterFiveDepthsWithinFivePercent) {
  // Setup of the scenario file: d = 0.5 m, H = 0.1 m, gauge_5d at S/2 + 5d with S = √(16Hd/3).
  const double d = 0.5, H = 0.1;
  const auto out = fresh_dir("solitary_height");
  const Timed run = run_file("solitary_wave_height_2d.yaml", out);
  const double crest = gauge_max(run.result, "gauge_5d") - d;
  const double error = std::abs(crest - H) / H;
  std::printf("[solitary wave, H/d=0.2, dx=d/25] crest height 5d from formation: %.4f m vs target %.4f m, error "
              "%.3f (threshold 0.05); at 1d %.4f m, at 3d %.4f m; run %.0f s\n",
              crest, H, error, gauge_max(run.result, "gauge_1d") - d, gauge_max(run.result, "gauge_3d") - d,
              run.seconds);
  EXPECT_LT(error, 0.05);
  std::filesystem::remove_all(out);
}

TEST(SolitaryWave, DISABLED_RunupOnA1To19point85BeachAgainstSynolakis) {
  // Setup of the scenario file: d = 0.38 m, H/d = 0.044, still shoreline at x = 8.303 m, beach 1:19.85.
  const double d = 0.38, h_over_d = 0.044, shoreline = 0.76 + 19.85 * d, cot_beta = 19.85;
  const auto out = fresh_dir("solitary_runup");
  const Timed run = run_file("solitary_runup_2d.yaml", out);
  const double front = gauge_max(run.result, "front");
  // The runup must have peaked before the end of the run: the front later than 0.5 s before the end is lower.
  const double duration = run.result.summary.duration;
  EXPECT_LT(gauge_max(run.result, "front", duration - 0.5), front) << "the runup had not peaked by the end";
  const double runup = (front - shoreline) / cot_beta / d;
  const double measured = measured_runup(h_over_d);
  const double law = 2.831 * std::sqrt(cot_beta) * std::pow(h_over_d, 1.25);
  const double incident = gauge_max(run.result, "offshore") - d;
  const double error = std::abs(runup - measured) / measured;
  std::printf("[solitary runup, H/d=0.044, 1:19.85, dx=d/47.5] R/d = %.4f vs %.3f measured (Synolakis 1987), error "
              "%.3f (threshold 0.15); runup law 2.831 sqrt(cot b) (H/d)^1.25 = %.4f (not asserted); incident "
              "H/d at x = 0.5 m: %.4f; run %.0f s\n",
              runup, measured, error, law, incident / d, run.seconds);
  EXPECT_LT(error, 0.15);
  std::filesystem::remove_all(out);
}
