# The benchmark programs, on the graded meshes of Testing/Meshes (ElasticQuadGradedMesh), when
# Google Benchmark (Debian's libbenchmark-dev) is found. Not registered with ctest:
# scripts/benchmarks/benchmark.sh runs them and writes BENCHMARKS.md.

# The communication of shared sweeps for 2-64 ranks, counted from the partition (BENCHMARKS.md,
# "Distributed"); core only.
add_executable(ElasticQuadPartitionModel PartitionModel.cxx)
target_link_libraries(ElasticQuadPartitionModel PRIVATE ElasticQuadGradedMesh ElasticQuadCore)

find_package(benchmark QUIET)
if (NOT benchmark_FOUND)
  message(STATUS "Google Benchmark not found (libbenchmark-dev): the benchmarks are not built")
  return()
endif ()

# The cases shared by the benchmark program and the memory driver.
add_library(ElasticQuadBenchmarkCases STATIC BenchmarkCases.cxx ConvergenceRun.cxx)
target_include_directories(ElasticQuadBenchmarkCases PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ElasticQuadBenchmarkCases PUBLIC
  ElasticQuadGradedMesh ElasticQuadCore VTK::CommonCore VTK::CommonDataModel)

add_executable(ElasticQuadBenchmarks SmoothingBenchmarks.cxx)
target_link_libraries(ElasticQuadBenchmarks PRIVATE
  ElasticQuadBenchmarkCases ElasticQuad::Smoothing VTK::FiltersCore benchmark::benchmark)

add_executable(ElasticQuadPeakMemory PeakMemory.cxx)
target_link_libraries(ElasticQuadPeakMemory PRIVATE ElasticQuadBenchmarkCases ElasticQuad::Smoothing)

# One benchmark mesh as a .vtp file, for quadsmooth and ParaView (BENCHMARKS.md, default run).
add_executable(ElasticQuadWriteMesh WriteBenchmarkMesh.cxx)
target_link_libraries(ElasticQuadWriteMesh PRIVATE ElasticQuadBenchmarkCases VTK::IOXML)

vtk_module_autoinit(TARGETS ElasticQuadBenchmarks ElasticQuadPeakMemory
  MODULES ElasticQuad::Smoothing VTK::CommonCore VTK::FiltersCore)
vtk_module_autoinit(TARGETS ElasticQuadWriteMesh MODULES VTK::CommonCore VTK::IOXML)
