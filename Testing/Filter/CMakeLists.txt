# VTK-level tests of vtkElasticQuadSmoother: the sample meshes, vtkMeshQuality cross-checks,
# bad input, threads, orientation, planes, abort.
add_executable(ElasticQuadFilterTests
  FilterTestUtilities.cxx
  TestBadInput.cxx
  TestFilterMethods.cxx
  TestUnusualInput.cxx
  TestFilterOnSampleMeshes.cxx
  TestFilterSettings.cxx
  TestGmshInput.cxx
  TestUntangling.cxx)
target_link_libraries(ElasticQuadFilterTests PRIVATE
  ElasticQuad::Smoothing
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersGeometry VTK::FiltersVerdict VTK::IOLegacy
  VTK::IOXML
  GTest::gtest_main)
target_compile_definitions(ElasticQuadFilterTests PRIVATE
  ELASTICQUAD_DATA_DIR="${PROJECT_SOURCE_DIR}/Data")
vtk_module_autoinit(TARGETS ElasticQuadFilterTests
  MODULES ElasticQuad::Smoothing VTK::CommonCore VTK::FiltersGeometry VTK::FiltersVerdict
  VTK::IOLegacy VTK::IOXML)
include(GoogleTest)
gtest_discover_tests(ElasticQuadFilterTests TEST_PREFIX "filter." DISCOVERY_TIMEOUT 60)
