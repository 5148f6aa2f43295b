// The 2D frame a planar mesh is smoothed in.
//
// A mesh whose z coordinates are all equal is smoothed in (x, y) exactly, z untouched, so
// nothing is lost to rounding. Any other plane gets an orthonormal frame (origin at the
// centroid, normal from the area-weighted quad normals, so a consistently oriented mesh is
// counter-clockwise in it); a point deviating from that plane by more than
// PlanarityTolerance times the bounding-box diagonal makes the mesh non-planar.
#ifndef ElasticQuad_PlanarFrame_h
#define ElasticQuad_PlanarFrame_h

#include "Base/Geometry.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace ElasticQuad
{
constexpr double PlanarityTolerance = 1e-6;

struct PlanarFrame
{
  bool ZConstant = true; ///< the (x, y) frame, z kept
  Vector3 Origin = Vector3::Zero();
  Vector3 U = Vector3::UnitX();
  Vector3 V = Vector3::UnitY();
  Vector3 Normal = Vector3::UnitZ();

  Vector2 ToPlane(const Vector3& point) const;
  /// `original` supplies z in the ZConstant frame.
  Vector3 FromPlane(const Vector2& point, const Vector3& original) const;
};

struct PlanarFrameOrError
{
  PlanarFrame Frame;
  std::string Error;
  /// With Error: the points have area but do not lie in one plane (a surface mesh, which the
  /// surface run smooths: Pipeline/SurfaceSmoothing.h).
  bool NotPlanar = false;
};

/// The frame of the points used by the quads and triangles; an error when they do not lie in
/// one plane. Without quads there is nothing to smooth and the frame is the (x, y) one.
PlanarFrameOrError FitPlanarFrame(const std::vector<Vector3>& points,
  const std::vector<Quad>& quads, const std::vector<Triangle>& triangles = {});
} // namespace ElasticQuad

#endif
