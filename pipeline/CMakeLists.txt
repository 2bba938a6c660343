# Everything that makes a database, one room a folder, each seeing only what it uses
# (cmake/fvss_room.cmake). From the bottom up: helpers (and MPI, for the distributed build), planning, vector features, the surface
# contract and GDAL ingest; meshing (no GDAL, OSG or assimp); visual content; the build, its check, exports;
# the fvss-db tool on top.
add_subdirectory(common)
add_subdirectory(distributed)
add_subdirectory(plan)
add_subdirectory(features)
add_subdirectory(ingest)
add_subdirectory(mesh)
add_subdirectory(texture)
add_subdirectory(model)
add_subdirectory(culture)
add_subdirectory(visual)
add_subdirectory(truth)
add_subdirectory(assembly)
add_subdirectory(check)
add_subdirectory(export)
add_subdirectory(tool)

# Every room of the pipeline, for the tests and benchmarks that reach into several of them.
add_library(fvss_pipeline INTERFACE)
target_link_libraries(fvss_pipeline INTERFACE fvss_pipeline_common fvss_features fvss_ingest fvss_plan fvss_mesh fvss_texture
  fvss_model fvss_culture fvss_visual fvss_assembly fvss_truth fvss_check fvss_export)
