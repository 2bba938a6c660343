# The flight model's files at the edge: vehicle definitions and initial states (JSON) and DAVE-ML
# models (XML, read with expat) parsed into runtime/fdm's typed structs. Kept apart so runtime/fdm
# itself depends on Eigen only.
fvss_room(fvss_fdm_io FOLDER runtime/fdm_io
  SOURCES daveml_file.cpp initial_state_file.cpp json_reader.cpp vehicle_file.cpp
  USES fvss_formats fvss_fdm
  LINKS EXPAT::EXPAT
  PUBLIC_LINKS nlohmann_json::nlohmann_json)
