# The scene (OSG): sky, haze and clouds, the aircraft with moving parts, culture and models, the
# HUD, camera views, off-screen rendering.
fvss_room(fvss_scene FOLDER runtime/scene
  SOURCES
    aircraft_node.cpp attitude_indicator.cpp camera_views.cpp cloud_layer.cpp cockpit_frame.cpp culture_node.cpp
    dials.cpp environment.cpp frames.cpp haze.cpp hud.cpp hud_canvas.cpp model_library.cpp model_node.cpp
    offscreen_render.cpp screen_capture.cpp sky_colors.cpp sky_dome.cpp solar_position.cpp tile_texture.cpp
    tile_visuals.cpp
  USES fvss_formats
  PUBLIC_LINKS fvss_osg Eigen3::Eigen)
