# Tests: GoogleTest programs under ctest, one folder per room. Tests that read ../shared/data
# skip with a clear message when it is absent; tests that render start their own Xvfb.
find_package(GTest REQUIRED)
include(GoogleTest)

find_file(FVSS_ETOPO5 etopo5.cdf PATHS /usr/share/ferret-vis/data NO_DEFAULT_PATH)
if(NOT FVSS_ETOPO5)
  message(FATAL_ERROR "ETOPO5 (etopo5.cdf) not found: run `make deps` to install ferret-datasets")
endif()

# Tests are the one room that sees every folder: they reach into any layer they specify.
include_directories(${PROJECT_SOURCE_DIR})

set(FVSS_TEST_SCRATCH ${CMAKE_BINARY_DIR}/test-scratch)
file(MAKE_DIRECTORY ${FVSS_TEST_SCRATCH})

add_library(fvss_test_support STATIC support/shared_data.cpp support/process.cpp)
target_link_libraries(fvss_test_support PUBLIC GTest::gtest fvss_warnings)
target_compile_definitions(fvss_test_support PUBLIC
  FVSS_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
  FVSS_ETOPO5_PATH="${FVSS_ETOPO5}"
  FVSS_TEST_SCRATCH_DIR="${FVSS_TEST_SCRATCH}"
  FVSS_DB_EXE="$<TARGET_FILE:fvss-db>"
  FVSS_FLY_EXE="$<TARGET_FILE:fvss-fly>"
  FVSS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_library(fvss_test_xvfb_main STATIC support/xvfb.cpp support/xvfb_main.cpp)
target_link_libraries(fvss_test_xvfb_main PUBLIC GTest::gtest)

# fvss_add_test(name SOURCES ... LIBS ... [XVFB] [LABELS ...])
function(fvss_add_test name)
  cmake_parse_arguments(T "XVFB" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE fvss_test_support ${T_LIBS})
  if(T_XVFB)
    target_link_libraries(${name} PRIVATE fvss_test_xvfb_main)
    list(APPEND T_LABELS render)
  else()
    target_link_libraries(${name} PRIVATE GTest::gtest_main)
  endif()
  # The lists are made when ctest starts. Twice, on a loaded machine, ctest ran a shorter suite
  # (437 and 438 of the 480-odd tests) without failing; the default 5 s for listing a binary's
  # tests is the likely cause, so listing gets 120 s.
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 120 PROPERTIES LABELS "${T_LABELS}")
endfunction()

add_subdirectory(formats)
add_subdirectory(fdm)
add_subdirectory(app)
add_subdirectory(pipeline)
add_subdirectory(runtime)
add_subdirectory(measure)
add_subdirectory(tools)
add_subdirectory(clients)
add_subdirectory(layers)
add_subdirectory(bench)
if(FVSS_FUZZ)
  add_subdirectory(fuzz)
endif()
