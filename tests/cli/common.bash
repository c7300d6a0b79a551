# Sourced by the scripts of tests/cli (ctest runs only the *.sh files) with their arguments, PATH/TO/inundate and
# SOURCE_DIR. Sets $inundate and $src as absolute paths, since the scripts work in $tmp, a temporary directory
# removed on exit; $failures and fail(); and run(), which runs "$@" and leaves the exit code in $rc and the output
# in $tmp/stdout and $tmp/stderr.
inundate=$(realpath "$1")
src=$(realpath "$2")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1
failures=0
fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}
run() {
  "$@" >"$tmp/stdout" 2>"$tmp/stderr"
  rc=$?
}
