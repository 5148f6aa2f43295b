// The geometry of quad meshes on curved surfaces: the closest point on the input surface
// (against a scan over all faces and a dense sampling of each triangle), the Oddy distortion
// of a quad in its own plane (closed forms on a cylinder), the feature curves of a cube and a
// cylinder, and the surface checks (orientation, a Moebius strip, degenerate cells).
#include "Mesh/Orientation.h"
#include "Mesh/ReferenceSurface.h"
#include "Mesh/SurfaceFeatures.h"
#include "Quality/OddyDistortion.h"
#include "Quality/SurfaceCells.h"

#include "SurfaceMeshes.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace ElasticQuad;
using namespace ElasticQuadTest;

namespace
{
constexpr double Pi = 3.14159265358979323846;

// The closest point on a triangle by sampling it densely (barycentric grid) and refining
// around the best sample: a second computation, with no region tests.
double SampledDistance(const Vector3& q, const Vector3& a, const Vector3& b, const Vector3& c)
{
  double best = INFINITY;
  const int n = 200;
  for (int i = 0; i <= n; ++i)
  {
    for (int j = 0; i + j <= n; ++j)
    {
      const double u = static_cast<double>(i) / n;
      const double v = static_cast<double>(j) / n;
      best = std::min(best, (a + u * (b - a) + v * (c - a) - q).norm());
    }
  }
  return best;
}
} // namespace

TEST(ReferenceSurface, ClosestPointOnTriangleMatchesDenseSampling)
{
  const std::uint64_t seed = TestSeed(2701);
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int sample = 0; sample < 60; ++sample)
  {
    SCOPED_TRACE(CaseLabel(seed, sample));
    const Vector3 a(unit(random), unit(random), unit(random));
    const Vector3 b(unit(random), unit(random), unit(random));
    const Vector3 c(unit(random), unit(random), unit(random));
    const Vector3 q = 1.5 * Vector3(unit(random), unit(random), unit(random));
    const Vector3 closest = ClosestPointOnTriangle(q, a, b, c);
    const double exact = (closest - q).norm();
    const double sampled = SampledDistance(q, a, b, c);
    // The sampling is never closer, and within its spacing of the exact point.
    EXPECT_LE(exact, sampled + 1e-12);
    EXPECT_GE(exact, sampled - 0.02 * ((b - a).norm() + (c - a).norm()));
    // The point lies on the triangle's plane, inside it (barycentric coordinates >= 0).
    const Vector3 normal = (b - a).cross(c - a);
    EXPECT_NEAR((closest - a).dot(normal.normalized()), 0.0, 1e-12);
    const double area = normal.norm();
    const double u = (c - closest).cross(a - closest).dot(normal) / (area * area);
    const double v = (a - closest).cross(b - closest).dot(normal) / (area * area);
    EXPECT_GE(u, -1e-12);
    EXPECT_GE(v, -1e-12);
    EXPECT_GE(1.0 - u - v, -1e-12);
  }
}

TEST(ReferenceSurface, ClosestPointEqualsTheScanOverAllFacesWhateverTheHint)
{
  const std::uint64_t seed = TestSeed(2702);
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const SurfaceTestMesh meshes[] = { WarpedSheet(12, 0.6, 0.3, seed), CubeSurface(5, true, 0.2),
    CubeSurface(4, false), OpenCylinder(16, 6, 0.5, 2.0) };
  int far = 0;
  for (const SurfaceTestMesh& input : meshes)
  {
    const QuadMesh mesh = BuildSurfaceOrFail(input);
    const ReferenceSurface surface(input.Points, mesh);
    ASSERT_EQ(surface.NumberOfTriangles(), static_cast<Index>(4 * mesh.Quads.size()));
    std::uniform_int_distribution<Index> triangle(0, surface.NumberOfTriangles() - 1);
    std::uniform_int_distribution<Index> vertex(0, mesh.NumberOfPoints - 1);
    for (int sample = 0; sample < 400; ++sample)
    {
      SCOPED_TRACE(CaseLabel(seed, sample));
      // Near the surface (what the sweeps ask), and anywhere around it.
      const Index v = vertex(random);
      const double spread = sample % 2 == 0 ? 0.05 : 1.5;
      const Vector3 q =
        input.Points[v] + spread * Vector3(unit(random), unit(random), unit(random));
      far += spread > 1.0 ? 1 : 0;
      const SurfacePoint scan = surface.ClosestPointByScan(q);
      for (const Index hint : { surface.TriangleAtVertex(v), triangle(random), Index(-1) })
      {
        const SurfacePoint found = surface.ClosestPoint(q, hint);
        ASSERT_EQ(found.Triangle, scan.Triangle);
        ASSERT_EQ(found.Point, scan.Point); // bit for bit
        ASSERT_EQ(found.SquaredDistance, scan.SquaredDistance);
      }
    }
  }
  EXPECT_GT(far, 100);
}

TEST(ReferenceSurface, InputPointsLieOnTheSurfaceAndQuadsAreFourTriangles)
{
  const SurfaceTestMesh input = WarpedSheet(6, 0.8, 0.3, 5);
  const QuadMesh mesh = BuildSurfaceOrFail(input);
  const ReferenceSurface surface(input.Points, mesh);
  for (Index v = 0; v < mesh.NumberOfPoints; ++v)
  {
    EXPECT_EQ(surface.ClosestPoint(input.Points[v], surface.TriangleAtVertex(v)).SquaredDistance, 0.0);
  }
  // Quad q's triangles 4q .. 4q + 3 run from its sides to its centroid, each with the quad's
  // orientation: their normals agree with the quad's diagonal cross product.
  for (std::size_t q = 0; q < mesh.Quads.size(); ++q)
  {
    const Vector3 normal = QuadNormal(input.Points, mesh.Quads[q]).normalized();
    Vector3 centroid = Vector3::Zero();
    for (const Index v : mesh.Quads[q])
    {
      centroid += 0.25 * input.Points[v];
    }
    for (int i = 0; i < 4; ++i)
    {
      const Index t = static_cast<Index>(4 * q + i);
      const std::array<Vector3, 3> c = surface.TriangleCorners(t);
      EXPECT_EQ(c[0], input.Points[mesh.Quads[q][i]]);
      EXPECT_EQ(c[1], input.Points[mesh.Quads[q][(i + 1) % 4]]);
      EXPECT_LE((c[2] - centroid).norm(), 1e-15);
      EXPECT_GT(surface.Normal(t).dot(normal), 0.5);
      EXPECT_NEAR(surface.Normal(t).norm(), 1.0, 1e-14);
    }
  }
}

TEST(SurfaceCells, PlanarQuadsInSpaceScoreTheirPlaneDistortion)
{
  // A parallelogram patch of the cylinder of radius R: corners at angles -t, t and heights
  // 0, s, s + h, h (two rulings of the cylinder, so planar); sides a = (w, s) and b = (0, h)
  // in its plane, w = 2 R sin t, every corner Q = (|a|^2 + |b|^2) / (2 |a x b|) =
  // (w^2 + s^2 + h^2) / (2 w h) and D = 2 (Q^2 - 1).
  for (const double radius : { 0.3, 1.0, 40.0 })
  {
    for (const double t : { 0.05, 0.3, 0.7 })
    {
      for (const double shear : { 0.0, 0.2, -0.5 })
      {
        const double h = 0.4 * radius * t;
        const double s = shear * h;
        const auto onCylinder = [&](double angle, double z) {
          return Vector3(radius * std::cos(angle), radius * std::sin(angle), z);
        };
        const std::array<Vector3, 4> corners = { onCylinder(-t, 0.0), onCylinder(t, s),
          onCylinder(t, s + h), onCylinder(-t, h) };
        const double w = 2.0 * radius * std::sin(t);
        const double q = (w * w + s * s + h * h) / (2.0 * w * h);
        const double expected = 2.0 * (q * q - 1.0);
        EXPECT_NEAR(SurfaceQuadDistortion(corners), expected, 1e-10 * (1.0 + expected));
        // Rotated and moved anywhere in space: the same value.
        const Eigen::Matrix3d rotation =
          Eigen::AngleAxisd(0.7, Vector3(1.0, 2.0, -0.5).normalized()).toRotationMatrix();
        std::array<Vector3, 4> moved;
        for (int i = 0; i < 4; ++i)
        {
          moved[i] = rotation * corners[i] + Vector3(3.0, -1.0, 2.0);
        }
        EXPECT_NEAR(SurfaceQuadDistortion(moved), expected, 1e-9 * (1.0 + expected));
      }
    }
  }
}

TEST(SurfaceCells, NonPlanarCylinderQuadScoresItsProjectedRectangle)
{
  // Corners on the cylinder of radius a at angles 0, alpha, pi, pi + alpha and heights c, -c,
  // c, -c: a skew quad (for c != 0) whose diagonals are perpendicular to the axis, so its
  // averaged normal is the axis and its projection the rectangle with diagonals 2a at angle
  // alpha: sides 2a sin(alpha / 2) and 2a cos(alpha / 2), r = cot(alpha / 2), D = (r^2 - 1)^2 /
  // (2 r^2), the same for any c.
  for (const double alpha : { 0.6, 1.2, Pi / 2, 2.0 })
  {
    for (const double c : { 0.0, 0.1, 0.5 })
    {
      const double a = 1.3;
      const auto at = [&](double angle, double z) {
        return Vector3(a * std::cos(angle), a * std::sin(angle), z);
      };
      const std::array<Vector3, 4> corners = { at(0.0, c), at(alpha, -c), at(Pi, c),
        at(Pi + alpha, -c) };
      const double r = 1.0 / std::tan(alpha / 2);
      const double expected = (r * r - 1.0) * (r * r - 1.0) / (2.0 * r * r);
      EXPECT_NEAR(SurfaceQuadDistortion(corners), expected, 1e-12 * (1.0 + expected));
      // Any first corner, the same value (the averaged normal does not depend on it).
      const std::array<Vector3, 4> rotated = { corners[1], corners[2], corners[3], corners[0] };
      EXPECT_NEAR(SurfaceQuadDistortion(rotated), expected, 1e-12 * (1.0 + expected));
    }
  }
}

TEST(SurfaceCells, ATriangleScoresItsPlaneValue)
{
  const std::array<Vector2, 3> flat = { Vector2(0.0, 0.0), Vector2(1.0, 0.1), Vector2(0.3, 0.8) };
  const Eigen::Matrix3d rotation =
    Eigen::AngleAxisd(1.1, Vector3(0.3, -1.0, 0.4).normalized()).toRotationMatrix();
  std::array<Vector3, 3> space;
  for (int i = 0; i < 3; ++i)
  {
    space[i] = rotation * Vector3(flat[i].x(), flat[i].y(), 0.0) + Vector3(1.0, 2.0, 3.0);
  }
  EXPECT_NEAR(SurfaceTriangleDistortion(space), TriangleDistortion(flat), 1e-12);
}

TEST(SurfaceCells, ValidityIsJudgedAgainstTheSurfaceNormal)
{
  const Vector3 corner(0.0, 0.0, 0.0), next(1.0, 0.0, 0.1), previous(0.0, 1.0, -0.1);
  EXPECT_TRUE(IsValidSurfaceCorner(corner, next, previous, Vector3::UnitZ()));
  EXPECT_FALSE(IsValidSurfaceCorner(corner, next, previous, -Vector3::UnitZ()));
  // Turned over: the same corner seen from the other side of the surface.
  EXPECT_FALSE(IsValidSurfaceCorner(corner, previous, next, Vector3::UnitZ()));
}

TEST(SurfaceFeatures, CubeHasTwelveFeatureEdgesAndEightCorners)
{
  for (const int n : { 1, 3, 4 })
  {
    SCOPED_TRACE("n=" + std::to_string(n));
    const SurfaceTestMesh cube = CubeSurface(n, false);
    const QuadMesh mesh = BuildSurfaceOrFail(cube);
    const SurfaceFeatures features = FindSurfaceFeatures(cube.Points, mesh, 45.0);
    EXPECT_EQ(features.Edges.size(), static_cast<std::size_t>(12 * n));
    int corners = 0, curve = 0;
    for (Index v = 0; v < mesh.NumberOfPoints; ++v)
    {
      const Vector3& p = cube.Points[v];
      const int onFaces = (std::abs(p.x()) == 1.0) + (std::abs(p.y()) == 1.0) + (std::abs(p.z()) == 1.0);
      const FeatureKind expected =
        onFaces == 3 ? FeatureKind::Corner : onFaces == 2 ? FeatureKind::Curve : FeatureKind::None;
      EXPECT_EQ(features.Kind[v], expected) << "vertex " << v;
      corners += features.Kind[v] == FeatureKind::Corner;
      curve += features.Kind[v] == FeatureKind::Curve;
    }
    EXPECT_EQ(corners, 8);
    EXPECT_EQ(curve, 12 * (n - 1));
    // Above 90 degrees nothing is a feature.
    EXPECT_TRUE(FindSurfaceFeatures(cube.Points, mesh, 91.0).Edges.empty());
  }
  // A cube sphere is smooth: no feature at 45 degrees.
  const SurfaceTestMesh sphere = CubeSurface(6, true);
  EXPECT_TRUE(FindSurfaceFeatures(sphere.Points, BuildSurfaceOrFail(sphere), 45.0).Edges.empty());
}

TEST(SurfaceFeatures, CylinderRulingsAreFeaturesOnlyBelowTheirAngle)
{
  // 8 quads around: neighbouring quads meet at 45 degrees along the rulings (axial edges).
  const SurfaceTestMesh tube = OpenCylinder(8, 3, 1.0, 2.0);
  const QuadMesh mesh = BuildSurfaceOrFail(tube);
  EXPECT_TRUE(FindSurfaceFeatures(tube.Points, mesh, 46.0).Edges.empty());
  const SurfaceFeatures features = FindSurfaceFeatures(tube.Points, mesh, 44.0);
  EXPECT_EQ(features.Edges.size(), static_cast<std::size_t>(8 * 3));
  for (const auto& [a, b] : features.Edges)
  {
    EXPECT_EQ(tube.Points[a].head<2>(), tube.Points[b].head<2>()); // axial
  }
  for (Index v = 0; v < mesh.NumberOfPoints; ++v)
  {
    const bool end = tube.Points[v].z() == 0.0 || tube.Points[v].z() == 2.0;
    EXPECT_EQ(features.Kind[v], end ? FeatureKind::Corner : FeatureKind::Curve);
  }
}

TEST(SurfaceOrientation, CellsAgainstTheirNeighboursAreTurnedAndTheMajorityKept)
{
  SurfaceTestMesh sphere = CubeSurface(4, true);
  const std::vector<Quad> original = sphere.Quads;
  for (const std::size_t q : { 3, 17, 40, 41, 90 })
  {
    std::swap(sphere.Quads[q][1], sphere.Quads[q][3]);
  }
  QuadMesh mesh = BuildSurfaceOrFail(sphere);
  const OrientationResult result = OrientSurfaceCells(mesh);
  EXPECT_EQ(result.Error, "");
  EXPECT_EQ(result.FlippedQuads, 5);
  for (std::size_t q = 0; q < original.size(); ++q)
  {
    // Outward again: the same normal as the generator gave.
    EXPECT_GT(QuadNormal(sphere.Points, mesh.Quads[q]).dot(QuadNormal(sphere.Points, original[q])), 0.0);
  }
}

TEST(SurfaceOrientation, MoebiusStripIsNotOrientable)
{
  const SurfaceTestMesh strip = MoebiusStrip(24, 3);
  QuadMesh mesh = BuildSurfaceOrFail(strip);
  EXPECT_TRUE(ContainsText(OrientSurfaceCells(mesh).Error, "not orientable"));
  // Cut open (one column of quads left out) it is an orientable strip.
  SurfaceTestMesh cut = strip;
  cut.Quads.resize(cut.Quads.size() - 3);
  QuadMesh open = BuildSurfaceOrFail(cut);
  EXPECT_EQ(OrientSurfaceCells(open).Error, "");
}

TEST(SurfaceFeatures, DegenerateCellsAreNamed)
{
  SurfaceTestMesh sheet = WarpedSheet(3, 0.5, 0.0, 3);
  EXPECT_EQ(DegenerateCellError(sheet.Points, BuildSurfaceOrFail(sheet)), "");
  // Two corners of quad 0 at one point (vertex 0 is in quad 0 alone).
  sheet.Points[0] = sheet.Points[1];
  EXPECT_TRUE(ContainsText(
    DegenerateCellError(sheet.Points, BuildSurfaceOrFail(sheet)), "cell 0 is degenerate"));
}
