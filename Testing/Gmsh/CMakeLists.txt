# gmsh's .msh in and out (vtkGmshReader, vtkGmshWriter), on real gmsh output: a fixture runs
# Debian's gmsh CLI on Data/l_shape.geo and channel_with_groups.geo (physical curves and a
# physical surface), ASCII and binary MSH 4.1, into the build tree; the tests read, smooth
# and write them back.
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
target_compile_definitions(ElasticQuadGmshTests PRIVATE ELASTICQUAD_GMSH_DIR="${gmsh_dir}")
vtk_module_autoinit(TARGETS ElasticQuadGmshTests
  MODULES ElasticQuad::IOGmsh ElasticQuad::Smoothing VTK::CommonCore)
include(GoogleTest)
gtest_discover_tests(ElasticQuadGmshTests TEST_PREFIX "gmsh." DISCOVERY_TIMEOUT 60
  PROPERTIES FIXTURES_REQUIRED gmsh_meshes LABELS gmsh)
