# VTK-level tests of vtkElasticQuadSmoother: the sample meshes, vtkMeshQuality cross-checks,
# bad input, threads, orientation, planes, abort, the output ports.
add_executable(ElasticQuadFilterTests
  FilterTestUtilities.cxx
  TestBadInput.cxx
  TestExceptionBarrier.cxx
  TestFilterMethods.cxx
  TestUnusualInput.cxx
  TestFilterOnSampleMeshes.cxx
  TestFilterSettings.cxx
  TestInputOrder.cxx
  TestOutputPorts.cxx
  TestGmshInput.cxx
  TestSettingRanges.cxx
  TestPieceInput.cxx
  TestSMPBackend.cxx
  TestSurfaceInput.cxx
  TestUntangling.cxx)
target_link_libraries(ElasticQuadFilterTests PRIVATE
  ElasticQuad::Smoothing
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersGeometry VTK::FiltersVerdict VTK::IOLegacy
  VTK::IOXML
  GTest::gtest_main)
# ElasticQuadSMPFor.h, the module's internal SMP adapter, and PieceInput.h, its reading of a
# rank's piece (exported by the library), are tested directly; PieceInput.h names the core's
# MeshPiece (headers only: the core is linked into the module, not here).
target_include_directories(ElasticQuadFilterTests PRIVATE
  "${PROJECT_SOURCE_DIR}/Filters/Smoothing" "${PROJECT_SOURCE_DIR}/Filters/Core")
target_link_libraries(ElasticQuadFilterTests PRIVATE Eigen3::Eigen)
# GoogleTest and the VTK headers most test files use, parsed once.
target_precompile_headers(ElasticQuadFilterTests PRIVATE
  <gtest/gtest.h> <vtkCellArray.h> <vtkCellData.h> <vtkDataArray.h> <vtkNew.h> <vtkPointData.h>
  <vtkPoints.h> <vtkPolyData.h> <algorithm> <cmath> <string> <vector>)
target_compile_definitions(ElasticQuadFilterTests PRIVATE
  ELASTICQUAD_DATA_DIR="${PROJECT_SOURCE_DIR}/Data")
vtk_module_autoinit(TARGETS ElasticQuadFilterTests
  MODULES ElasticQuad::Smoothing VTK::CommonCore VTK::FiltersGeometry VTK::FiltersVerdict
  VTK::IOLegacy VTK::IOXML)
include(GoogleTest)
gtest_discover_tests(ElasticQuadFilterTests TEST_PREFIX "filter." DISCOVERY_TIMEOUT 60)

# The SMP backend the smoothing runs on, with the user's choice set in the environment
# before the program starts (TestSMPBackend.cxx), and with none.
add_test(NAME filter.SMPBackend.Sequential
  COMMAND ElasticQuadFilterTests --gtest_filter=SMPBackend.*)
set_tests_properties(filter.SMPBackend.Sequential PROPERTIES
  ENVIRONMENT "VTK_SMP_BACKEND_IN_USE=Sequential")
add_test(NAME filter.SMPBackend.Unset
  COMMAND ElasticQuadFilterTests --gtest_filter=SMPBackend.*)
set_tests_properties(filter.SMPBackend.Unset PROPERTIES
  ENVIRONMENT_MODIFICATION "VTK_SMP_BACKEND_IN_USE=unset:")
