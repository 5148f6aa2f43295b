# The graded test meshes (no VTK): a generator the core tests, the benchmarks and
# ElasticQuadWriteMesh share, with its own GoogleTest suite.
add_library(ElasticQuadGradedMesh STATIC GradedQuadMesh.cxx)
target_include_directories(ElasticQuadGradedMesh PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ElasticQuadGradedMesh PUBLIC ElasticQuadCore)

if (NOT TARGET GTest::gtest_main)
  return()
endif ()
find_package(Threads REQUIRED)
# TestMeshes: the core tests' mesh checks (BuildMeshOrFail), compiled in.
add_executable(ElasticQuadGradedMeshTests GradedQuadMeshTest.cxx
  ${PROJECT_SOURCE_DIR}/Testing/Core/TestMeshes.cxx)
target_include_directories(ElasticQuadGradedMeshTests PRIVATE ${PROJECT_SOURCE_DIR}/Testing/Core)
target_link_libraries(ElasticQuadGradedMeshTests PRIVATE ElasticQuadGradedMesh
  GTest::gtest_main Threads::Threads)
include(GoogleTest)
gtest_discover_tests(ElasticQuadGradedMeshTests
  DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS "core")
