#include "inundate/tools/run_summary.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>
#include <stdexcept>

#ifndef INUNDATE_VERSION
#define INUNDATE_VERSION "unknown"
#endif

namespace inundate::tools {
namespace {

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace

std::string summary_json(const RunSummary& s) {
  using nlohmann::json;
  json j;
  j["inundate_version"] = INUNDATE_VERSION;
  j["scenario"] = s.scenario;
  j["scenario_file"] = s.scenario_file;
  j["scenario_hash"] = s.scenario_hash;
  j["status"] = s.status;
  j["message"] = s.message;
  j["dimension"] = s.dimension;
  j["duration"] = number(s.duration);
  j["simulated_time"] = number(s.simulated_time);
  j["steps"] = s.steps;
  j["resumed"] = s.resumed;
  j["resumed_from"] = s.resumed ? json{{"time", number(s.resumed_from_time)}, {"step", s.resumed_from_step}}
                                : json(nullptr);
  j["threads"] = s.threads;
  j["solver"] = {{"method", s.solver}, {"pressure_solver", s.pressure_solver}};
  j["particles"] = {{"total", s.particles_total}, {"fluid", s.fluid}, {"wall", s.wall}, {"dummy", s.dummy},
                    {"body", s.body}, {"open", s.open}};
  if (s.open_faces > 0)
    j["open_boundaries"] = {{"faces", s.open_faces}, {"inserted", s.open_inserted}, {"removed", s.open_removed}};
  else
    j["open_boundaries"] = nullptr;
  j["wall_time"] = {{"total", number(s.wall_time_total)},
                    {"session", number(s.wall_time_session)},
                    {"neighbours", number(s.times.neighbours)},
                    {"ppe_assembly", number(s.times.ppe_assembly)},
                    {"ppe_solve", number(s.times.ppe_solve)},
                    {"other", number(s.times.other)},
                    {"bodies", number(s.times.bodies)},
                    {"output", number(s.times.output)}};
  j["ppe"] = {{"iterations_mean", number(s.ppe_iterations_mean)},
              {"iterations_max", s.ppe_iterations_max},
              {"residual_max", number(s.ppe_residual_max)}};
  j["dt"] = {{"min", number(s.dt_min)}, {"max", number(s.dt_max)}};
  j["volume_error"] = {{"max", number(s.volume_error_max)},
                       {"final", number(s.volume_error_final)},
                       {"mean_max", number(s.volume_error_mean_max)},
                       {"interior_volume_max", number(s.interior_volume_error_max)}};
  j["outputs"] = {{"directory", s.out_dir},       {"snapshots", s.snapshots},
                  {"run_h5", "run.h5"},            {"run_xdmf", "run.xdmf"},
                  {"checkpoint", s.checkpoint_written ? json("checkpoint.h5") : json(nullptr)}, {"gauges", "gauges.csv"},
                  {"resolved_scenario", "scenario.resolved.yaml"}};
  j["failure"] = s.failure_particles_file.empty() && s.failure_state_file.empty()
                     ? json(nullptr)
                     : json{{"particles_file", s.failure_particles_file},
                            {"state_file", s.failure_state_file},
                            {"offending_particles", s.offending_particles}};
  return j.dump(2) + "\n";
}

void write_summary(const std::filesystem::path& path, const RunSummary& summary) {
  write_file_atomically(path, summary_json(summary));
}

void write_file_atomically(const std::filesystem::path& path, const std::string& text) {
  const std::string tmp = path.string() + ".tmp";
  const auto fail = [&](const std::string& what) {
    const std::string reason = std::strerror(errno);
    ::unlink(tmp.c_str());
    throw std::runtime_error(path.string() + ": " + what + " failed: " + reason);
  };
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail("creating " + tmp);
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int saved = errno;
      ::close(fd);
      errno = saved;
      fail("writing " + tmp);
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) {
    const int saved = errno;
    ::close(fd);
    errno = saved;
    fail("syncing " + tmp);
  }
  if (::close(fd) != 0) fail("closing " + tmp);
  if (::rename(tmp.c_str(), path.c_str()) != 0) fail("renaming " + tmp);
}

}  // namespace inundate::tools
