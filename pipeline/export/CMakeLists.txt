# Exports to the tools people use: OpenSceneGraph .osgb and OpenFlight .flt (through OSG), 3D Tiles (glTF).
fvss_room(fvss_export FOLDER pipeline/export
  SOURCES database_export.cpp export_scene.cpp gltf_model.cpp glb_writer.cpp tile_content.cpp
    tileset_export.cpp
  USES fvss_formats fvss_pipeline_common fvss_ingest fvss_model
  LINKS nlohmann_json::nlohmann_json Eigen3::Eigen
  PUBLIC_LINKS fvss_osg)
