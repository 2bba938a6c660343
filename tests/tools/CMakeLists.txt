fvss_add_test(tool_tests SOURCES cli_test.cpp)
add_dependencies(tool_tests fvss-db fvss-fly)
target_compile_definitions(tool_tests PRIVATE FVSS_EXPECTED_VERSION="${PROJECT_VERSION}")
