# 3D models: the parametric aircraft, assimp import, optimisation (meshoptimizer), levels of
# detail, the .fvm files.
fvss_room(fvss_model FOLDER pipeline/model
  SOURCES
    assimp_import.cpp f16.cpp generated_parts.cpp kitty_hawk.cpp kitty_hawk_airframe.cpp kitty_hawk_gear.cpp kitty_hawk_surfaces.cpp
    lod_chain.cpp mesh_cleanup.cpp mesh_distance.cpp mesh_stats.cpp model_file.cpp model_optimiser.cpp
    node_transforms.cpp part_map.cpp shape_builder.cpp texture_image.cpp
  USES fvss_formats fvss_pipeline_common fvss_ingest
  LINKS assimp::assimp meshoptimizer::meshoptimizer nlohmann_json::nlohmann_json)

# The default aircraft is optimised once, when fvss-db is compiled, and embedded (pipeline/tool):
# its level-of-detail error bounds cost every build half a second of CPU otherwise.
fvss_room(fvss_bake_default_aircraft EXECUTABLE FOLDER pipeline/model
  SOURCES bake_default_aircraft.cpp
  USES fvss_model)
