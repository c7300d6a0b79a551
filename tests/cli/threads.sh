#!/usr/bin/env bash
# The same run on 1 and on 2 OpenMP threads ends bit for bit the same (particles, gauges, bodies), and so does a
# 2-thread run resumed from its checkpoint. scripts/test.sh runs every other test on one thread (OMP_NUM_THREADS=1),
# so this is where the parallel loops meet concurrency: a race or a reduction whose order depends on the threads
# shows as a difference here. Cases: the tiny 2D dam break with a resolved crate and a drag can; a 3D tank with
# a rotated building (tests/data/scenarios/good/harbour_3d.yaml), 0.06 s.
# Usage: bash threads.sh PATH/TO/inundate SOURCE_DIR
set -u
source "$(dirname "$0")/common.bash" "$@"
run_ok() {  # run, and a failure unless it exits 0
  run "$@"
  [ "$rc" -eq 0 ] || { fail "$* : exit code $rc"; cat "$tmp/stderr"; }
}
same() {  # same DIR_A DIR_B FILE...
  local a=$1 b=$2
  shift 2
  for f in "$@"; do
    case "$f" in
      # Everything but the wall-clock times of the phases.
      *.h5) h5diff --exclude-path /state/statistics/times "$a/$f" "$b/$f" >"$tmp/h5diff" 2>&1 ||
        { fail "$a/$f and $b/$f differ (h5diff)"; head -n 20 "$tmp/h5diff"; } ;;
      *) cmp -s "$a/$f" "$b/$f" || fail "$a/$f and $b/$f differ" ;;
    esac
  done
}

# 1. 2D with bodies.
cp "$src/tests/data/cli/tiny_dam_break.yaml" bodies.yaml
cat >>bodies.yaml <<'YAML'
      - {type: debris, name: crate, min: [0.3, 0], max: [0.38, 0.04], density: 600, velocity: [0.1, 0], coupling: resolved}
      - {type: debris, name: can, min: [0.1, 0.1], max: [0.12, 0.12], density: 300, coupling: drag}
YAML
run_ok "$inundate" run bodies.yaml --threads 1 --out one --set solver.collision_distance=0.8
run_ok "$inundate" run bodies.yaml --threads 2 --out two --set solver.collision_distance=0.8
grep -q '"threads": 2' two/summary.json || fail "two/summary.json does not say 2 threads"
same one two run.h5 checkpoint.h5 gauges.csv bodies.csv
run_ok "$inundate" run bodies.yaml --threads 2 --out half --set solver.collision_distance=0.8 --set duration=0.025
run_ok "$inundate" run bodies.yaml --threads 2 --out half --set solver.collision_distance=0.8 --resume
same two half checkpoint.h5 gauges.csv bodies.csv

# 2. 3D.
harbour="$src/tests/data/scenarios/good/harbour_3d.yaml"
run_ok "$inundate" run "$harbour" --threads 1 --out one3d --set duration=0.06
run_ok "$inundate" run "$harbour" --threads 2 --out two3d --set duration=0.06
same one3d two3d run.h5 checkpoint.h5 gauges.csv

[ "$failures" -eq 0 ] && echo "threads: 1 and 2 threads give the same runs" && exit 0
echo "threads: $failures failure(s)"
exit 1
