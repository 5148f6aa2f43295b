# The smoothing core: plain C++17 and Eigen, no VTK, so GoogleTest can test it alone and a
# later distributed or GPU driver can reuse it.
add_library(ElasticQuadCore STATIC
  CornerTriangles.cxx
  GiulianiSmoothing.cxx
  IdealDiagonal.cxx
  LaplacianSmoothing.cxx
  OddyDistortion.cxx
  OscillationDamping.cxx
  Orientation.cxx
  PlanarFrame.cxx
  PolynomialRoots.cxx
  ProductSmoothing.cxx
  QualityMeasures.cxx
  QuadMesh.cxx
  SarrateHuertaSmoothing.cxx
  SmoothingMethod.cxx
  Springs.cxx
  StoppingRule.cxx
  Sweeps.cxx
  VertexSolver.cxx
  VertexStar.cxx
  VertexStep.cxx
)
target_include_directories(ElasticQuadCore PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ElasticQuadCore PUBLIC Eigen3::Eigen)
set_target_properties(ElasticQuadCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_features(ElasticQuadCore PUBLIC cxx_std_17)
