fvss_add_test(tool_tests SOURCES cli_test.cpp)
add_dependencies(tool_tests fvss-db fvss-fly)
target_compile_definitions(tool_tests PRIVATE FVSS_EXPECTED_VERSION="${PROJECT_VERSION}")

# `make install` into a scratch prefix: the installed tools and data, working from there.
fvss_add_test(install_tests SOURCES install_test.cpp)
add_dependencies(install_tests fvss-db fvss-fly)
target_compile_definitions(install_tests PRIVATE FVSS_EXPECTED_VERSION="${PROJECT_VERSION}"
  FVSS_CMAKE_COMMAND="${CMAKE_COMMAND}" FVSS_BUILD_DIR="${CMAKE_BINARY_DIR}")
