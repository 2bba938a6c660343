# The user's own source samples, read straight from the source files, and the error of a
# database's tiles against them: what the error bound promises (DESIGN.md, "Error").
fvss_room(fvss_truth FOLDER pipeline/truth
  SOURCES source_points.cpp source_cache.cpp tile_surface.cpp source_error.cpp
  USES fvss_formats fvss_ingest fvss_pipeline_common fvss_plan
  HEADERS pipeline/surface)
