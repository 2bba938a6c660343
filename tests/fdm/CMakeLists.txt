fvss_add_test(fdm_tests SOURCES atmosphere_test.cpp LIBS fvss_fdm)
