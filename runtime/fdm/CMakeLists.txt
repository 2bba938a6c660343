# Flight dynamics: Eigen only. No OSG, no GDAL, nothing of the scene.
add_library(fvss_fdm
  atmosphere.cpp
)
target_link_libraries(fvss_fdm PUBLIC Eigen3::Eigen PRIVATE fvss_warnings)
target_include_directories(fvss_fdm PUBLIC ${PROJECT_SOURCE_DIR})
