#include "Mesh/PlanarFrame.h"

#include <Eigen/Geometry>

#include <cmath>
#include <sstream>

namespace ElasticQuad
{
Vector2 PlanarFrame::ToPlane(const Vector3& point) const
{
  if (this->ZConstant)
  {
    return { point.x(), point.y() };
  }
  const Vector3 relative = point - this->Origin;
  return { relative.dot(this->U), relative.dot(this->V) };
}

Vector3 PlanarFrame::FromPlane(const Vector2& point, const Vector3& original) const
{
  if (this->ZConstant)
  {
    return { point.x(), point.y(), original.z() };
  }
  return this->Origin + point.x() * this->U + point.y() * this->V;
}

PlanarFrameOrError FitPlanarFrame(const std::vector<Vector3>& points,
  const std::vector<Quad>& quads, const std::vector<Triangle>& triangles)
{
  PlanarFrameOrError result;
  if (quads.empty())
  {
    return result;
  }
  std::vector<std::uint8_t> used(points.size(), 0);
  for (const Quad& quad : quads)
  {
    for (const Index v : quad)
    {
      used[v] = 1;
    }
  }
  for (const Triangle& triangle : triangles)
  {
    for (const Index v : triangle)
    {
      used[v] = 1;
    }
  }
  Vector3 lower = Vector3::Constant(INFINITY);
  Vector3 upper = Vector3::Constant(-INFINITY);
  Vector3 centroid = Vector3::Zero();
  double count = 0.0;
  bool sameZ = true;
  double firstZ = NAN;
  for (std::size_t v = 0; v < points.size(); ++v)
  {
    if (!used[v])
    {
      continue;
    }
    lower = lower.cwiseMin(points[v]);
    upper = upper.cwiseMax(points[v]);
    centroid += points[v];
    count += 1.0;
    if (std::isnan(firstZ))
    {
      firstZ = points[v].z();
    }
    sameZ = sameZ && points[v].z() == firstZ;
  }
  if (sameZ)
  {
    return result; // the exact (x, y) frame
  }
  centroid /= count;
  // Newell's area-weighted normal of every quad, summed: its direction is the plane's, and
  // its sign makes the mesh counter-clockwise when its quads agree with each other.
  Vector3 normal = Vector3::Zero();
  for (const Quad& quad : quads)
  {
    for (int i = 0; i < 4; ++i)
    {
      normal += (points[quad[i]] - centroid).cross(points[quad[(i + 1) % 4]] - centroid);
    }
  }
  for (const Triangle& triangle : triangles)
  {
    for (int i = 0; i < 3; ++i)
    {
      normal +=
        (points[triangle[i]] - centroid).cross(points[triangle[(i + 1) % 3]] - centroid);
    }
  }
  const double diagonal = (upper - lower).norm();
  if (!(normal.norm() > 0.0))
  {
    result.Error = "the quads have no area: all points lie on a line";
    return result;
  }
  normal.normalize();
  double deviation = 0.0;
  for (std::size_t v = 0; v < points.size(); ++v)
  {
    if (used[v])
    {
      deviation = std::max(deviation, std::abs((points[v] - centroid).dot(normal)));
    }
  }
  if (deviation > PlanarityTolerance * diagonal)
  {
    std::ostringstream message;
    message << "the mesh is not planar: a point lies " << deviation
            << " off the best plane (more than " << PlanarityTolerance
            << " times the bounding-box diagonal " << diagonal << ")";
    result.Error = message.str();
    result.NotPlanar = true;
    return result;
  }
  PlanarFrame& frame = result.Frame;
  frame.ZConstant = false;
  frame.Origin = centroid;
  frame.Normal = normal;
  // U along the coordinate axis least aligned with the normal, projected into the plane.
  Vector3 axis = Vector3::Zero();
  int smallest = 0;
  normal.cwiseAbs().minCoeff(&smallest);
  axis[smallest] = 1.0;
  frame.U = (axis - axis.dot(normal) * normal).normalized();
  frame.V = normal.cross(frame.U);
  return result;
}
} // namespace ElasticQuad
