#pragma once
// How many CPUs this process may really use: the CPUs it may run on (sched_getaffinity) capped by the
// cgroup CPU quota (cgroup v2 cpu.max, v1 cpu.cfs_quota_us / cpu.cfs_period_us). A container limited to
// two CPUs on a 64-core host reports 64 to nproc and to OpenMP; 64 threads on two CPUs' worth of quota
// spend their time waiting at barriers (the solver's 2D tank ran 40x slower so), hence the cap.
#include <optional>
#include <string_view>

namespace inundate::tools {

// The quota of a cgroup v2 `cpu.max` text ("200000 100000" -> 2; "max 100000" -> none), in CPUs, rounded up.
std::optional<int> cpu_quota_from_cpu_max(std::string_view cpu_max);
// The quota of cgroup v1 cpu.cfs_quota_us and cpu.cfs_period_us texts ("-1" -> none), in CPUs, rounded up.
std::optional<int> cpu_quota_from_cfs(std::string_view quota_us, std::string_view period_us);

// min(affinity CPUs, cgroup quota), at least 1.
int usable_cpus();
// The thread count a run uses when none is given: OpenMP's own when OMP_NUM_THREADS is set, usable_cpus() otherwise.
int default_threads();

}  // namespace inundate::tools
