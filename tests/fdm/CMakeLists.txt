fvss_add_test(fdm_tests
  SOURCES atmosphere_test.cpp rotation_test.cpp simulation_test.cpp trim_test.cpp vehicle_file_test.cpp
  LIBS fvss_fdm fvss_fdm_io)
