#!/bin/sh
# The viewer's figures (issue 5): fvss-fly flies CONFIG over DB under Xvfb at 1280x720 from a cold
# start, RUNS times, FRAMES frames each in real time (--benchmark-frames), and this prints each
# run and the medians over the runs of: start to first frame with terrain, start to the first
# complete view, frame-time median/p99/max while flying, frames over twice the median and how
# many of them had paging in flight. The machine may be shared: the medians are what to quote.
# Usage: fly_bench.sh FVSS_FLY CONFIG DB OUT_DIR [RUNS=5] [FRAMES=600]
set -eu
fly=$1 config=$2 db=$3 out=$4 runs=${5:-5} frames=${6:-600}
[ -f "$db/manifest.json" ] || { echo "fly_bench: error: $db is not a database (run make demo-database)"; exit 1; }
mkdir -p "$out"
rm -f "$out"/fly-run-*.json
i=1
while [ "$i" -le "$runs" ]; do
  xvfb-run -a -s "-screen 0 1280x720x24" "$fly" "$config" --database "$db" \
    --benchmark-frames "$frames" --report-json "$out/fly-run-$i.json" | sed "s/^/fly_bench: run $i: /"
  i=$((i + 1))
done
# One number per key and run, then the median over the runs of each key.
for key in start_to_first_terrain_frame_s start_to_complete_view_s median p99 max \
           frames_over_twice_median frames_with_paging_over_twice_median; do
  for f in "$out"/fly-run-*.json; do
    sed -n "s/^ *\"$key\": \([-0-9.e]*\),\{0,1\}$/\1/p" "$f"
  done | sort -g | awk -v key="$key" '{ v[NR] = $1 }
    END { m = NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2; printf "%s=%.4g ", key, m }'
done | sed 's/^/fly_bench: medians over '"$runs"' runs (frame_ms: median, p99, max): /; s/ $/\n/'
