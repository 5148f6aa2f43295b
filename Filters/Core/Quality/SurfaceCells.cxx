#include "Quality/SurfaceCells.h"

#include "Mesh/ReferenceSurface.h"
#include "Quality/OddyDistortion.h"

#include <Eigen/Geometry>

namespace ElasticQuad
{
namespace
{
template <std::size_t N>
std::array<Vector2, N> ProjectCorners(const std::array<Vector3, N>& corners, const Vector3& normal)
{
  std::array<Vector2, N> projected;
  if (!(normal.norm() > 0.0))
  {
    projected.fill(Vector2::Zero());
    return projected;
  }
  Vector3 centroid = Vector3::Zero();
  for (const Vector3& c : corners)
  {
    centroid += c;
  }
  centroid /= static_cast<double>(N);
  const PlaneAxes axes = AxesNormalTo(normal);
  for (std::size_t i = 0; i < N; ++i)
  {
    const Vector3 relative = corners[i] - centroid;
    projected[i] = Vector2(relative.dot(axes.U), relative.dot(axes.V));
  }
  return projected;
}
} // namespace

std::array<Vector2, 4> QuadInOwnPlane(const std::array<Vector3, 4>& corners)
{
  // The diagonals' cross product: half the sum of the corner cross products.
  return ProjectCorners(corners, (corners[2] - corners[0]).cross(corners[3] - corners[1]));
}

std::array<Vector2, 3> TriangleInOwnPlane(const std::array<Vector3, 3>& corners)
{
  return ProjectCorners(corners, CornerNormal(corners[0], corners[1], corners[2]));
}

double SurfaceQuadDistortion(const std::array<Vector3, 4>& corners)
{
  return QuadDistortion(QuadInOwnPlane(corners));
}

double SurfaceTriangleDistortion(const std::array<Vector3, 3>& corners)
{
  return TriangleDistortion(TriangleInOwnPlane(corners));
}
} // namespace ElasticQuad
