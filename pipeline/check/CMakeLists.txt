# fvss-db check: what a database promises, proven from its files (and its sources).
fvss_room(fvss_check FOLDER pipeline/check
  SOURCES db_check.cpp feature_audit.cpp surface_grid.cpp tile_audit.cpp
  USES fvss_formats fvss_pipeline_common fvss_plan fvss_mesh fvss_features fvss_assembly
  HEADERS pipeline/surface)
