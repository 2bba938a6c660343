# Fixtures shared by the formats tests, the formats benchmarks and the fuzz seed generator.
add_library(fvss_formats_fixtures STATIC tile_fixtures.cpp)
target_link_libraries(fvss_formats_fixtures PUBLIC fvss_formats PRIVATE fvss_warnings meshoptimizer::meshoptimizer)

fvss_add_test(formats_tests
  SOURCES tile_key_test.cpp tile_codec_test.cpp
  LIBS fvss_formats fvss_formats_fixtures)
