# Everything that makes a database: GDAL ingest, planning, meshing, textures, culture, models,
# exporters, the validator, and the fvss-db tool.
add_library(fvss_pipeline
  ingest/gdal_session.cpp
  ingest/raster_probe.cpp
)
target_link_libraries(fvss_pipeline
  PUBLIC fvss_formats
  PRIVATE fvss_warnings GDAL::GDAL CGAL::CGAL meshoptimizer::meshoptimizer assimp::assimp
          nlohmann_json::nlohmann_json Threads::Threads)

add_executable(fvss-db
  tool/main.cpp
  tool/probe_command.cpp
)
target_link_libraries(fvss-db PRIVATE fvss_pipeline fvss_version fvss_warnings CLI11::CLI11)
