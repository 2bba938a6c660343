# The on-disk database: pure C++, no OSG, GDAL or CGAL. Every decoder treats its input as untrusted.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET GLOBAL libzstd)

fvss_room(fvss_formats FOLDER formats
  SOURCES
    bc1.cpp culture_section.cpp database.cpp file_read.cpp file_write.cpp geo_frame.cpp height_query.cpp manifest_io.cpp
    mesh_streams.cpp model_check.cpp model_codec.cpp path_safety.cpp texture_section.cpp tile_check.cpp
    tile_codec.cpp tile_directory.cpp tile_key.cpp vertex_attributes.cpp
  LINKS meshoptimizer::meshoptimizer nlohmann_json::nlohmann_json ZLIB::ZLIB PkgConfig::ZSTD)
