# Rooms: one CMake target per source folder, seeing only the folders it is declared to use.
#
#   fvss_room(TARGET FOLDER DIR [EXECUTABLE] SOURCES ... [USES rooms...] [HEADERS files...]
#             [LINKS targets...] [PUBLIC_LINKS targets...])
#
# Includes are rooted at the repository ("formats/tile_key.h"), but a room does not get the
# repository as its include path: it gets an include root of its own under
# ${CMAKE_BINARY_DIR}/rooms/, made of symbolic links to its own folder, to the folders of the rooms
# it USES (and theirs, transitively) and to single HEADERS it may use without linking their room
# (a header-only contract such as formats/result.h). So an include of a room it does not use is
# "No such file or directory" at compile time: the layers are enforced by the compiler, and
# tests/layers tries forbidden includes to prove it. A room links exactly the rooms it USES and
# the third-party targets it LINKS (PUBLIC_LINKS when its own headers include them).

# The folders and files a room may include: its own folder, its HEADERS, and what its USES may.
function(_fvss_room_entries out folder)
  set(entries ${folder} ${ARGN})
  list(REMOVE_DUPLICATES entries)
  # A file inside a folder that is already there is covered by the folder's link.
  set(kept "")
  foreach(entry IN LISTS entries)
    set(covered FALSE)
    foreach(other IN LISTS entries)
      if(NOT entry STREQUAL other AND entry MATCHES "^${other}/")
        set(covered TRUE)
      endif()
    endforeach()
    if(NOT covered)
      list(APPEND kept ${entry})
    endif()
  endforeach()
  list(SORT kept)
  set(${out} ${kept} PARENT_SCOPE)
endfunction()

# Builds the include root of links. Its name carries a hash of its entries, so a changed
# declaration gets a fresh root and nothing is ever deleted through a link.
function(_fvss_room_root out target entries)
  string(SHA1 hash "${entries}")
  string(SUBSTRING ${hash} 0 10 hash)
  set(root ${CMAKE_BINARY_DIR}/rooms/${target}-${hash})
  foreach(entry IN LISTS entries)
    if(NOT EXISTS ${PROJECT_SOURCE_DIR}/${entry})
      message(FATAL_ERROR "room ${target}: ${entry} does not exist")
    endif()
    get_filename_component(parent ${root}/${entry} DIRECTORY)
    file(MAKE_DIRECTORY ${parent})
    if(NOT IS_SYMLINK ${root}/${entry})
      file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${entry} ${root}/${entry} SYMBOLIC)
    endif()
  endforeach()
  set(${out} ${root} PARENT_SCOPE)
endfunction()

function(fvss_room target)
  cmake_parse_arguments(R "EXECUTABLE" "FOLDER" "SOURCES;USES;HEADERS;LINKS;PUBLIC_LINKS" ${ARGN})
  if(NOT R_FOLDER)
    message(FATAL_ERROR "fvss_room(${target}) needs FOLDER")
  endif()
  set(visible "")
  foreach(used IN LISTS R_USES)
    get_property(used_entries GLOBAL PROPERTY FVSS_ROOM_ENTRIES_${used})
    if(NOT used_entries)
      message(FATAL_ERROR "room ${target} uses ${used}, which is not a room declared before it")
    endif()
    list(APPEND visible ${used_entries})
  endforeach()
  _fvss_room_entries(entries ${R_FOLDER} ${R_HEADERS} ${visible})
  set_property(GLOBAL PROPERTY FVSS_ROOM_ENTRIES_${target} ${entries})
  set_property(GLOBAL APPEND PROPERTY FVSS_ROOMS ${target})

  if(R_EXECUTABLE)
    add_executable(${target} ${R_SOURCES})
  else()
    add_library(${target} STATIC ${R_SOURCES})
  endif()
  _fvss_room_root(root ${target} "${entries}")
  target_include_directories(${target} PRIVATE ${root})
  target_link_libraries(${target} PRIVATE fvss_warnings ${R_LINKS})
  if(R_EXECUTABLE)
    target_link_libraries(${target} PRIVATE ${R_USES} ${R_PUBLIC_LINKS})
  else()
    target_link_libraries(${target} PUBLIC ${R_USES} ${R_PUBLIC_LINKS})
  endif()
endfunction()
