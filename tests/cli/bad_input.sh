#!/usr/bin/env bash
# `inundate` on bad input: every file in tests/data/scenarios/bad/ exits 2 with `error: FILE:LINE:COL: ...`,
# a mistyped --set key gets a did-you-mean, usage errors exit 2; --version and --help work.
# Usage: bash bad_input.sh PATH/TO/inundate SOURCE_DIR
set -u
source "$(dirname "$0")/common.bash" "$@"

count=0
for file in "$src"/tests/data/scenarios/bad/*.yaml; do
  name=$(basename "$file")
  count=$((count + 1))
  run "$inundate" run "$file" --out "$tmp/out"
  [ "$rc" -eq 2 ] || fail "$name: exit code $rc, expected 2"
  # error: .../NAME:LINE:COL: message, with a line number of at least 1
  if ! grep -Eq "^error: .*/${name//./\\.}:[1-9][0-9]*:[1-9][0-9]*: " "$tmp/stderr"; then
    fail "$name: no 'error: $name:LINE:COL:' on stderr:"
    cat "$tmp/stderr"
  fi
  [ ! -e "$tmp/out" ] || fail "$name: an output directory was created"
done
[ "$count" -gt 0 ] || fail "no files in $src/tests/data/scenarios/bad"

good="$src/tests/data/cli/tiny_dam_break.yaml"
run "$inundate" run "$good" --out "$tmp/out" --set solver.clf=0.1
[ "$rc" -eq 2 ] || fail "--set solver.clf=0.1: exit code $rc, expected 2"
grep -Fq "error: --set solver.clf: unknown key 'clf' in solver; did you mean 'cfl'?" "$tmp/stderr" ||
  { fail "--set solver.clf=0.1: no did-you-mean message:"; cat "$tmp/stderr"; }

run "$inundate" run "$good" --out "$tmp/out" --set solver.cfl
[ "$rc" -eq 2 ] || fail "--set without '=': exit code $rc, expected 2"
grep -q "^error: --set solver.cfl" "$tmp/stderr" || { fail "--set without '=': no message"; cat "$tmp/stderr"; }

run "$inundate" run "$tmp/missing.yaml"
[ "$rc" -eq 2 ] || fail "missing file: exit code $rc, expected 2"
grep -q "^error: .*missing.yaml: cannot open" "$tmp/stderr" || { fail "missing file: no message"; cat "$tmp/stderr"; }

run "$inundate" run "$good" --no-such-option
[ "$rc" -eq 2 ] || fail "unknown option: exit code $rc, expected 2"
grep -q "^error: " "$tmp/stderr" || fail "unknown option: no 'error:' message"

run "$inundate" run "$good" --threads -3
[ "$rc" -eq 2 ] || fail "--threads -3: exit code $rc, expected 2"

run "$inundate"
[ "$rc" -eq 2 ] || fail "no subcommand: exit code $rc, expected 2"

run "$inundate" --version
[ "$rc" -eq 0 ] || fail "--version: exit code $rc"
grep -Eqx "inundate [0-9]+\.[0-9]+\.[0-9]+" "$tmp/stdout" || { fail "--version printed:"; cat "$tmp/stdout"; }

run "$inundate" --help
[ "$rc" -eq 0 ] || fail "--help: exit code $rc"
grep -q "run" "$tmp/stdout" && grep -q "bench" "$tmp/stdout" || fail "--help does not list run and bench"

run "$inundate" run --help
[ "$rc" -eq 0 ] || fail "run --help: exit code $rc"
for opt in --out --set --resume --threads; do
  grep -q -- "$opt" "$tmp/stdout" || fail "run --help does not mention $opt"
done

[ ! -e "$tmp/out" ] || fail "bad input created $tmp/out"
if [ "$failures" -ne 0 ]; then
  echo "$failures failure(s)"
  exit 1
fi
echo "bad_input: $count bad files and the command-line errors behave"
