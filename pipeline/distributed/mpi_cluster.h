// A build's processes as the ranks of an MPI job: `mpirun -n N fvss-db build ...` (or srun
// --mpi=pmix, or mpiexec in a batch script) runs the same command on N ranks, each with its
// threads, into an output directory every rank sees. Only this folder includes <mpi.h>; the
// build is written against pipeline/common/cluster.h and runs the same code in one process.
//
// How the work is shared (run()): rank 0's main thread is the dispatcher. It hands out item
// numbers in increasing order, one per request, to its own workers and to the other ranks,
// whose main threads ask for the next one as soon as their pool has none waiting; so the
// faster or less loaded ranks take more, and an item is a tile (or a strip of rows), short
// next to the microseconds a request takes. Only main threads call MPI (MPI_THREAD_FUNNELED).
#pragma once

#include <memory>

#include "formats/result.h"
#include "pipeline/common/cluster.h"

namespace fvss::pipeline {

// Whether a launcher started this process as a rank of an MPI job (Open MPI's mpirun, PMIx
// under srun --mpi=pmix, a PMI launcher): only then does fvss-db join one; a plain run of
// fvss-db is a single process and never initialises MPI.
bool launched_as_mpi_rank();

// Joins the job (MPI_Init_thread, funneled); the cluster finalises MPI when destroyed. Refuses
// a job that srun started as separate one-rank jobs (no --mpi=pmix): they would all build the
// same directory.
Result<std::unique_ptr<Cluster>> join_mpi_job();

// The job this process belongs to: the MPI job when launched as a rank, else a single process.
Result<std::unique_ptr<Cluster>> join_build_cluster();

}  // namespace fvss::pipeline
