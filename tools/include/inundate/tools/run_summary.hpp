#pragma once
// What a run reports about itself: the RunSummary struct and its file DIR/summary.json.
#include <cstdint>
#include <filesystem>
#include <string>

#include "inundate/simulation/run_state.hpp"

namespace inundate::tools {

struct RunSummary {
  std::string scenario;       // scenario name
  std::string scenario_file;  // the file it was loaded from ("" when built from text)
  std::string scenario_hash;
  std::string status = "failed";  // "completed", "failed" or "interrupted"
  std::string message;            // why it failed or stopped; "" when completed
  int dimension = 2;
  double duration = 0.0;        // requested simulated seconds
  double simulated_time = 0.0;  // reached
  std::int64_t steps = 0;
  bool resumed = false;
  double resumed_from_time = 0.0;
  std::int64_t resumed_from_step = 0;
  int threads = 0;
  std::string solver = "isph";
  std::string pressure_solver;

  std::int64_t particles_total = 0, fluid = 0, wall = 0, dummy = 0, body = 0, open = 0;
  // Open boundaries (inflow/outflow faces): particles that entered and left through them over the run.
  int open_faces = 0;
  std::int64_t open_inserted = 0, open_removed = 0;

  double wall_time_total = 0.0;    // all sessions of the run: phases restored from the checkpoint + this one
  double wall_time_session = 0.0;  // this invocation, setup included
  sim::PhaseTimes times;           // accumulated over all sessions (restored from the checkpoint)

  double ppe_iterations_mean = 0.0;
  std::int64_t ppe_iterations_max = 0;
  double ppe_residual_max = 0.0;
  double dt_min = 0.0, dt_max = 0.0;  // NaN (null in JSON) before the first step
  double volume_error_max = 0.0, volume_error_final = 0.0, volume_error_mean_max = 0.0;
  double interior_volume_error_max = 0.0;  // largest |Σ n0/n_i − N|/N of interior fluid over the steps

  std::string out_dir;  // absolute
  std::int64_t snapshots = 0;
  bool checkpoint_written = false;  // DIR/checkpoint.h5 exists (not after a failure before the first one)
  // Only after a SimulationFailure:
  std::string failure_particles_file, failure_state_file;
  std::int64_t offending_particles = 0;
};

// The JSON text of summary.json:
//   inundate_version, scenario, scenario_file, scenario_hash, status, message, dimension, duration,
//   simulated_time, steps, resumed, resumed_from {time, step} | null, threads,
//   solver {method, pressure_solver}, particles {total, fluid, wall, dummy, body, open},
//   open_boundaries {faces, inserted, removed} | null (particles that entered / left through inflow/outflow faces),
//   wall_time {total, session, neighbours, ppe_assembly, ppe_solve, other, bodies, output} (seconds),
//   ppe {iterations_mean, iterations_max, residual_max}, dt {min, max}, volume_error {max, final, mean_max, interior_volume_max},
//   outputs {directory, snapshots, run_h5, run_xdmf, checkpoint (null when none), gauges,
//   resolved_scenario},
//   failure {particles_file, state_file, offending_particles} | null.
// Non-finite numbers are written as null.
std::string summary_json(const RunSummary& summary);

// Writes summary.json atomically (PATH.tmp, then renamed over PATH). Throws std::runtime_error.
void write_summary(const std::filesystem::path& path, const RunSummary& summary);

// Replaces `path` with `text` atomically: PATH.tmp is written, synced and renamed over PATH.
void write_file_atomically(const std::filesystem::path& path, const std::string& text);

}  // namespace inundate::tools
