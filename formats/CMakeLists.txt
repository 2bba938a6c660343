# The on-disk database: pure C++, no OSG, GDAL or CGAL. Every decoder treats its input as untrusted.
add_library(fvss_formats
  tile_key.cpp
)
target_link_libraries(fvss_formats PRIVATE fvss_warnings)
target_include_directories(fvss_formats PUBLIC ${PROJECT_SOURCE_DIR})
