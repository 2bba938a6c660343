# Culture: buildings and trees placed from vector files (OGR) or procedurally, shared models.
fvss_room(fvss_culture FOLDER pipeline/culture
  SOURCES culture_models.cpp culture_placement.cpp tile_culturist.cpp vector_culture.cpp
  USES fvss_formats fvss_ingest fvss_model fvss_texture)
