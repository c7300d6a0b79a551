#!/usr/bin/env bash
# Sets up what is missing (Debian packages, as root), builds, and runs the whole test suite:
# unit tests, validation against reference data, and the command end to end.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
source scripts/usable_cpus.sh
jobs=$(usable_cpus)
# One OpenMP thread per test and as many tests at once as there are usable CPUs: the suite is many small
# runs, and two 2-thread solver runs on two cores wait at each other's barriers (a 2D tank took 5.2 s so,
# 0.95 s with one thread each; the whole suite 712 s against 218 s).
export OMP_NUM_THREADS="${OMP_NUM_THREADS:-1}"
echo "[test] $(affinity_cpus) CPUs in the affinity mask, $jobs usable (that mask capped by any cgroup CPU quota): ctest -j $jobs, OMP_NUM_THREADS=$OMP_NUM_THREADS"
ctest --test-dir build/release --output-on-failure -j "$jobs" "$@"
