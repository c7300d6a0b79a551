#!/usr/bin/env bash
# Sets up what is missing, builds, and runs the bundled scenario end to end.
# Outputs: out/dam_break_2d/ (run.h5 + run.xdmf for ParaView, gauges.csv, summary.json, checkpoint.h5).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
./build/release/tools/inundate run scenarios/dam_break_2d/dam_break_2d.yaml --out out/dam_break_2d "$@"
echo "outputs in $(pwd)/out/dam_break_2d"
