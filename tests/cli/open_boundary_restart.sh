#!/usr/bin/env bash
# Open boundaries through `inundate run`: the inflow channel (particles enter and leave, so the particle count
# changes) run straight for 0.6 s, and run for 0.3 s then resumed to 0.6 s, end bit for bit the same (gauges,
# steps, checkpoint particles); summary.json counts the particles that entered and left.
# Usage: bash open_boundary_restart.sh PATH/TO/inundate SOURCE_DIR
set -u
source "$(dirname "$0")/common.bash" "$@"
yaml="$src/scenarios/inflow_channel_2d/inflow_channel_2d.yaml"
show() {
  echo "--- stdout"; tail -n 20 "$tmp/stdout"; echo "--- stderr"; tail -n 20 "$tmp/stderr"
}

run "$inundate" run "$yaml" --threads 1 --out full --set duration=0.6 --set outputs.checkpoint_interval=50
[ "$rc" -eq 0 ] || { fail "full run: exit code $rc"; show; }
grep -q '"open_boundaries": {' full/summary.json || fail "summary.json has no open_boundaries"
inserted=$(grep -A3 '"open_boundaries"' full/summary.json | grep '"inserted"' | tr -dc '0-9')
[ "${inserted:-0}" -gt 0 ] || fail "no particle entered (summary.json inserted=$inserted)"
grep -q "particles entered" "$tmp/stderr" || fail "the run summary does not report the open boundaries"

run "$inundate" run "$yaml" --threads 1 --out half --set duration=0.3 --set outputs.checkpoint_interval=50
[ "$rc" -eq 0 ] || { fail "half run: exit code $rc"; show; }
run "$inundate" run "$yaml" --threads 1 --out half --resume --set duration=0.6 --set outputs.checkpoint_interval=50
[ "$rc" -eq 0 ] || { fail "resumed run: exit code $rc"; show; }
cmp -s full/gauges.csv half/gauges.csv || fail "gauges.csv differs between the full and the resumed run"
cmp -s full/steps.csv half/steps.csv || fail "steps.csv differs between the full and the resumed run"
if command -v h5diff >/dev/null 2>&1; then
  h5diff full/checkpoint.h5 half/checkpoint.h5 /particles /particles >"$tmp/h5diff" 2>&1 ||
    { fail "checkpoint particles differ"; head -n 20 "$tmp/h5diff"; }
  h5diff full/checkpoint.h5 half/checkpoint.h5 /open_boundaries /open_boundaries >"$tmp/h5diff" 2>&1 ||
    { fail "checkpoint open-boundary state differs"; head -n 20 "$tmp/h5diff"; }
fi

if [ "$failures" -gt 0 ]; then
  echo "$failures failure(s)"
  exit 1
fi
echo "open boundaries: full and resumed runs agree; $inserted particles entered"
