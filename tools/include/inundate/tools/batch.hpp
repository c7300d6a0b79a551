#pragma once
// `inundate batch`: many runs of one base scenario with values swept over (scenarios/BATCH_FORMAT.md).
//
// Files in `out_dir`:
//   <case name>/            one run_scenario() output folder per case, plus case.json (its overrides)
//   batch_summary.csv       a row per case: name, the swept values, status, exit code, wall time, steps,
//                           max-depth statistics of <case>/depth_max.tif (empty without that file)
//   ensemble/               depth_max_max.tif, depth_max_mean.tif, exceed_<level>m.tif, when the
//                           completed cases have depth_max.tif
//
// A batch is resumable: run it again with the same batch file and output folder and finished cases (same
// overrides, same scenario hash and duration, status completed) are skipped, interrupted or failed cases
// with a checkpoint are resumed from it (bitwise the uninterrupted run with the same threads per job),
// everything else runs from the start.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "inundate/scenarios/scenario.hpp"
#include "inundate/scenarios/scenario_loader.hpp"

namespace inundate::tools {

// A bad batch file, or a case whose overrides the base scenario rejects. what() is the full message,
// "batch.yaml:7:5: sweep.parameters: ..." (the position of the offending key where there is one).
class BatchError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct BatchCase {
  std::string name;                            // its folder under the output directory
  std::vector<std::string> values;             // one per BatchSpec::parameters; "" where the case leaves it
  std::vector<scenarios::Override> overrides;  // the batch's `set`, then the case's own values
  scenarios::Scenario scenario;                // the base scenario with `overrides` applied (load_batch)
};

struct BatchSpec {
  std::filesystem::path file;           // the batch file ("" when parsed from text)
  std::filesystem::path scenario_file;  // the base scenario, relative paths resolved against the batch file
  std::string mode;                     // "product", "zip" or "cases"
  std::vector<std::string> parameters;  // the swept paths, in file order: columns of batch_summary.csv
  std::vector<BatchCase> cases;
  std::vector<double> exceedance_levels{0.5, 2.0};  // m, for ensemble/exceed_<level>m.tif
};

// Reads the batch file and expands the sweep into cases, without loading the base scenario (cases'
// `scenario` left default). `base_dir` resolves a relative `scenario:`. Throws BatchError.
BatchSpec parse_batch(const std::string& yaml_text, const std::string& file_name,
                      const std::filesystem::path& base_dir);
// parse_batch() of a file, then load_scenario() of every case with its overrides: a path or value the base
// scenario rejects is an error here, before anything runs. Throws BatchError.
BatchSpec load_batch(const std::filesystem::path& file);

struct BatchOptions {
  std::filesystem::path out_dir;
  int jobs = 1;             // cases run at the same time (std::thread workers)
  int threads_per_job = 0;  // RunOptions::threads of every case; 0: max(1, usable_cpus() / jobs)
  std::function<void(std::string)> log;  // every message line (those of the runs prefixed "NAME: "); spdlog when empty
};

// Statistics of a case's depth_max.tif over its valid (not nodata) cells.
struct DepthStats {
  double max = 0.0;   // m; NaN when no cell is valid
  double mean = 0.0;  // m; NaN when no cell is valid
  std::int64_t wet_cells = 0;  // valid cells with a depth > 0
};

struct CaseOutcome {
  std::string name;
  // What this invocation did: "ran" (from the start), "resumed" (from its checkpoint), "skipped"
  // (completed by an earlier invocation) or "not run" (the batch was interrupted before it started).
  std::string session = "not run";
  std::string status = "not run";  // completed, failed (simulation failure), error (bad input/io), interrupted, not run
  int exit_code = -1;              // run_scenario's (kExit*); -1 when not run
  std::string message;
  double wall_time = 0.0;  // s, all sessions of the run (summary.json wall_time.total)
  std::int64_t steps = 0;
  double simulated_time = 0.0;
  std::optional<DepthStats> depth;  // when <case>/depth_max.tif exists
};

// Batch exit codes: 0 every case completed (and the ensemble, if any, was written); 2 the output folder
// or the ensemble could not be written; 3 at least one case did not complete; 130 interrupted by
// SIGINT/SIGTERM (run the same command again to continue). A bad batch file is load_batch()'s BatchError.
inline constexpr int kBatchSomeCasesFailed = 3;

struct BatchResult {
  int exit_code = 2;
  std::string message;  // "" when every case completed
  std::vector<CaseOutcome> cases;  // in BatchSpec::cases order
  std::vector<std::filesystem::path> ensemble_files;  // written this time; empty without depth_max.tif
};

// Runs the cases `options.jobs` at a time. Never throws. Holds an InterruptGuard for its whole length: a
// SIGINT/SIGTERM stops every running case with a checkpoint and starts no other.
BatchResult run_batch(const BatchSpec& spec, const BatchOptions& options);

// The rows of batch_summary.csv (header first), as written by run_batch().
std::string batch_summary_csv(const BatchSpec& spec, const std::vector<CaseOutcome>& cases);

// GeoTIFF products (batch_rasters.cpp). Statistics of a depth_max.tif; nullopt when there is no such
// file. Throws std::runtime_error when it cannot be read.
std::optional<DepthStats> depth_max_stats(const std::filesystem::path& tif);
// "exceed_0.5m.tif" for 0.5.
std::string exceedance_file_name(double level);
// Writes depth_max_max.tif, depth_max_mean.tif and one exceed_<level>m.tif per level into `dir` from the
// depth_max.tif of the members (Float32, nodata -9999, the members' projection and geotransform):
//   max: the largest valid depth; mean: the sum of valid depths / members (nodata counts as 0);
//   exceed: the fraction of members whose valid depth is > level. Nodata where no member is valid.
// Throws std::runtime_error when a member cannot be read or the members' grids differ. Returns the files.
std::vector<std::filesystem::path> write_ensemble(const std::vector<std::filesystem::path>& depth_max_files,
                                                  const std::filesystem::path& dir,
                                                  const std::vector<double>& levels);

}  // namespace inundate::tools
