# The paged terrain as OSG draws it: tile nodes, shading, the scene the pager fills.
fvss_room(fvss_terrain FOLDER runtime/terrain
  SOURCES field_pattern.cpp osg_view.cpp terrain_scene.cpp terrain_shading.cpp tile_geometry.cpp
  USES fvss_formats fvss_paging fvss_scene
  PUBLIC_LINKS fvss_osg)
