fvss_add_test(app_tests
  SOURCES app_config_test.cpp environment_test.cpp flight_test.cpp frames_views_test.cpp joystick_test.cpp
          pilot_controls_test.cpp
  LIBS fvss_app)
fvss_add_test(app_fly_tests SOURCES fly_test.cpp image_regions.cpp LIBS fvss_terrain fvss_scene XVFB LABELS slow)
add_dependencies(app_fly_tests fvss-fly fvss-db)
fvss_add_test(app_fly_ground_tests SOURCES fly_ground_test.cpp image_regions.cpp LIBS fvss_terrain fvss_scene XVFB LABELS slow)
add_dependencies(app_fly_ground_tests fvss-fly fvss-db)
# The viewer in-process, driven through its event queue: keys, joystick, crash and reset.
fvss_add_test(app_viewer_tests SOURCES viewer_input_test.cpp hills_database.cpp image_regions.cpp LIBS fvss_app XVFB)
add_dependencies(app_viewer_tests fvss-db)
# fvss-fly's real frame loop in a window, driven by X keyboard events (xdotool).
fvss_add_test(app_interactive_tests SOURCES interactive_flight_test.cpp hills_database.cpp LIBS fvss_formats XVFB LABELS slow)
add_dependencies(app_interactive_tests fvss-fly fvss-db)
