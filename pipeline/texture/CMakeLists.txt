# Tile textures: baked land cover or imagery warped to the frame (GDAL), BC1 with mip chains.
fvss_room(fvss_texture FOLDER pipeline/texture
  SOURCES bc1_encoder.cpp imagery_source.cpp mip_chain.cpp terrain_texture.cpp tile_texturer.cpp
  USES fvss_formats fvss_ingest)
