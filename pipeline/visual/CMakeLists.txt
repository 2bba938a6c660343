# A tile's visual content (texture and culture sections, features painted in) and the
# database's shared models.
fvss_room(fvss_visual FOLDER pipeline/visual
  SOURCES feature_paint.cpp runway_markings.cpp tile_visuals.cpp
  USES fvss_formats fvss_culture fvss_model fvss_texture fvss_features
  HEADERS pipeline/surface)
