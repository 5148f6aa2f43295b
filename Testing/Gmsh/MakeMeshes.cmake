# cmake -DGMSH=... -DDATA=... -DOUT=... -P MakeMeshes.cmake: real gmsh output for the tests
# (Data/l_shape.geo: a surface group only; channel_with_groups.geo: curve groups too;
# quad_dominant.geo: triangles among the quads),
# single-threaded with fixed options so reruns give the same files.
file(MAKE_DIRECTORY "${OUT}")
foreach (geo "${DATA}/l_shape.geo" "${CMAKE_CURRENT_LIST_DIR}/channel_with_groups.geo"
    "${CMAKE_CURRENT_LIST_DIR}/quad_dominant.geo")
  get_filename_component(name "${geo}" NAME_WE)
  foreach (encoding ascii binary)
    set(extra)
    if (encoding STREQUAL "binary")
      set(extra -bin)
    endif ()
    execute_process(
      COMMAND "${GMSH}" "${geo}" -2 -nt 1 -format msh41 ${extra}
              -o "${OUT}/${name}-${encoding}.msh"
      RESULT_VARIABLE status OUTPUT_VARIABLE log ERROR_VARIABLE log)
    if (NOT status EQUAL 0)
      message(FATAL_ERROR "gmsh failed on ${geo} (${encoding}):\n${log}")
    endif ()
  endforeach ()
endforeach ()
