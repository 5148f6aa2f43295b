# Fails when an include in Filters/Core points up or sideways to a later room, or when the
# core includes a VTK header (the core is plain C++ and Eigen).
#   cmake -DCORE_DIR=<Filters/Core> "-DROOMS=Base;Mesh;..." -P CheckRoomLayering.cmake
# ROOMS lists the rooms lowest first (ELASTICQUAD_CORE_ROOMS); a file of room k may include
# only headers of rooms 0..k. Run by ctest as Core.RoomLayering.
if (NOT CORE_DIR OR NOT ROOMS)
  message(FATAL_ERROR "CheckRoomLayering: pass -DCORE_DIR=... and -DROOMS=...")
endif ()

set(violations "")
set(files_checked 0)
list(LENGTH ROOMS room_count)
foreach (room IN LISTS ROOMS)
  list(FIND ROOMS "${room}" level)
  file(GLOB room_files "${CORE_DIR}/${room}/*.h" "${CORE_DIR}/${room}/*.cxx")
  if (NOT room_files)
    string(APPEND violations "\n  room ${room} has no files (is ROOMS out of date?)")
  endif ()
  foreach (file IN LISTS room_files)
    math(EXPR files_checked "${files_checked} + 1")
    file(STRINGS "${file}" includes REGEX "^[ \t]*#[ \t]*include")
    file(RELATIVE_PATH shown "${CORE_DIR}" "${file}")
    foreach (line IN LISTS includes)
      if (line MATCHES "#[ \t]*include[ \t]*[<\"](vtk[A-Za-z0-9_]*\\.h)[>\"]")
        string(APPEND violations "\n  ${shown} includes the VTK header ${CMAKE_MATCH_1}")
      elseif (line MATCHES "#[ \t]*include[ \t]*\"([A-Za-z]+)/([A-Za-z0-9_]+\\.h)\"")
        set(target_room "${CMAKE_MATCH_1}")
        set(target_file "${CMAKE_MATCH_1}/${CMAKE_MATCH_2}")
        list(FIND ROOMS "${target_room}" target_level)
        if (target_level EQUAL -1)
          string(APPEND violations "\n  ${shown} includes ${target_file}: not a room of the core")
        elseif (target_level GREATER level)
          string(APPEND violations
            "\n  ${shown} (room ${room}) includes ${target_file} (room ${target_room}, above it)")
        elseif (NOT EXISTS "${CORE_DIR}/${target_file}")
          string(APPEND violations "\n  ${shown} includes ${target_file}, which does not exist")
        endif ()
      endif ()
    endforeach ()
  endforeach ()
endforeach ()

# Every folder of the core is a room: a new folder must be placed in the order.
file(GLOB entries LIST_DIRECTORIES true "${CORE_DIR}/*")
foreach (entry IN LISTS entries)
  if (IS_DIRECTORY "${entry}")
    get_filename_component(folder "${entry}" NAME)
    list(FIND ROOMS "${folder}" found)
    if (found EQUAL -1)
      string(APPEND violations
        "\n  folder ${folder} is not in the room order (ELASTICQUAD_CORE_ROOMS)")
    endif ()
  endif ()
endforeach ()

if (violations)
  message(FATAL_ERROR "The rooms of Filters/Core do not stack (lowest first: ${ROOMS}):"
    "${violations}")
endif ()
message(STATUS "${files_checked} files in ${room_count} rooms: every include points down")
