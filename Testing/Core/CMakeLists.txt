# GoogleTest suite of the smoothing core (Filters/Core): every formula against an
# independent computation (closed forms, finite differences, brute-force scans).
# Expects the including project to have run find_package(GTest) and enable_testing(), and
# to define the ElasticQuadCore target.
find_package(Threads REQUIRED)

add_executable(ElasticQuadCoreTests
  TestMeshes.cxx
  BaselineObjectivesTest.cxx
  BaselineSweepsTest.cxx
  BoundarySlidingTest.cxx
  EscapeTangles.cxx
  GlobalPredictorTest.cxx
  IdealDiagonalTest.cxx
  LocalSizeTest.cxx
  MergePiecesTest.cxx
  OddyDistortionTest.cxx
  OscillationDampingTest.cxx
  OrientationTest.cxx
  PieceSmoothingTest.cxx
  PlanarFrameTest.cxx
  PolynomialRootsTest.cxx
  PropertyTest.cxx
  QualityMeasuresTest.cxx
  QuadMeshTest.cxx
  RandomMeshes.cxx
  ShapePhaseTest.cxx
  SharedSweepsTest.cxx
  StageProgressTest.cxx
  SpringsTest.cxx
  StoppingRuleTest.cxx
  SurfaceGeometryTest.cxx
  SurfaceMeshes.cxx
  SurfaceSweepsTest.cxx
  SweepsTest.cxx
  SweepReferenceTest.cxx
  TriangleTest.cxx
  UntangleTest.cxx
  VertexSolverTest.cxx
)
# ElasticQuadGradedMesh (Testing/Meshes): the graded meshes some tests run on.
target_link_libraries(ElasticQuadCoreTests PRIVATE ElasticQuadCore ElasticQuadGradedMesh GTest::gtest_main Threads::Threads)
target_compile_features(ElasticQuadCoreTests PRIVATE cxx_std_17)
# Every test file parses GoogleTest and Eigen: once, precompiled, instead of in each of them.
target_precompile_headers(ElasticQuadCoreTests PRIVATE
  <gtest/gtest.h> <Eigen/Core> <Eigen/Eigenvalues> <Eigen/LU>
  <algorithm> <cmath> <functional> <map> <random> <string> <thread> <vector>)

include(GoogleTest)
# One ctest test per TEST(); the random tests honour ELASTICQUAD_TEST_SEED.
gtest_discover_tests(ElasticQuadCoreTests
  DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS "core"
)

# The rooms of the core stack: no include points up, no VTK header (CheckRoomLayering.cmake).
add_test(NAME Core.RoomLayering
  COMMAND ${CMAKE_COMMAND} "-DCORE_DIR=${PROJECT_SOURCE_DIR}/Filters/Core"
          "-DROOMS=${ELASTICQUAD_CORE_ROOMS}"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/CheckRoomLayering.cmake")
set_tests_properties(Core.RoomLayering PROPERTIES LABELS "core")
