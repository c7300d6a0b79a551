// Open boundaries (issue 4): "a steady inflow of known depth and velocity into a flat channel keeps that depth
// and discharge within 5% downstream". scenarios/inflow_channel_2d: 0.2 m of water at 0.5 m/s through a 4 m
// flat channel, an inflow face at x = 0 and an outflow face at x = 4 m with the tailwater level, for 8 s (the
// water passes the channel once), run through `inundate run`'s loop.
// Measured downstream of the inflow buffer and upstream of the outflow buffer (1 m ≤ x ≤ 3 m):
//  - the depth at the depth gauges (1, 2, 3 m) at every sample after the first second;
//  - from the final state (checkpoint.h5): the mean depth as the water's volume over the window's length, and
//    the discharge as the depth-integrated flux, q = Σ u_x V / L over the window's particles.
// Thresholds: 5% of the inflow's depth and discharge.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "inundate/scenarios/scenario_loader.hpp"
#include "inundate/simulation/io/checkpoint.hpp"
#include "inundate/tools/run_scenario.hpp"

using namespace inundate;
namespace fs = std::filesystem;

TEST(InflowChannel, SteadyInflowKeepsDepthAndDischargeDownstream) {
  const fs::path file = fs::path(INUNDATE_SOURCE_DIR) / "scenarios" / "inflow_channel_2d" / "inflow_channel_2d.yaml";
  const scenarios::Scenario s = scenarios::load_scenario(file);  // 8 s: the water passes the channel once
  const double depth = 0.2, velocity = 0.5, q_in = depth * velocity;
  const fs::path out = fs::temp_directory_path() / ("inundate_inflow_channel_" + std::to_string(::getpid()));
  fs::remove_all(out);
  tools::RunOptions options;
  options.out_dir = out;
  options.progress_bar = false;
  options.log = [](std::string) {};
  const tools::RunResult r = tools::run_scenario(s, options);
  ASSERT_EQ(r.exit_code, tools::kExitCompleted) << r.message;
  EXPECT_GT(r.summary.open_inserted, 0);
  EXPECT_GT(r.summary.open_removed, 0);

  // Depth gauges: the worst relative deviation after t = 1 s.
  double worst_gauge = 0.0;
  std::size_t samples = 0;
  for (const auto& row : r.gauge_rows) {
    if (row[0] < 1.0) continue;
    for (std::size_t g = 0; g < r.gauge_names.size(); ++g) {
      if (r.gauge_names[g].rfind("depth_", 0) != 0) continue;
      worst_gauge = std::max(worst_gauge, std::abs(row[g + 1] - depth) / depth);
      ++samples;
    }
  }

  // The final state: volume depth and flux over 1 m ≤ x ≤ 3 m.
  const sim::io::Checkpoint c = sim::io::read_checkpoint(out / "checkpoint.h5");
  const double x0 = 1.0, x1 = 3.0, V = s.dx * s.dx;
  double volume = 0.0, flux = 0.0;
  for (std::size_t i = 0; i < c.particles.size(); ++i) {
    if (c.particles.kind[i] != sim::Kind::Fluid) continue;
    const double x = c.particles.position[i].x;
    if (x < x0 || x >= x1) continue;
    volume += V;
    flux += c.particles.velocity[i].x * V;
  }
  const double h = volume / (x1 - x0), q = flux / (x1 - x0);
  const double depth_error = std::abs(h - depth) / depth, discharge_error = std::abs(q - q_in) / q_in;
  std::printf("[inflow channel, dx=%.3f, t=%.1f s, %lld steps, %lld particles in, %lld out] depth gauges after 1 s: "
              "worst %.2f%% of %.2f m (%zu samples; threshold 5%%); at the end over 1-3 m: depth %.4f m (%.2f%%, "
              "threshold 5%%), discharge %.4f m2/s (%.2f%% of %.3f, threshold 5%%)\n",
              s.dx, r.summary.simulated_time, static_cast<long long>(r.summary.steps),
              static_cast<long long>(r.summary.open_inserted), static_cast<long long>(r.summary.open_removed),
              100.0 * worst_gauge, depth, samples, h, 100.0 * depth_error, q, 100.0 * discharge_error, q_in);
  EXPECT_GT(samples, 100u);
  EXPECT_LT(worst_gauge, 0.05);
  EXPECT_LT(depth_error, 0.05);
  EXPECT_LT(discharge_error, 0.05);
  fs::remove_all(out);
}
