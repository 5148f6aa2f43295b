// The cells of a quad mesh lying on a curved surface, measured in 3D.
//
// A non-planar quad has no plane of its own, so its Oddy distortion (OddyDistortion.h) is
// taken in the plane through its centroid normal to its averaged corner normal, the sum of
// its four corner cross products, which is twice the cross product of its diagonals
// (Mesh/SurfaceFeatures.h, QuadNormal): that
// normal does not depend on which corner is first, is the quad's own normal when the quad is
// planar (so a planar quad scores exactly its plane's value, up to rounding), and is the
// direction in which the quad's projection has the largest area, so the projection loses the
// least of its shape. A triangle is planar and is measured in its own plane.
//
// Validity on a surface is measured against the surface, not against the cell: a corner is
// valid when its cross product (next - corner) x (previous - corner) points to the same side
// as the surface's normal there (a positive dot product), so neither a folded corner nor a
// whole cell turned over (a normal flip) passes.
#ifndef ElasticQuad_SurfaceCells_h
#define ElasticQuad_SurfaceCells_h

#include "Base/Geometry.h"

#include <array>
#include <vector>

namespace ElasticQuad
{
/// The points of a cell's corners, in its order.
template <std::size_t N>
std::array<Vector3, N> CornerPoints(const std::vector<Vector3>& points, const std::array<Index, N>& cell)
{
  std::array<Vector3, N> corners;
  for (std::size_t i = 0; i < N; ++i)
  {
    corners[i] = points[cell[i]];
  }
  return corners;
}

/// The quad's corners in its own plane (see above), counter-clockwise about its averaged
/// corner normal; the zero vector for a quad with no such normal (all four on a line).
std::array<Vector2, 4> QuadInOwnPlane(const std::array<Vector3, 4>& corners);
std::array<Vector2, 3> TriangleInOwnPlane(const std::array<Vector3, 3>& corners);

/// Oddy distortion in the cell's own plane (QuadDistortion, TriangleDistortion).
double SurfaceQuadDistortion(const std::array<Vector3, 4>& corners);
double SurfaceTriangleDistortion(const std::array<Vector3, 3>& corners);

/// The cross product at `corner` of edges to `next` and `previous`: the corner's normal,
/// twice the area of its local parallelogram in length.
inline Vector3 CornerNormal(const Vector3& corner, const Vector3& next, const Vector3& previous)
{
  return (next - corner).cross(previous - corner);
}

/// True when the corner's normal points to the side of `surfaceNormal`.
inline bool IsValidSurfaceCorner(
  const Vector3& corner, const Vector3& next, const Vector3& previous, const Vector3& surfaceNormal)
{
  return CornerNormal(corner, next, previous).dot(surfaceNormal) > 0.0;
}
} // namespace ElasticQuad

#endif
