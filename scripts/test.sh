#!/usr/bin/env bash
# Sets up what is missing (Debian packages, as root), builds, and runs the whole test suite:
# unit tests, validation against reference data, and the command end to end.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
jobs=$(nproc)
ctest --test-dir build/release --output-on-failure -j "$jobs" "$@"
