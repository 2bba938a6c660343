# The terrain pipeline's benchmarks (included by tests/bench/CMakeLists.txt).
# fvss_add_bench_command(name SOURCES ... LIBS ... [ARGS ...]): a program that measures and
# prints its own table (no Google Benchmark), run once by the `bench` target.
function(fvss_add_bench_command name)
  cmake_parse_arguments(B "" "" "SOURCES;LIBS;ARGS" ${ARGN})
  add_executable(${name} ${B_SOURCES})
  target_link_libraries(${name} PRIVATE ${B_LIBS} fvss_warnings)
  target_compile_definitions(${name} PRIVATE
    FVSS_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
    FVSS_BENCH_SCRATCH_DIR="${CMAKE_BINARY_DIR}/bench-scratch")
  add_custom_target(run_${name} COMMAND $<TARGET_FILE:${name}> ${B_ARGS} DEPENDS ${name} USES_TERMINAL)
  add_dependencies(bench run_${name})
endfunction()

# The terrain pipeline: inputs generated in bench-scratch (see bench_inputs.h).
add_library(fvss_bench_inputs STATIC bench_inputs.cpp)
target_link_libraries(fvss_bench_inputs PUBLIC fvss_pipeline fvss_test_surfaces GDAL::GDAL PRIVATE fvss_warnings)
target_compile_definitions(fvss_bench_inputs PRIVATE
  FVSS_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
  FVSS_BENCH_SCRATCH_DIR="${CMAKE_BINARY_DIR}/bench-scratch")
fvss_add_bench_command(simplifier_bench SOURCES simplifier_bench.cpp alternative_simplifiers.cpp
  LIBS fvss_bench_inputs fvss_pipeline meshoptimizer::meshoptimizer)
fvss_add_benchmark(pipeline_bench SOURCES pipeline_bench.cpp LIBS fvss_bench_inputs fvss_pipeline)
target_compile_definitions(pipeline_bench PRIVATE FVSS_DB_EXE="$<TARGET_FILE:fvss-db>")
add_dependencies(pipeline_bench fvss-db)
