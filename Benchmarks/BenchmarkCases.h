// The benchmark meshes at the four sizes, built once per process and shared by every
// benchmark: the generator's flat arrays, the core's topology, and the same mesh as
// vtkPolyData (double points, quads, point array "size") for the VTK filters.
#ifndef ElasticQuad_BenchmarkCases_h
#define ElasticQuad_BenchmarkCases_h

#include "GradedQuadMesh.h"
#include "Mesh/QuadMesh.h"
#include "Solve/Sweeps.h"

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <string>
#include <vector>

namespace ElasticQuadBenchmark
{
// The generator lives with the test meshes (Testing/Meshes), which the benchmarks share.
using ElasticQuadMeshes::GradedQuadMesh;
using ElasticQuadMeshes::GradedQuadMeshOptions;
using ElasticQuadMeshes::MakeGradedQuadMesh;

/// "1e4", "1e5", "1e6", "4e6" and their target vertex counts.
struct SizeName
{
  const char* Name;
  ElasticQuad::Index Vertices;
};
const std::vector<SizeName>& BenchmarkSizes();

struct BenchmarkCase
{
  GradedQuadMesh Geometry;
  ElasticQuad::QuadMesh Topology;
  std::vector<std::uint8_t> Movable;
  vtkSmartPointer<vtkPolyData> PolyData;
};

/// The case of that size, generated on first use (seed fixed, so every run sees one mesh).
const BenchmarkCase& GetBenchmarkCase(const SizeName& size);

/// The same mesh as vtkPolyData.
vtkSmartPointer<vtkPolyData> ToPolyData(const GradedQuadMesh& mesh);

/// Bytes of the input mesh itself: points + connectivity + offsets + size array.
std::size_t InputMeshBytes(vtkPolyData* mesh);

/// A ParallelFor over vtkSMPTools (as the filter does); the caller sets the thread count
/// with vtkSMPTools::LocalScope.
ElasticQuad::ParallelFor SMPParallelFor();

/// The thread counts benchmarked: 1 and every core (one entry on a single-core machine).
std::vector<int> ThreadCounts();
} // namespace ElasticQuadBenchmark

#endif
