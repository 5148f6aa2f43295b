# gmsh's .msh in and out (vtkGmshReader, vtkGmshWriter), on real gmsh output: a fixture runs
# Debian's gmsh CLI on Data/l_shape.geo, channel_with_groups.geo (physical curves and a
# physical surface) and quad_dominant.geo (triangles among the quads), ASCII and binary MSH
# 4.1, into the build tree; the tests read, smooth and write them back.
find_program(GMSH_EXECUTABLE gmsh)
if (NOT GMSH_EXECUTABLE)
  message(FATAL_ERROR "gmsh not found: run scripts/install-deps.sh")
endif ()
set(gmsh_dir "${CMAKE_CURRENT_BINARY_DIR}/meshes")
add_test(NAME gmsh.make_meshes
  COMMAND "${CMAKE_COMMAND}" -DGMSH=${GMSH_EXECUTABLE} -DDATA=${PROJECT_SOURCE_DIR}/Data
          -DOUT=${gmsh_dir} -P "${CMAKE_CURRENT_SOURCE_DIR}/MakeMeshes.cmake")
set_tests_properties(gmsh.make_meshes PROPERTIES FIXTURES_SETUP gmsh_meshes LABELS gmsh)

add_executable(ElasticQuadGmshTests TestGmshFiles.cxx)
target_link_libraries(ElasticQuadGmshTests PRIVATE
  ElasticQuad::IOGmsh ElasticQuad::Smoothing
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersGeometry
  GTest::gtest_main)
target_include_directories(ElasticQuadGmshTests PRIVATE "${GMSH_INCLUDE_DIR}")
target_link_libraries(ElasticQuadGmshTests PRIVATE "${GMSH_LIBRARY}")
target_compile_definitions(ElasticQuadGmshTests PRIVATE ELASTICQUAD_GMSH_DIR="${gmsh_dir}"
  ELASTICQUAD_DATA_DIR="${PROJECT_SOURCE_DIR}/Data")
vtk_module_autoinit(TARGETS ElasticQuadGmshTests
  MODULES ElasticQuad::IOGmsh ElasticQuad::Smoothing VTK::CommonCore)
include(GoogleTest)
gtest_discover_tests(ElasticQuadGmshTests TEST_PREFIX "gmsh." DISCOVERY_TIMEOUT 60
  PROPERTIES FIXTURES_REQUIRED gmsh_meshes LABELS gmsh)

# quadsmooth in.msh out.msh with no option (no size array in a .msh: the mesh's own size),
# and the written .msh read back; a .msh output from a non-.msh input is a usage error.
set(msh "${gmsh_dir}/channel_with_groups-binary.msh")
set(out "${CMAKE_CURRENT_BINARY_DIR}/cli")
add_test(NAME gmsh.quadsmooth_msh_to_msh
  COMMAND sh -c "mkdir -p '${out}' && rm -f '${out}/out.msh' && \"$0\" '${msh}' '${out}/out.msh' -q \
    && \"$0\" '${out}/out.msh' '${out}/again.vtp' -q" "$<TARGET_FILE:quadsmooth>")
add_test(NAME gmsh.quadsmooth_msh_needs_a_msh_input
  COMMAND sh -c "\"$0\" '${PROJECT_SOURCE_DIR}/Data/l_shape.vtp' '${out}/no.msh' 2>&1; test $? -eq 2" "$<TARGET_FILE:quadsmooth>")
# A .msh gmsh cannot parse (a node line garbled): gmsh's own words, once, and what to do.
add_test(NAME gmsh.quadsmooth_corrupt_msh
  COMMAND sh -c "mkdir -p '${out}' && sed 's/^[$]Nodes$/$Nodes\\nnot a node line/' '${gmsh_dir}/l_shape-ascii.msh' > '${out}/garbled.msh' \
    && \"$0\" '${out}/garbled.msh' '${out}/never.msh' 2>&1; test $? -eq 1 && test ! -e '${out}/never.msh' && echo 'exit 1, nothing written'" "$<TARGET_FILE:quadsmooth>")
set_tests_properties(gmsh.quadsmooth_corrupt_msh PROPERTIES FIXTURES_REQUIRED gmsh_meshes LABELS gmsh
  PASS_REGULAR_EXPRESSION "quadsmooth: error: cannot read input '[^']*garbled[.]msh': gmsh: Could not read nodes [(]the file is damaged or not a mesh gmsh can read: 'gmsh -check [^']*garbled[.]msh' says more. export the mesh from gmsh again[)]\nexit 1, nothing written")
# --slide-boundary on a .msh: the reader's GmshGeometricPoint (the ends of gmsh's curves)
# becomes the Fixed Points mask, as the metrics record.
add_test(NAME gmsh.quadsmooth_slide_boundary
  COMMAND sh -c "mkdir -p '${out}' && \"$0\" '${msh}' '${out}/slid.msh' --slide-boundary --metrics '${out}/slid.json' -q \
    && grep -q '\"fixed_array\": \"GmshGeometricPoint\"' '${out}/slid.json' \
    && grep -q '\"boundary_sliding\": true' '${out}/slid.json'" "$<TARGET_FILE:quadsmooth>")
set_tests_properties(gmsh.quadsmooth_slide_boundary PROPERTIES FIXTURES_REQUIRED gmsh_meshes LABELS gmsh)
set_tests_properties(gmsh.quadsmooth_msh_to_msh gmsh.quadsmooth_msh_needs_a_msh_input PROPERTIES
  FIXTURES_REQUIRED gmsh_meshes LABELS gmsh)
set_tests_properties(gmsh.quadsmooth_msh_needs_a_msh_input PROPERTIES
  PASS_REGULAR_EXPRESSION "output '[^']*no[.]msh' is a [.]msh, which is written back into the input's [.]msh structure: the input must be a [.]msh too")

# gmsh's legacy .vtk with every element saved (point, line and quad cells; Data/README.md)
# through quadsmooth: the vertex and line cells pass through, the mesh's own size is used.
add_test(NAME gmsh.quadsmooth_save_all_vtk
  COMMAND sh -c "mkdir -p '${out}' && \"$0\" '${PROJECT_SOURCE_DIR}/Data/gmsh/l_shape_save_all.vtk' '${out}/save_all.vtp'" "$<TARGET_FILE:quadsmooth>")
set_tests_properties(gmsh.quadsmooth_save_all_vtk PROPERTIES LABELS gmsh
  PASS_REGULAR_EXPRESSION "l_shape_save_all[.]vtk -> [^\n]*save_all[.]vtp [(]1627 points, 1546 quads[)]")

# docs/gmsh.md's walkthrough without its figure (scripts/figures/gmsh-walkthrough.sh --no-figure):
# Data/walkthrough_bracket.geo -> gmsh -> quadsmooth in.msh out.msh -> gmsh -check and -save
# read it back; the physical groups kept, p99 Oddy improved, nothing inverted. The two tests
# after it make the script's checks fail on purpose (no sweep; a .geo without physical
# groups), so a check that cannot fail would show.
set(walkthrough "${PROJECT_SOURCE_DIR}/scripts/figures/gmsh-walkthrough.sh")
set(walkthrough_env "QUADSMOOTH=$<TARGET_FILE:quadsmooth>" "GMSH=${GMSH_EXECUTABLE}"
    "PYTHON=${Python3_EXECUTABLE}")
add_test(NAME gmsh.walkthrough COMMAND bash "${walkthrough}" --no-figure)
add_test(NAME gmsh.walkthrough_fails_without_improvement
  COMMAND sh -c "out=$(QUADSMOOTH_OPTIONS='--max-sweeps 0' bash \"$0\" --no-figure 2>&1); status=$?; \
    echo \"$out\"; test $status -eq 1 && echo \"$out\" | grep -q 'check failed: p99 Oddy distortion did not improve'"
    "${walkthrough}")
set(nogroups "${CMAKE_CURRENT_BINARY_DIR}/walkthrough_no_groups.geo")
add_test(NAME gmsh.walkthrough_fails_without_groups
  COMMAND sh -c "sed '/^Physical/d' '${PROJECT_SOURCE_DIR}/Data/walkthrough_bracket.geo' > '${nogroups}' && \
    out=$(bash \"$0\" --no-figure --geo '${nogroups}' 2>&1); status=$?; \
    echo \"$out\"; test $status -eq 1 && echo \"$out\" | grep -q 'check failed: in.msh has no physical groups'"
    "${walkthrough}")
set_tests_properties(gmsh.walkthrough gmsh.walkthrough_fails_without_improvement
  gmsh.walkthrough_fails_without_groups PROPERTIES
  ENVIRONMENT "${walkthrough_env}" LABELS gmsh TIMEOUT 300)
