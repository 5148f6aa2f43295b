#include "Mesh/SurfaceFeatures.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace ElasticQuad
{
namespace
{
constexpr double RadiansPerDegree = 0.017453292519943295769236907684886;

bool DegenerateTriangle(const Vector3& a, const Vector3& b, const Vector3& c)
{
  const double longest =
    std::max({ (b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm() });
  return !(0.5 * (b - a).cross(c - a).norm() > 1e-12 * longest);
}

// The cells at edge a-b (quads first, then triangles, numbered as cells), at most two.
int CellsAtEdge(const QuadMesh& mesh, Index a, Index b, std::array<std::size_t, 2>& cells)
{
  int found = 0;
  const auto hasEdge = [&](const auto& cell) {
    const std::size_t n = cell.size();
    for (std::size_t i = 0; i < n; ++i)
    {
      const Index x = cell[i];
      const Index y = cell[(i + 1) % n];
      if ((x == a && y == b) || (x == b && y == a))
      {
        return true;
      }
    }
    return false;
  };
  for (Index n = mesh.VertexQuadOffsets[a]; n < mesh.VertexQuadOffsets[a + 1] && found < 2; ++n)
  {
    if (hasEdge(mesh.Quads[mesh.VertexQuads[n]]))
    {
      cells[found++] = static_cast<std::size_t>(mesh.VertexQuads[n]);
    }
  }
  for (Index n = mesh.VertexTriangleOffsets[a]; n < mesh.VertexTriangleOffsets[a + 1] && found < 2;
       ++n)
  {
    if (hasEdge(mesh.Triangles[mesh.VertexTriangles[n]]))
    {
      cells[found++] = mesh.Quads.size() + static_cast<std::size_t>(mesh.VertexTriangles[n]);
    }
  }
  return found;
}
} // namespace

Vector3 QuadNormal(const std::vector<Vector3>& points, const Quad& quad)
{
  return (points[quad[2]] - points[quad[0]]).cross(points[quad[3]] - points[quad[1]]);
}

Vector3 TriangleNormal(const std::vector<Vector3>& points, const Triangle& triangle)
{
  return (points[triangle[1]] - points[triangle[0]]).cross(points[triangle[2]] - points[triangle[0]]);
}

std::string DegenerateCellError(const std::vector<Vector3>& points, const QuadMesh& mesh)
{
  for (std::size_t q = 0; q < mesh.Quads.size(); ++q)
  {
    const Quad& quad = mesh.Quads[q];
    const Vector3 centroid =
      0.25 * (points[quad[0]] + points[quad[1]] + points[quad[2]] + points[quad[3]]);
    for (int i = 0; i < 4; ++i)
    {
      if (DegenerateTriangle(points[quad[i]], points[quad[(i + 1) % 4]], centroid))
      {
        return "cell " + std::to_string(q) +
          " is degenerate: it has no area (two corners at one point, or its corners on a line)";
      }
    }
  }
  for (std::size_t t = 0; t < mesh.Triangles.size(); ++t)
  {
    const Triangle& triangle = mesh.Triangles[t];
    if (DegenerateTriangle(points[triangle[0]], points[triangle[1]], points[triangle[2]]))
    {
      return "cell " + std::to_string(mesh.Quads.size() + t) +
        " is degenerate: it has no area (two corners at one point, or its corners on a line)";
    }
  }
  return {};
}

SurfaceFeatures FindSurfaceFeatures(
  const std::vector<Vector3>& points, const QuadMesh& mesh, double featureAngle)
{
  SurfaceFeatures features;
  features.Kind.assign(mesh.NumberOfPoints, FeatureKind::None);
  const double cosine = std::cos(featureAngle * RadiansPerDegree);
  const auto normalOf = [&](std::size_t cell) -> Vector3 {
    return cell < mesh.Quads.size()
      ? QuadNormal(points, mesh.Quads[cell])
      : TriangleNormal(points, mesh.Triangles[cell - mesh.Quads.size()]);
  };
  std::vector<int> count(mesh.NumberOfPoints, 0);
  ForEachEdge(mesh, [&](Index a, Index b) {
    std::array<std::size_t, 2> cells{};
    if (CellsAtEdge(mesh, a, b, cells) != 2)
    {
      return; // the boundary is not a feature: it has rules of its own
    }
    const Vector3 first = normalOf(cells[0]).normalized();
    const Vector3 second = normalOf(cells[1]).normalized();
    if (first.dot(second) < cosine)
    {
      features.Edges.emplace_back(a, b);
      ++count[a];
      ++count[b];
    }
  });
  for (Index v = 0; v < mesh.NumberOfPoints; ++v)
  {
    if (count[v] == 0)
    {
      continue;
    }
    features.Kind[v] =
      count[v] == 2 && !mesh.OnBoundary[v] ? FeatureKind::Curve : FeatureKind::Corner;
  }
  return features;
}
} // namespace ElasticQuad
