# Fixtures shared by the formats tests, the formats benchmarks and the fuzz seed generator.
add_library(fvss_formats_fixtures STATIC tile_fixtures.cpp manifest_fixtures.cpp rtin_fixture.cpp)
target_link_libraries(fvss_formats_fixtures PUBLIC fvss_formats PRIVATE fvss_warnings meshoptimizer::meshoptimizer)

fvss_add_test(formats_tests
  SOURCES tile_key_test.cpp tile_codec_test.cpp tile_codec_malformed_test.cpp
          manifest_io_test.cpp database_test.cpp
          geo_frame_test.cpp height_query_test.cpp
          vertex_attributes_test.cpp
  LIBS fvss_formats fvss_formats_fixtures ZLIB::ZLIB nlohmann_json::nlohmann_json)
