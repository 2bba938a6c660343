# libFuzzer targets, one per decoder (-DFVSS_FUZZ=ON with clang; `make fuzz` builds and runs
# them). fvss_warnings carries the coverage and sanitizer flags to our libraries.
add_executable(fvss_fuzz_seeds fuzz_seeds.cpp)
target_link_libraries(fvss_fuzz_seeds PRIVATE fvss_formats fvss_formats_fixtures fvss_visual_fixtures fvss_warnings)

foreach(target fuzz_tile fuzz_manifest fuzz_model fuzz_visual_sections)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE fvss_formats fvss_warnings)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
