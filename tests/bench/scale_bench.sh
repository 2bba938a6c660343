#!/bin/sh
# Scaling past this machine, by simulation (issue 15; tests/bench/scale_model.cpp says how):
# a real build of the SIZE x SIZE synthetic on 2 MPI ranks logs every tile's cost, which the
# model replays on 16 to 4096 ranks for SAMPLES samples. Prints the table and plots the parallel
# efficiency and the wall time to OUT_DIR/scale.png.
# Usage: scale_bench.sh FVSS_DB MPIEXEC SCALE_MODEL OUT_DIR [SIZE=8193] [SAMPLES=1e11]
set -eu
db_tool=$1 mpiexec=$2 model=$3 out=$4 size=${5:-8193} samples=${6:-1e11}
mkdir -p "$out"
dem=$out/synthetic_$size.tif db=$out/synthetic_$size.db
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
[ -f "$dem" ] || "$db_tool" synth -o "$dem" --size "$size" -q
if [ ! -f "$db/build-log.json" ]; then
  rm -rf "$db"
  "$mpiexec" --oversubscribe --bind-to none -n 2 "$db_tool" build "$dem" -o "$db" --threads 1 -q > /dev/null
fi
"$model" "$db/build-log.json" --samples "$samples" --csv "$out/scale.csv"
gnuplot <<PLOT
set terminal pngcairo size 1000,420 font "DejaVu Sans,10"
set output "$out/scale.png"
set datafile separator ","
set multiplot layout 1,2 title "fvss-db build of $samples samples, modelled from the logged $size x $size build"
set logscale x 2
set xlabel "ranks (1 thread each)"
set ylabel "parallel efficiency (%)"
set yrange [0:105]
set key bottom left
plot "< grep ',today,' $out/scale.csv" using 1:(100*\$4) with linespoints title "today: coarse tiles stream their samples", \
     "< grep ',children,' $out/scale.csv" using 1:(100*\$4) with linespoints title "coarse from children (model, not built)", \
     80 with lines dashtype 2 title "target at 256 ranks"
set logscale y 10
set ylabel "wall time (s)"
set yrange [*:*]
set key top right
plot "< grep ',today,' $out/scale.csv" using 1:3 with linespoints title "today", \
     "< grep ',children,' $out/scale.csv" using 1:3 with linespoints title "coarse from children (model)"
unset multiplot
PLOT
echo "scale_bench: plot in $out/scale.png"
