# The viewer behind fvss-fly (a library so the tests reach its parts), and fvss-fly itself, which
# also runs the headless measurement (runtime/measure) and the flight model alone.
fvss_room(fvss_app FOLDER runtime/app
  SOURCES
    aircraft_model.cpp benchmark_run.cpp fdm_command.cpp fdm_plots.cpp flight_viewer.cpp frame_log.cpp joystick.cpp
    keyboard.cpp run_modes.cpp terrain_layer.cpp
  USES fvss_formats fvss_fdm fvss_fdm_io fvss_report fvss_flight fvss_paging fvss_scene fvss_terrain
  PUBLIC_LINKS fvss_osg)

fvss_room(fvss-fly EXECUTABLE FOLDER runtime/app
  SOURCES main.cpp
  USES fvss_app fvss_measure
  LINKS CLI11::CLI11 fvss_version)
# The tools land side by side in build/bin, where the README finds them.
set_target_properties(fvss-fly PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
install(TARGETS fvss-fly RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
