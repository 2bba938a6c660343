fvss_add_test(fdm_tests
  SOURCES atmosphere_test.cpp autopilot_test.cpp checkcase_test.cpp fast_math_test.cpp ground_test.cpp
          modes_test.cpp rigid_body_test.cpp rotation_test.cpp simulation_test.cpp trim_test.cpp
          turbulence_test.cpp vehicle_file_test.cpp ground_handling_test.cpp propulsion_test.cpp
          daveml_test.cpp daveml_vehicle_test.cpp f16_checkcase_test.cpp earth_test.cpp
  LIBS fvss_fdm fvss_fdm_io)

# `fvss-fly fdm` end to end (runs the executable, gnuplot for the figures).
fvss_add_test(fdm_command_tests SOURCES fdm_command_test.cpp)
add_dependencies(fdm_command_tests fvss-fly)
