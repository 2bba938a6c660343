# Exports to the tools people use: OpenSceneGraph .osgb and OpenFlight .flt (through OSG), glTF.
fvss_room(fvss_export FOLDER pipeline/export
  SOURCES database_export.cpp export_scene.cpp glb_export.cpp glb_writer.cpp
  USES fvss_formats fvss_model
  LINKS nlohmann_json::nlohmann_json
  PUBLIC_LINKS fvss_osg)
