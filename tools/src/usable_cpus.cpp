#include "inundate/tools/usable_cpus.hpp"

#include <omp.h>
#include <sched.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace inundate::tools {
namespace {

std::optional<long long> parse_integer(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
  long long value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

std::optional<int> quota_in_cpus(long long quota, long long period) {
  if (quota <= 0 || period <= 0) return std::nullopt;
  return static_cast<int>(std::max<long long>(1, (quota + period - 1) / period));
}

std::string read_file(const char* path) {
  std::ifstream in(path);
  if (!in) return {};
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

int affinity_cpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  return std::max(1, omp_get_num_procs());
}

}  // namespace

std::optional<int> cpu_quota_from_cpu_max(std::string_view cpu_max) {
  const auto space = cpu_max.find(' ');
  if (space == std::string_view::npos) return std::nullopt;
  const auto quota = parse_integer(cpu_max.substr(0, space));  // "max" (no limit) does not parse
  const auto period = parse_integer(cpu_max.substr(space + 1));
  if (!quota || !period) return std::nullopt;
  return quota_in_cpus(*quota, *period);
}

std::optional<int> cpu_quota_from_cfs(std::string_view quota_us, std::string_view period_us) {
  const auto quota = parse_integer(quota_us);
  const auto period = parse_integer(period_us);
  if (!quota || !period) return std::nullopt;
  return quota_in_cpus(*quota, *period);  // -1: no limit
}

// The cgroup v2 path of this process ("0::/path" in /proc/self/cgroup), empty when none.
std::string cgroup_v2_path() {
  std::istringstream lines(read_file("/proc/self/cgroup"));
  for (std::string line; std::getline(lines, line);)
    if (line.rfind("0::", 0) == 0) return line.substr(3);
  return {};
}

int usable_cpus() {
  int cpus = affinity_cpus();
  // cgroup v2: the tightest cpu.max from the process's own cgroup up to the root of /sys/fs/cgroup (inside
  // a container with a cgroup namespace the process's cgroup is that root).
  std::filesystem::path dir = std::filesystem::path("/sys/fs/cgroup") / std::filesystem::path(cgroup_v2_path()).relative_path();
  for (;; dir = dir.parent_path()) {
    if (const auto v2 = cpu_quota_from_cpu_max(read_file((dir / "cpu.max").c_str()))) cpus = std::min(cpus, *v2);
    if (dir == "/sys/fs/cgroup" || dir == dir.parent_path()) break;
  }
  if (const auto v1 = cpu_quota_from_cfs(read_file("/sys/fs/cgroup/cpu/cpu.cfs_quota_us"),
                                         read_file("/sys/fs/cgroup/cpu/cpu.cfs_period_us")))
    cpus = std::min(cpus, *v1);
  return std::max(1, cpus);
}

int default_threads() {
  const char* set = std::getenv("OMP_NUM_THREADS");
  if (set != nullptr && *set != '\0') return std::max(1, omp_get_max_threads());
  return usable_cpus();
}

}  // namespace inundate::tools
