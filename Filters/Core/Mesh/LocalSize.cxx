#include "Mesh/LocalSize.h"

namespace ElasticQuad
{
namespace
{
template <typename Point>
std::vector<double> MeanSideLengthOf(const QuadMesh& mesh, const std::vector<Point>& positions)
{
  std::vector<double> length(mesh.NumberOfPoints, 0.0);
  for (Index v = 0; v < mesh.NumberOfPoints; ++v)
  {
    double sum = 0.0;
    for (Index n = mesh.NeighbourOffsets[v]; n < mesh.NeighbourOffsets[v + 1]; ++n)
    {
      sum += (positions[mesh.Neighbours[n]] - positions[v]).norm();
    }
    const Index count = mesh.NumberOfNeighboursOf(v);
    length[v] = count > 0 ? sum / static_cast<double>(count) : 0.0;
  }
  return length;
}
} // namespace

std::vector<double> MeanIncidentSideLength(
  const QuadMesh& mesh, const std::vector<Vector2>& positions)
{
  return MeanSideLengthOf(mesh, positions);
}

std::vector<double> MeanIncidentSideLength(
  const QuadMesh& mesh, const std::vector<Vector3>& points)
{
  return MeanSideLengthOf(mesh, points);
}

std::vector<double> SmoothOverRings(const QuadMesh& mesh, std::vector<double> values, int rings)
{
  std::vector<double> next = values;
  for (int ring = 0; ring < rings; ++ring)
  {
    for (Index v = 0; v < mesh.NumberOfPoints; ++v)
    {
      if (!mesh.IsUsed(v))
      {
        continue;
      }
      double sum = values[v];
      for (Index n = mesh.NeighbourOffsets[v]; n < mesh.NeighbourOffsets[v + 1]; ++n)
      {
        sum += values[mesh.Neighbours[n]];
      }
      next[v] = sum / static_cast<double>(mesh.NumberOfNeighboursOf(v) + 1);
    }
    values.swap(next);
  }
  return values;
}

std::vector<double> MeshLocalSize(
  const QuadMesh& mesh, const std::vector<Vector2>& positions, int rings)
{
  return SmoothOverRings(mesh, MeanIncidentSideLength(mesh, positions), rings);
}

std::vector<double> MeshLocalSize(
  const QuadMesh& mesh, const std::vector<Vector3>& points, int rings)
{
  return SmoothOverRings(mesh, MeanIncidentSideLength(mesh, points), rings);
}
} // namespace ElasticQuad
