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

add_executable(fvss-fly app/main.cpp)
target_link_libraries(fvss-fly PRIVATE fvss_runtime fvss_version fvss_warnings CLI11::CLI11)
