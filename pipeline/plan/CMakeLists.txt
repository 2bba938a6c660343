# The quadtree plan, tile coverage and the sample grid the mesher reads: pure C++.
fvss_room(fvss_plan FOLDER pipeline/plan
  SOURCES quadtree_plan.cpp sample_grid.cpp tile_coverage.cpp
  USES fvss_formats
  HEADERS pipeline/surface)
