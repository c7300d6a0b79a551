#!/usr/bin/env bash
# `inundate run` end to end on the tiny dam break: a full run; a half run resumed to the full duration
# ends with the same checkpoint, snapshots and gauges; SIGTERM stops with exit 130 and a checkpoint;
# --resume without a checkpoint or with other physics is refused.
# Usage: bash restart.sh PATH/TO/inundate SOURCE_DIR
set -u
source "$(dirname "$0")/common.bash" "$@"
yaml="$src/tests/data/cli/tiny_dam_break.yaml"
show() {
  echo "--- stdout"; cat "$tmp/stdout"; echo "--- stderr"; cat "$tmp/stderr"
}

# 1. Straight to the end, into the default directory out/<scenario name>.
run "$inundate" run "$yaml" --threads 1
[ "$rc" -eq 0 ] || { fail "full run: exit code $rc"; show; }
full=out/tiny_dam_break
for f in run.h5 run.xdmf checkpoint.h5 gauges.csv steps.csv summary.json scenario.resolved.yaml; do
  [ -s "$full/$f" ] || fail "full run: no $full/$f"
done
grep -q "outputs: $full" "$tmp/stdout" || { fail "full run: does not say where the outputs are"; show; }
grep -q '"status": "completed"' "$full/summary.json" || fail "full run: summary.json status is not completed"
head -n 1 "$full/gauges.csv" | grep -qx "time,toe,column_height,wall_pressure" || fail "gauges.csv header"

# 2. Half the duration, then resumed to the full duration.
run "$inundate" run "$yaml" --threads 1 --out half --set duration=0.025
[ "$rc" -eq 0 ] || { fail "half run: exit code $rc"; show; }
run "$inundate" run "$yaml" --threads 1 --out half --resume
[ "$rc" -eq 0 ] || { fail "resumed run: exit code $rc"; show; }
grep -q "resuming" "$tmp/stderr" || fail "resumed run: no 'resuming' message"
grep -q '"resumed": true' half/summary.json || fail "resumed run: summary.json does not say resumed"
cmp -s "$full/gauges.csv" half/gauges.csv || fail "gauges.csv differs between the full and the resumed run"
cmp -s "$full/steps.csv" half/steps.csv || fail "steps.csv differs between the full and the resumed run"
cmp -s "$full/profiles.csv" half/profiles.csv || fail "profiles.csv (2D inundation maps) differs between the full and the resumed run"
# `inundate products` makes the maps again from case.h5 and the last checkpoint, identical.
cp half/profiles.csv "$tmp/profiles.before"
run "$inundate" products half
[ "$rc" -eq 0 ] || { fail "inundate products: exit code $rc"; show; }
cmp -s half/profiles.csv "$tmp/profiles.before" || fail "inundate products: profiles.csv differs from the run's"
run "$inundate" products nothing_here
[ "$rc" -eq 2 ] || fail "inundate products without a run: exit code $rc, expected 2"

if command -v h5diff >/dev/null 2>&1; then
  # Exact comparison (h5diff without tolerances): the particle arrays of the final checkpoints, and every
  # snapshot. The checkpoints' wall-clock attributes differ, so only /particles is compared there.
  h5diff "$full/checkpoint.h5" half/checkpoint.h5 /particles /particles >"$tmp/h5diff" 2>&1 ||
    { fail "checkpoint particles differ"; head -n 40 "$tmp/h5diff"; }
  h5diff "$full/run.h5" half/run.h5 /snapshots /snapshots >"$tmp/h5diff" 2>&1 ||
    { fail "snapshots differ"; head -n 40 "$tmp/h5diff"; }
else
  echo "h5diff not found (package hdf5-tools): skipping the comparison of the HDF5 files"
fi

# 3. Refused resumes leave the directory alone.
run "$inundate" run "$yaml" --out nothing_here --resume
[ "$rc" -eq 2 ] || fail "resume without checkpoint: exit code $rc, expected 2"
grep -q "^error: no checkpoint.h5 in nothing_here to resume from" "$tmp/stderr" || { fail "no-checkpoint message"; show; }
cp "$full/checkpoint.h5" "$tmp/checkpoint.before"
run "$inundate" run "$yaml" --out "$full" --resume --set dx=0.025
[ "$rc" -eq 2 ] || fail "resume with other physics: exit code $rc, expected 2"
grep -q "^error: .*physics changed" "$tmp/stderr" || { fail "other-physics message"; show; }
cmp -s "$full/checkpoint.h5" "$tmp/checkpoint.before" || fail "a refused resume changed checkpoint.h5"

# 4. SIGTERM (a background job of a script ignores SIGINT): a checkpoint, exit code 130, status interrupted.
"$inundate" run "$yaml" --threads 1 --out stopped --set duration=2 >"$tmp/stdout" 2>"$tmp/stderr" &
pid=$!
for _ in $(seq 1 100); do  # until the first progress line (t = 0.2 s) or 10 s
  grep -q "t=0\.2" "$tmp/stderr" 2>/dev/null && break
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.1
done
kill -TERM "$pid" 2>/dev/null
wait "$pid"
rc=$?
[ "$rc" -eq 130 ] || { fail "SIGTERM: exit code $rc, expected 130"; show; }
[ -s stopped/checkpoint.h5 ] || fail "SIGTERM: no checkpoint"
grep -q '"status": "interrupted"' stopped/summary.json 2>/dev/null || fail "SIGTERM: summary.json status"
grep -q -- "--resume" "$tmp/stderr" || { fail "SIGTERM: no hint to --resume"; show; }

if [ "$failures" -ne 0 ]; then
  echo "$failures failure(s)"
  exit 1
fi
echo "restart: full, half + resume, refused resumes and SIGTERM behave"
