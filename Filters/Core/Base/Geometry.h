// Plain 2D vector algebra shared by every part of the core.
#ifndef ElasticQuad_Geometry_h
#define ElasticQuad_Geometry_h

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <vector>

namespace ElasticQuad
{
using Vector2 = Eigen::Vector2d;
using Matrix2 = Eigen::Matrix2d;
/// Input points, before they are mapped to the mesh's plane (PlanarFrame).
using Vector3 = Eigen::Vector3d;

/// Vertex and cell indices. 32-bit: the topology arrays are most of what smoothing keeps
/// beside the input (BENCHMARKS.md, memory), and 2^31 - 1 vertices is a 2D mesh of over
/// 100 GB; larger inputs are refused with a message (MaximumIndex).
using Index = std::int32_t;
inline constexpr Index MaximumIndex = 2147483647;

/// A quad as four vertex indices, counter-clockwise.
using Quad = std::array<Index, 4>;

/// A triangle of a quad-dominant mesh as three vertex indices, counter-clockwise.
using Triangle = std::array<Index, 3>;

/// z component of the 3D cross product: twice the signed area of the triangle (0, a, b).
inline double Cross(const Vector2& a, const Vector2& b)
{
  return a.x() * b.y() - a.y() * b.x();
}

/// The positions of a quad's four vertices, in its order.
inline std::array<Vector2, 4> QuadCorners(const std::vector<Vector2>& positions, const Quad& quad)
{
  return { positions[quad[0]], positions[quad[1]], positions[quad[2]], positions[quad[3]] };
}

/// The positions of a triangle's three vertices, in its order.
inline std::array<Vector2, 3> TriangleCorners(
  const std::vector<Vector2>& positions, const Triangle& triangle)
{
  return { positions[triangle[0]], positions[triangle[1]], positions[triangle[2]] };
}

/// Twice the signed area of a quad (shoelace formula); positive when counter-clockwise.
inline double SignedDoubleArea(const std::array<Vector2, 4>& corners)
{
  double sum = 0.0;
  for (int i = 0; i < 4; ++i)
  {
    sum += Cross(corners[i], corners[(i + 1) % 4]);
  }
  return sum;
}
} // namespace ElasticQuad

#endif
