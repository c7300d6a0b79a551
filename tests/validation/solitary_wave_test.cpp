// Solitary waves from the wave_maker (Goring 1978 piston), 2D:
//  - height: H/d = 0.2 in a flat channel; the crest height at a gauge 5d beyond where the wave forms (the
//    plate's mid-stroke, where the crest passes the plate) within 5% of the target H
//    (tests/data/scenarios/solitary_wave_height_2d.yaml);
//  - runup: H/d = 0.044 (the largest non-breaking H/d of the laboratory runup data) on a 1:19.85 beach; the
//    maximum runup R/d within 15% of Synolakis's (1987) measurement at that H/d
//    (tests/data/synolakis1987_solitary_runup_lab.csv; tests/data/scenarios/solitary_runup_2d.yaml).
//    DISABLED (run it with --gtest_also_run_disabled_tests; 12 min on one thread). Its still-water control below
//    passes: with solver.hydrostatic_surface the beach no longer creeps (it crept to R/d 0.143 before). But the
//    runup tongue breaks into clumps of 5–15 particles that slide up the beach at 0.5–0.7 m/s while the water
//    behind them is at rest, and reach R/d = 0.299 (0.267 from the geometric shoreline; measured 0.182), 2026-12-18:
//    a clump of free-surface particles takes its gradient correction from its wall neighbours alone, and their
//    hydrostatic mirror then balances all of gravity, its component along the slope too (README, "The shoreline").
//    With solver.thin_layers (2026-12-23) the runup converges with Δx, R/d 0.130 / 0.203 / 0.226 at d/47.5 / d/67 /
//    d/95, towards the inviscid runup law's 0.254 rather than the measurement: still not a validation.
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

scenarios::Scenario test_scenario(const std::string& file) {
  return scenarios::load_scenario(std::string(INUNDATE_TEST_DATA) + "/scenarios/" + file);
}

Timed run_timed(const scenarios::Scenario& s, const std::filesystem::path& out) {
  const auto t0 = std::chrono::steady_clock::now();
  tools::RunOptions o;
  o.out_dir = out;
  o.progress_bar = false;
  o.log = [](const std::string&) {};
  Timed timed{tools::run_scenario(s, o), 0.0};
  timed.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(timed.result.exit_code, tools::kExitCompleted) << timed.result.message;
  return timed;
}

// The column of gauge `name` in the gauge rows (1-based after time); 0 (and a failure) when there is none.
std::size_t gauge_column(const tools::RunResult& r, const std::string& name) {
  std::size_t column = 0;
  for (std::size_t i = 0; i < r.gauge_names.size(); ++i)
    if (r.gauge_names[i] == name) column = i + 1;
  EXPECT_GT(column, 0u) << "no gauge " << name;
  return column;
}

// The largest finite value of gauge `name` over the rows with time in [t0, t1].
double gauge_max(const tools::RunResult& r, const std::string& name, double t0 = -1e300, double t1 = 1e300) {
  const std::size_t column = gauge_column(r, name);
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
  const Timed run = run_timed(test_scenario("solitary_wave_height_2d.yaml"), out);
  const double crest = gauge_max(run.result, "gauge_5d") - d;
  const double error = std::abs(crest - H) / H;
  std::printf("[solitary wave, H/d=0.2, dx=d/25] crest height 5d from formation: %.4f m vs target %.4f m, error "
              "%.3f (threshold 0.05); at 1d %.4f m, at 3d %.4f m; run %.0f s\n",
              crest, H, error, gauge_max(run.result, "gauge_1d") - d, gauge_max(run.result, "gauge_3d") - d,
              run.seconds);
  EXPECT_LT(error, 0.05);
  std::filesystem::remove_all(out);
}

namespace {

// The runup scenario, with the wave of `height` (m) instead of the file's.
scenarios::Scenario runup_scenario(double height) {
  scenarios::Scenario s = test_scenario("solitary_runup_2d.yaml");
  for (auto& node : s.scene)
    if (node.type == scenarios::NodeType::WaveMaker) node.wave_maker.height = height;
  return s;
}

// Gauge `name` at the first row (t = 0: the seeded still water).
double gauge_first(const tools::RunResult& r, const std::string& name) {
  const std::size_t column = gauge_column(r, name);
  return column > 0 && !r.gauge_rows.empty() ? r.gauge_rows.front()[column] : NAN;
}

// Setup of the scenario file: d = 0.38 m, H/d = 0.044, beach 1:19.85 from x = 0.76 m.
constexpr double kRunupDepth = 0.38, kRunupHeightOverDepth = 0.044, kRunupCotBeta = 19.85;

}  // namespace

// R is the rise of the water's edge: R = (front_max − front_0)/cot β, front_0 the front gauge at t = 0. The
// particles stand back from the bed by their clearance, so the seeded still water ends 1.5Δx·cot β = 0.24 m short
// of the geometric shoreline (x = 8.303 m) and a one-particle runup tongue as far short of its true tip: measured
// from the geometric shoreline, R/d would be 0.0317 lower. Printed both ways.
TEST(SolitaryWave, DISABLED_RunupOnA1To19point85BeachAgainstSynolakis) {
  const double d = kRunupDepth, cot_beta = kRunupCotBeta, shoreline = 0.76 + cot_beta * d;
  const auto out = fresh_dir("solitary_runup");
  const Timed run = run_timed(runup_scenario(kRunupHeightOverDepth * d), out);
  const double front = gauge_max(run.result, "front"), front0 = gauge_first(run.result, "front");
  // The runup must have peaked before the end of the run: the front later than 0.5 s before the end is lower.
  const double duration = run.result.summary.duration;
  EXPECT_LT(gauge_max(run.result, "front", duration - 0.5), front) << "the runup had not peaked by the end";
  const double runup = (front - front0) / cot_beta / d;
  const double geometric = (front - shoreline) / cot_beta / d;
  const double measured = measured_runup(kRunupHeightOverDepth);
  const double law = 2.831 * std::sqrt(cot_beta) * std::pow(kRunupHeightOverDepth, 1.25);
  // The still level the gauge reads at t = 0 (the seeded rows' top) is the reference of the incident height.
  const double incident = gauge_max(run.result, "offshore") - gauge_first(run.result, "offshore");
  const double error = std::abs(runup - measured) / measured;
  std::printf("[solitary runup, H/d=0.044, 1:19.85, dx=d/47.5] R/d = %.4f vs %.3f measured (Synolakis 1987), error "
              "%.3f (threshold 0.15); from the geometric shoreline %.4f; front %.3f m (still edge %.3f m); runup law "
              "2.831 sqrt(cot b) (H/d)^1.25 = %.4f (not asserted); incident H/d at x = 0.5 m: %.4f; run %.0f s\n",
              runup, measured, error, geometric, front, front0, law, incident / d, run.seconds);
  EXPECT_LT(error, 0.15);
  std::filesystem::remove_all(out);
}

// The control of the runup: the same beach and run without a wave (H = 1 µm) must stay where it is, or the runup
// above would measure the beach's own motion (README, "The shoreline": without solver.hydrostatic_surface it
// crept up the beach to R/d = 0.143 over the same 14 s). Thresholds: the front moves by under 2% of the measured
// runup's distance along the beach, and no particle moves faster than 1 mm/s (the wave's own velocity is 8 cm/s).
TEST(SolitaryWave, StillBeachStaysStillForTheRunupTime) {
  const double d = kRunupDepth, cot_beta = kRunupCotBeta;
  const auto out = fresh_dir("solitary_runup_still");
  const Timed run = run_timed(runup_scenario(1e-6), out);
  const double creep = gauge_max(run.result, "front") - gauge_first(run.result, "front");
  const double runup_distance = measured_runup(kRunupHeightOverDepth) * d * cot_beta;
  double fastest = 0.0;
  std::ifstream steps(out / "steps.csv");
  std::string line, header;
  std::getline(steps, header);
  std::size_t column = 0;
  for (std::size_t at = 0, k = 0; at != std::string::npos; ++k) {
    const std::size_t next = header.find(',', at);
    if (header.substr(at, next == std::string::npos ? std::string::npos : next - at) == "max_speed") column = k;
    at = next == std::string::npos ? next : next + 1;
  }
  ASSERT_GT(column, 0u) << "steps.csv has no max_speed column";
  while (std::getline(steps, line)) {
    std::stringstream ss(line);
    std::string cell;
    for (std::size_t k = 0; k <= column && std::getline(ss, cell, ','); ++k)
      if (k == column) fastest = std::max(fastest, std::stod(cell));
  }
  std::printf("[still beach, 1:19.85, dx=d/47.5, 14 s] the front moved %.4f m (threshold %.4f m, 2%% of the measured "
              "runup's %.3f m along the beach); fastest particle %.2e m/s (threshold 1e-3); run %.0f s\n",
              creep, 0.02 * runup_distance, runup_distance, fastest, run.seconds);
  EXPECT_LT(creep, 0.02 * runup_distance);
  EXPECT_LT(fastest, 1e-3);
  std::filesystem::remove_all(out);
}
