#!/bin/sh
# The documented batch script (data/slurm/fvss-build.sbatch) on a Slurm cluster started here
# (tests/pipeline/slurm_cluster.sh: one node, munge, slurmctld, slurmd), as users run it: a
# real build (ETOPO5 over Shenyang with 30 m detail) submitted with sbatch on 2 tasks, and a
# resume on 1 after the job was cancelled mid-build; each database byte for byte the
# one-process build. The daemons are stopped by their process ids whatever happens.
# Usage: slurm_build_test.sh FVSS_DB SOURCE_DIR SCRATCH_DIR   (exit 77: skipped)
set -eu
db_tool=$1 source_dir=$2 scratch=$3
for tool in munged mungekey slurmctld slurmd sbatch srun scancel; do
  if ! command -v "$tool" > /dev/null 2>&1 && ! [ -x "/usr/sbin/$tool" ]; then
    echo "SKIP: $tool is not installed (make deps installs slurm-wlm and munge)"; exit 77
  fi
done
if [ "$(id -u)" != 0 ]; then echo "SKIP: the test cluster's daemons run as root; run the suite as root"; exit 77; fi
PATH=$PATH:/usr/sbin
rm -rf "$scratch" && mkdir -p "$scratch"
cluster=$scratch/cluster
trap '"$source_dir/tests/pipeline/slurm_cluster.sh" stop "$cluster"' EXIT
eval "export $("$source_dir/tests/pipeline/slurm_cluster.sh" start "$cluster" | tail -1)"
etopo5=/usr/share/ferret-vis/data/etopo5.cdf
options="--source-crs EPSG:4326 --bounds 123.15,41.55,123.95,42.05 --detail --spacing 30 --detail-spacing 30 --name shenyang"
# shellcheck disable=SC2086
"$db_tool" build "$etopo5" -o "$scratch/serial" $options -q > /dev/null
fail() { echo "FAIL: $*"; for log in "$scratch"/*.log "$cluster"/*.log; do [ -f "$log" ] && sed "s|^|$(basename "$log"): |" "$log" | tail -20; done; exit 1; }
same() { diff -r -x build-log.json "$scratch/serial" "$1" > /dev/null || fail "$1 differs from the one-process build"; }

# shellcheck disable=SC2086
FVSS_DB=$db_tool sbatch --wait --ntasks=2 --cpus-per-task=1 --output="$scratch/job.log" \
  "$source_dir/data/slurm/fvss-build.sbatch" build "$etopo5" -o "$scratch/slurm" $options -q > /dev/null ||
  fail "the batch job failed"
same "$scratch/slurm"
grep -q '"ranks": 2' "$scratch/slurm/build-log.json" || fail "the job did not run as 2 ranks"
echo "slurm_build_test: sbatch on 2 tasks gave the one-process database"

# Cancelled once it has written tiles, then resumed by a second job on one task.
# shellcheck disable=SC2086
job=$(FVSS_DB=$db_tool sbatch --parsable --ntasks=2 --cpus-per-task=1 --output="$scratch/cut.log" \
  "$source_dir/data/slurm/fvss-build.sbatch" build "$etopo5" -o "$scratch/cut" $options --threads 1 -q)
i=0
until [ "$(find "$scratch/cut/tiles" -name '*.fvt' 2>/dev/null | wc -l)" -ge 10 ]; do
  i=$((i + 1)); [ $i -lt 600 ] || fail "the job wrote no tiles"; sleep 0.1
done
scancel --signal=KILL "$job"
i=0
while squeue -h -j "$job" 2>/dev/null | grep -q .; do i=$((i + 1)); [ $i -lt 300 ] || fail "the job did not end"; sleep 0.1; done
[ ! -f "$scratch/cut/manifest.json" ] || fail "the job finished before it was cancelled"
# shellcheck disable=SC2086
FVSS_DB=$db_tool sbatch --wait --ntasks=1 --cpus-per-task=2 --output="$scratch/resume.log" \
  "$source_dir/data/slurm/fvss-build.sbatch" build "$etopo5" -o "$scratch/cut" $options --resume -q > /dev/null ||
  fail "the resuming job failed"
same "$scratch/cut"
echo "slurm_build_test: a job cancelled mid-build and resumed by another gave the one-process database"
