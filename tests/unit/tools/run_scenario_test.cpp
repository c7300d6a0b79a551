// run_scenario(): a tiny 2D dam break from start to end, and what it leaves in the output directory.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "inundate/simulation/io/checkpoint.hpp"
#include "inundate/tools/landing.hpp"
#include "inundate/tools/scenario_hash.hpp"
#include "tools_test_support.hpp"

namespace inundate::tools {
namespace {

namespace fs = std::filesystem;
using testing::quiet_options;
using testing::read_text;
using testing::TempDir;
using testing::tiny_scenario;

class TinyDamBreak : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    log_ = new std::vector<std::string>;
    result_ = new RunResult(run_scenario(tiny_scenario(), quiet_options(dir_->path(), log_)));
  }
  static void TearDownTestSuite() {
    delete result_;
    delete log_;
    delete dir_;
  }
  static TempDir* dir_;
  static std::vector<std::string>* log_;
  static RunResult* result_;
};
TempDir* TinyDamBreak::dir_ = nullptr;
std::vector<std::string>* TinyDamBreak::log_ = nullptr;
RunResult* TinyDamBreak::result_ = nullptr;

TEST_F(TinyDamBreak, Completes) {
  EXPECT_EQ(result_->exit_code, 0) << result_->message;
  EXPECT_EQ(result_->message, "");
  EXPECT_EQ(result_->summary.status, "completed");
  EXPECT_EQ(result_->summary.simulated_time, 0.05);
  EXPECT_GT(result_->summary.steps, 10);
  for (const char* name : {"run.h5", "run.xdmf", "checkpoint.h5", "gauges.csv", "summary.json",
                           "scenario.resolved.yaml"})
    EXPECT_TRUE(fs::is_regular_file(dir_->path() / name)) << name;
  EXPECT_FALSE(fs::exists(dir_->path() / "failure_particles.h5"));
  EXPECT_FALSE(fs::exists(dir_->path() / "summary.json.tmp"));
}

TEST_F(TinyDamBreak, WritesSnapshotsAtTheIntervalAndAtTheEnd) {
  const std::string xdmf = read_text(dir_->path() / "run.xdmf");
  std::vector<double> times;
  for (std::size_t at = xdmf.find("<Time Value=\""); at != std::string::npos;
       at = xdmf.find("<Time Value=\"", at + 1))
    times.push_back(std::stod(xdmf.substr(at + 13)));
  ASSERT_EQ(times.size(), 6u) << xdmf;  // t = 0, every 0.01 s, and the end
  EXPECT_EQ(times.front(), 0.0);
  EXPECT_DOUBLE_EQ(times.back(), 0.05);
  for (std::size_t i = 1; i + 1 < times.size(); ++i) {
    EXPECT_GE(times[i], 0.01 * static_cast<double>(i) - 1e-12);
    EXPECT_LT(times[i], 0.01 * static_cast<double>(i) + 0.002);  // within one step of the interval
  }
  EXPECT_EQ(result_->summary.snapshots, 6);
  // The final snapshot holds all particles, and the water has moved.
  const auto position = testing::read_dataset_bytes(dir_->path() / "run.h5", "/snapshots/000005/position");
  EXPECT_EQ(position.size(), 3 * sizeof(double) * static_cast<std::size_t>(result_->summary.particles_total));
  const auto first = testing::read_dataset_bytes(dir_->path() / "run.h5", "/snapshots/000000/position");
  EXPECT_EQ(first.size(), position.size());
  EXPECT_NE(first, position);
}

TEST_F(TinyDamBreak, RecordsGaugesEveryStep) {
  const std::string text = read_text(dir_->path() / "gauges.csv");
  EXPECT_EQ(text.rfind("time,toe,height,wall_pressure\n", 0), 0u) << text.substr(0, 80);
  ASSERT_EQ(result_->gauge_names, (std::vector<std::string>{"toe", "height", "wall_pressure"}));
  const auto& rows = result_->gauge_rows;
  ASSERT_EQ(rows.size(), static_cast<std::size_t>(result_->summary.steps) + 1);  // t = 0 and every step
  EXPECT_EQ(rows.front()[0], 0.0);
  EXPECT_EQ(rows.back()[0], 0.05);
  EXPECT_NEAR(rows.front()[1], 0.2, 1e-9);   // toe: the column's face
  EXPECT_NEAR(rows.front()[2], 0.4, 1e-9);   // water level at x = 0.05: the column's top
  for (std::size_t i = 0; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), 4u);
    if (i > 0) {
      EXPECT_GT(rows[i][0], rows[i - 1][0]);
    }
  }
  EXPECT_GT(rows.back()[1], 0.21);  // the front advanced
  EXPECT_LT(rows.back()[2], 0.4);   // the column dropped
  EXPECT_GT(rows.back()[3], 500.0);  // hydrostatic-ish pressure near the bottom (Pa)
  EXPECT_LT(rows.back()[3], 8000.0);
}

TEST_F(TinyDamBreak, SummaryJsonHasTheStatistics) {
  const auto j = nlohmann::json::parse(read_text(dir_->path() / "summary.json"));
  EXPECT_EQ(j["scenario"], "tiny");
  EXPECT_EQ(j["status"], "completed");
  EXPECT_EQ(j["message"], "");
  EXPECT_EQ(j["simulated_time"].get<double>(), 0.05);
  EXPECT_EQ(j["duration"].get<double>(), 0.05);
  EXPECT_EQ(j["steps"].get<long>(), result_->summary.steps);
  EXPECT_EQ(j["threads"], 1);
  EXPECT_EQ(j["dimension"], 2);
  EXPECT_EQ(j["resumed"], false);
  EXPECT_TRUE(j["resumed_from"].is_null());
  EXPECT_TRUE(j["failure"].is_null());
  EXPECT_EQ(j["scenario_hash"], scenario_hash(tiny_scenario()));
  EXPECT_EQ(j["solver"]["method"], "isph");
  EXPECT_FALSE(j["solver"]["pressure_solver"].get<std::string>().empty());
  const auto& p = j["particles"];
  EXPECT_EQ(p["fluid"], 200);  // 10 x 20 lattice points in the column
  EXPECT_GT(p["wall"].get<long>(), 0);
  EXPECT_GT(p["dummy"].get<long>(), 0);
  EXPECT_EQ(p["body"], 0);
  EXPECT_EQ(p["total"].get<long>(),
            p["fluid"].get<long>() + p["wall"].get<long>() + p["dummy"].get<long>() + p["body"].get<long>());
  double phases = 0.0;
  for (const char* k : {"neighbours", "ppe_assembly", "ppe_solve", "other", "output"}) {
    ASSERT_TRUE(j["wall_time"][k].is_number()) << k;
    EXPECT_GE(j["wall_time"][k].get<double>(), 0.0) << k;
    phases += j["wall_time"][k].get<double>();
  }
  EXPECT_GT(j["wall_time"]["output"].get<double>(), 0.0);
  EXPECT_LE(phases, j["wall_time"]["total"].get<double>() * 1.001);
  EXPECT_GT(j["ppe"]["iterations_mean"].get<double>(), 0.0);
  EXPECT_GE(j["ppe"]["iterations_max"].get<double>(), j["ppe"]["iterations_mean"].get<double>());
  EXPECT_LT(j["ppe"]["residual_max"].get<double>(), 1e-6);
  EXPECT_GT(j["dt"]["min"].get<double>(), 0.0);
  EXPECT_LE(j["dt"]["min"].get<double>(), j["dt"]["max"].get<double>());
  EXPECT_GE(j["volume_error"]["max"].get<double>(), j["volume_error"]["final"].get<double>());
  EXPECT_LT(j["volume_error"]["max"].get<double>(), 0.2);
  EXPECT_EQ(j["outputs"]["snapshots"], 6);
  EXPECT_EQ(j["outputs"]["checkpoint"], "checkpoint.h5");
  EXPECT_EQ(fs::path(j["outputs"]["directory"].get<std::string>()), fs::absolute(dir_->path()).lexically_normal());
}

TEST_F(TinyDamBreak, ResolvedScenarioReadsBack) {
  const std::string text = read_text(dir_->path() / "scenario.resolved.yaml");
  EXPECT_EQ(text, scenarios::to_yaml(tiny_scenario()));
  EXPECT_EQ(scenarios::to_yaml(scenarios::parse_scenario(text, "resolved.yaml")), text);
}

// The run lands on its duration in up to kLandingSteps equal steps (landing.hpp); the final checkpoint is the
// state before them, since a longer run would not take them.
TEST_F(TinyDamBreak, FinalCheckpointIsTheStateBeforeTheEndSteps) {
  const auto cp = sim::io::read_checkpoint(dir_->path() / "checkpoint.h5");
  EXPECT_EQ(cp.scenario_hash, scenario_hash(tiny_scenario()));
  EXPECT_GE(cp.state.step, result_->summary.steps - kLandingSteps);
  EXPECT_LE(cp.state.step, result_->summary.steps - 1);
  EXPECT_LT(cp.state.time, 0.05);
  EXPECT_GT(cp.state.time, 0.05 - kLandingSteps * result_->summary.dt_max);
  EXPECT_EQ(cp.particles.size(), static_cast<std::size_t>(result_->summary.particles_total));
}

TEST_F(TinyDamBreak, LogsProgressAndASummaryBlock) {
  int progress = 0;
  bool summary = false, outputs = false;
  for (const auto& line : *log_) {
    if (line.rfind("t=", 0) == 0) {
      ++progress;
      EXPECT_NE(line.find(" s ("), std::string::npos) << line;
      EXPECT_NE(line.find(" step "), std::string::npos) << line;
      EXPECT_NE(line.find(" dt="), std::string::npos) << line;
      EXPECT_NE(line.find(" ppe="), std::string::npos) << line;
      EXPECT_NE(line.find(" eta "), std::string::npos) << line;
    }
    summary = summary || line.rfind("tiny completed", 0) == 0;
    outputs = outputs || line.find("outputs in ") != std::string::npos;
  }
  EXPECT_EQ(progress, 5) << "one line per snapshot interval";
  EXPECT_TRUE(summary);
  EXPECT_TRUE(outputs);
}

TEST(RunScenario, GaugeIntervalSamplesOncePerInterval) {
  TempDir dir;
  const auto r = run_scenario(tiny_scenario({"outputs.gauge_interval=0.01", "outputs.snapshot_interval=0"}),
                              quiet_options(dir.path()));
  ASSERT_EQ(r.exit_code, 0) << r.message;
  ASSERT_EQ(r.gauge_rows.size(), 6u);  // t = 0 and once in each of the five intervals of 0.01 s
  for (std::size_t i = 1; i < r.gauge_rows.size(); ++i)
    EXPECT_EQ(std::floor(r.gauge_rows[i][0] / 0.01), std::floor(r.gauge_rows[i - 1][0] / 0.01) + 1.0)
        << r.gauge_rows[i][0];
  EXPECT_EQ(r.summary.snapshots, 2);  // snapshot_interval 0: the first and the last only
}

TEST(RunScenario, SimulationFailureLeavesDiagnostics) {
  TempDir dir;
  std::vector<std::string> log;
  const auto r = run_scenario(tiny_scenario({"solver.ppe_max_iterations=2"}), quiet_options(dir.path(), &log));
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(r.summary.status, "failed");
  EXPECT_NE(r.message.find("did not converge"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("failure_particles.h5"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("failure_state.h5"), std::string::npos) << r.message;
  EXPECT_TRUE(fs::is_regular_file(dir / "failure_particles.h5"));
  EXPECT_TRUE(fs::is_regular_file(dir / "failure_state.h5"));
  const auto state = sim::io::read_checkpoint(dir / "failure_state.h5");
  EXPECT_EQ(state.state.step, 0);
  EXPECT_EQ(state.particles.size(), static_cast<std::size_t>(r.summary.particles_total));
  const auto j = nlohmann::json::parse(read_text(dir / "summary.json"));
  EXPECT_EQ(j["status"], "failed");
  EXPECT_EQ(j["message"], r.message);
  EXPECT_EQ(j["failure"]["particles_file"], "failure_particles.h5");
  EXPECT_EQ(j["failure"]["state_file"], "failure_state.h5");
  EXPECT_GT(j["failure"]["offending_particles"].get<long>(), 0);
  EXPECT_TRUE(j["outputs"]["checkpoint"].is_null());
  bool logged = false;
  for (const auto& line : log) logged = logged || line.find("error: simulation failed") == 0;
  EXPECT_TRUE(logged);
}

// A diverged flow stops with a failure that names the fastest particle, instead of crawling on at a time step
// of 1e-12 s (the Synolakis runup case did that for an hour).
TEST(RunScenario, ACollapsedTimeStepIsAFailureNotAHang) {
  TempDir dir;
  const auto r = run_scenario(tiny_scenario({"scene.tank.column.velocity.0=1e5"}), quiet_options(dir.path()));
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.message.find("the flow diverged: the stable time step fell to"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("moves at 100000 m/s"), std::string::npos) << r.message;
  EXPECT_TRUE(fs::is_regular_file(dir / "failure_particles.h5"));
  EXPECT_EQ(r.summary.steps, 0);
}

TEST(RunScenario, UnusableOutputDirectoryIsAnError) {
  TempDir dir;
  std::ofstream(dir / "file") << "not a directory";
  const auto r = run_scenario(tiny_scenario(), quiet_options(dir / "file" / "out"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(r.message.empty());
}

}  // namespace
}  // namespace inundate::tools
