#include "Elastic/VertexSprings.h"

#include "Elastic/IdealDiagonal.h"
#include "Quality/OddyDistortion.h"

#include <cmath>

namespace ElasticQuad
{
namespace
{
// The sums of a cell's desired side lengths (each the mean size at its two ends) and of its
// actual side lengths, in the cell's order: what DiagonalRescaling compares.
struct SideSums
{
  double Desired = 0.0;
  double Actual = 0.0;
};
template <std::size_t N, typename PositionOf>
SideSums SumSides(const std::array<Index, N>& cell, const PositionOf& positions,
  const std::vector<double>& size)
{
  SideSums sums;
  for (std::size_t i = 0; i < N; ++i)
  {
    const Index a = cell[i];
    const Index b = cell[(i + 1) % N];
    sums.Desired += 0.5 * (size[a] + size[b]);
    sums.Actual += (positions(a) - positions(b)).norm();
  }
  return sums;
}

// GatherVertexSprings for the positions `positions(i)` gives: the plane's own, or a surface
// vertex's chart (TangentChart).
template <typename PositionOf>
void GatherSprings(const QuadMesh& mesh, const PositionOf& positions,
  const std::vector<double>& size, const SpringParameters& parameters, Index v,
  VertexSprings& springs)
{
  springs.Position = positions(v);
  springs.Size = size[v];
  springs.SideEnds.clear();
  springs.SideRestLengths.clear();
  springs.Diagonals.clear();
  springs.Triangles.clear();
  for (Index n = mesh.NeighbourOffsets[v]; n < mesh.NeighbourOffsets[v + 1]; ++n)
  {
    const Index other = mesh.Neighbours[n];
    springs.SideEnds.push_back(positions(other));
    springs.SideRestLengths.push_back(0.5 * (size[other] + size[v])); // section 3.1
  }
  for (Index n = mesh.VertexQuadOffsets[v]; n < mesh.VertexQuadOffsets[v + 1]; ++n)
  {
    const Quad& quad = mesh.Quads[mesh.VertexQuads[n]];
    const int corner = mesh.VertexQuadCorners[n];
    const Index j = quad[(corner + 1) % 4];
    const Index pi = quad[(corner + 2) % 4];
    const Index k = quad[(corner + 3) % 4];
    const SideSums sides = SumSides(quad, positions, size);
    const DiagonalSpringInput diagonal = MakeDiagonalSpring(positions(v), positions(j),
      positions(pi), positions(k), sides.Desired, sides.Actual, parameters);
    springs.Diagonals.push_back(diagonal);
  }
  for (Index n = mesh.VertexTriangleOffsets[v]; n < mesh.VertexTriangleOffsets[v + 1]; ++n)
  {
    const Triangle& triangle = mesh.Triangles[mesh.VertexTriangles[n]];
    const int corner = mesh.VertexTriangleCorners[n];
    const Index b = triangle[(corner + 1) % 3];
    const Index c = triangle[(corner + 2) % 3];
    const SideSums sides = SumSides(triangle, positions, size);
    springs.Triangles.push_back(MakeTriangleSpring(
      positions(v), positions(b), positions(c), sides.Desired, sides.Actual, parameters));
  }
}
} // namespace

Vector2 TangentChart::operator()(Index i) const
{
  const Vector3 relative = (*this->Points)[i] - this->Origin;
  const Vector2 projected(relative.dot(this->U), relative.dot(this->V));
  const double length = projected.norm();
  // Unfolded: the projected direction, the distance in space (see the header).
  return length > 0.0 ? Vector2(projected * (relative.norm() / length)) : projected;
}

DiagonalSpringInput MakeDiagonalSpring(const Vector2& p, const Vector2& j, const Vector2& pi,
  const Vector2& k, double desiredSides, double actualSides, const SpringParameters& parameters)
{
  DiagonalSpringInput diagonal;
  diagonal.P = p;
  diagonal.J = j;
  diagonal.Pi = pi;
  diagonal.K = k;
  diagonal.DiagonalWeight = parameters.DiagonalWeight;
  diagonal.ShapeWeight = parameters.ShapeWeight;
  diagonal.ShapeExponent = parameters.ShapeExponent;
  diagonal.Jacobian = parameters.Jacobian;
  const IdealDiagonal ideal = ComputeIdealDiagonal(p, j, pi, k);
  if (ideal.Feasible)
  {
    diagonal.RestLength = ideal.Length;
    diagonal.OptimalPosition = p + ideal.M * (pi - p);
    diagonal.OptimalDistortion = ideal.Distortion;
    if (parameters.DiagonalRescaling && actualSides > 0.0) // Listing 1, line 21
    {
      diagonal.RestLength *= desiredSides / actualSides;
    }
  }
  else
  {
    // No slide along the diagonal gives a valid quad (its corner at Pi is inverted): aim
    // for the diagonal of a square of the desired size, which needs no rescaling.
    diagonal.RestLength = std::sqrt(2.0) * desiredSides / 4.0;
    diagonal.OptimalPosition = pi + (p - pi).normalized() * diagonal.RestLength;
    diagonal.OptimalDistortion = 0.0;
  }
  return diagonal;
}

TriangleSpringInput MakeTriangleSpring(const Vector2& p, const Vector2& b, const Vector2& c,
  double desiredSides, double actualSides, const SpringParameters& parameters)
{
  TriangleSpringInput triangle;
  triangle.B = b;
  triangle.C = c;
  triangle.RestLength = 0.5 * std::sqrt(3.0) * (c - b).norm();
  if (parameters.DiagonalRescaling && actualSides > 0.0)
  {
    triangle.RestLength *= desiredSides / actualSides;
  }
  triangle.Stiffness = DiagonalStiffness(parameters.DiagonalWeight + parameters.ShapeWeight,
    parameters.ShapeExponent, TriangleDistortion({ p, b, c }))
                         .Value;
  return triangle;
}

void GatherVertexSprings(const QuadMesh& mesh, const std::vector<Vector2>& positions,
  const std::vector<double>& size, const SpringParameters& parameters, Index v,
  VertexSprings& springs)
{
  GatherSprings(mesh, [&](Index i) -> const Vector2& { return positions[i]; }, size, parameters,
    v, springs);
}

void GatherVertexSprings(const QuadMesh& mesh, const TangentChart& chart,
  const std::vector<double>& size, const SpringParameters& parameters, Index v,
  VertexSprings& springs)
{
  GatherSprings(mesh, chart, size, parameters, v, springs);
}
} // namespace ElasticQuad
