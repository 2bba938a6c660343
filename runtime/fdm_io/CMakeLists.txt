# The flight model's files at the edge: vehicle definitions and initial states (JSON) parsed
# into runtime/fdm's typed structs. Kept apart so runtime/fdm itself depends on Eigen only.
add_library(fvss_fdm_io
  initial_state_file.cpp
  json_reader.cpp
  vehicle_file.cpp
)
target_link_libraries(fvss_fdm_io PUBLIC fvss_fdm nlohmann_json::nlohmann_json PRIVATE fvss_warnings)
