#pragma once
// Progress of a run for a person watching: a one-line bar on a terminal, log lines otherwise, and a
// summary block at the end.
#include <chrono>
#include <cstdint>
#include <functional>
#include <string>

#include "inundate/tools/run_summary.hpp"

namespace inundate::tools {

// isatty(fileno(stderr)).
bool stderr_is_terminal();

// Where messages go: a function of one line, or spdlog (info / warn / error) when empty.
using LogFunction = std::function<void(std::string)>;

struct ProgressSample {
  double time = 0.0;  // simulated seconds after the step
  std::int64_t step = 0;
  double dt = 0.0;
  int ppe_iterations = 0;
};

class ProgressReporter {
 public:
  // `log_interval`: simulated seconds between log lines when there is no bar (the snapshot interval, or
  // 10% of the duration when that is 0). With `bar`, a line on stderr redrawn at most 5 times a second.
  ProgressReporter(double duration, double log_interval, bool bar, LogFunction log);
  ~ProgressReporter();

  // The run begins (or resumes) at simulated time `time`: the origin of the ETA.
  void start(double time);
  void update(const ProgressSample& sample);
  // Removes the bar (before the summary).
  void finish();

  // Messages; the bar, if shown, is cleared first and redrawn with the next update.
  void info(const std::string& message);
  void warn(const std::string& message);
  void error(const std::string& message);

  // The block printed at the end: status, per-phase wall times, PPE iterations, volume error, outputs.
  void print_summary(const RunSummary& summary);

 private:
  using Clock = std::chrono::steady_clock;
  void draw(const ProgressSample& sample, double elapsed);
  void clear_bar();
  std::string eta_text(double time, double elapsed) const;

  double duration_;
  double log_interval_;
  bool bar_;
  LogFunction log_;
  Clock::time_point started_{};
  double start_time_ = 0.0;
  double last_draw_ = -1.0;  // elapsed seconds at the last redraw
  bool bar_visible_ = false;
  long long last_log_bucket_ = 0;
};

// Helpers shared with the summary block (exposed for tests).
std::string format_seconds(double seconds);   // "12 s", "3 min 20 s", "2.1 h"
std::string format_short_exp(double value);   // 2.9e-4
}  // namespace inundate::tools
