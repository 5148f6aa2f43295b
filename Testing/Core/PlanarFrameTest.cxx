// PlanarFrame.h: the exact (x, y) frame, tilted planes, and non-planar meshes.
#include "Mesh/PlanarFrame.h"

#include "TestMeshes.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>

using namespace ElasticQuad;
using namespace ElasticQuadTest;

namespace
{
// A perturbed grid with z = 0, as 3D points.
std::vector<Vector3> FlatPoints(const PlanarMesh& mesh, double z)
{
  std::vector<Vector3> points;
  for (const Vector2& p : mesh.Positions)
  {
    points.emplace_back(p.x(), p.y(), z);
  }
  return points;
}

double Area(const std::array<Vector2, 4>& q)
{
  double sum = 0.0;
  for (int i = 0; i < 4; ++i)
  {
    sum += CrossReference(q[i], q[(i + 1) % 4]);
  }
  return sum;
}
} // namespace

TEST(PlanarFrame, ConstantZUsesTheExactXYFrame)
{
  PlanarMesh mesh = UniformGrid(4, 4, 0.1, Vector2(1.0 / 3.0, -7.1));
  PerturbGridInterior(mesh, 4, 4, 0.1, 0.2, 501);
  const std::vector<Vector3> points = FlatPoints(mesh, 3.7);
  const PlanarFrameOrError fitted = FitPlanarFrame(points, mesh.Quads);
  ASSERT_EQ(fitted.Error, "");
  EXPECT_TRUE(fitted.Frame.ZConstant);
  for (std::size_t v = 0; v < points.size(); ++v)
  {
    const Vector2 inPlane = fitted.Frame.ToPlane(points[v]);
    EXPECT_EQ(inPlane.x(), points[v].x());
    EXPECT_EQ(inPlane.y(), points[v].y());
    const Vector3 back = fitted.Frame.FromPlane(inPlane, points[v]);
    EXPECT_EQ(back.x(), points[v].x());
    EXPECT_EQ(back.y(), points[v].y());
    EXPECT_EQ(back.z(), points[v].z());
  }
  // A moved point keeps its own z.
  const Vector3 moved = fitted.Frame.FromPlane(Vector2(0.25, 0.5), points[6]);
  EXPECT_EQ(moved, Vector3(0.25, 0.5, 3.7));
}

TEST(PlanarFrame, TiltedPlaneRoundTripsAndIsCounterClockwise)
{
  const std::uint64_t seed = TestSeed(502);
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int sample = 0; sample < 20; ++sample)
  {
    SCOPED_TRACE(CaseLabel(seed, sample));
    PlanarMesh mesh = UniformGrid(5, 4, 0.3);
    PerturbGridInterior(mesh, 5, 4, 0.3, 0.25, seed + sample);
    // A random rotation (unit quaternion) and shift of the z = 0 plane.
    Eigen::Quaterniond rotation(unit(random), unit(random), unit(random), unit(random));
    rotation.normalize();
    const Eigen::Matrix3d R = rotation.toRotationMatrix();
    const Vector3 shift(10 * unit(random), 10 * unit(random), 10 * unit(random));
    std::vector<Vector3> points;
    for (const Vector2& p : mesh.Positions)
    {
      points.push_back(R * Vector3(p.x(), p.y(), 0.0) + shift);
    }
    if (std::abs((R * Vector3::UnitZ()).z()) > 1.0 - 1e-12)
    {
      continue; // practically z-constant
    }
    const PlanarFrameOrError fitted = FitPlanarFrame(points, mesh.Quads);
    ASSERT_EQ(fitted.Error, "");
    const PlanarFrame& frame = fitted.Frame;
    EXPECT_FALSE(frame.ZConstant);
    // An orthonormal right-handed frame whose normal is the rotated z axis (same sign: the
    // grid is counter-clockwise seen from +z).
    EXPECT_NEAR(frame.U.norm(), 1.0, 1e-14);
    EXPECT_NEAR(frame.V.norm(), 1.0, 1e-14);
    EXPECT_NEAR(frame.U.dot(frame.V), 0.0, 1e-14);
    EXPECT_LE((frame.U.cross(frame.V) - frame.Normal).norm(), 1e-14);
    EXPECT_LE((frame.Normal - R * Vector3::UnitZ()).norm(), 1e-12);
    const double scale = 10.0;
    std::vector<Vector2> inPlane;
    for (const Vector3& p : points)
    {
      inPlane.push_back(frame.ToPlane(p));
      const Vector3 back = frame.FromPlane(inPlane.back(), p);
      EXPECT_LE((back - p).norm(), 1e-12 * scale);
    }
    // Distances are preserved and every quad is counter-clockwise in the frame.
    for (std::size_t v = 1; v < points.size(); ++v)
    {
      EXPECT_NEAR((inPlane[v] - inPlane[0]).norm(), (points[v] - points[0]).norm(), 1e-12 * scale);
    }
    for (const Quad& q : mesh.Quads)
    {
      EXPECT_GT(Area(CornersOf(inPlane, q)), 0.0);
      EXPECT_NEAR(Area(CornersOf(inPlane, q)), Area(CornersOf(mesh.Positions, q)), 1e-12);
    }
  }
}

TEST(PlanarFrame, ClockwiseMeshInATiltedPlaneIsClockwiseInItsFrame)
{
  // The frame follows the quads: seen in its frame a consistently oriented mesh is CCW.
  PlanarMesh mesh = UniformGrid(3, 3, 1.0);
  for (Quad& q : mesh.Quads)
  {
    q = { q[3], q[2], q[1], q[0] };
  }
  std::vector<Vector3> points;
  for (const Vector2& p : mesh.Positions)
  {
    points.emplace_back(p.x(), 0.5 * p.y(), 0.3 * p.x() + 0.8 * p.y());
  }
  const PlanarFrameOrError fitted = FitPlanarFrame(points, mesh.Quads);
  ASSERT_EQ(fitted.Error, "");
  std::vector<Vector2> inPlane;
  for (const Vector3& p : points)
  {
    inPlane.push_back(fitted.Frame.ToPlane(p));
  }
  for (const Quad& q : mesh.Quads)
  {
    EXPECT_GT(Area(CornersOf(inPlane, q)), 0.0);
  }
}

TEST(PlanarFrame, NonPlanarMeshIsAnError)
{
  PlanarMesh mesh = UniformGrid(4, 4, 1.0);
  std::vector<Vector3> points;
  for (const Vector2& p : mesh.Positions)
  {
    points.emplace_back(p.x(), p.y(), 0.2 * p.x() + 0.1 * p.y());
  }
  // Lift one interior point off the plane by 1e-3 of the size.
  points[GridIndex(4, 2, 2)].z() += 1e-3;
  const PlanarFrameOrError fitted = FitPlanarFrame(points, mesh.Quads);
  EXPECT_TRUE(ContainsText(fitted.Error, "not planar"));

  // A deviation well below PlanarityTolerance x diagonal is accepted.
  points[GridIndex(4, 2, 2)].z() -= 1e-3 - 1e-9;
  EXPECT_EQ(FitPlanarFrame(points, mesh.Quads).Error, "");
}

TEST(PlanarFrame, UnusedPointsAreIgnored)
{
  PlanarMesh mesh = UniformGrid(2, 2, 1.0);
  std::vector<Vector3> points = FlatPoints(mesh, 0.0);
  points.emplace_back(100.0, 100.0, 55.0); // used by no quad
  const PlanarFrameOrError fitted = FitPlanarFrame(points, mesh.Quads);
  EXPECT_EQ(fitted.Error, "");
  EXPECT_TRUE(fitted.Frame.ZConstant);
}
