# The on-disk database: pure C++, no OSG, GDAL or CGAL. Every decoder treats its input as untrusted.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)

add_library(fvss_formats
  database.cpp
  geo_frame.cpp
  height_query.cpp
  manifest_io.cpp
  mesh_streams.cpp
  path_safety.cpp
  tile_check.cpp
  tile_codec.cpp
  tile_directory.cpp
  tile_key.cpp
  vertex_attributes.cpp
)
target_link_libraries(fvss_formats
  PRIVATE fvss_warnings meshoptimizer::meshoptimizer nlohmann_json::nlohmann_json ZLIB::ZLIB PkgConfig::ZSTD)
target_include_directories(fvss_formats PUBLIC ${PROJECT_SOURCE_DIR})

# Visual content (issue 7): the tile's texture and culture sections, BC1, the .fvm model file.
target_sources(fvss_formats PRIVATE
  bc1.cpp
  culture_section.cpp
  model_check.cpp
  model_codec.cpp
  texture_section.cpp
)
