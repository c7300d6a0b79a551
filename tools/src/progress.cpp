#include "inundate/tools/progress.hpp"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <vector>

namespace inundate::tools {
namespace {

std::string printf_string(const char* format, ...) __attribute__((format(printf, 1, 2)));
std::string printf_string(const char* format, ...) {
  char buffer[512];
  va_list args;
  va_start(args, format);
  const int n = std::vsnprintf(buffer, sizeof buffer, format, args);
  va_end(args);
  if (n < 0) return {};
  if (static_cast<std::size_t>(n) < sizeof buffer) return std::string(buffer, static_cast<std::size_t>(n));
  std::string big(static_cast<std::size_t>(n) + 1, '\0');
  va_start(args, format);
  std::vsnprintf(big.data(), big.size(), format, args);
  va_end(args);
  big.resize(static_cast<std::size_t>(n));
  return big;
}

// Decimals that show a time of this duration to about a thousandth of it.
int time_decimals(double duration) {
  if (!(duration > 0.0)) return 3;
  return std::clamp(2 - static_cast<int>(std::floor(std::log10(duration))), 3, 9);
}

constexpr double kRedrawSeconds = 0.2;  // at most 5 redraws a second
constexpr int kBarWidth = 20;

}  // namespace

bool stderr_is_terminal() { return ::isatty(::fileno(stderr)) != 0; }

std::string format_seconds(double s) {
  if (!std::isfinite(s) || s < 0.0) return "?";
  if (s < 10.0) return printf_string("%.1f s", s);
  if (s < 120.0) return printf_string("%.0f s", s);
  if (s < 7200.0) {
    const long total = std::lround(s);
    return printf_string("%ld min %02ld s", total / 60, total % 60);
  }
  return printf_string("%.1f h", s / 3600.0);
}

std::string format_short_exp(double value) {
  if (!std::isfinite(value)) return value != value ? "nan" : (value > 0 ? "inf" : "-inf");
  std::string text = printf_string("%.1e", value);
  // 2.9e-04 -> 2.9e-4, 1.0e+01 -> 1.0e+1
  const auto e = text.find('e');
  if (e != std::string::npos && e + 2 < text.size()) {
    std::size_t digits = e + 2;
    while (digits + 1 < text.size() && text[digits] == '0') text.erase(digits, 1);
  }
  return text;
}

ProgressReporter::ProgressReporter(double duration, double log_interval, bool bar, LogFunction log)
    : duration_(duration),
      log_interval_(log_interval > 0.0 ? log_interval : 0.1 * duration),
      bar_(bar),
      log_(std::move(log)) {}

ProgressReporter::~ProgressReporter() { clear_bar(); }

void ProgressReporter::start(double time) {
  started_ = Clock::now();
  start_time_ = time;
  last_draw_ = -1.0;
  last_log_bucket_ = log_interval_ > 0.0 ? static_cast<long long>(std::floor(time / log_interval_ + 1e-9)) : 0;
}

std::string ProgressReporter::eta_text(double time, double elapsed) const {
  const double done = time - start_time_;
  if (!(done > 0.0)) return "?";
  return format_seconds(elapsed * std::max(0.0, duration_ - time) / done);
}

void ProgressReporter::update(const ProgressSample& sample) {
  const double elapsed = std::chrono::duration<double>(Clock::now() - started_).count();
  if (bar_) {
    if (last_draw_ < 0.0 || elapsed - last_draw_ >= kRedrawSeconds) {
      draw(sample, elapsed);
      last_draw_ = elapsed;
    }
    return;
  }
  if (!(log_interval_ > 0.0)) return;
  const auto bucket = static_cast<long long>(std::floor(sample.time / log_interval_ + 1e-9));
  if (bucket <= last_log_bucket_) return;
  last_log_bucket_ = bucket;
  const int d = time_decimals(duration_);
  const double percent = duration_ > 0.0 ? 100.0 * sample.time / duration_ : 100.0;
  info(printf_string("t=%.*f/%.*f s (%.0f%%) step %lld dt=%s ppe=%d it eta %s", d, sample.time, d, duration_,
                     std::floor(percent), static_cast<long long>(sample.step), format_short_exp(sample.dt).c_str(),
                     sample.ppe_iterations, eta_text(sample.time, elapsed).c_str()));
}

void ProgressReporter::draw(const ProgressSample& sample, double elapsed) {
  const double fraction = duration_ > 0.0 ? std::clamp(sample.time / duration_, 0.0, 1.0) : 1.0;
  const int filled = static_cast<int>(fraction * kBarWidth);
  std::string bar(static_cast<std::size_t>(kBarWidth), ' ');
  for (int i = 0; i < filled; ++i) bar[static_cast<std::size_t>(i)] = '=';
  if (filled < kBarWidth) bar[static_cast<std::size_t>(filled)] = '>';
  const int d = time_decimals(duration_);
  const std::string line = printf_string(
      "\r[%s] %3.0f%% t=%.*f/%.*f s step %lld dt=%s ppe=%d it %s elapsed, eta %s\x1b[K", bar.c_str(),
      std::floor(100.0 * fraction), d, sample.time, d, duration_, static_cast<long long>(sample.step),
      format_short_exp(sample.dt).c_str(), sample.ppe_iterations, format_seconds(elapsed).c_str(),
      eta_text(sample.time, elapsed).c_str());
  std::fputs(line.c_str(), stderr);
  std::fflush(stderr);
  bar_visible_ = true;
}

void ProgressReporter::clear_bar() {
  if (!bar_visible_) return;
  std::fputs("\r\x1b[K", stderr);
  std::fflush(stderr);
  bar_visible_ = false;
  last_draw_ = -1.0;  // redraw at the next update
}

void ProgressReporter::finish() { clear_bar(); }

void ProgressReporter::info(const std::string& message) {
  clear_bar();
  if (log_)
    log_(message);
  else
    spdlog::info("{}", message);
}

void ProgressReporter::warn(const std::string& message) {
  clear_bar();
  if (log_)
    log_("warning: " + message);
  else
    spdlog::warn("{}", message);
}

void ProgressReporter::error(const std::string& message) {
  clear_bar();
  if (log_)
    log_("error: " + message);
  else
    spdlog::error("{}", message);
}

void ProgressReporter::print_summary(const RunSummary& s) {
  finish();
  const int d = time_decimals(s.duration);
  info(printf_string("%s %s: t=%.*f/%.*f s in %lld steps, %lld particles (%lld fluid), wall %s on %d thread%s",
                     s.scenario.c_str(), s.status.c_str(), d, s.simulated_time, d, s.duration,
                     static_cast<long long>(s.steps), static_cast<long long>(s.particles_total),
                     static_cast<long long>(s.fluid), format_seconds(s.wall_time_total).c_str(), s.threads,
                     s.threads == 1 ? "" : "s"));
  const std::vector<std::pair<const char*, double>> phases = {{"neighbours", s.times.neighbours},
                                                              {"ppe assembly", s.times.ppe_assembly},
                                                              {"ppe solve", s.times.ppe_solve},
                                                              {"other", s.times.other},
                                                              {"bodies", s.times.bodies},
                                                              {"output", s.times.output}};
  for (const auto& [name, seconds] : phases) {
    const double share = s.wall_time_total > 0.0 ? 100.0 * seconds / s.wall_time_total : 0.0;
    info(printf_string("  %-13s %10.3f s %5.1f%%", name, seconds, share));
  }
  if (s.steps > 0) {
    info(printf_string("  PPE iterations: mean %.1f, max %lld; largest residual %s", s.ppe_iterations_mean,
                       static_cast<long long>(s.ppe_iterations_max), format_short_exp(s.ppe_residual_max).c_str()));
    info(printf_string("  dt: min %s, max %s s; interior volume error |sum n0/n - N|/N up to %s; interior |n/n0 - 1|: "
                       "mean up to %s, any particle up to %s, final %s",
                       format_short_exp(s.dt_min).c_str(), format_short_exp(s.dt_max).c_str(),
                       format_short_exp(s.interior_volume_error_max).c_str(),
                       format_short_exp(s.volume_error_mean_max).c_str(), format_short_exp(s.volume_error_max).c_str(),
                       format_short_exp(s.volume_error_final).c_str()));
  } else {
    info("  no step was taken");
  }
  if (s.open_faces > 0)
    info(printf_string("  open boundaries (%d face%s): %lld particles entered, %lld left; %lld in the buffers now",
                       s.open_faces, s.open_faces == 1 ? "" : "s", static_cast<long long>(s.open_inserted),
                       static_cast<long long>(s.open_removed), static_cast<long long>(s.open)));
  if (!s.failure_particles_file.empty())
    info(printf_string("  failure: %lld offending particles in %s, last good state in %s",
                       static_cast<long long>(s.offending_particles), s.failure_particles_file.c_str(),
                       s.failure_state_file.c_str()));
  info(printf_string("  outputs in %s: run.xdmf (%lld snapshot%s, open in ParaView), gauges.csv, steps.csv, summary.json%s",
                     s.out_dir.c_str(), static_cast<long long>(s.snapshots), s.snapshots == 1 ? "" : "s",
                     s.checkpoint_written ? ", checkpoint.h5" : ""));
}

}  // namespace inundate::tools
