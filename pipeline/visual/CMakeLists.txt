# A tile's visual content (texture and culture sections) and the database's shared models.
fvss_room(fvss_visual FOLDER pipeline/visual
  SOURCES tile_visuals.cpp
  USES fvss_formats fvss_culture fvss_model fvss_texture
  HEADERS pipeline/surface)
