#include "Mesh/BoundaryCurves.h"

#include <algorithm>
#include <cmath>

namespace ElasticQuad
{
namespace
{
// The number of cells with the side a - b: quads and triangles, either direction (a quad side
// beside a triangle is no boundary, though one quad has it).
int CellsWithSide(const QuadMesh& mesh, Index a, Index b)
{
  int count = 0;
  for (Index n = mesh.VertexQuadOffsets[a]; n < mesh.VertexQuadOffsets[a + 1]; ++n)
  {
    const Quad& quad = mesh.Quads[mesh.VertexQuads[n]];
    const int corner = mesh.VertexQuadCorners[n];
    count += (quad[(corner + 1) % 4] == b || quad[(corner + 3) % 4] == b) ? 1 : 0;
  }
  for (Index n = mesh.VertexTriangleOffsets[a]; n < mesh.VertexTriangleOffsets[a + 1]; ++n)
  {
    const Triangle& triangle = mesh.Triangles[mesh.VertexTriangles[n]];
    const int corner = mesh.VertexTriangleCorners[n];
    count += (triangle[(corner + 1) % 3] == b || triangle[(corner + 2) % 3] == b) ? 1 : 0;
  }
  return count;
}

// Marks `slot` with `value`, or with -1 (ambiguous) if it was set already.
void Link(Index& slot, Index value, std::vector<std::uint8_t>& seen, Index v)
{
  slot = seen[v] ? -1 : value;
  seen[v] = 1;
}
} // namespace

BoundaryLinks LinkBoundary(const QuadMesh& mesh)
{
  BoundaryLinks links;
  links.Next.assign(mesh.NumberOfPoints, -1);
  links.Previous.assign(mesh.NumberOfPoints, -1);
  std::vector<std::uint8_t> hasNext(mesh.NumberOfPoints, 0);
  std::vector<std::uint8_t> hasPrevious(mesh.NumberOfPoints, 0);
  for (const Quad& quad : mesh.Quads)
  {
    for (int i = 0; i < 4; ++i)
    {
      const Index a = quad[i];
      const Index b = quad[(i + 1) % 4];
      // With the quad on its left, a boundary side runs a -> b round the boundary.
      if (mesh.OnBoundary[a] && mesh.OnBoundary[b] && CellsWithSide(mesh, a, b) == 1)
      {
        Link(links.Next[a], b, hasNext, a);
        Link(links.Previous[b], a, hasPrevious, b);
      }
    }
  }
  return links;
}

double TurningAngleDegrees(
  const BoundaryLinks& links, const std::vector<Vector2>& positions, Index v)
{
  const Vector2 arriving = positions[v] - positions[links.Previous[v]];
  const Vector2 leaving = positions[links.Next[v]] - positions[v];
  return std::atan2(std::abs(Cross(arriving, leaving)), arriving.dot(leaving)) * 180.0 / M_PI;
}

Vector2 BoundaryCurve::PointAt(double s) const
{
  const std::size_t last = this->Points.size() - 1;
  if (s <= this->ArcLength.front())
  {
    return this->Points.front();
  }
  if (s >= this->ArcLength[last])
  {
    return this->Points[last];
  }
  // The segment [i, i + 1] with ArcLength[i] <= s < ArcLength[i + 1].
  const std::size_t i = std::upper_bound(this->ArcLength.begin(), this->ArcLength.end(), s) -
    this->ArcLength.begin() - 1;
  const double length = this->ArcLength[i + 1] - this->ArcLength[i];
  const double t = length > 0.0 ? (s - this->ArcLength[i]) / length : 0.0;
  return this->Points[i] + t * (this->Points[i + 1] - this->Points[i]);
}

double BoundaryCurve::NearestArcLength(const Vector2& target, double from, double to) const
{
  std::size_t i = std::upper_bound(this->ArcLength.begin(), this->ArcLength.end(), from) -
    this->ArcLength.begin();
  i = i == 0 ? 0 : i - 1;
  double best = from;
  double bestDistance = (this->PointAt(from) - target).squaredNorm();
  for (; i + 1 < this->Points.size() && this->ArcLength[i] < to; ++i)
  {
    const Vector2 a = this->Points[i];
    const Vector2 segment = this->Points[i + 1] - a;
    const double length = this->ArcLength[i + 1] - this->ArcLength[i];
    const double squared = segment.squaredNorm();
    const double t =
      squared > 0.0 ? std::clamp((target - a).dot(segment) / squared, 0.0, 1.0) : 0.0;
    const double s = std::clamp(this->ArcLength[i] + t * length, from, to);
    const double distance = (this->PointAt(s) - target).squaredNorm();
    if (distance < bestDistance)
    {
      best = s;
      bestDistance = distance;
    }
  }
  return best;
}
} // namespace ElasticQuad
