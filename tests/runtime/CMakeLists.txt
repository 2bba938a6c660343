# Test databases from an analytic height function, shared by the runtime's tests and benchmarks.
add_library(fvss_test_terrain STATIC support/analytic_database.cpp)
target_link_libraries(fvss_test_terrain PUBLIC fvss_paging fvss_formats PRIVATE fvss_warnings)

fvss_add_test(runtime_render_tests SOURCES offscreen_render_test.cpp LIBS fvss_terrain fvss_scene XVFB)
fvss_add_test(runtime_paging_tests
  SOURCES selection_test.cpp pager_test.cpp pager_policy_test.cpp request_queue_test.cpp
          database_paging_test.cpp
  LIBS fvss_paging fvss_test_terrain)
fvss_add_test(runtime_terrain_tests
  SOURCES tile_geometry_test.cpp field_pattern_test.cpp
  LIBS fvss_terrain fvss_scene fvss_test_terrain)
fvss_add_test(runtime_terrain_render_tests
  SOURCES terrain_render_test.cpp terrain_scene_test.cpp
  LIBS fvss_terrain fvss_scene fvss_test_terrain
  XVFB)

# Visual content: textured terrain, culture, the aircraft with moving parts. Links the
# pipeline only to make its inputs (models, textures) as a database would hold them.
fvss_add_test(runtime_visual_tests SOURCES visual_render_test.cpp LIBS fvss_terrain fvss_scene fvss_pipeline fvss_test_surfaces XVFB)
