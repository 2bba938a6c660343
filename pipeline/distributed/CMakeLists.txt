# The distributed build's transport: MPI (Open MPI from Debian), and nothing else of it leaves
# this folder. The build itself sees only pipeline/common/cluster.h.
fvss_room(fvss_distributed FOLDER pipeline/distributed
  SOURCES mpi_cluster.cpp
  USES fvss_formats fvss_pipeline_common
  LINKS MPI::MPI_CXX Threads::Threads)
