// Mesh/BoundaryCurves.h and Solve/BoundarySliding.h: the boundary links and turning angles
// of a grid worked out by hand, the nearest point of a polyline against a brute-force scan,
// which vertices slide, and sliding runs whose boundary vertices must stay on the input's
// boundary polyline, in order, with the corners and curve ends bit-for-bit in place.
#include "Solve/BoundarySliding.h"
#include "Mesh/BoundaryCurves.h"
#include "Quality/QualityMeasures.h"
#include "Solve/Sweeps.h"

#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace ElasticQuad;
using namespace ElasticQuadTest;

namespace
{
// Distance from p to the segment [a, b], written out.
double DistanceToSegment(const Vector2& p, const Vector2& a, const Vector2& b)
{
  const Vector2 ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

// Distance from p to the closed polygon `ring`.
double DistanceToRing(const Vector2& p, const std::vector<Vector2>& ring)
{
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < ring.size(); ++i)
  {
    nearest = std::min(nearest, DistanceToSegment(p, ring[i], ring[(i + 1) % ring.size()]));
  }
  return nearest;
}

// A full annulus, radii 1 and 2: `around` cells round, `across` cells from the inner to the
// outer circle; vertex (k, j) is k + around j. The boundary vertices' angles are jittered by
// up to 0.35 of a cell, so their spacing is uneven; the size is the cell width at the radius.
PlanarMesh Annulus(int around, int across, std::uint64_t seed)
{
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> jitter(-0.35, 0.35);
  PlanarMesh mesh;
  const double step = 2.0 * M_PI / around;
  for (int j = 0; j <= across; ++j)
  {
    const double r = 1.0 + static_cast<double>(j) / across;
    for (int k = 0; k < around; ++k)
    {
      const bool ring = j == 0 || j == across;
      const double angle = step * (k + (ring ? jitter(random) : 0.0));
      mesh.Positions.emplace_back(r * std::cos(angle), r * std::sin(angle));
      mesh.Size.push_back(step * r);
    }
  }
  for (int j = 0; j < across; ++j)
  {
    for (int k = 0; k < around; ++k)
    {
      const int next = (k + 1) % around;
      // Counter-clockwise: outwards first, then round.
      mesh.Quads.push_back(
        { static_cast<Index>(k + around * j), static_cast<Index>(k + around * (j + 1)),
          static_cast<Index>(next + around * (j + 1)), static_cast<Index>(next + around * j) });
    }
  }
  return mesh;
}

// A 8 x 6 grid of unit cells whose bottom side's inner vertices are bunched to the left
// (x = 8 (i / 8)^2), so its bottom row of cells is badly sized.
PlanarMesh GridWithBunchedBottom()
{
  PlanarMesh mesh = UniformGrid(8, 6, 1.0);
  for (int i = 1; i < 8; ++i)
  {
    mesh.Positions[GridIndex(8, i, 0)].x() = 8.0 * (i / 8.0) * (i / 8.0);
  }
  return mesh;
}

std::vector<std::uint8_t> SlidingMask(const QuadMesh& mesh, const PlanarMesh& geometry,
  double featureAngle = 30.0, const std::vector<std::uint8_t>& pinned = {})
{
  std::vector<std::uint8_t> movable = MovableVertices(mesh, pinned);
  MarkSlidingVertices(mesh, geometry.Positions, pinned, featureAngle, movable);
  return movable;
}

SmoothingSettings ColoredSettings()
{
  SmoothingSettings settings;
  settings.Mode = SweepMode::ColoredGaussSeidel;
  settings.MaximumSweeps = 200;
  return settings;
}
} // namespace

TEST(BoundaryCurves, LinksGoRoundTheGridWithTheMeshOnTheLeft)
{
  const PlanarMesh grid = UniformGrid(3, 2, 1.0);
  const QuadMesh mesh = BuildMeshOrFail(grid);
  const BoundaryLinks links = LinkBoundary(mesh);
  // Counter-clockwise round the outside: along the bottom to the right, up the right side.
  EXPECT_EQ(links.Next[GridIndex(3, 0, 0)], GridIndex(3, 1, 0));
  EXPECT_EQ(links.Next[GridIndex(3, 3, 0)], GridIndex(3, 3, 1));
  EXPECT_EQ(links.Next[GridIndex(3, 3, 2)], GridIndex(3, 2, 2));
  EXPECT_EQ(links.Previous[GridIndex(3, 0, 0)], GridIndex(3, 0, 1));
  EXPECT_EQ(links.Next[GridIndex(3, 1, 1)], -1); // interior
  EXPECT_EQ(links.Previous[GridIndex(3, 2, 1)], -1);
  EXPECT_NEAR(TurningAngleDegrees(links, grid.Positions, GridIndex(3, 3, 0)), 90.0, 1e-12);
  EXPECT_NEAR(TurningAngleDegrees(links, grid.Positions, GridIndex(3, 1, 0)), 0.0, 1e-12);
}

TEST(BoundaryCurves, TwoLoopsTouchingAtAVertexLeaveItUnlinked)
{
  // Two unit squares sharing only the vertex 2: it has two boundary sides out and two in.
  PlanarMesh bowtie;
  bowtie.Positions = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 }, { 2, 1 }, { 2, 2 }, { 1, 2 } };
  bowtie.Quads = { { 0, 1, 2, 3 }, { 2, 4, 5, 6 } };
  bowtie.Size.assign(7, 1.0);
  const BoundaryLinks links = LinkBoundary(BuildMeshOrFail(bowtie));
  EXPECT_EQ(links.Next[2], -1);
  EXPECT_EQ(links.Previous[2], -1);
  EXPECT_EQ(links.Next[1], 2);
  EXPECT_EQ(links.Previous[4], 2);
}

TEST(BoundaryCurves, NearestArcLengthMatchesABruteForceScan)
{
  BoundaryCurve curve;
  curve.Points = { { 0, 0 }, { 1, 0 }, { 1.5, 0.8 }, { 1.4, 2.0 }, { 0.2, 2.5 } };
  curve.ArcLength = { 0.0 };
  for (std::size_t i = 1; i < curve.Points.size(); ++i)
  {
    curve.ArcLength.push_back(
      curve.ArcLength.back() + (curve.Points[i] - curve.Points[i - 1]).norm());
  }
  for (std::size_t i = 0; i < curve.Points.size(); ++i)
  {
    EXPECT_EQ(curve.PointAt(curve.ArcLength[i]), curve.Points[i]); // bit for bit
  }
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> coordinate(-0.5, 3.0);
  std::uniform_real_distribution<double> share(0.0, 1.0);
  const double length = curve.ArcLength.back();
  for (int trial = 0; trial < 200; ++trial)
  {
    const Vector2 target(coordinate(random), coordinate(random));
    double from = share(random) * length;
    double to = share(random) * length;
    if (from > to)
    {
      std::swap(from, to);
    }
    const double found = curve.NearestArcLength(target, from, to);
    ASSERT_GE(found, from);
    ASSERT_LE(found, to);
    double scanned = std::numeric_limits<double>::infinity();
    for (int n = 0; n <= 20000; ++n)
    {
      scanned =
        std::min(scanned, (curve.PointAt(from + (to - from) * n / 20000.0) - target).norm());
    }
    EXPECT_LE((curve.PointAt(found) - target).norm(), scanned + 1e-12) << "trial " << trial;
    EXPECT_GE((curve.PointAt(found) - target).norm(), scanned - 1e-3 * length) << "trial " << trial;
  }
}

TEST(BoundarySliding, CornersPinnedPointsAndOneVertexPerClosedLoopStayFixed)
{
  const PlanarMesh grid = UniformGrid(4, 3, 1.0);
  const QuadMesh gridMesh = BuildMeshOrFail(grid);
  std::vector<std::uint8_t> pinned(gridMesh.NumberOfPoints, 0);
  pinned[GridIndex(4, 2, 0)] = 1;
  const std::vector<std::uint8_t> movable = SlidingMask(gridMesh, grid, 30.0, pinned);
  for (int j = 0; j <= 3; ++j)
  {
    for (int i = 0; i <= 4; ++i)
    {
      const bool corner = (i == 0 || i == 4) && (j == 0 || j == 3);
      const Index v = GridIndex(4, i, j);
      const std::uint8_t expected = !OnGridRing(4, 3, i, j) ? 1
        : (corner || pinned[v])                             ? 0
                                                            : SlidesAlongBoundary;
      EXPECT_EQ(movable[v], expected) << "vertex (" << i << ", " << j << ")";
    }
  }
  // The corners turn by 90 degrees: a feature angle above that lets them slide too, but
  // then the square's outer loop slides all round and its lowest vertex must stay.
  const std::vector<std::uint8_t> all = SlidingMask(gridMesh, grid, 95.0);
  EXPECT_EQ(all[GridIndex(4, 0, 0)], 0);
  EXPECT_EQ(all[GridIndex(4, 4, 0)], SlidesAlongBoundary);

  const PlanarMesh ring = Annulus(24, 3, 1);
  const QuadMesh ringMesh = BuildMeshOrFail(ring);
  const std::vector<std::uint8_t> ringMovable = SlidingMask(ringMesh, ring);
  for (Index v = 0; v < ringMesh.NumberOfPoints; ++v)
  {
    const bool loopStart = v == 0 || v == 24 * 3; // the lowest vertex of each circle
    const std::uint8_t expected = !ringMesh.OnBoundary[v] ? 1 : loopStart ? 0 : SlidesAlongBoundary;
    EXPECT_EQ(ringMovable[v], expected) << "vertex " << v;
  }
  EXPECT_EQ(SlidingMask(ringMesh, ring, 1.0), MovableVertices(ringMesh, {})); // 15 degree turns
}

TEST(BoundarySliding, EvensOutABunchedStraightSideAndKeepsItStraight)
{
  const PlanarMesh grid = GridWithBunchedBottom();
  const QuadMesh mesh = BuildMeshOrFail(grid);
  const std::vector<std::uint8_t> movable = SlidingMask(mesh, grid);
  // The paper's stiffness law (p = 1): the side springs set the spacing. With the default
  // p = 2 the diagonals of the 8:1 cells at the left (D about 30, E about 0.5 D^2 = 450)
  // outweigh the sides, and two of the bottom vertices stay where they are (measured).
  SmoothingSettings settings = ColoredSettings();
  settings.Springs.ShapeExponent = 1.0;
  std::vector<Vector2> fixedBoundary = grid.Positions;
  SmoothMesh(mesh, grid.Size, MovableVertices(mesh, {}), settings, SerialFor, nullptr,
    fixedBoundary);
  std::vector<Vector2> sliding = grid.Positions;
  SmoothMesh(mesh, grid.Size, movable, settings, SerialFor, nullptr, sliding);

  double worstBefore = 0.0;
  double worstAfter = 0.0;
  for (int i = 0; i <= 8; ++i)
  {
    const Index v = GridIndex(8, i, 0);
    EXPECT_EQ(sliding[v].y(), 0.0) << "bottom vertex " << i << " left the side";
    worstBefore = std::max(worstBefore, std::abs(grid.Positions[v].x() - i));
    worstAfter = std::max(worstAfter, std::abs(sliding[v].x() - i));
    if (i > 0)
    {
      EXPECT_GT(sliding[v].x(), sliding[GridIndex(8, i - 1, 0)].x()) << "out of order at " << i;
    }
  }
  for (const Index corner :
    { GridIndex(8, 0, 0), GridIndex(8, 8, 0), GridIndex(8, 0, 6), GridIndex(8, 8, 6) })
  {
    EXPECT_EQ(sliding[corner], grid.Positions[corner]);
  }
  EXPECT_LT(worstAfter, 0.25 * worstBefore) << "the bottom side's spacing did not even out";
  const QualitySummary fixedQuality = SummarizeQuality(mesh, fixedBoundary, grid.Size);
  const QualitySummary slidingQuality = SummarizeQuality(mesh, sliding, grid.Size);
  EXPECT_EQ(slidingQuality.InvertedCells, 0);
  EXPECT_LT(slidingQuality.MeanSideSizeError, 0.5 * fixedQuality.MeanSideSizeError);
  EXPECT_LT(slidingQuality.P99OddyDistortion, fixedQuality.P99OddyDistortion);
}

TEST(BoundarySliding, CurvedBoundaryVerticesStayOnTheInputPolylineForEveryMethodAndMode)
{
  const PlanarMesh ring = Annulus(24, 3, 5);
  const QuadMesh mesh = BuildMeshOrFail(ring);
  const std::vector<std::uint8_t> movable = SlidingMask(mesh, ring);
  std::vector<Vector2> inner(ring.Positions.begin(), ring.Positions.begin() + 24);
  std::vector<Vector2> outer(ring.Positions.end() - 24, ring.Positions.end());
  const std::pair<SmoothingMethod, SweepMode> runs[] = {
    { SmoothingMethod::Elastic, SweepMode::ColoredGaussSeidel },
    { SmoothingMethod::Elastic, SweepMode::Jacobi },
    { SmoothingMethod::Elastic, SweepMode::GaussSeidel },
    { SmoothingMethod::Laplacian, SweepMode::ColoredGaussSeidel },
  };
  for (const auto& [method, mode] : runs)
  {
    SCOPED_TRACE(std::string(SmoothingMethodName(method)) + " " + SweepModeName(mode));
    SmoothingSettings settings = ColoredSettings();
    settings.Method = method;
    settings.Mode = mode;
    std::vector<Vector2> positions = ring.Positions;
    SmoothMesh(mesh, ring.Size, movable, settings, SerialFor, nullptr, positions);
    double largestGapBefore = 0.0;
    double largestGapAfter = 0.0;
    int moved = 0;
    for (Index v = 0; v < mesh.NumberOfPoints; ++v)
    {
      if (!mesh.OnBoundary[v])
      {
        continue;
      }
      const std::vector<Vector2>& circle = v < 24 ? inner : outer;
      EXPECT_LE(DistanceToRing(positions[v], circle), 1e-14)
        << "vertex " << v << " left the boundary";
      moved += positions[v] != ring.Positions[v] ? 1 : 0;
      const Index next = v < 24 ? (v + 1) % 24 : 72 + (v - 72 + 1) % 24;
      largestGapBefore =
        std::max(largestGapBefore, (ring.Positions[next] - ring.Positions[v]).norm());
      largestGapAfter = std::max(largestGapAfter, (positions[next] - positions[v]).norm());
    }
    EXPECT_EQ(positions[0], ring.Positions[0]);
    EXPECT_EQ(positions[72], ring.Positions[72]);
    EXPECT_GE(moved, 40) << "of 46 sliding vertices";
    EXPECT_LT(largestGapAfter, largestGapBefore);
    EXPECT_EQ(SummarizeQuality(mesh, positions, ring.Size).InvertedCells, 0);
  }
}

TEST(BoundarySliding, SameBitsOnOneAndTwoThreads)
{
  const PlanarMesh ring = Annulus(32, 4, 9);
  const QuadMesh mesh = BuildMeshOrFail(ring);
  const std::vector<std::uint8_t> movable = SlidingMask(mesh, ring);
  for (const SweepMode mode : { SweepMode::ColoredGaussSeidel, SweepMode::Jacobi })
  {
    SmoothingSettings settings = ColoredSettings();
    settings.Mode = mode;
    std::vector<Vector2> one = ring.Positions;
    std::vector<Vector2> two = ring.Positions;
    SmoothMesh(mesh, ring.Size, movable, settings, SerialFor, nullptr, one);
    SmoothMesh(mesh, ring.Size, movable, settings, ThreadedFor(2), nullptr, two);
    EXPECT_EQ(one, two) << SweepModeName(mode);
    EXPECT_NE(one, ring.Positions);
  }
}

TEST(BoundarySliding, WithoutSlidingVerticesTheRunIsUnchanged)
{
  // MarkSlidingVertices with a feature angle no vertex meets leaves the mask as it was, and
  // SmoothMesh then gives the bits of a run that never heard of sliding.
  const PlanarMesh grid = GridWithBunchedBottom();
  const QuadMesh mesh = BuildMeshOrFail(grid);
  std::vector<std::uint8_t> movable = MovableVertices(mesh, {});
  EXPECT_EQ(MarkSlidingVertices(mesh, grid.Positions, {}, -1.0, movable), 0);
  EXPECT_EQ(movable, MovableVertices(mesh, {}));
  std::vector<Vector2> positions = grid.Positions;
  SmoothMesh(mesh, grid.Size, movable, ColoredSettings(), SerialFor, nullptr, positions);
  for (Index v = 0; v < mesh.NumberOfPoints; ++v)
  {
    if (mesh.OnBoundary[v])
    {
      EXPECT_EQ(positions[v], grid.Positions[v]);
    }
  }
}
