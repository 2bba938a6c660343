# Level selection and paging without OpenSceneGraph: the viewer and headless runs share it.
fvss_room(fvss_paging FOLDER runtime/paging
  SOURCES
    database_loader.cpp fault_injection.cpp height_query.cpp load_executor.cpp pager.cpp prediction.cpp quadtree_layout.cpp
    request_queue.cpp resident_set.cpp selection.cpp tile_memory.cpp view.cpp
  USES fvss_formats
  PUBLIC_LINKS Threads::Threads)
