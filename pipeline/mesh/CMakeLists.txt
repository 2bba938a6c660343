# The error-bounded mesher: pure C++ over sample grids (no GDAL, OSG or assimp).
fvss_room(fvss_mesh FOLDER pipeline/mesh
  SOURCES border_polyline.cpp delaunay_tin.cpp error_measure.cpp greedy_mesher.cpp tile_verifier.cpp
  USES fvss_formats fvss_plan)
