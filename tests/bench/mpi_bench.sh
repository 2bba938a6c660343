#!/bin/sh
# The distributed build's overhead on one machine (issue 15): the SIZE x SIZE synthetic (fvss-db
# synth; textures and culture) built RUNS times as one process with 2 threads and RUNS times as
# 2 MPI ranks of 1 thread each, alternating, so both see the same machine. Prints each run's wall
# time and every rank's peak resident set (from the build log), the medians, the overhead of the
# ranks against the threads, and whether the two databases are the same bytes.
# Usage: mpi_bench.sh FVSS_DB MPIEXEC OUT_DIR [RUNS=3] [SIZE=8193]
set -eu
db_tool=$1 mpiexec=$2 out=$3 runs=${4:-3} size=${5:-8193}
mkdir -p "$out"
dem=$out/synthetic_$size.tif
[ -f "$dem" ] || "$db_tool" synth -o "$dem" --size "$size" -q
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
median() { sort -g | awk '{ v[NR] = $1 } END { print NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
peaks() { grep -o '"peak_rss_bytes": [0-9]*' "$1/build-log.json" | grep -o '[0-9]*$' | awk '{ printf "%s%.0f", (NR > 1 ? "," : ""), $1 / 1048576 }'; }
: > "$out/threads.times"; : > "$out/ranks.times"
echo "mpi_bench: $dem, $runs alternating runs each; load average $(cut -d' ' -f1-3 /proc/loadavg)"
i=1
while [ "$i" -le "$runs" ]; do
  for how in threads ranks; do
    rm -rf "$out/$how.db"
    start=$(date +%s.%N)
    if [ "$how" = threads ]; then
      "$db_tool" build "$dem" -o "$out/$how.db" --name synthetic --threads 2 -q > /dev/null
    else
      "$mpiexec" --oversubscribe --bind-to none -n 2 "$db_tool" build "$dem" -o "$out/$how.db" --name synthetic --threads 1 -q > /dev/null
    fi
    t=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.2f", b - a }')
    echo "$t" >> "$out/$how.times"
    echo "mpi_bench: run $i, $how: $t s, peak resident set per rank $(peaks "$out/$how.db") MiB"
  done
  i=$((i + 1))
done
a=$(median < "$out/threads.times") b=$(median < "$out/ranks.times")
echo "mpi_bench: 1 rank x 2 threads: median $a s; 2 ranks x 1 thread: median $b s; ranks against threads: $(awk -v a="$a" -v b="$b" 'BEGIN { printf "%+.1f%%", 100 * (b - a) / a }')"
if diff -r -x build-log.json "$out/threads.db" "$out/ranks.db" > /dev/null; then
  echo "mpi_bench: the two databases are the same bytes"
else
  echo "mpi_bench: the two databases DIFFER"; exit 1
fi
