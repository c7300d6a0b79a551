#!/usr/bin/env bash
# The bundled city scenario end to end, shortened: scenarios/yokosuka/yokosuka.yaml for its first 1.5 s
# (the README's first command runs 12 s). Every product must be there and open: the GeoTIFFs with the
# scenario's CRS (gdalinfo), the quicklooks, exposure with one row per building, gauges, the surface meshes
# and the context mesh, and a completed summary.
# Usage: bash yokosuka.sh PATH/TO/inundate SOURCE_DIR
set -u
source "$(dirname "$0")/common.bash" "$@"
out="$tmp/yokosuka"

"$inundate" run "$src/scenarios/yokosuka/yokosuka.yaml" --out "$out" --set duration=1.5 >"$tmp/log" 2>&1
rc=$?
[ "$rc" -eq 0 ] || { fail "run: exit code $rc"; tail -20 "$tmp/log"; }
for f in case.h5 preview.png run.h5 run.xdmf gauges.csv steps.csv summary.json checkpoint.h5 \
         depth_max.tif depth_max.png arrival_time.tif arrival_time.png speed_max.tif speed_max.png \
         momentum_flux_max.tif momentum_flux_max.png duration.tif duration.png exposure.csv exposure.geojson \
         context.ply context.obj context.georef.json bodies.csv debris_tracks.geojson; do
  [ -s "$out/$f" ] || fail "missing or empty: $f"
done
ls "$out"/surface/*.ply >/dev/null 2>&1 || fail "no free-surface mesh in surface/"
if command -v gdalinfo >/dev/null; then
  gdalinfo "$out/depth_max.tif" 2>/dev/null | grep -q "JGD2011" || fail "depth_max.tif: no JGD2011 CRS in gdalinfo"
fi
rows=$(($(wc -l <"$out/exposure.csv") - 1))
[ "$rows" -eq 13 ] || fail "exposure.csv: $rows building rows, expected 13"
grep -q '"status": *"completed"' "$out/summary.json" || fail "summary.json: not completed"
# The four parked cars: sub-resolution bodies, one track each, in the scenario CRS.
tracks=$(grep -c '"LineString"' "$out/debris_tracks.geojson")
[ "$tracks" -eq 4 ] || fail "debris_tracks.geojson: $tracks tracks, expected 4"
grep -q 'EPSG::6677' "$out/debris_tracks.geojson" || fail "debris_tracks.geojson: no EPSG:6677 crs member"
grep -q 'debris bodies 4' "$tmp/log" || fail "the build log does not count the 4 cars"
echo "[yokosuka end to end, 1.5 s] exit $rc, $(grep -c . "$out/steps.csv") step rows, $rows exposure rows, $tracks debris tracks; $failures failure(s)"
[ "$failures" -eq 0 ]
