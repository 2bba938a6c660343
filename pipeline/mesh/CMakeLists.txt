# The error-bounded mesher over sample grids (no GDAL, OSG or assimp); CGAL inside conform_tin.cpp only.
fvss_room(fvss_mesh FOLDER pipeline/mesh
  SOURCES border_polyline.cpp conform_tin.cpp delaunay_tin.cpp error_measure.cpp greedy_mesher.cpp tile_verifier.cpp
  USES fvss_formats fvss_plan
  LINKS CGAL::CGAL)
