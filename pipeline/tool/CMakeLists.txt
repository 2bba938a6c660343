# fvss-db: the pipeline's command line, one file a subcommand.
fvss_room(fvss-db EXECUTABLE FOLDER pipeline/tool
  SOURCES
    build_command.cpp check_command.cpp convert_command.cpp export_command.cpp info_command.cpp main.cpp
    model_command.cpp probe_command.cpp source_truth_cli.cpp surface_cli.cpp synth_command.cpp
  USES fvss_formats fvss_pipeline_common fvss_ingest fvss_plan fvss_texture fvss_model fvss_culture
       fvss_assembly fvss_truth fvss_check fvss_export fvss_distributed fvss_features
  LINKS CLI11::CLI11 fvss_version)

# The default aircraft, optimised by fvss_bake_default_aircraft (pipeline/model) and embedded.
set(aircraft_fvm ${CMAKE_CURRENT_BINARY_DIR}/default_aircraft/kitty_hawk_500.fvm)
set(aircraft_cpp ${CMAKE_CURRENT_BINARY_DIR}/default_aircraft/default_aircraft_bytes.cpp)
add_custom_command(OUTPUT ${aircraft_cpp}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/default_aircraft
  COMMAND fvss_bake_default_aircraft ${aircraft_fvm}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${aircraft_fvm} -DOUTPUT=${aircraft_cpp}
          -DHEADER=pipeline/tool/default_aircraft_bytes.h -DSYMBOL=kDefaultAircraftFvm
          -P ${PROJECT_SOURCE_DIR}/pipeline/model/embed_bytes.cmake
  DEPENDS fvss_bake_default_aircraft ${PROJECT_SOURCE_DIR}/pipeline/model/embed_bytes.cmake
  COMMENT "Optimising the default aircraft for fvss-db")
target_sources(fvss-db PRIVATE ${aircraft_cpp})
# The tools land side by side in build/bin, where the README finds them.
set_target_properties(fvss-db PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
install(TARGETS fvss-db RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${aircraft_fvm} DESTINATION ${CMAKE_INSTALL_DATADIR}/fvss/models)
