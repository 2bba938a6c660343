# The light runtime, one room a folder (cmake/fvss_room.cmake). It links formats, never GDAL, CGAL
# or assimp: whatever needs those happens in the pipeline. From the bottom up: the flight model
# (Eigen only) and its files, reports, paging (no OSG), the flight and the headless measurement
# (no OSG), then the scene, the terrain and the viewer (OSG).
add_subdirectory(fdm)
add_subdirectory(fdm_io)
add_subdirectory(report)
add_subdirectory(paging)
add_subdirectory(flight)
add_subdirectory(measure)
add_subdirectory(scene)
add_subdirectory(terrain)
add_subdirectory(app)
