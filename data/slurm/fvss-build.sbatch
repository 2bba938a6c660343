#!/bin/sh
# A database built by a Slurm job: every task is an MPI rank of one fvss-db build (Open MPI
# through PMIx), each with --cpus-per-task threads, writing into a directory all nodes see.
#
#   sbatch --ntasks=N --cpus-per-task=T fvss-build.sbatch build SOURCES... -o DB [options]
#   sbatch --ntasks=N --cpus-per-task=T fvss-build.sbatch build SOURCES... -o DB [options] --resume
#
# The arguments are fvss-db's; FVSS_DB names the tool when it is not on the PATH. A job cut
# short (a node lost, the time limit) leaves no manifest: submit it again with --resume, on any
# number of tasks.
#SBATCH --job-name=fvss-build
#SBATCH --output=fvss-build-%j.log
set -eu
case " $* " in
  *" --threads "*) ;;
  *) set -- "$@" --threads "${SLURM_CPUS_PER_TASK:-1}" ;;
esac
exec srun --mpi=pmix "${FVSS_DB:-fvss-db}" "$@"
