add_subdirectory(paging)

# The light runtime: scene (OSG), pager, application. Links formats and fdm, never GDAL,
# CGAL or assimp: whatever needs those happens in the pipeline.
add_library(fvss_runtime
  scene/offscreen_render.cpp
  terrain/osg_view.cpp
  terrain/terrain_scene.cpp
  terrain/tile_geometry.cpp
)
target_link_libraries(fvss_runtime
  PUBLIC fvss_formats fvss_fdm fvss_paging fvss_osg
  PRIVATE fvss_warnings Threads::Threads)

add_executable(fvss-fly app/main.cpp app/fdm_command.cpp app/fdm_plots.cpp app/flight_recorder.cpp app/control_inputs.cpp)
target_link_libraries(fvss-fly PRIVATE fvss_runtime fvss_fdm_io fvss_report fvss_version fvss_warnings CLI11::CLI11)
