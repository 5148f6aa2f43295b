# Python-level tests: the plugin in pvpython / pvbatch / mpiexec pvbatch / the
# paraview GUI, the plugin's help pages, and the wrapped module on its own.
# Executables are used by full path so a stray pvpython or python3 on PATH
# (pyenv, conda) is never picked up.
foreach (prog IN ITEMS pvpython pvbatch paraview xvfb-run mpiexec)
  string(TOUPPER "${prog}_EXECUTABLE" var)
  string(REPLACE "-" "_" var "${var}")
  find_program("${var}" "${prog}")
  if (NOT ${var})
    message(FATAL_ERROR "${prog} not found: run scripts/install-deps.sh")
  endif ()
endforeach ()

set(test_env
  # the plugin target's file: build/lib/paraview-5.11/plugins/ElasticQuadSmoothing/*.so
  "ELASTICQUAD_PLUGIN=$<TARGET_FILE:ElasticQuadSmoothing>"
  # eqtest.py, and the `elasticquad` package of the build tree.
  "PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}:${CMAKE_BINARY_DIR}/${ELASTICQUAD_PYTHON_DESTINATION}"
  # OpenMPI: CI runs as root; shared memory only, no network fabric probing.
  "OMPI_ALLOW_RUN_AS_ROOT=1" "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1" "OMPI_MCA_btl=self,vader")
set(plugin_script "${CMAKE_CURRENT_SOURCE_DIR}/TestPlugin.py")
set(module_script "${CMAKE_CURRENT_SOURCE_DIR}/TestPythonModule.py")

function (elasticquad_python_test name)
  add_test(NAME "${name}" COMMAND ${ARGN})
  set_tests_properties("${name}" PROPERTIES
    ENVIRONMENT "${test_env}" TIMEOUT 300 LABELS python)
endfunction ()

# (a) plugin in pvpython, (b) in pvbatch, on 1 and 2 MPI ranks.
elasticquad_python_test(Python.Plugin.pvpython
  "${PVPYTHON_EXECUTABLE}" --force-offscreen-rendering "${plugin_script}")
elasticquad_python_test(Python.Plugin.pvbatch
  "${PVBATCH_EXECUTABLE}" --force-offscreen-rendering "${plugin_script}")
elasticquad_python_test(Python.Plugin.pvbatch.mpi2
  "${MPIEXEC_EXECUTABLE}" --allow-run-as-root -np 2
  "${PVBATCH_EXECUTABLE}" --force-offscreen-rendering "${plugin_script}")
set_tests_properties(Python.Plugin.pvbatch.mpi2 PROPERTIES PROCESSORS 2)

# (c) plugin in the paraview GUI under Xvfb.
elasticquad_python_test(Python.Plugin.paraview-gui
  bash "${CMAKE_CURRENT_SOURCE_DIR}/run_gui_test.sh"
  "${XVFB_RUN_EXECUTABLE}" "${PARAVIEW_EXECUTABLE}" "${plugin_script}")
# xvfb-run -a picks a free display, but two starting at once can still race.
set_tests_properties(Python.Plugin.paraview-gui PROPERTIES RUN_SERIAL ON)

# (d) the wrapped module, without the plugin, in pvpython and Debian's python3.
elasticquad_python_test(Python.Module.pvpython
  "${PVPYTHON_EXECUTABLE}" --force-offscreen-rendering "${module_script}")
elasticquad_python_test(Python.Module.python3 "${Python3_EXECUTABLE}" "${module_script}")

# (e) the plugin's GUI help pages (Plugin/CMakeLists.txt, ELASTICQUAD_PLUGIN_HELP): the
# compiled help holds the filter's page with every property, and the plugin embeds it.
if (ELASTICQUAD_PLUGIN_HELP)
  elasticquad_python_test(Python.Plugin.help "${Python3_EXECUTABLE}"
    "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginHelp.py"
    "${CMAKE_BINARY_DIR}/Plugin/paraview_help/ElasticQuadSmoothing.qch"
    "$<TARGET_FILE:ElasticQuadSmoothing>")
endif ()

# (e) the gmsh reader and writer of the plugin in pvpython, on real gmsh output.
elasticquad_python_test(Python.Plugin.gmsh
  "${PVPYTHON_EXECUTABLE}" --force-offscreen-rendering
  "${CMAKE_CURRENT_SOURCE_DIR}/TestGmshInParaView.py")
find_program(GMSH_EXECUTABLE gmsh REQUIRED)
set_tests_properties(Python.Plugin.gmsh PROPERTIES
  ENVIRONMENT "${test_env};ELASTICQUAD_GMSH_MESH=${CMAKE_BINARY_DIR}/Testing/Gmsh/meshes/channel_with_groups-binary.msh;ELASTICQUAD_GMSH=${GMSH_EXECUTABLE}"
  FIXTURES_REQUIRED gmsh_meshes)

# (e) distributed data (issue 15): the sample meshes cut over 2 and 3 ranks (3 oversubscribed)
# by RedistributeDataSet, as an unstructured grid, as polydata and from a .pvtp written in
# parallel, against the serial result bit for bit; and the same through pvserver, with the
# filter applied from a pvpython client.
find_program(PVSERVER_EXECUTABLE pvserver)
set(distributed_script "${CMAKE_CURRENT_SOURCE_DIR}/TestDistributed.py")
# "slit": a grid cut by a slit, made by the script (two points at each place along the slit,
# told apart by their global ids only); "feature_line": a grid with a feature curve of line
# cells from side to side, which the cut crosses.
set(sample_meshes holdout_channel.vtp l_shape.vtp plate_with_hole.vtp rectangle_circle.vtp
  two_holes.vtp slit feature_line)
foreach (ranks IN ITEMS 2 3)
  elasticquad_python_test(Python.Distributed.pvbatch.mpi${ranks}
    "${MPIEXEC_EXECUTABLE}" --allow-run-as-root --oversubscribe -np ${ranks}
    "${PVBATCH_EXECUTABLE}" --force-offscreen-rendering "${distributed_script}"
    "${PROJECT_SOURCE_DIR}/Data" ${sample_meshes})
  set_tests_properties(Python.Distributed.pvbatch.mpi${ranks} PROPERTIES PROCESSORS 2)
endforeach ()
# 4 ranks (oversubscribed) on four of them: every rank sweeps a share on its own sub-mesh.
elasticquad_python_test(Python.Distributed.pvbatch.mpi4
  "${MPIEXEC_EXECUTABLE}" --allow-run-as-root --oversubscribe -np 4
  "${PVBATCH_EXECUTABLE}" --force-offscreen-rendering "${distributed_script}"
  "${PROJECT_SOURCE_DIR}/Data" l_shape.vtp plate_with_hole.vtp slit feature_line)
set_tests_properties(Python.Distributed.pvbatch.mpi4 PROPERTIES PROCESSORS 2)
# A surface mesh (the open pipe with its size field) on 2 ranks: rank 0 smooths it alone (the
# surface sweeps are not shared), still the serial result bit for bit.
elasticquad_python_test(Python.Distributed.pvbatch.mpi2.surface
  "${MPIEXEC_EXECUTABLE}" --allow-run-as-root --oversubscribe -np 2
  "${PVBATCH_EXECUTABLE}" --force-offscreen-rendering "${distributed_script}"
  "${PROJECT_SOURCE_DIR}/Data" surfaces/open_pipe.vtp)
set_tests_properties(Python.Distributed.pvbatch.mpi2.surface PROPERTIES PROCESSORS 2)
# Boundary sliding on 2 ranks: the boundary moves too, still the serial result bit for bit
# (two_holes: closed loops without a corner, whose fixed vertex must not depend on the cut).
elasticquad_python_test(Python.Distributed.pvbatch.mpi2.sliding
  "${MPIEXEC_EXECUTABLE}" --allow-run-as-root --oversubscribe -np 2
  "${PVBATCH_EXECUTABLE}" --force-offscreen-rendering "${distributed_script}"
  "${PROJECT_SOURCE_DIR}/Data" holdout_channel.vtp two_holes.vtp)
set_tests_properties(Python.Distributed.pvbatch.mpi2.sliding PROPERTIES PROCESSORS 2
  ENVIRONMENT "${test_env};ELASTICQUAD_TEST_BOUNDARY_SLIDING=1")
# A quad-dominant mesh on 3 ranks: the triangles' points move, still the serial result bit for
# bit.
elasticquad_python_test(Python.Distributed.pvbatch.mpi3.quad_dominant
  "${MPIEXEC_EXECUTABLE}" --allow-run-as-root --oversubscribe -np 3
  "${PVBATCH_EXECUTABLE}" --force-offscreen-rendering "${distributed_script}"
  "${PROJECT_SOURCE_DIR}/Data" l_shape.vtp two_holes.vtp)
set_tests_properties(Python.Distributed.pvbatch.mpi3.quad_dominant PROPERTIES PROCESSORS 2
  ENVIRONMENT "${test_env};ELASTICQUAD_TEST_QUAD_DOMINANT=1")
# The global predictor (issue 28) on 2 ranks: rank 0 predicts the whole mesh before it cuts the
# sub-meshes, still the serial result bit for bit.
elasticquad_python_test(Python.Distributed.pvbatch.mpi2.predictor
  "${MPIEXEC_EXECUTABLE}" --allow-run-as-root --oversubscribe -np 2
  "${PVBATCH_EXECUTABLE}" --force-offscreen-rendering "${distributed_script}"
  "${PROJECT_SOURCE_DIR}/Data" l_shape.vtp)
set_tests_properties(Python.Distributed.pvbatch.mpi2.predictor PROPERTIES PROCESSORS 2
  ENVIRONMENT "${test_env};ELASTICQUAD_TEST_GLOBAL_PREDICTOR=1")
# One rank's piece is bad: every rank reports the error naming that rank, none hangs, every
# output is empty; with good pieces a seam point moves the same on both ranks. A plain VTK
# script that every rank runs (pvbatch --symmetric).
elasticquad_python_test(Python.Distributed.pvbatch.mpi2.bad_piece
  "${MPIEXEC_EXECUTABLE}" --allow-run-as-root -np 2
  "${PVBATCH_EXECUTABLE}" --symmetric --force-offscreen-rendering
  "${CMAKE_CURRENT_SOURCE_DIR}/TestDistributedBadPiece.py")
set_tests_properties(Python.Distributed.pvbatch.mpi2.bad_piece PROPERTIES PROCESSORS 2
  TIMEOUT 120)
# A rank that fails at any stage (issue 25): every rank reports the same error naming it and
# the stage, every output is empty, no rank waits for another (the filter's test hook,
# ELASTICQUAD_TEST_FAIL, injects the failure on rank 1 and on rank 0 at each stage).
elasticquad_python_test(Python.Distributed.pvbatch.mpi2.failures
  "${MPIEXEC_EXECUTABLE}" --allow-run-as-root -np 2
  "${PVBATCH_EXECUTABLE}" --symmetric --force-offscreen-rendering
  "${CMAKE_CURRENT_SOURCE_DIR}/TestDistributedFailures.py")
set_tests_properties(Python.Distributed.pvbatch.mpi2.failures PROPERTIES PROCESSORS 2
  TIMEOUT 180)
elasticquad_python_test(Python.Distributed.pvserver.mpi2
  bash "${CMAKE_CURRENT_SOURCE_DIR}/run_pvserver_test.sh" "${MPIEXEC_EXECUTABLE}"
  "${PVSERVER_EXECUTABLE}" 2
  "${PVPYTHON_EXECUTABLE}" --force-offscreen-rendering "${distributed_script}" --server @PORT@
  "${PROJECT_SOURCE_DIR}/Data" l_shape.vtp two_holes.vtp)
set_tests_properties(Python.Distributed.pvserver.mpi2 PROPERTIES PROCESSORS 2 RUN_SERIAL ON)
# The paraview GUI connected to `mpiexec -np 2 pvserver`: the filter applied and shown from
# the GUI, its sweeps shared by both ranks, its QualitySummary the serial one. The server has
# no display: --disable-xdisplay-test keeps the GUI from stopping at its modal "server OpenGL
# inadequate" warning (the small mesh is rendered on the client). A server under Xvfb of its
# own instead lost rank 1's X connection in 2 of 7 runs.
elasticquad_python_test(Python.Distributed.paraview-gui.pvserver.mpi2
  bash "${CMAKE_CURRENT_SOURCE_DIR}/run_pvserver_test.sh" "${MPIEXEC_EXECUTABLE}"
  "${PVSERVER_EXECUTABLE}" 2
  bash "${CMAKE_CURRENT_SOURCE_DIR}/run_gui_test.sh" "${XVFB_RUN_EXECUTABLE}"
  "${PARAVIEW_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestDistributedInGUI.py"
  --server-url=cs://localhost:@PORT@)
set_tests_properties(Python.Distributed.paraview-gui.pvserver.mpi2 PROPERTIES PROCESSORS 2
  RUN_SERIAL ON ENVIRONMENT
  "${test_env};SERVER_ARGUMENTS=--disable-xdisplay-test;ELASTICQUAD_TEST_MESH=${PROJECT_SOURCE_DIR}/Data/l_shape.vtp")

# (f) the panel, the result and the help as a new user meets them in the paraview GUI: the
# widgets the GUI builds from the XML (their visibility rules, defaults, labels, plain
# entries), Apply's colouring, the quality table in a spreadsheet view and the help page, on
# a sample and on a gmsh mesh. The GUI's widgets are read with PyQt5 (python3-pyqt5).
elasticquad_python_test(Python.Plugin.paraview-gui.panel
  bash "${CMAKE_CURRENT_SOURCE_DIR}/run_gui_test.sh"
  "${XVFB_RUN_EXECUTABLE}" "${PARAVIEW_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPanelInGUI.py")
set_tests_properties(Python.Plugin.paraview-gui.panel PROPERTIES RUN_SERIAL ON
  FIXTURES_REQUIRED gmsh_meshes ENVIRONMENT
  "${test_env};ELASTICQUAD_TEST_MESH=${PROJECT_SOURCE_DIR}/Data/plate_with_hole.vtp;ELASTICQUAD_GMSH_MESH=${CMAKE_BINARY_DIR}/Testing/Gmsh/meshes/channel_with_groups-binary.msh")
