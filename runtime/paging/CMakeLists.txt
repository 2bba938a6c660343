# Level selection and paging without OpenSceneGraph: the viewer and headless runs share it.
add_library(fvss_paging
  database_loader.cpp
  height_query.cpp
  load_executor.cpp
  pager.cpp
  prediction.cpp
  quadtree_layout.cpp
  request_queue.cpp
  resident_set.cpp
  selection.cpp
  tile_memory.cpp
  view.cpp
)
target_link_libraries(fvss_paging PUBLIC fvss_formats Threads::Threads PRIVATE fvss_warnings)
target_include_directories(fvss_paging PUBLIC ${PROJECT_SOURCE_DIR})
