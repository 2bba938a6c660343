add_subdirectory(paging)

# The light runtime: scene (OSG), pager, application. Links formats and fdm, never GDAL,
# CGAL or assimp: whatever needs those happens in the pipeline.
add_library(fvss_runtime
  scene/attitude_indicator.cpp
  scene/camera_views.cpp
  scene/cloud_layer.cpp
  scene/cockpit_frame.cpp
  scene/dials.cpp
  scene/environment.cpp
  scene/frames.cpp
  scene/haze.cpp
  scene/hud.cpp
  scene/hud_canvas.cpp
  scene/offscreen_render.cpp
  scene/screen_capture.cpp
  scene/sky_colors.cpp
  scene/sky_dome.cpp
  scene/solar_position.cpp
  terrain/osg_view.cpp
  terrain/field_pattern.cpp
  terrain/terrain_scene.cpp
  terrain/terrain_shading.cpp
  terrain/tile_geometry.cpp
)
target_link_libraries(fvss_runtime
  PUBLIC fvss_formats fvss_fdm fvss_paging fvss_osg
  PRIVATE fvss_warnings Threads::Threads)

# The application behind fvss-fly (a library so the tests reach its parts).
add_library(fvss_app
  app/aircraft_model.cpp
  app/app_config.cpp
  app/benchmark_run.cpp
  app/control_inputs.cpp
  app/fdm_command.cpp
  app/fdm_plots.cpp
  app/flight.cpp
  app/flight_log.cpp
  app/flight_recorder.cpp
  app/flight_setup.cpp
  app/flight_viewer.cpp
  app/iso_time.cpp
  app/joystick.cpp
  app/keyboard.cpp
  app/process_memory.cpp
  app/run_modes.cpp
  app/terrain_layer.cpp
)
target_link_libraries(fvss_app
  PUBLIC fvss_runtime fvss_fdm_io fvss_report
  PRIVATE fvss_warnings CLI11::CLI11)

# Headless measurement of paging and memory (fvss-fly --headless): the pager and the flight, no
# window and no GL.
add_library(fvss_measure
  measure/flown_motion.cpp
  measure/headless_command.cpp
  measure/headless_flight.cpp
  measure/headless_report.cpp
  measure/headless_run.cpp
  measure/paging_plots.cpp
  measure/recorded_motion.cpp
  measure/route_file.cpp
)
target_link_libraries(fvss_measure
  PUBLIC fvss_app fvss_paging fvss_report
  PRIVATE fvss_warnings)

add_executable(fvss-fly app/main.cpp)
target_link_libraries(fvss-fly PRIVATE fvss_measure fvss_app fvss_version fvss_warnings CLI11::CLI11)

# Visual content (issue 7): models, the aircraft with moving parts, tile textures and culture.
target_sources(fvss_runtime PRIVATE
  scene/aircraft_node.cpp
  scene/culture_node.cpp
  scene/model_library.cpp
  scene/model_node.cpp
  scene/tile_texture.cpp
  scene/tile_visuals.cpp
)
