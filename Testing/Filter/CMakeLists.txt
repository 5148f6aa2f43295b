# VTK-level tests of vtkElasticQuadSmoother: the sample meshes, vtkMeshQuality cross-checks,
# bad input, threads, orientation, planes, abort.
add_executable(ElasticQuadFilterTests
  FilterTestUtilities.cxx
  TestBadInput.cxx
  TestExceptionBarrier.cxx
  TestFilterMethods.cxx
  TestUnusualInput.cxx
  TestFilterOnSampleMeshes.cxx
  TestFilterSettings.cxx)
target_link_libraries(ElasticQuadFilterTests PRIVATE
  ElasticQuad::Smoothing
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersVerdict VTK::IOXML
  GTest::gtest_main)
# ElasticQuadSMPFor.h, the module's internal SMP adapter, is tested directly.
target_include_directories(ElasticQuadFilterTests PRIVATE
  "${PROJECT_SOURCE_DIR}/Filters/Smoothing")
target_compile_definitions(ElasticQuadFilterTests PRIVATE
  ELASTICQUAD_DATA_DIR="${PROJECT_SOURCE_DIR}/Data")
vtk_module_autoinit(TARGETS ElasticQuadFilterTests
  MODULES ElasticQuad::Smoothing VTK::CommonCore VTK::FiltersVerdict VTK::IOXML)
include(GoogleTest)
gtest_discover_tests(ElasticQuadFilterTests TEST_PREFIX "filter." DISCOVERY_TIMEOUT 60)
