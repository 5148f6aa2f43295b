# The smoothing core: plain C++17 and Eigen, no VTK, so GoogleTest can test it alone and a
# later distributed or GPU driver can reuse it. One folder per role; includes name the folder
# ("Mesh/QuadMesh.h"). Dependencies run one way, each folder using only those above it:
#   Mesh/       topology (CSR adjacency), geometry, the plane of the mesh, orientation,
#               the boundary as curves
#   Quality/    Oddy distortion, the quality measures of Table 1, the quality stopping rule
#   Elastic/    the paper's springs, ideal diagonals and per-vertex semi-smooth Newton solve
#   Baselines/  the methods of Table 1 the paper compares against
#   Untangle/   the untangling stage SmoothMesh runs first on a tangled input (regularised
#               distortion, per-vertex minimiser, colored sweeps)
#   Solve/      the guard, the per-vertex step of any method, the sweeps, the damping,
#               boundary sliding, the sweeps shared by the ranks of a distributed run
# (Elastic/VertexSolver.cxx and Baselines/VertexStar.cxx call the guard of Solve/Guard.h,
# which reads only Elastic/VertexSprings.h; Baselines/VertexStar.cxx and Untangle/Untangling.cxx
# take their Newton step from the header-only Solve/NewtonStep.h; Untangling.cxx uses
# Solve/'s ParallelFor and vertex colouring, and Solve/Sweeps.cxx calls the stage;
# Quality/StoppingRule takes the header-only Solve/ParallelFor.h and Solve/RankLink.h.)
add_library(ElasticQuadCore STATIC
  Mesh/BoundaryCurves.cxx
  Mesh/LocalSize.cxx
  Mesh/MergePieces.cxx
  Mesh/Orientation.cxx
  Mesh/PlanarFrame.cxx
  Mesh/QuadMesh.cxx
  Quality/OddyDistortion.cxx
  Quality/QualityMeasures.cxx
  Quality/StoppingRule.cxx
  Elastic/IdealDiagonal.cxx
  Elastic/PolynomialRoots.cxx
  Elastic/Springs.cxx
  Elastic/VertexSolver.cxx
  Elastic/VertexSprings.cxx
  Baselines/CornerTriangles.cxx
  Baselines/GiulianiSmoothing.cxx
  Baselines/LaplacianSmoothing.cxx
  Baselines/ProductSmoothing.cxx
  Baselines/SarrateHuertaSmoothing.cxx
  Baselines/VertexStar.cxx
  Solve/BoundarySliding.cxx
  Solve/Guard.cxx
  Solve/OscillationDamping.cxx
  Solve/ParallelFor.cxx
  Solve/ShapePhase.cxx
  Solve/SmoothingMethod.cxx
  Solve/Sweeps.cxx
  Solve/SweepMode.cxx
  Solve/SweepPartition.cxx
  Solve/VertexStep.cxx
  Untangle/RegularisedDistortion.cxx
  Untangle/Untangling.cxx
)
target_include_directories(ElasticQuadCore PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ElasticQuadCore PUBLIC Eigen3::Eigen)
set_target_properties(ElasticQuadCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_features(ElasticQuadCore PUBLIC cxx_std_17)
