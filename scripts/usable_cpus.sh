# Sourced by setup.sh and test.sh. usable_cpus prints the CPUs this shell may really use: nproc (the
# affinity mask) capped by the cgroup CPU quota, which nproc does not see. In a container given two CPUs
# of quota on a many-core host, nproc reports all the host's cores; as many build jobs, test jobs and
# OpenMP threads on two CPUs' worth of time made the test suite some 10-40x slower (a CI run took 78 min).
# The CPUs in the affinity mask (nproc itself honours OMP_NUM_THREADS and OMP_THREAD_LIMIT: asked without them).
affinity_cpus() {
  env -u OMP_NUM_THREADS -u OMP_THREAD_LIMIT nproc 2>/dev/null || echo 1
}
usable_cpus() {
  local n quota period
  n=$(affinity_cpus)
  local dir q p
  dir="/sys/fs/cgroup$(sed -n 's/^0:://p' /proc/self/cgroup 2>/dev/null | head -n 1)"
  if [ -r /sys/fs/cgroup/cpu.max ] || [ -r "$dir/cpu.max" ]; then   # cgroup v2: "QUOTA PERIOD" or "max PERIOD",
    while :; do                                                      # the tightest from this cgroup up to the root
      if [ -r "$dir/cpu.max" ] && read -r q p <"$dir/cpu.max" && [[ "$q" =~ ^[0-9]+$ ]] && [[ "$p" =~ ^[0-9]+$ ]] &&
         [ "$p" -gt 0 ] && { [ -z "${quota:-}" ] || [ $(( q * period )) -lt $(( quota * p )) ]; }; then
        quota=$q; period=$p
      fi
      [ "$dir" = /sys/fs/cgroup ] || [ "$dir" = / ] && break
      dir=$(dirname "$dir")
    done
  elif [ -r /sys/fs/cgroup/cpu/cpu.cfs_quota_us ]; then        # cgroup v1: -1 is no limit
    quota=$(cat /sys/fs/cgroup/cpu/cpu.cfs_quota_us)
    period=$(cat /sys/fs/cgroup/cpu/cpu.cfs_period_us)
  fi
  if [[ "${quota:-}" =~ ^[0-9]+$ ]] && [[ "${period:-}" =~ ^[0-9]+$ ]] && [ "$quota" -gt 0 ] && [ "$period" -gt 0 ]; then
    quota=$(( (quota + period - 1) / period ))
    [ "$quota" -lt "$n" ] && n=$quota
  fi
  [ "$n" -ge 1 ] 2>/dev/null || n=1
  echo "$n"
}
