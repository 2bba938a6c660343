#!/bin/sh
# The export figures (issue 18): the 16385 x 16385 synthetic database (fvss-db synth, 30 m
# posts, 7 levels, 5,461 tiles, textures and 42 million procedural culture instances) exported
# to 3D Tiles RUNS times and to osgb and OpenFlight OSG_RUNS times (each of those writes an OSG
# node per culture instance: 10-30 minutes a run), the medians of each format's export time and
# its bytes; then CesiumJS in headless
# Chromium opens the 3D Tiles export RUNS times (tests/web/cesium_view.mjs) and this prints the
# median time to the first finest-level tile after the camera comes close and after the page
# opens; the close view is 1 km from a finest tile, where its 1 m error is over a pixel. The
# database is built once into OUT_DIR and kept.
# Usage: export_bench.sh FVSS_DB WEB_DIR OUT_DIR [RUNS=3] [SIZE=16385] [OSG_RUNS=1]
set -eu
db_tool=$1 web=$2 out=$3 runs=${4:-3} size=${5:-16385} osg_runs=${6:-1}
mkdir -p "$out"
dem=$out/synthetic_$size.tif db=$out/synthetic_$size.db
[ -f "$dem" ] || "$db_tool" synth -o "$dem" --size "$size" -q
[ -f "$db/manifest.json" ] || "$db_tool" build "$dem" -o "$db" -q
tiles=$(grep -o '"tile_count": [0-9]*' "$db/manifest.json" | tail -1 | grep -o '[0-9]*$')
levels=$(grep -c '"error_budget_m"' "$db/manifest.json")
echo "export_bench: $db: $tiles tiles in $levels levels, $(du -sb "$db" | cut -f1) bytes; load average $(cut -d' ' -f1-3 /proc/loadavg)"
median() { sort -g | awk '{ v[NR] = $1 } END { print NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
for format in 3dtiles osgb flt; do
  n=$runs
  [ "$format" = 3dtiles ] || n=$osg_runs
  i=1
  : > "$out/$format.times"
  while [ "$i" -le "$n" ]; do
    rm -rf "$out/export_$format"
    start=$(date +%s.%N)
    "$db_tool" export "$db" --format "$format" "$out/export_$format" > /dev/null
    awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.2f\n", b - a }' >> "$out/$format.times"
    i=$((i + 1))
  done
  echo "export_bench: $format: median $(median < "$out/$format.times") s over $n runs ($(tr '\n' ' ' < "$out/$format.times")s), $(du -sb "$out/export_$format" | cut -f1) bytes in $(find "$out/export_$format" -type f | wc -l) files"
  [ "$format" = 3dtiles ] || rm -rf "$out/export_$format"  # tens of gigabytes
done
finest=$((levels - 1))
: > "$out/cesium.close" ; : > "$out/cesium.open"
i=1
while [ "$i" -le "$runs" ]; do
  # A run the test's criteria fail (a view of low-contrast farmland looks untextured to them)
  # still times its tiles: its reasons are printed, and the timing kept.
  node "$web/cesium_view.mjs" --tileset "$out/export_3dtiles" --finest-level "$finest" --screenshot "$out/cesium-$i.png" \
    --close-level "$finest" --close-range-m 1000 > "$out/cesium-$i.json" 2> "$out/cesium-$i.err" ||
    sed "s/^/export_bench: cesium run $i: /" "$out/cesium-$i.err"
  grep -o '"first_finest_tile_after_close_view_ms": [0-9.]*' "$out/cesium-$i.json" | grep -o '[0-9.]*$' >> "$out/cesium.close" || true
  grep -o '"first_finest_tile_after_open_ms": [0-9.]*' "$out/cesium-$i.json" | grep -o '[0-9.]*$' >> "$out/cesium.open" || true
  i=$((i + 1))
done
echo "export_bench: cesium: first level-$finest tile median $(median < "$out/cesium.close") ms after the close view," \
  "$(median < "$out/cesium.open") ms after the page opened ($runs runs)"
