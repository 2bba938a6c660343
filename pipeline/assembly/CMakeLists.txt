# The database build: the sample cache, each tile's inputs, mesh and assembly, the output
# directory and the driver that runs it all.
fvss_room(fvss_assembly FOLDER pipeline/assembly
  SOURCES build_driver.cpp build_log.cpp build_output.cpp build_update.cpp input_digests.cpp sample_cache.cpp tile_assembly.cpp tile_builder.cpp tile_inputs.cpp tile_truth.cpp
  USES fvss_formats fvss_pipeline_common fvss_plan fvss_mesh fvss_features fvss_visual fvss_truth
  HEADERS pipeline/surface
  LINKS meshoptimizer::meshoptimizer nlohmann_json::nlohmann_json Threads::Threads)
