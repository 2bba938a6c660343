# Vector features in the frame (feature_set.h) and the surface each gives the terrain: pure C++.
fvss_room(fvss_features FOLDER pipeline/features
  SOURCES feature_surface.cpp
  USES fvss_formats)
