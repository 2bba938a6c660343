fvss_add_test(formats_tests SOURCES tile_key_test.cpp LIBS fvss_formats)
