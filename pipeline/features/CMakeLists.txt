# Vector features in the frame (feature_set.h), the surface each gives the terrain, the build's
# grid seen through them, and their outlines on the vertex lattice (CGAL inside feature_graph.cpp only).
fvss_room(fvss_features FOLDER pipeline/features
  SOURCES feature_field.cpp feature_graph.cpp feature_groups.cpp feature_surface.cpp
  USES fvss_formats fvss_plan
  LINKS CGAL::CGAL)
