# The layers, checked by the build itself. Each probe is one line of source compiled as if it were
# part of a room (that room's include root and link targets): it includes a header the room may
# not use, and its test passes only when the compiler stops at that very include ("No such file
# or directory"). A control probe includes what the room may use and must compile, so a probe
# cannot pass for another reason (a broken include root fails the control).
#
# A room sees the folders of the rooms it uses and, transitively, theirs (their headers include
# them). What the compiler cannot see (OSG, assimp and CGAL headers sit on the default include
# path) is checked by third_party_includes.cmake over the sources.

function(fvss_layer_probe name room header)
  set(source ${CMAKE_CURRENT_BINARY_DIR}/${name}.cpp)
  file(WRITE ${source} "#include ${header}\n")
  add_library(${name} OBJECT EXCLUDE_FROM_ALL ${source})
  # The room's include root alone: not the whole repository the other tests see.
  set_property(TARGET ${name} PROPERTY INCLUDE_DIRECTORIES $<TARGET_PROPERTY:${room},INCLUDE_DIRECTORIES>)
  target_link_libraries(${name} PRIVATE $<TARGET_PROPERTY:${room},LINK_LIBRARIES>)
  add_test(NAME layers.${name} COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target ${name})
  # Probes build in the one build tree: one at a time.
  set_tests_properties(layers.${name} PROPERTIES RESOURCE_LOCK fvss_build_tree LABELS layers)
endfunction()

function(fvss_forbidden_include name room header)
  fvss_layer_probe(${name} ${room} "${header}")
  string(REGEX REPLACE "[<>\"]" "" file ${header})
  string(REPLACE "." "\\." file_regex ${file})
  set_tests_properties(layers.${name} PROPERTIES PASS_REGULAR_EXPRESSION "${file_regex}: No such file or directory")
endfunction()

# Controls: what a room may use compiles.
fvss_layer_probe(mesh_may_include_formats fvss_mesh "\"formats/tile.h\"")
fvss_layer_probe(fdm_may_include_result fvss_fdm "\"formats/result.h\"")
fvss_layer_probe(measure_may_include_paging fvss_measure "\"runtime/paging/pager.h\"")

# The pure mesher: no ingest, no GDAL.
fvss_forbidden_include(mesh_no_ingest fvss_mesh "\"pipeline/ingest/gdal_session.h\"")
fvss_forbidden_include(mesh_no_gdal fvss_mesh "<gdal.h>")
# formats is the bottom layer.
fvss_forbidden_include(formats_no_pipeline fvss_formats "\"pipeline/plan/quadtree_plan.h\"")
fvss_forbidden_include(formats_no_runtime fvss_formats "\"runtime/paging/pager.h\"")
# The flight model: Eigen and formats/result.h only.
fvss_forbidden_include(fdm_no_formats_tiles fvss_fdm "\"formats/tile.h\"")
fvss_forbidden_include(fdm_no_scene fvss_fdm "\"runtime/scene/hud.h\"")
# Paging and the headless measurement: nothing of the scene or the viewer.
fvss_forbidden_include(paging_no_scene fvss_paging "\"runtime/scene/hud.h\"")
fvss_forbidden_include(measure_no_app fvss_measure "\"runtime/app/flight_viewer.h\"")
fvss_forbidden_include(flight_no_terrain fvss_flight "\"runtime/terrain/terrain_scene.h\"")
# runtime and pipeline never meet.
fvss_forbidden_include(runtime_no_pipeline fvss_terrain "\"pipeline/ingest/open_surface.h\"")
fvss_forbidden_include(pipeline_no_runtime fvss_assembly "\"runtime/paging/pager.h\"")
# MPI stays in pipeline/distributed: the build and the runtime are written without it.
fvss_layer_probe(distributed_may_include_mpi fvss_distributed "<mpi.h>")
fvss_forbidden_include(assembly_no_mpi fvss_assembly "<mpi.h>")
fvss_forbidden_include(runtime_no_mpi fvss_paging "<mpi.h>")
# Planning sees the elevation surface, not GDAL ingest; the visual stages do not reach up into
# the build that runs them.
fvss_forbidden_include(plan_no_ingest fvss_plan "\"pipeline/ingest/open_surface.h\"")
fvss_forbidden_include(texture_no_assembly fvss_texture "\"pipeline/assembly/build_driver.h\"")

add_test(NAME layers.third_party_includes
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/third_party_includes.cmake)
set_tests_properties(layers.third_party_includes PROPERTIES LABELS layers)
