# Benchmarks (`make bench`): never run by ctest; they print figures, they do not assert on time.
# fvss_add_benchmark(name SOURCES ... LIBS ... [ARGS ...]) builds a Google Benchmark program and
# hangs its run on the `bench` target with repetitions so medians are reported.
find_package(benchmark REQUIRED)
add_custom_target(bench)

function(fvss_add_benchmark name)
  cmake_parse_arguments(B "" "" "SOURCES;LIBS;ARGS" ${ARGN})
  add_executable(${name} ${B_SOURCES})
  target_link_libraries(${name} PRIVATE benchmark::benchmark ${B_LIBS} fvss_warnings)
  target_compile_definitions(${name} PRIVATE
    FVSS_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
    FVSS_BENCH_SCRATCH_DIR="${CMAKE_BINARY_DIR}/bench-scratch")
  add_custom_target(run_${name}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/bench-scratch
    COMMAND $<TARGET_FILE:${name}> --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
            --benchmark_out=${CMAKE_BINARY_DIR}/bench-${name}.json --benchmark_out_format=json ${B_ARGS}
    DEPENDS ${name} USES_TERMINAL)
  add_dependencies(bench run_${name})
endfunction()
include(${CMAKE_CURRENT_SOURCE_DIR}/terrain.cmake)
fvss_add_benchmark(formats_bench SOURCES formats_bench.cpp LIBS fvss_formats fvss_formats_fixtures)
fvss_add_benchmark(sampling_bench SOURCES sampling_bench.cpp LIBS fvss_pipeline)

fvss_add_benchmark(runtime_terrain_bench
  SOURCES terrain_bench.cpp
  LIBS fvss_terrain fvss_scene fvss_test_terrain)
target_compile_definitions(runtime_terrain_bench PRIVATE FVSS_DB_EXE="$<TARGET_FILE:fvss-db>")
add_dependencies(runtime_terrain_bench fvss-db)

# The flight model's steps per second (target: 1,000,000 RK4 steps/s on one core).
fvss_add_benchmark(fdm_bench SOURCES fdm_bench.cpp LIBS fvss_fdm fvss_fdm_io)
target_compile_definitions(fdm_bench PRIVATE FVSS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Paging over the shipped routes and the Shenyang demo database (make demo-database).
fvss_add_bench_command(paging_bench SOURCES paging_bench.cpp LIBS fvss_measure)
target_compile_definitions(paging_bench PRIVATE FVSS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Visual content: model optimisation per step, texture formats, culture memory.
fvss_add_benchmark(visual_bench SOURCES visual_bench.cpp LIBS fvss_pipeline fvss_terrain fvss_scene GDAL::GDAL)

# Airfields and water: the feature step's cost on the demo region (target: under 25 % of the
# build with 1,000 feature polygons).
fvss_add_bench_command(feature_bench SOURCES feature_bench.cpp LIBS fvss_formats)
target_compile_definitions(feature_bench PRIVATE FVSS_DB_EXE="$<TARGET_FILE:fvss-db>" FVSS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(feature_bench fvss-db)

# The distributed build on 16-4096 ranks, by simulation from a real build's logged tile costs.
add_executable(scale_model scale_model.cpp)
target_link_libraries(scale_model PRIVATE nlohmann_json::nlohmann_json fvss_warnings)
