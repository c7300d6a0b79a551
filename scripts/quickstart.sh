#!/usr/bin/env bash
# Sets up what is missing, builds, and runs the bundled real-city scenario end to end: 13 PLATEAU buildings
# at Kannonzaki, Yokosuka, a 6 m bore from the sea, 12 s (about 2 minutes on 2 cores after a 4-minute build).
# Outputs: out/yokosuka/ (depth_max.tif/.png and the other maps, exposure.csv/.geojson, surface meshes,
# run.h5 + run.xdmf for ParaView, gauges.csv, summary.json, checkpoint.h5).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh inundate   # the command only; scripts/test.sh builds the tests too
./build/release/tools/inundate run scenarios/yokosuka/yokosuka.yaml --out out/yokosuka "$@"
echo "outputs in $(pwd)/out/yokosuka (open depth_max.tif in QGIS, run.xdmf in ParaView)"
