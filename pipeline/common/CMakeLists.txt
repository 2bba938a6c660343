# Helpers every stage of the pipeline shares: the worker pool, the one progress reporter, the one
# convention for files that appear whole or not at all.
fvss_room(fvss_pipeline_common FOLDER pipeline/common
  SOURCES atomic_output.cpp cluster.cpp progress.cpp worker_pool.cpp
  USES fvss_formats
  LINKS Threads::Threads)
