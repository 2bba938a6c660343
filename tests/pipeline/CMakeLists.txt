fvss_add_test(pipeline_tests
  SOURCES aligned_frame_test.cpp convert_test.cpp detail_test.cpp formats_test.cpp gdal_sources_test.cpp mosaic_test.cpp surface_test.cpp
          source_placement_test.cpp synth_test.cpp test_rasters.cpp feature_reader_test.cpp feature_surface_test.cpp
  LIBS fvss_pipeline GDAL::GDAL)
add_dependencies(pipeline_tests fvss-db)

# The database build: planning, meshing, tiles, the driver, check and info.
add_library(fvss_test_surfaces STATIC analytic_surface.cpp)
target_link_libraries(fvss_test_surfaces PUBLIC fvss_pipeline PRIVATE fvss_warnings)
add_executable(terrain_build_child build_child.cpp)
target_link_libraries(terrain_build_child PRIVATE fvss_pipeline fvss_test_surfaces fvss_warnings)
fvss_add_test(terrain_tests SOURCES tile_mesh_test.cpp build_test.cpp row_scan_test.cpp tile_coverage_test.cpp input_digests_test.cpp LIBS fvss_pipeline fvss_test_surfaces)
fvss_add_test(feature_build_tests SOURCES feature_build_test.cpp LIBS fvss_pipeline fvss_test_surfaces fvss_fdm fvss_fdm_io)
add_dependencies(terrain_tests terrain_build_child)
target_compile_definitions(terrain_tests PRIVATE FVSS_BUILD_CHILD_EXE="$<TARGET_FILE:terrain_build_child>")
fvss_add_test(terrain_cli_tests SOURCES db_cli_test.cpp source_truth_test.cpp test_rasters.cpp LIBS fvss_pipeline GDAL::GDAL)
add_dependencies(terrain_cli_tests fvss-db)

# Visual content: textures, culture, models.
add_library(fvss_visual_test_grids STATIC visual_grids.cpp)
target_link_libraries(fvss_visual_test_grids PUBLIC fvss_pipeline PRIVATE GDAL::GDAL fvss_warnings)
fvss_add_test(visual_pipeline_tests
  SOURCES texture_test.cpp culture_test.cpp model_test.cpp model_import_test.cpp mesh_distance_test.cpp
  LIBS fvss_pipeline fvss_visual_test_grids assimp::assimp)
add_dependencies(visual_pipeline_tests fvss-db)
fvss_add_test(visual_build_tests
  SOURCES visual_build_test.cpp
  LIBS fvss_pipeline fvss_test_surfaces fvss_osg assimp::assimp)
add_dependencies(visual_build_tests fvss-db)

# The distributed build under mpirun (Open MPI oversubscribing this machine's cores).
fvss_add_test(distributed_build_tests SOURCES distributed_build_test.cpp test_rasters.cpp LIBS fvss_pipeline GDAL::GDAL nlohmann_json::nlohmann_json)
add_dependencies(distributed_build_tests fvss-db)
target_compile_definitions(distributed_build_tests PRIVATE FVSS_MPIEXEC="${MPIEXEC_EXECUTABLE}")
# The documented Slurm batch script on a one-node Slurm cluster the test starts and stops.
add_test(NAME DistributedBuild.TheBatchScriptUnderSlurmGivesTheOneProcessDatabase
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/slurm_build_test.sh $<TARGET_FILE:fvss-db> ${PROJECT_SOURCE_DIR}
          ${CMAKE_BINARY_DIR}/test-scratch/slurm_build)
set_tests_properties(DistributedBuild.TheBatchScriptUnderSlurmGivesTheOneProcessDatabase PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
