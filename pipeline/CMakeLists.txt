# Everything that makes a database: GDAL ingest, planning, meshing, textures, culture, models,
# exporters, the validator, and the fvss-db tool.
add_library(fvss_pipeline
  ingest/atomic_output.cpp
  ingest/crs_transforms.cpp
  ingest/dem_convert.cpp
  ingest/dted_cells.cpp
  ingest/fractal_detail.cpp
  ingest/fractal_synth.cpp
  ingest/gdal_session.cpp
  ingest/local_frame.cpp
  ingest/mosaic_surface.cpp
  ingest/open_surface.cpp
  ingest/pixel_mapper.cpp
  ingest/raster_probe.cpp
  ingest/raster_warp.cpp
  ingest/region_plan.cpp
  ingest/sha256.cpp
  ingest/source_files.cpp
  ingest/source_georef.cpp
  ingest/source_reader.cpp
  ingest/source_sampler.cpp
  ingest/source_vrt.cpp
  ingest/vertical_units.cpp
  ingest/void_fill.cpp
  plan/quadtree_plan.cpp
  plan/tile_coverage.cpp
  plan/sample_grid.cpp
  mesh/delaunay_tin.cpp
  mesh/greedy_mesher.cpp
  mesh/border_polyline.cpp
  mesh/error_measure.cpp
  mesh/tile_verifier.cpp
  mesh/alternative_simplifiers.cpp
  build/worker_pool.cpp
  build/sample_cache.cpp
  build/tile_inputs.cpp
  build/tile_assembly.cpp
  build/tile_builder.cpp
  build/atomic_file.cpp
  build/progress.cpp
  build/build_output.cpp
  build/build_driver.cpp
  check/surface_grid.cpp
  check/tile_audit.cpp
  check/db_check.cpp
)
target_link_libraries(fvss_pipeline
  PUBLIC fvss_formats
  PRIVATE fvss_warnings GDAL::GDAL OpenSSL::Crypto CGAL::CGAL meshoptimizer::meshoptimizer assimp::assimp
          nlohmann_json::nlohmann_json Threads::Threads)

add_executable(fvss-db
  tool/convert_command.cpp
  tool/main.cpp
  tool/probe_command.cpp
  tool/progress.cpp
  tool/surface_cli.cpp
  tool/synth_command.cpp
  tool/build_command.cpp
  tool/info_command.cpp
  tool/check_command.cpp
)
target_link_libraries(fvss-db PRIVATE fvss_pipeline fvss_version fvss_warnings CLI11::CLI11)

# Visual content (issue 7): terrain textures, culture, models (the parametric aircraft, import,
# optimisation, levels of detail).
target_sources(fvss_pipeline PRIVATE
  culture/culture_models.cpp
  culture/culture_placement.cpp
  culture/tile_culturist.cpp
  culture/vector_culture.cpp
  export/database_export.cpp
  export/export_scene.cpp
  export/glb_export.cpp
  export/glb_writer.cpp
  model/assimp_import.cpp
  model/kitty_hawk.cpp
  model/kitty_hawk_airframe.cpp
  model/kitty_hawk_gear.cpp
  model/kitty_hawk_surfaces.cpp
  model/lod_chain.cpp
  model/mesh_cleanup.cpp
  model/mesh_distance.cpp
  model/mesh_stats.cpp
  model/model_file.cpp
  model/model_optimiser.cpp
  model/node_transforms.cpp
  model/part_map.cpp
  model/shape_builder.cpp
  model/texture_image.cpp
  texture/bc1_encoder.cpp
  texture/imagery_source.cpp
  texture/mip_chain.cpp
  texture/terrain_texture.cpp
  texture/tile_texturer.cpp
  visual/tile_visuals.cpp
)
target_sources(fvss-db PRIVATE tool/export_command.cpp tool/model_command.cpp)

# The default aircraft is optimised once, when fvss-db is compiled, and embedded: its
# level-of-detail error bounds cost every build half a second of CPU otherwise.
add_executable(fvss_bake_default_aircraft model/bake_default_aircraft.cpp)
target_link_libraries(fvss_bake_default_aircraft PRIVATE fvss_pipeline fvss_warnings)
set(aircraft_fvm ${CMAKE_CURRENT_BINARY_DIR}/default_aircraft/kitty_hawk_500.fvm)
set(aircraft_cpp ${CMAKE_CURRENT_BINARY_DIR}/default_aircraft/default_aircraft_bytes.cpp)
add_custom_command(OUTPUT ${aircraft_cpp}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/default_aircraft
  COMMAND fvss_bake_default_aircraft ${aircraft_fvm}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${aircraft_fvm} -DOUTPUT=${aircraft_cpp}
          -DHEADER=pipeline/tool/default_aircraft_bytes.h -DSYMBOL=kDefaultAircraftFvm
          -P ${CMAKE_CURRENT_SOURCE_DIR}/model/embed_bytes.cmake
  DEPENDS fvss_bake_default_aircraft model/embed_bytes.cmake
  COMMENT "Optimising the default aircraft for fvss-db")
target_sources(fvss-db PRIVATE ${aircraft_cpp})
# The exporters write OpenSceneGraph and OpenFlight files through OSG (the pipeline may; the
# runtime never links GDAL or assimp).
target_link_libraries(fvss_pipeline PRIVATE fvss_osg)
