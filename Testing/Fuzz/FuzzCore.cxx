// libFuzzer target: arbitrary bytes -> a small mesh (MeshBytes.h) -> the checks the filter
// makes -> the smoother. Any crash, sanitizer report or broken promise is a finding:
// a run never inverts a cell that was valid (the inverted count never rises), never moves
// a boundary or pinned vertex, and never produces a non-finite coordinate.
//
// The checks mirror vtkElasticQuadSmoother::RequestData in the same order (quads only,
// topology, finite used points, finite positive sizes, planarity, orientation), without VTK,
// so one execution takes microseconds.
#include "MeshBytes.h"

#include "Quality/OddyDistortion.h"
#include "Mesh/Orientation.h"
#include "Quality/QualityMeasures.h"
#include "Mesh/QuadMesh.h"
#include "Solve/Sweeps.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

using namespace ElasticQuad;

namespace
{
void Finding(const char* what)
{
  std::fprintf(stderr, "FuzzCore: %s\n", what);
  std::abort();
}

Index InvertedCells(const QuadMesh& mesh, const std::vector<Vector2>& positions)
{
  Index count = 0;
  for (const Quad& quad : mesh.Quads)
  {
    count += IsInvertedQuad(QuadCorners(positions, quad)) ? 1 : 0;
  }
  return count;
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const ElasticQuadFuzz::DecodedMesh decoded = ElasticQuadFuzz::DecodeMesh(data, size);
  const Index numberOfPoints = static_cast<Index>(decoded.Points.size());
  std::vector<Quad> quads;
  for (const std::vector<Index>& cell : decoded.Cells)
  {
    if (cell.size() != 4)
    {
      return 0; // the filter: "only quads are accepted"
    }
    quads.push_back({ cell[0], cell[1], cell[2], cell[3] });
  }
  if (quads.empty() || decoded.Sizes.size() != decoded.Points.size())
  {
    return 0; // empty: passed through; wrong size count: rejected
  }
  QuadMeshOrError built = BuildQuadMesh(numberOfPoints, quads);
  if (!built.Error.empty())
  {
    return 0;
  }
  for (Index v = 0; v < numberOfPoints; ++v)
  {
    if (built.Mesh.IsUsed(v) &&
      !(decoded.Points[v].allFinite() && std::isfinite(decoded.Sizes[v]) && decoded.Sizes[v] > 0))
    {
      return 0;
    }
  }
  const PlanarFrameOrError frame = FitPlanarFrame(decoded.Points, quads);
  if (!frame.Error.empty())
  {
    return 0;
  }
  std::vector<Vector2> positions(numberOfPoints, Vector2::Zero());
  for (Index v = 0; v < numberOfPoints; ++v)
  {
    if (built.Mesh.IsUsed(v))
    {
      positions[v] = frame.Frame.ToPlane(decoded.Points[v]);
    }
  }
  const OrientationResult orientation = OrientQuadsCounterClockwise(built.Mesh, positions);
  if (!orientation.Error.empty())
  {
    return 0;
  }
  const QuadMesh& mesh = built.Mesh;
  const QuadMeshOrError rebuilt = BuildQuadMesh(numberOfPoints, mesh.Quads);
  if (!rebuilt.Error.empty() || rebuilt.Mesh.VertexQuads != mesh.VertexQuads ||
    rebuilt.Mesh.VertexQuadCorners != mesh.VertexQuadCorners)
  {
    Finding("re-orienting left a mesh that BuildQuadMesh would not build from its quads");
  }

  SmoothingSettings settings;
  settings.Method = decoded.Method;
  settings.Mode = decoded.Mode;
  settings.MaximumSweeps = decoded.MaximumSweeps;
  const std::vector<std::uint8_t> movable = MovableVertices(mesh, decoded.Pinned);
  const std::vector<Vector2> before = positions;
  const Index invertedBefore = InvertedCells(mesh, positions);
  SummarizeQuality(mesh, positions, decoded.Sizes);
  SmoothMesh(mesh, decoded.Sizes, movable, settings, SerialFor, nullptr, positions);
  for (Index v = 0; v < numberOfPoints; ++v)
  {
    if (!movable[v] && !(positions[v].x() == before[v].x() && positions[v].y() == before[v].y()))
    {
      Finding("a boundary, pinned or unused vertex moved");
    }
    if (!positions[v].allFinite())
    {
      Finding("a coordinate became non-finite");
    }
  }
  if (InvertedCells(mesh, positions) > invertedBefore)
  {
    Finding("the number of inverted cells rose");
  }
  MeasureCells(mesh, positions, decoded.Sizes);
  SummarizeQuality(mesh, positions, decoded.Sizes);
  return 0;
}
