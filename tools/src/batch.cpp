// run_batch(): the cases of a batch on std::thread workers, skipping and resuming what earlier invocations
// left; batch_summary.csv; the ensemble products.
#include <spdlog/spdlog.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "inundate/tools/batch.hpp"
#include "inundate/tools/interrupt.hpp"
#include "inundate/tools/run_scenario.hpp"
#include "inundate/tools/run_summary.hpp"
#include "inundate/tools/scenario_hash.hpp"
#include "inundate/tools/usable_cpus.hpp"

namespace inundate::tools {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json overrides_json(const std::vector<scenarios::Override>& overrides) {
  json list = json::array();
  for (const auto& o : overrides) list.push_back({{"path", o.path}, {"value", o.value}});
  return list;
}

std::string case_json(const BatchSpec& spec, const BatchCase& c) {
  json j;
  j["name"] = c.name;
  j["batch_file"] = spec.file.empty() ? "" : fs::absolute(spec.file).lexically_normal().string();
  j["scenario_file"] = fs::absolute(spec.scenario_file).lexically_normal().string();
  j["overrides"] = overrides_json(c.overrides);
  return j.dump(2) + "\n";
}

std::optional<json> read_json(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  try {
    return json::parse(in);
  } catch (const json::exception&) {
    return std::nullopt;
  }
}

template <class T>
T get_or(const json& j, const char* key, T fallback) {
  const auto it = j.find(key);
  if (it == j.end() || it->is_null()) return fallback;
  try {
    return it->get<T>();
  } catch (const json::exception&) {
    return fallback;
  }
}

std::string status_of_exit(int code) {
  switch (code) {
    case kExitCompleted: return "completed";
    case kExitFailed: return "failed";
    case kExitInterrupted: return "interrupted";
    default: return "error";
  }
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (char ch : text) {
    if (ch == '"') out += '"';
    out += ch == '\n' || ch == '\r' ? ' ' : ch;
  }
  return out + "\"";
}

std::string number(double v, const char* format = "%.9g") {
  if (!std::isfinite(v)) return "";
  char text[40];
  std::snprintf(text, sizeof text, format, v);
  return text;
}

class BatchRun {
 public:
  BatchRun(const BatchSpec& spec, const BatchOptions& options) : spec_(spec), options_(options) {
    outcomes_.resize(spec.cases.size());
    for (std::size_t i = 0; i < spec.cases.size(); ++i) outcomes_[i].name = spec.cases[i].name;
    const int jobs = std::max(1, options.jobs);
    jobs_ = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(jobs), std::max<std::size_t>(1, spec.cases.size())));
    const int hardware = usable_cpus();
    threads_ = options.threads_per_job > 0 ? options.threads_per_job : std::max(1, hardware / jobs);
  }

  BatchResult execute() {
    BatchResult result;
    InterruptGuard interrupt_guard;  // outermost: the runs' own guards share it
    try {
      fs::create_directories(options_.out_dir);
    } catch (const std::exception& e) {
      result.exit_code = kExitError;
      result.message = std::string("cannot create the output folder: ") + e.what();
      return result;
    }
    info("batch: " + std::to_string(spec_.cases.size()) + " case" + (spec_.cases.size() == 1 ? "" : "s") + " (" +
         spec_.mode + " of " + spec_.scenario_file.filename().string() + "), " + std::to_string(jobs_) + " at a time, " +
         std::to_string(threads_) + " thread" + (threads_ == 1 ? "" : "s") + " each; outputs in " +
         options_.out_dir.string());
    write_csv();

    std::vector<std::thread> workers;
    for (int w = 0; w < jobs_; ++w) workers.emplace_back([this] { work(); });
    for (auto& t : workers) t.join();

    result.cases = outcomes_;
    if (!write_csv(&result.message)) result.exit_code = kExitError;

    std::size_t completed = 0, not_done = 0;
    for (const auto& o : outcomes_) (o.status == "completed" ? completed : not_done)++;
    if (interrupt_requested()) {
      result.exit_code = kExitInterrupted;
      result.message = "interrupted: " + std::to_string(completed) + " of " + std::to_string(outcomes_.size()) +
                       " cases completed; run the same batch again to continue";
      warn(result.message);
      return result;
    }

    // Ensemble of the completed cases that have a depth_max.tif.
    std::vector<fs::path> members;
    for (std::size_t i = 0; i < outcomes_.size(); ++i)
      if (outcomes_[i].status == "completed" && outcomes_[i].depth)
        members.push_back(options_.out_dir / spec_.cases[i].name / "depth_max.tif");
    if (!members.empty()) {
      if (members.size() < completed)
        warn("ensemble: " + std::to_string(completed - members.size()) + " completed case(s) have no depth_max.tif");
      try {
        result.ensemble_files = write_ensemble(members, options_.out_dir / "ensemble", spec_.exceedance_levels);
        info("ensemble of " + std::to_string(members.size()) + " case(s) in " + (options_.out_dir / "ensemble").string());
      } catch (const std::exception& e) {
        result.exit_code = kExitError;
        result.message = std::string("ensemble: ") + e.what();
        warn(result.message);
        return result;
      }
    }
    if (result.exit_code == kExitError && !result.message.empty()) return result;
    if (not_done > 0) {
      result.exit_code = kBatchSomeCasesFailed;
      result.message = std::to_string(not_done) + " of " + std::to_string(outcomes_.size()) +
                       " cases did not complete (see batch_summary.csv)";
      warn(result.message);
    } else {
      result.exit_code = kExitCompleted;
      info("batch: all " + std::to_string(outcomes_.size()) + " cases completed");
    }
    return result;
  }

 private:
  void log(const std::string& line, bool warning) {
    if (options_.log) {
      const std::lock_guard<std::mutex> lock(log_mutex_);
      options_.log(line);
    } else if (warning) {
      spdlog::warn(line);
    } else {
      spdlog::info(line);
    }
  }
  void info(const std::string& line) { log(line, false); }
  void warn(const std::string& line) { log("warning: " + line, true); }

  void work() {
    for (;;) {
      if (interrupt_requested()) return;
      const std::size_t i = next_++;
      if (i >= spec_.cases.size()) return;
      CaseOutcome outcome;
      try {
        outcome = run_case(spec_.cases[i]);
      } catch (const std::exception& e) {  // io around the run (case.json); the run itself never throws
        outcome.name = spec_.cases[i].name;
        outcome.session = "ran";
        outcome.status = "error";
        outcome.exit_code = kExitError;
        outcome.message = e.what();
      }
      outcome.name = spec_.cases[i].name;
      if (outcome.status != "completed")
        warn(outcome.name + ": " + outcome.status + " (exit code " + std::to_string(outcome.exit_code) + ")" +
             (outcome.message.empty() ? "" : ": " + outcome.message));
      {
        const std::lock_guard<std::mutex> lock(outcome_mutex_);
        outcomes_[i] = outcome;
      }
      write_csv();
    }
  }

  CaseOutcome run_case(const BatchCase& c) {
    const fs::path dir = options_.out_dir / c.name;
    const std::string hash = scenario_hash(c.scenario);
    const auto old_case = read_json(dir / "case.json");
    const bool same_overrides = old_case && old_case->contains("overrides") &&
                                (*old_case)["overrides"] == overrides_json(c.overrides);
    const auto summary = same_overrides ? read_json(dir / "summary.json") : std::nullopt;
    const bool same_physics = summary && get_or<std::string>(*summary, "scenario_hash", "") == hash;
    CaseOutcome outcome;

    if (same_physics && get_or<std::string>(*summary, "status", "") == "completed" &&
        get_or<double>(*summary, "duration", -1.0) == c.scenario.duration) {
      outcome.session = "skipped";
      outcome.status = "completed";
      outcome.exit_code = kExitCompleted;
      outcome.steps = get_or<std::int64_t>(*summary, "steps", 0);
      outcome.simulated_time = get_or<double>(*summary, "simulated_time", 0.0);
      if (summary->contains("wall_time") && (*summary)["wall_time"].is_object())
        outcome.wall_time = get_or<double>((*summary)["wall_time"], "total", 0.0);
      info(c.name + ": completed earlier, skipped");
    } else {
      RunOptions run;
      run.out_dir = dir;
      run.threads = threads_;
      run.progress_bar = false;
      run.resume = same_physics && fs::is_regular_file(dir / "checkpoint.h5");
      run.log = [this, name = c.name](std::string line) { log(name + ": " + line, line.rfind("warning: ", 0) == 0); };
      fs::create_directories(dir);
      if (!run.resume) {
        // Results of other overrides or physics must not outlive this run, whatever becomes of it.
        std::error_code ec;
        for (const char* stale : {"summary.json", "depth_max.tif"}) fs::remove(dir / stale, ec);
        if (old_case && !same_overrides) info(c.name + ": the overrides changed since the last batch: running from the start");
      }
      write_file_atomically(dir / "case.json", case_json(spec_, c));
      info(c.name + (run.resume ? ": resuming from its checkpoint" : ": running"));
      const RunResult r = run_scenario(c.scenario, run);
      outcome.session = run.resume ? "resumed" : "ran";
      outcome.exit_code = r.exit_code;
      outcome.status = status_of_exit(r.exit_code);
      outcome.message = r.message;
      outcome.steps = r.summary.steps;
      outcome.simulated_time = r.summary.simulated_time;
      outcome.wall_time = r.summary.wall_time_total;
      if (outcome.status == "completed") info(c.name + ": completed");
    }
    if (outcome.status == "completed") {
      try {
        outcome.depth = depth_max_stats(dir / "depth_max.tif");
      } catch (const std::exception& e) {
        warn(c.name + ": " + e.what());
      }
    }
    return outcome;
  }

  bool write_csv(std::string* error = nullptr) {
    const std::lock_guard<std::mutex> lock(outcome_mutex_);
    try {
      write_file_atomically(options_.out_dir / "batch_summary.csv", batch_summary_csv(spec_, outcomes_));
      return true;
    } catch (const std::exception& e) {
      if (error) *error = std::string("cannot write batch_summary.csv: ") + e.what();
      warn(std::string("cannot write batch_summary.csv: ") + e.what());
      return false;
    }
  }

  const BatchSpec& spec_;
  const BatchOptions& options_;
  int jobs_ = 1;
  int threads_ = 1;
  std::atomic<std::size_t> next_{0};
  std::vector<CaseOutcome> outcomes_;
  std::mutex outcome_mutex_;
  std::mutex log_mutex_;
};

}  // namespace

std::string batch_summary_csv(const BatchSpec& spec, const std::vector<CaseOutcome>& cases) {
  std::ostringstream out;
  out << "name";
  for (const auto& p : spec.parameters) out << "," << csv_field(p);
  out << ",status,exit_code,wall_time_s,steps,simulated_time_s,depth_max_max_m,depth_max_mean_m,wet_cells,session,"
         "message\n";
  for (std::size_t i = 0; i < cases.size() && i < spec.cases.size(); ++i) {
    const CaseOutcome& o = cases[i];
    const bool ran = o.exit_code >= 0;
    out << csv_field(spec.cases[i].name);
    for (const auto& v : spec.cases[i].values) out << "," << csv_field(v);
    out << "," << o.status << "," << (ran ? std::to_string(o.exit_code) : "") << ","
        << (ran ? number(o.wall_time, "%.3f") : "") << "," << (ran ? std::to_string(o.steps) : "") << ","
        << (ran ? number(o.simulated_time, "%.12g") : "") << ",";
    if (o.depth) out << number(o.depth->max) << "," << number(o.depth->mean) << "," << o.depth->wet_cells;
    else out << ",,";
    out << "," << o.session << "," << csv_field(o.message) << "\n";
  }
  return out.str();
}

BatchResult run_batch(const BatchSpec& spec, const BatchOptions& options) {
  try {
    BatchRun run(spec, options);
    return run.execute();
  } catch (const std::exception& e) {
    BatchResult result;
    result.exit_code = kExitError;
    result.message = e.what();
    return result;
  } catch (...) {
    BatchResult result;
    result.exit_code = kExitError;
    result.message = "unknown error";
    return result;
  }
}

}  // namespace inundate::tools
