#!/bin/sh
# The viewer's figures (issue 5): fvss-fly flies CONFIG over DB under Xvfb at 1280x720 from a cold
# start, RUNS times, FRAMES frames each in real time (--benchmark-frames), and this prints each
# run and the medians over the runs of: start to first frame with terrain, start to the first
# complete view, frame-time median/p99/max while flying, frames over twice the median, the
# frames with paging activity (tiles decoding, taken in, compiling or merged in that frame: the
# paging frames) with their own median/p99/max and how many of them are over twice the overall
# median, and the CPU time per frame (all the process's threads: far less sensitive than wall
# time to the load of a shared machine). Quote the medians, with the load averages it prints.
# With ROUTE (data/routes/*.json) the flight is that route's (its start, autopilot and terrain
# following) instead of the config's. Each run's frames are in OUT_DIR/fly-run-N-frames.csv.
# Usage: fly_bench.sh FVSS_FLY CONFIG DB OUT_DIR [RUNS=5] [FRAMES=600] [ROUTE]
set -eu
fly=$1 config=$2 db=$3 out=$4 runs=${5:-5} frames=${6:-600} route=${7:-}
[ -f "$db/manifest.json" ] || { echo "fly_bench: error: $db is not a database (run make demo-database)"; exit 1; }
mkdir -p "$out"
rm -f "$out"/fly-run-*.json "$out"/fly-run-*-frames.csv
echo "fly_bench: ${route:-$config}: $runs runs of $frames frames; load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
i=1
while [ "$i" -le "$runs" ]; do
  xvfb-run -a -s "-screen 0 1280x720x24" "$fly" "$config" --database "$db" ${route:+--route "$route"} \
    --benchmark-frames "$frames" --report-json "$out/fly-run-$i.json" --frames-csv "$out/fly-run-$i-frames.csv" |
    sed "s/^/fly_bench: run $i: /"
  i=$((i + 1))
done
echo "fly_bench: load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
# Each run's figures as section.key=value lines, then the median over the runs of each.
flat() {
  awk '/^  "[a-z_]*": \{/ { split($1, k, "\""); section = k[2] "."; next }
       /^  \}/ { section = ""; next }
       /^ *"[a-z_0-9]*": [-0-9.e]+,?$/ { split($1, k, "\""); v = $2; sub(",", "", v); print section k[2], v }' "$1"
}
for key in start_to_first_terrain_frame_s cpu_to_first_terrain_frame_s start_to_complete_view_s frame_ms.median frame_ms.p99 frame_ms.max \
           frame_cpu_ms.median frames_over_twice_median frames_with_paging paging_frame_ms.median paging_frame_ms.p99 \
           paging_frame_ms.max frames_with_paging_over_twice_median flight_time_s; do
  for f in "$out"/fly-run-*.json; do flat "$f"; done | awk -v key="$key" '$1 == key { print $2 }' | sort -g |
    awk -v key="$key" '{ v[NR] = $1 } END { m = NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2; printf "%s=%.4g ", key, m }'
done | sed 's/^/fly_bench: medians over '"$runs"' runs: /; s/ $/\n/'
