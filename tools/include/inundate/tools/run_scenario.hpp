#pragma once
// One run of a scenario, from seeding to the last output: the pipeline behind `inundate run`.
//
// Files in `out_dir`:
//   scenario.resolved.yaml   the scenario as run (defaults filled in, overrides applied)
//   run.h5 + run.xdmf        snapshots (open run.xdmf in ParaView)
//   gauges.csv               `time,<gauge names>`, a row per sample, numbers as %.17g
//   checkpoint.h5            the resume point (see below); written every outputs.checkpoint_interval steps,
//                            on SIGINT/SIGTERM and at the end
//   summary.json             status, times, statistics (keys in run_summary.hpp)
//   failure_particles.h5 (+.xdmf), failure_state.h5   after a SimulationFailure only
//
// Resuming: the checkpoint holds a scenario hash (scenario_hash.hpp); a run resumes only with the same
// physics, but may be given a longer duration or other outputs. A run's last step is shortened to land on
// the duration; a longer run would not have taken that step, so the checkpoint written at the end is the
// state before that step (the step is taken again on resume). That way a run to T/2 resumed to T gives
// the same particles, bit for bit, as a run straight to T with the same number of threads.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "inundate/scenarios/scenario.hpp"
#include "inundate/tools/progress.hpp"
#include "inundate/tools/run_summary.hpp"

namespace inundate::tools {

struct RunOptions {
  std::filesystem::path out_dir;
  bool resume = false;
  int threads = 0;                          // > 0: omp_set_num_threads(threads); 0: default_threads() (usable_cpus.hpp)
  bool progress_bar = stderr_is_terminal();  // false: a log line per snapshot interval instead
  std::function<void(std::string)> log;     // every message line; spdlog when empty
};

// Exit codes (also those of `inundate run`).
inline constexpr int kExitCompleted = 0;
inline constexpr int kExitError = 2;        // bad input, an unusable checkpoint, seeding or io errors
inline constexpr int kExitFailed = 3;       // the simulation failed (SimulationFailure)
inline constexpr int kExitInterrupted = 130;

struct RunResult {
  int exit_code = kExitError;
  std::string message;  // "" when completed; otherwise what went wrong or why it stopped
  RunSummary summary;   // what summary.json holds (partly filled when the run never started)
  std::vector<std::string> gauge_names;
  std::vector<std::vector<double>> gauge_rows;  // time, then one value per gauge; all rows of gauges.csv
};

// Never throws: every error ends up in exit_code and message. Installs SIGINT/SIGTERM handlers for the
// length of the run (interrupt.hpp). Calls into HDF5 from the calling thread only.
RunResult run_scenario(const scenarios::Scenario& scenario, const RunOptions& options);

}  // namespace inundate::tools
