// Solitary waves from the wave_maker (Goring 1978 piston), 2D:
//  - height: H/d = 0.2 in a flat channel; the crest height at a gauge 5d beyond where the wave forms (the
//    plate's mid-stroke, where the crest passes the plate) within 5% of the target H
//    (tests/data/scenarios/solitary_wave_height_2d.yaml);
//  - runup: H/d = 0.0185 (NTHMP benchmark problem 4's non-breaking case; the laboratory breaks for H/d > 0.045) on a
//    1:19.85 beach, Δx = d/67 with solver.thin_layers; the maximum runup R/d within 15% of Synolakis's (1987)
//    measurement, the mean of the rows at H/d = 0.018 and 0.019 (tests/data/synolakis1987_solitary_runup_lab.csv;
//    tests/data/scenarios/solitary_runup_2d.yaml; about 40 min on one thread). DISABLED with its still-water control
//    (run them with --gtest_also_run_disabled_tests). Both passed at d/67 with the front gauge before 2026-12-24
//    (fresh-clone CI: R/d 0.0733 against 0.0757, 3.2%), but the runup is not converged there: R/d from the seeded edge is 0.0571 / 0.0733 / 0.0970
//    at d/47.5 / d/67 / d/95 (−25% / −3% / +28%), from the geometric shoreline 0.0255 / 0.0630 / 0.0865 (the inviscid
//    runup law: 0.086); at d/95 the edge climbs in two stages (README, "The shoreline"). With bed friction
//    (solver.wall_friction: log_law) it is 0.0604 / 0.0592 / 0.0794 (−20% / −22% / +5%), not converged either. A pass
//    at one Δx that fails at the next finer one is not a validation. A control of the default solver (no thin_layers)
//    runs. These figures are from the front gauge before 2026-12-24 (the edge of any water with two fluid
//    neighbours); by the edge of the largest body of water, which the test now measures, the d/67 runs' snapshots
//    read 0.063 without friction and 0.054 with it: the tongue's tip breaks off pieces ahead of the body.
//  - the runup at H/d = 0.044, the laboratory's largest non-breaking height (it breaks for H/d > 0.045), with bed
//    friction (solver.wall_friction: log_law), Δx = d/67, 13 s (about 35 min on one thread): within 15% of the
//    measured 0.182. Without friction it converges with Δx (R/d 0.130 / 0.203 / 0.226 at d/47.5 / d/67 / d/95,
//    2026-12-23) towards the inviscid runup law's 0.254; with it, 0.159 at d/67 (−12.7%, 2026-12-24; README, "The
//    shoreline"). The front gauge is the edge of the largest body of water (since 2026-12-24: a trio of particles
//    that left the tongue slid on to the tank's end, x = 11.3 m, at 12.8 s).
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
#include "inundate/simulation/io/case_file.hpp"
#include "inundate/simulation/io/checkpoint.hpp"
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

scenarios::Scenario test_scenario(const std::string& file, const std::vector<scenarios::Override>& overrides = {}) {
  return scenarios::load_scenario(std::string(INUNDATE_TEST_DATA) + "/scenarios/" + file, overrides);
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

// The mean R/d of the rows of the runup data with H/d in [lo, hi] (the laboratory repeated most heights at
// slightly different ones: no row has exactly the benchmark's 0.0185).
double measured_runup(double lo, double hi) {
  std::ifstream in(std::string(INUNDATE_TEST_DATA) + "/synolakis1987_solitary_runup_lab.csv");
  EXPECT_TRUE(in.good());
  std::string line;
  double sum = 0.0;
  int rows = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("H_over_d", 0) == 0) continue;
    std::stringstream ss(line);
    std::string h, r;
    std::getline(ss, h, ',');
    std::getline(ss, r, ',');
    const double h_over_d = std::stod(h);
    if (h_over_d >= lo - 1e-9 && h_over_d <= hi + 1e-9) sum += std::stod(r), ++rows;
  }
  EXPECT_GT(rows, 0) << "no row with H/d in [" << lo << ", " << hi << "]";
  return rows > 0 ? sum / rows : NAN;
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

// The first time gauge `name` reads `value` or more (NAN if never).
double gauge_first_time_at_or_above(const tools::RunResult& r, const std::string& name, double value) {
  const std::size_t column = gauge_column(r, name);
  for (const auto& row : r.gauge_rows)
    if (column > 0 && std::isfinite(row[column]) && row[column] >= value) return row[0];
  return NAN;
}

// Gauge `name` at the first row (t = 0: the seeded still water).
double gauge_first(const tools::RunResult& r, const std::string& name) {
  const std::size_t column = gauge_column(r, name);
  return column > 0 && !r.gauge_rows.empty() ? r.gauge_rows.front()[column] : NAN;
}

// Setup of the scenario file: d = 0.38 m, H/d = 0.0185 (laboratory rows 0.018–0.019), beach 1:19.85 from x = 0.76 m.
constexpr double kRunupDepth = 0.38, kRunupCotBeta = 19.85;
constexpr double kRunupHeightOverDepth = 0.0185, kRunupRowsFrom = 0.018, kRunupRowsTo = 0.019;

// R/d of a run of the runup scenario: R = (front_max − front_0)/cot β, front_0 the front gauge at t = 0, and the
// same from the geometric shoreline (x = 8.303 m). The particles stand back from the bed by their clearance, so the
// seeded still water ends 0.69Δx·cot β short of the geometric shoreline at d/67 (1.5Δx·cot β at d/47.5), and a
// one-particle runup tongue as far short of its true tip. Checks that the runup peaked over 0.5 s before the end
// (with thin_layers the edge's film is then held where it stopped).
struct Runup {
  double seeded = NAN, geometric = NAN, front = NAN, front0 = NAN, peaked_at = NAN, incident = NAN;
};
Runup measure_runup(const tools::RunResult& r) {
  const double d = kRunupDepth, cot_beta = kRunupCotBeta, shoreline = 0.76 + cot_beta * d;
  Runup u;
  u.front = gauge_max(r, "front");
  u.front0 = gauge_first(r, "front");
  u.peaked_at = gauge_first_time_at_or_above(r, "front", u.front);
  EXPECT_LT(u.peaked_at, r.summary.duration - 0.5) << "the runup had not peaked by the end";
  u.seeded = (u.front - u.front0) / cot_beta / d;
  u.geometric = (u.front - shoreline) / cot_beta / d;
  // The still level the gauge reads at t = 0 (the seeded rows' top) is the reference of the incident height.
  u.incident = (gauge_max(r, "offshore") - gauge_first(r, "offshore")) / d;
  return u;
}

double runup_law(double h_over_d) { return 2.831 * std::sqrt(kRunupCotBeta) * std::pow(h_over_d, 1.25); }

// The largest distance a fluid particle of run directory `out` moved between the seeded case (case.h5) and the run's
// end (the final checkpoint.h5), matched by id.
double largest_fluid_displacement(const std::filesystem::path& out) {
  const sim::Particles start = sim::io::read_case(out / "case.h5").particles;
  const sim::Particles end = sim::io::read_checkpoint(out / "checkpoint.h5").particles;
  std::vector<std::int64_t> at(start.size(), -1);
  for (std::size_t i = 0; i < start.size(); ++i)
    if (start.id[i] >= 0 && static_cast<std::size_t>(start.id[i]) < at.size())
      at[start.id[i]] = static_cast<std::int64_t>(i);
  double largest = 0.0;
  for (std::size_t i = 0; i < end.size(); ++i) {
    if (end.kind[i] != sim::Kind::Fluid) continue;
    const std::int64_t j =
        end.id[i] >= 0 && static_cast<std::size_t>(end.id[i]) < at.size() ? at[end.id[i]] : -1;
    EXPECT_GE(j, 0) << "fluid particle id " << end.id[i] << " is not in case.h5";
    if (j >= 0) largest = std::max(largest, norm(end.position[i] - start.position[j]));
  }
  return largest;
}

// The fastest particle of steps.csv in run directory `out`: over the whole run (and when), and over t >= t_from.
struct Fastest {
  double over_run = 0.0, at = 0.0, from = 0.0;
};
Fastest fastest_particle(const std::filesystem::path& out, double t_from) {
  Fastest f;
  std::ifstream steps(out / "steps.csv");
  std::string line, header;
  std::getline(steps, header);
  std::size_t column = 0;
  for (std::size_t at = 0, k = 0; at != std::string::npos; ++k) {
    const std::size_t next = header.find(',', at);
    if (header.substr(at, next == std::string::npos ? std::string::npos : next - at) == "max_speed") column = k;
    at = next == std::string::npos ? next : next + 1;
  }
  EXPECT_GT(column, 0u) << "steps.csv has no max_speed column";
  while (column > 0 && std::getline(steps, line)) {
    std::stringstream ss(line);
    std::string cell;
    double time = 0.0;
    for (std::size_t k = 0; k <= column && std::getline(ss, cell, ','); ++k) {
      if (k == 0) time = std::stod(cell);
      if (k != column) continue;
      const double speed = std::stod(cell);
      if (speed > f.over_run) f.over_run = speed, f.at = time;
      if (time >= t_from) f.from = std::max(f.from, speed);
    }
  }
  return f;
}

}  // namespace

TEST(SolitaryWave, DISABLED_RunupOnA1To19point85BeachAgainstSynolakis) {
  const auto out = fresh_dir("solitary_runup");
  const Timed run = run_timed(test_scenario("solitary_runup_2d.yaml"), out);
  const Runup u = measure_runup(run.result);
  const double measured = measured_runup(kRunupRowsFrom, kRunupRowsTo);
  const double error = std::abs(u.seeded - measured) / measured;
  std::printf("[solitary runup, H/d=0.0185, 1:19.85, dx=d/67, thin layers] R/d = %.4f vs %.4f measured (Synolakis "
              "1987, mean of the rows at H/d 0.018-0.019), error %.3f (threshold 0.15); from the geometric shoreline "
              "%.4f (error %.3f, not asserted); front %.3f m at t = %.2f s (still edge %.3f m); runup law "
              "2.831 sqrt(cot b) (H/d)^1.25 = %.4f (not asserted); incident H/d at x = 0.5 m: %.4f; run %.0f s\n",
              u.seeded, measured, error, u.geometric, std::abs(u.geometric - measured) / measured, u.front,
              u.peaked_at, u.front0, runup_law(kRunupHeightOverDepth), u.incident, run.seconds);
  EXPECT_LT(error, 0.15);
  std::filesystem::remove_all(out);
}

// The runup at H/d = 0.044, the laboratory's largest non-breaking height on this beach (its row at d = 37.97 cm is
// this tank's depth), with the bed friction of a smooth bed (solver.wall_friction: log_law), Δx = d/67, 13 s: within
// 15% of the measured 0.182 (file header). Without friction it runs up to the inviscid law (0.226 at d/95).
TEST(SolitaryWave, RunupNearBreakingWithBedFrictionAgainstSynolakis) {
  const double h_over_d = 0.044;
  const auto out = fresh_dir("solitary_runup_044");
  const Timed run = run_timed(
      test_scenario("solitary_runup_2d.yaml", {{"scene.piston.height", std::to_string(h_over_d * kRunupDepth)},
                                               {"solver.wall_friction", "log_law"},
                                               {"duration", "13"}}),
      out);
  const Runup u = measure_runup(run.result);
  const double measured = measured_runup(h_over_d, h_over_d);
  const double error = std::abs(u.seeded - measured) / measured;
  std::printf("[solitary runup, H/d=0.044, 1:19.85, dx=d/67, thin layers, bed friction] R/d = %.4f vs %.3f measured "
              "(Synolakis 1987, d = 37.97 cm), error %.3f (threshold 0.15); from the geometric shoreline %.4f (error "
              "%.3f, not asserted); front %.3f m at t = %.2f s; runup law %.4f (not asserted); incident H/d at "
              "x = 0.5 m %.4f; run %.0f s\n",
              u.seeded, measured, error, u.geometric, std::abs(u.geometric - measured) / measured, u.front,
              u.peaked_at, runup_law(h_over_d), u.incident, run.seconds);
  EXPECT_LT(error, 0.15);
  std::filesystem::remove_all(out);
}

// The control of the runup: the same beach, solver and run without a wave (H = 1 µm) must stay where it is, or the
// runup above would measure the beach's own motion (README, "The shoreline": without solver.hydrostatic_surface it
// crept up the beach to R/d = 0.143 in 14 s). Thresholds: the water's edge, and every fluid particle by the end, move
// by under 2% of the measured runup's distance along the beach; in the last second no particle is faster than
// 1 mm/s. Not asserted, printed: the fastest particle over the whole run. With thin_layers the two-row film behind
// the edge settles by about half a Δx at 8–11 s, at up to 6 mm/s (measured 2026-12-23), where the default solver's
// control below stays under 1 mm/s throughout.
TEST(SolitaryWave, DISABLED_StillBeachStaysStillForTheRunupTime) {
  const double d = kRunupDepth, cot_beta = kRunupCotBeta;
  const auto out = fresh_dir("solitary_runup_still");
  const Timed run = run_timed(test_scenario("solitary_runup_2d.yaml", {{"scene.piston.height", "1e-6"}}), out);
  const double creep = gauge_max(run.result, "front") - gauge_first(run.result, "front");
  const double limit = 0.02 * measured_runup(kRunupRowsFrom, kRunupRowsTo) * d * cot_beta;
  const Fastest fastest = fastest_particle(out, run.result.summary.duration - 1.0);
  const double moved = largest_fluid_displacement(out);
  std::printf("[still beach, 1:19.85, dx=d/67, thin layers, 16 s] the front moved %.4f m, the farthest fluid particle "
              "%.4f m (threshold %.4f m, 2%% of the measured runup's %.3f m along the beach); fastest particle in the "
              "last second %.2e m/s (threshold 1e-3); over the run %.2e m/s at t = %.2f s (not asserted); run %.0f s\n",
              creep, moved, limit, limit / 0.02, fastest.from, fastest.over_run, fastest.at, run.seconds);
  EXPECT_LT(creep, limit);
  EXPECT_LT(moved, limit);
  EXPECT_LT(fastest.from, 1e-3);
  std::filesystem::remove_all(out);
}

// The same control with the default solver (no thin_layers) at Δx = d/47.5 over 14 s: with the hydrostatic surface
// alone the still beach holds still to under 1 mm/s in every step. It runs in the suite (9 min) where the two above
// are disabled: the beach's stillness with hydrostatic_surface is a result on its own (README, "The shoreline").
TEST(SolitaryWave, StillBeachStaysStillWithoutThinLayers) {
  const double d = kRunupDepth, cot_beta = kRunupCotBeta;
  const auto out = fresh_dir("solitary_runup_still_default");
  const Timed run = run_timed(test_scenario("solitary_runup_2d.yaml", {{"scene.piston.height", "1e-6"},
                                                                       {"dx", "0.008"},
                                                                       {"solver.numerical_viscosity", "1.5e-4"},
                                                                       {"solver.thin_layers", "false"},
                                                                       {"duration", "14"}}),
                              out);
  const double creep = gauge_max(run.result, "front") - gauge_first(run.result, "front");
  const double limit = 0.02 * measured_runup(kRunupRowsFrom, kRunupRowsTo) * d * cot_beta;
  const Fastest fastest = fastest_particle(out, 0.0);
  std::printf("[still beach, 1:19.85, dx=d/47.5, no thin layers, 14 s] the front moved %.4f m (threshold %.4f m, 2%% "
              "of the measured runup's %.3f m along the beach); fastest particle %.2e m/s at t = %.2f s (threshold "
              "1e-3); run %.0f s\n",
              creep, limit, limit / 0.02, fastest.over_run, fastest.at, run.seconds);
  EXPECT_LT(creep, limit);
  EXPECT_LT(fastest.over_run, 1e-3);
  std::filesystem::remove_all(out);
}
