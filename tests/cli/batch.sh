#!/usr/bin/env bash
# `inundate batch` end to end on the tiny dam break: a batch of 4 cases straight through; the same batch
# stopped by SIGTERM after its first case completed, then run again, runs every case exactly once and ends
# with the results of the uninterrupted batch; a path the base scenario rejects stops the batch before
# anything runs; a failing case is recorded while the others complete.
# Usage: bash batch.sh PATH/TO/inundate SOURCE_DIR
set -u
source "$(dirname "$0")/common.bash" "$@"
yaml="$src/tests/data/cli/tiny_dam_break.yaml"
show() {
  echo "--- stdout"; cat "$tmp/stdout"; echo "--- stderr"; tail -n 30 "$tmp/stderr"
}
# The value of column $2 (by header name) in the row of case $3 of the CSV file $1.
field() {
  awk -F, -v col="$2" -v name="$3" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == col) c = i; next }
                                     $1 == name { print $c }' "$1"
}

cat >sweep.yaml <<EOF
# 4 cases of 0.1 s each (about 60 steps)
scenario: $yaml
set: {duration: 0.3}  # long enough (about 0.3 s a case) that SIGTERM finds a case running
sweep:
  mode: product
  parameters:
    scene.tank.column.max.1: [0.3, 0.4]
    solver.cfl: [0.2, 0.3]
EOF
cases="max.1-0.3_cfl-0.2 max.1-0.3_cfl-0.3 max.1-0.4_cfl-0.2 max.1-0.4_cfl-0.3"

# 1. Straight through, two cases at a time.
run "$inundate" batch sweep.yaml --out straight --jobs 2 --threads-per-job 1
[ "$rc" -eq 0 ] || { fail "straight batch: exit code $rc"; show; }
[ "$(wc -l <straight/batch_summary.csv)" -eq 5 ] || fail "batch_summary.csv: not a header and 4 rows"
head -n 1 straight/batch_summary.csv | grep -q "^name,scene.tank.column.max.1,solver.cfl,status,exit_code,wall_time_s,steps," ||
  fail "batch_summary.csv header: $(head -n 1 straight/batch_summary.csv)"
for c in $cases; do
  [ "$(field straight/batch_summary.csv status "$c")" = completed ] || fail "straight: $c not completed"
  [ "$(field straight/batch_summary.csv session "$c")" = ran ] || fail "straight: $c not run"
  [ -s "straight/$c/case.json" ] || fail "straight: no $c/case.json"
  grep -q '"status": "completed"' "straight/$c/summary.json" 2>/dev/null || fail "straight: $c/summary.json"
done
grep -q "outputs: straight" "$tmp/stdout" || { fail "does not say where the outputs are"; show; }

# 2. The same batch stopped by SIGTERM once a case has completed (a background job ignores SIGINT).
"$inundate" batch sweep.yaml --out stopped --jobs 2 --threads-per-job 1 >"$tmp/stdout" 2>"$tmp/stderr" &
pid=$!
for _ in $(seq 1 3000); do  # until a case has completed, or 60 s
  grep -ls '"status": "completed"' stopped/*/summary.json >/dev/null 2>&1 && break
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.02
done
kill -TERM "$pid" 2>/dev/null
wait "$pid"
rc=$?
[ "$rc" -eq 130 ] || { fail "SIGTERM: exit code $rc, expected 130 (did the batch end before the signal?)"; show; }
grep -q "run the same batch again to continue" "$tmp/stderr" || { fail "SIGTERM: no hint to run again"; show; }
done_before=""
for c in $cases; do
  case "$(field stopped/batch_summary.csv status "$c")" in
    completed) done_before="$done_before $c"; cp "stopped/$c/summary.json" "$tmp/$c.summary.before" ;;
    interrupted) [ -s "stopped/$c/checkpoint.h5" ] || fail "interrupted $c has no checkpoint" ;;
    "not run") [ ! -e "stopped/$c" ] || fail "$c is 'not run' but has a folder" ;;
    *) fail "stopped: $c has status '$(field stopped/batch_summary.csv status "$c")'" ;;
  esac
done
[ -n "$done_before" ] || fail "SIGTERM: no case had completed"
[ "$(grep -c ',interrupted,130,' stopped/batch_summary.csv)" -ge 1 ] || fail "SIGTERM: no case interrupted"

# 3. Again: the completed cases are skipped, the interrupted ones resumed, the rest run.
cp stopped/batch_summary.csv "$tmp/summary.stopped.csv"
run "$inundate" batch sweep.yaml --out stopped --jobs 2 --threads-per-job 1
[ "$rc" -eq 0 ] || { fail "rerun: exit code $rc"; show; }
for c in $cases; do
  before=$(field "$tmp/summary.stopped.csv" status "$c")
  session=$(field stopped/batch_summary.csv session "$c")
  [ "$(field stopped/batch_summary.csv status "$c")" = completed ] || fail "rerun: $c not completed"
  case "$before" in
    completed) [ "$session" = skipped ] || fail "rerun: completed $c was '$session', not skipped"
               cmp -s "stopped/$c/summary.json" "$tmp/$c.summary.before" || fail "rerun: completed $c was run again" ;;
    interrupted) [ "$session" = resumed ] || fail "rerun: interrupted $c was '$session', not resumed"
                 grep -q '"resumed": true' "stopped/$c/summary.json" || fail "rerun: $c summary does not say resumed" ;;
    *) [ "$session" = ran ] || fail "rerun: $c not run before was '$session'" ;;
  esac
  # Exactly once, and the same results: every step once (steps.csv), the same gauges and particles.
  cmp -s "straight/$c/steps.csv" "stopped/$c/steps.csv" || fail "$c: steps.csv differs from the uninterrupted batch"
  cmp -s "straight/$c/gauges.csv" "stopped/$c/gauges.csv" || fail "$c: gauges.csv differs from the uninterrupted batch"
  [ "$(field straight/batch_summary.csv steps "$c")" = "$(field stopped/batch_summary.csv steps "$c")" ] ||
    fail "$c: another number of steps"
  if command -v h5diff >/dev/null 2>&1; then
    h5diff "straight/$c/checkpoint.h5" "stopped/$c/checkpoint.h5" /particles /particles >"$tmp/h5diff" 2>&1 ||
      { fail "$c: checkpoint particles differ"; head -n 20 "$tmp/h5diff"; }
  fi
done
command -v h5diff >/dev/null 2>&1 || echo "h5diff not found (package hdf5-tools): particles not compared"

# 4. A path the base scenario does not have: an error with the batch file's line, nothing runs.
cat >bad.yaml <<EOF
scenario: $yaml
sweep:
  parameters:
    solver.cfl: [0.2, 0.3]
    solver.cflx: [1]
EOF
run "$inundate" batch bad.yaml --out bad
[ "$rc" -eq 2 ] || { fail "bad path: exit code $rc, expected 2"; show; }
grep -q "^error: bad.yaml:5:5: case cfl-0.2_cflx-1: .*solver.cflx" "$tmp/stderr" || { fail "bad path message"; show; }
grep -q "nothing was run" "$tmp/stderr" || { fail "bad path: does not say nothing ran"; show; }
[ ! -e bad ] || fail "bad path: the output folder was created"

# 5. A failing case (one PPE iteration cannot reach 1e-14) is recorded; the others complete.
cat >failing.yaml <<EOF
scenario: $yaml
set: {duration: 0.01}
sweep:
  cases:
    - {name: fine}
    - {name: broken, set: {solver.ppe_max_iterations: 1, solver.ppe_tolerance: 1e-14}}
    - {name: also_fine, set: {solver.cfl: 0.3}}
EOF
run "$inundate" batch failing.yaml --out failing --jobs 2 --threads-per-job 1
[ "$rc" -eq 3 ] || { fail "failing case: exit code $rc, expected 3"; show; }
[ "$(field failing/batch_summary.csv status broken)" = failed ] || fail "broken: not recorded as failed"
[ "$(field failing/batch_summary.csv exit_code broken)" = 3 ] || fail "broken: exit code not 3"
grep -q "^broken,.*did not converge" failing/batch_summary.csv || fail "broken: no error message in the summary"
for c in fine also_fine; do
  [ "$(field failing/batch_summary.csv status "$c")" = completed ] || fail "failing batch: $c did not complete"
done

if [ "$failures" -ne 0 ]; then
  echo "$failures failure(s)"
  exit 1
fi
echo "batch: straight, stopped + rerun (each case once, same results), bad path and failing case behave"
