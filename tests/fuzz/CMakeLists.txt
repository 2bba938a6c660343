# libFuzzer targets, one per decoder (-DFVSS_FUZZ=ON with clang; `make fuzz` builds and runs
# them). fvss_warnings carries the coverage and sanitizer flags to our libraries.
add_executable(fvss_fuzz_seeds fuzz_seeds.cpp)
target_link_libraries(fvss_fuzz_seeds PRIVATE fvss_formats fvss_formats_fixtures fvss_visual_fixtures fvss_warnings)

target_compile_definitions(fvss_fuzz_seeds PRIVATE FVSS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The database's decoders, and the parsers of the files a user hands the flight model and the
# viewer (vehicles, initial states, configurations and routes).
set(fuzz_tile_libs fvss_formats)
set(fuzz_manifest_libs fvss_formats)
set(fuzz_model_libs fvss_formats)
set(fuzz_visual_sections_libs fvss_formats)
set(fuzz_vehicle_libs fvss_fdm_io)
set(fuzz_initial_state_libs fvss_fdm_io)
set(fuzz_daveml_libs fvss_fdm_io)
set(fuzz_app_config_libs fvss_flight)
set(fuzz_route_libs fvss_measure)
# The vector features a user hands the build (airfields, water), and their snapping onto the lattice.
set(fuzz_features_libs fvss_ingest fvss_features)
foreach(target fuzz_tile fuzz_manifest fuzz_model fuzz_visual_sections fuzz_vehicle fuzz_initial_state fuzz_app_config
       fuzz_route fuzz_daveml fuzz_features)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE ${${target}_libs} fvss_warnings)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
# The route fuzzer overlays the shipped configuration.
target_compile_definitions(fuzz_route PRIVATE FVSS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
