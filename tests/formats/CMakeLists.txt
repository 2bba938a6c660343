# Fixtures shared by the formats tests, the formats benchmarks and the fuzz seed generator.
add_library(fvss_formats_fixtures STATIC tile_fixtures.cpp manifest_fixtures.cpp rtin_fixture.cpp)
target_link_libraries(fvss_formats_fixtures PUBLIC fvss_formats PRIVATE fvss_warnings meshoptimizer::meshoptimizer)

fvss_add_test(formats_tests
  SOURCES tile_key_test.cpp tile_codec_test.cpp tile_codec_malformed_test.cpp
          manifest_io_test.cpp database_test.cpp
          geo_frame_test.cpp height_query_test.cpp
          vertex_attributes_test.cpp
  LIBS fvss_formats fvss_formats_fixtures ZLIB::ZLIB nlohmann_json::nlohmann_json)

# Visual content: texture and culture sections, BC1, the model file.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FVSS_TEST_ZSTD REQUIRED IMPORTED_TARGET libzstd)
add_library(fvss_visual_fixtures STATIC visual_fixtures.cpp)
target_link_libraries(fvss_visual_fixtures PUBLIC fvss_formats PRIVATE fvss_warnings)
fvss_add_test(visual_formats_tests
  SOURCES visual_sections_test.cpp model_codec_test.cpp
  LIBS fvss_formats fvss_visual_fixtures PkgConfig::FVSS_TEST_ZSTD)
