// The untangling stage (Filters/Core/Untangle): the regularised area h and the corner
// distortion eta against closed forms, their gradients against central differences, the
// choice of delta, the per-vertex minimiser and the sweep driver on tangled grids.
#include "Untangle/RegularisedDistortion.h"
#include "Untangle/Untangling.h"

#include "Baselines/VertexStar.h"

#include "EscapeTangles.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

using namespace ElasticQuad;
using namespace ElasticQuadTest;

namespace
{
VertexSprings StarOf(const PlanarMesh& geometry, Index v)
{
  const QuadMesh mesh = BuildMeshOrFail(geometry);
  VertexSprings star;
  GatherVertexStar(mesh, geometry.Positions, geometry.Size, v, star);
  return star;
}

Vector2 RandomVector(std::mt19937_64& random, double scale)
{
  std::uniform_real_distribution<double> u(-scale, scale);
  return Vector2(u(random), u(random));
}
} // namespace

TEST(Untangle, RegularisedAreaClosedForms)
{
  // delta = 0: h(sigma) = max(sigma, 0).
  EXPECT_EQ(RegularisedArea(2.5, 0.0), 2.5);
  EXPECT_EQ(RegularisedArea(-2.5, 0.0), 0.0);
  EXPECT_EQ(RegularisedArea(0.0, 0.0), 0.0);
  // sigma = 0: h = delta.
  EXPECT_DOUBLE_EQ(RegularisedArea(0.0, 0.3), 0.3);
  // h is the positive root of h^2 - sigma h - delta^2 = 0, also far into the fold where the
  // textbook form (sigma + sqrt(sigma^2 + 4 delta^2)) / 2 loses every digit.
  for (const double sigma : { -1e8, -1e3, -1.0, -1e-3, 0.0, 1e-3, 1.0, 1e3 })
  {
    for (const double delta : { 1e-6, 1e-3, 0.5, 2.0 })
    {
      const double h = RegularisedArea(sigma, delta);
      EXPECT_GT(h, 0.0) << sigma << " " << delta;
      // Relative residual of the quadratic, scaled by its largest term.
      const double largest = std::max({ h * h, std::abs(sigma * h), delta * delta });
      EXPECT_LT(std::abs(h * h - sigma * h - delta * delta) / largest, 1e-14) << sigma << " " << delta;
    }
  }
  // Increasing in sigma.
  double previous = 0.0;
  for (double sigma = -10.0; sigma <= 10.0; sigma += 0.25)
  {
    const double h = RegularisedArea(sigma, 0.1);
    EXPECT_GT(h, previous);
    previous = h;
  }
}

TEST(Untangle, CornerDistortionClosedForms)
{
  // delta = 0 on a valid corner: eta = (|a|^2 + |b|^2) / (2 a x b), 1 for a square corner and
  // for any rotated, scaled square corner.
  EXPECT_DOUBLE_EQ(RegularisedCornerDistortion(Vector2(1, 0), Vector2(0, 1), 0.0).Value, 1.0);
  EXPECT_DOUBLE_EQ(RegularisedCornerDistortion(Vector2(0, 3), Vector2(-3, 0), 0.0).Value, 1.0);
  // An r:1 rectangle corner: (r^2 + 1) / (2 r).
  EXPECT_DOUBLE_EQ(RegularisedCornerDistortion(Vector2(4, 0), Vector2(0, 1), 0.0).Value, 17.0 / 8.0);
  // Its square is the Oddy Q^2: D = 2 (eta^2 - 1) (OddyDistortion.h).
  const Vector2 a(1.3, 0.2);
  const Vector2 b(-0.4, 0.9);
  const double eta = RegularisedCornerDistortion(a, b, 0.0).Value;
  EXPECT_NEAR(2.0 * (eta * eta - 1.0), VerdictCornerOddy(a, b), 1e-12);
  // delta = 0 on an inverted or flat corner: infinite.
  EXPECT_EQ(RegularisedCornerDistortion(Vector2(0, 1), Vector2(1, 0), 0.0).Value,
    std::numeric_limits<double>::infinity());
  EXPECT_EQ(RegularisedCornerDistortion(Vector2(1, 0), Vector2(2, 0), 0.0).Value,
    std::numeric_limits<double>::infinity());
  // delta > 0 on a flat corner: |A|^2 / (2 delta).
  EXPECT_DOUBLE_EQ(RegularisedCornerDistortion(Vector2(1, 0), Vector2(2, 0), 0.25).Value, 5.0 / 0.5);
  // delta > 0 on a mirrored square corner (sigma = -1): h = 2 delta^2 / (sqrt(1 + 4 delta^2) + 1).
  const double delta = 0.1;
  const double h = 2.0 * delta * delta / (std::sqrt(1.0 + 4.0 * delta * delta) + 1.0);
  EXPECT_NEAR(RegularisedCornerDistortion(Vector2(0, 1), Vector2(1, 0), delta).Value, 1.0 / h, 1e-12 / h);
  // The fold costs more the deeper it is, and opening it lowers eta.
  double previous = std::numeric_limits<double>::infinity();
  for (double y = -2.0; y <= 1.0; y += 0.125)
  {
    const double value = RegularisedCornerDistortion(Vector2(1, 0), Vector2(0, y), delta).Value;
    EXPECT_LT(value, previous) << y;
    previous = value;
  }
}

TEST(Untangle, CornerGradientMatchesCentralDifferences)
{
  std::mt19937_64 random(TestSeed(11));
  for (int sample = 0; sample < 200; ++sample)
  {
    SCOPED_TRACE(CaseLabel(11, sample));
    const Vector2 a = RandomVector(random, 2.0);
    const Vector2 b = RandomVector(random, 2.0);
    const double delta = sample % 4 == 0 ? 0.0 : std::pow(10.0, -3.0 * (sample % 3)) * 0.5;
    const RegularisedCorner corner = RegularisedCornerDistortion(a, b, delta);
    if (!std::isfinite(corner.Value))
    {
      continue;
    }
    const double h = 1e-6;
    for (int k = 0; k < 2; ++k)
    {
      const Vector2 e = Vector2::Unit(k) * h;
      const double dA = (RegularisedCornerDistortion(a + e, b, delta).Value -
                          RegularisedCornerDistortion(a - e, b, delta).Value) / (2 * h);
      const double dB = (RegularisedCornerDistortion(a, b + e, delta).Value -
                          RegularisedCornerDistortion(a, b - e, delta).Value) / (2 * h);
      const double tolerance = 1e-6 * std::max(1.0, corner.WithRespectToA.norm() + corner.WithRespectToB.norm());
      EXPECT_NEAR(corner.WithRespectToA[k], dA, tolerance);
      EXPECT_NEAR(corner.WithRespectToB[k], dB, tolerance);
    }
  }
}

TEST(Untangle, StarDistortionAndGradientOnATangledStar)
{
  // The centre of a 2 x 2 grid of unit squares, moved out of the star (tangling it) or not.
  PlanarMesh grid = UniformGrid(2, 2, 1.0);
  const Index centre = GridIndex(2, 1, 1);
  std::mt19937_64 random(TestSeed(12));
  for (int sample = 0; sample < 100; ++sample)
  {
    SCOPED_TRACE(CaseLabel(12, sample));
    const VertexSprings star = StarOf(grid, centre);
    const Vector2 p = Vector2(1, 1) + RandomVector(random, 2.5);
    const double delta = 0.01 + 0.2 * (sample % 5);
    const ObjectiveValue value = RegularisedStarDistortion(star, p, delta);
    ASSERT_TRUE(std::isfinite(value.Value));
    // The value is the sum of the 12 moving corners written out.
    double sum = 0.0;
    for (const DiagonalSpringInput& q : star.Diagonals)
    {
      const std::array<Vector2, 4> c = { p, q.J, q.Pi, q.K };
      for (const int i : { 0, 1, 3 })
      {
        sum += RegularisedCornerDistortion(c[(i + 1) % 4] - c[i], c[(i + 3) % 4] - c[i], delta).Value;
      }
    }
    EXPECT_NEAR(value.Value, sum, 1e-12 * sum);
    const double h = 1e-6;
    for (int k = 0; k < 2; ++k)
    {
      const Vector2 e = Vector2::Unit(k) * h;
      const double d = (RegularisedStarDistortion(star, p + e, delta).Value -
                         RegularisedStarDistortion(star, p - e, delta).Value) / (2 * h);
      EXPECT_NEAR(value.Gradient[k], d, 1e-6 * std::max(1.0, value.Gradient.norm()));
    }
  }
  // The untangled centre of the unit grid is the star's minimum with delta = 0: 12 corners
  // of value 1 and a zero gradient.
  const ObjectiveValue atCentre = RegularisedStarDistortion(StarOf(grid, centre), Vector2(1, 1), 0.0);
  EXPECT_DOUBLE_EQ(atCentre.Value, 12.0);
  EXPECT_LT(atCentre.Gradient.norm(), 1e-14);
}

TEST(Untangle, DeltaFollowsEscobarsRule)
{
  PlanarMesh grid = UniformGrid(2, 2, 1.0);
  const VertexSprings star = StarOf(grid, GridIndex(2, 1, 1));
  // Valid unit star: every moving corner has sigma = 1, scale 1: delta = 0.
  const StarAreas valid = MovingCornerAreas(star, Vector2(1, 1));
  EXPECT_DOUBLE_EQ(valid.SmallestArea, 1.0);
  EXPECT_DOUBLE_EQ(valid.AreaScale, 1.0);
  EXPECT_EQ(StarRegularisation(valid, 1e-3), 0.0);
  // The centre thrown to (2.5, 1): the corner at p in the right quads is inverted.
  const StarAreas tangled = MovingCornerAreas(star, Vector2(2.5, 1));
  EXPECT_LT(tangled.SmallestArea, 0.0);
  const double epsilon = 1e-3 * tangled.AreaScale;
  EXPECT_DOUBLE_EQ(StarRegularisation(tangled, 1e-3),
    std::sqrt(epsilon * (epsilon - tangled.SmallestArea)));
  // Scaling the star by s scales delta by s^2 (it is an area), bit for bit by 2.
  PlanarMesh doubled = grid;
  for (Vector2& x : doubled.Positions)
  {
    x *= 2.0;
  }
  const VertexSprings big = StarOf(doubled, GridIndex(2, 1, 1));
  EXPECT_EQ(StarRegularisation(MovingCornerAreas(big, Vector2(5, 2)), 1e-3),
    4.0 * StarRegularisation(tangled, 1e-3));
}

TEST(Untangle, OneVisitOpensAThrownCentre)
{
  PlanarMesh grid = UniformGrid(2, 2, 1.0);
  const Index centre = GridIndex(2, 1, 1);
  for (const Vector2& thrown : { Vector2(2.6, 1.1), Vector2(-0.7, -0.4), Vector2(1.2, 2.9) })
  {
    SCOPED_TRACE(thrown.transpose());
    grid.Positions[centre] = thrown;
    const VertexSprings star = StarOf(grid, centre);
    const int before = InvertedQuadsAround(star, thrown);
    ASSERT_GT(before, 0);
    UntangleSettings settings;
    Vector2 p = thrown;
    // A few visits (each re-chooses delta) bring it home.
    for (int visit = 0; visit < 20 && InvertedQuadsAround(star, p) > 0; ++visit)
    {
      VertexSprings moved = star;
      moved.Position = p;
      const Vector2 next = p + UntangleVertex(moved, settings).Displacement;
      EXPECT_LE(InvertedQuadsAround(star, next), InvertedQuadsAround(star, p));
      p = next;
    }
    EXPECT_EQ(InvertedQuadsAround(star, p), 0);
    // Untangled, the barrier form finds the symmetric centre.
    for (int visit = 0; visit < 10; ++visit)
    {
      VertexSprings moved = star;
      moved.Position = p;
      p += UntangleVertex(moved, settings).Displacement;
    }
    EXPECT_NEAR(p.x(), 1.0, 1e-6);
    EXPECT_NEAR(p.y(), 1.0, 1e-6);
  }
}

TEST(Untangle, ValidMeshIsNotTouched)
{
  PlanarMesh grid = UniformGrid(6, 5, 1.0);
  PerturbGridInterior(grid, 6, 5, 1.0, 0.3, 5);
  const QuadMesh mesh = BuildMeshOrFail(grid);
  std::vector<Vector2> positions = grid.Positions;
  const UntangleResult result =
    UntangleMesh(mesh, MovableVertices(mesh, {}), UntangleSettings{}, ThreadedFor(2), positions);
  EXPECT_EQ(result.Sweeps, 0);
  EXPECT_EQ(result.InvertedBefore, 0);
  EXPECT_EQ(positions, grid.Positions);
}

TEST(Untangle, SweepsUntangleAGridWithThrownVerticesTheSameOnAnyThreadCount)
{
  for (const std::uint64_t seed : { 1, 2, 3, 4, 5, 6, 7, 8 })
  {
    SCOPED_TRACE(seed);
    const int n = 10;
    PlanarMesh grid = UniformGrid(n, n, 1.0);
    PerturbGridInterior(grid, n, n, 1.0, 0.25, seed);
    std::mt19937_64 random(seed);
    std::uniform_int_distribution<int> interior(1, n - 1);
    std::uniform_real_distribution<double> angle(0.0, 6.283185307179586);
    std::uniform_real_distribution<double> distance(1.0, 3.0);
    for (int i = 0; i < 4; ++i)
    {
      const double a = angle(random);
      grid.Positions[GridIndex(n, interior(random), interior(random))] +=
        distance(random) * Vector2(std::cos(a), std::sin(a));
    }
    const QuadMesh mesh = BuildMeshOrFail(grid);
    const std::vector<std::uint8_t> movable = MovableVertices(mesh, {});
    ASSERT_GT(CountInvertedQuads(mesh, grid.Positions), 0);
    EXPECT_EQ(CountInvertedQuads(mesh, grid.Positions), CountInvertedCells(grid.Positions, grid.Quads));
    std::vector<std::vector<Vector2>> results;
    for (const int threads : { 1, 2, 3 })
    {
      std::vector<Vector2> positions = grid.Positions;
      const UntangleResult result =
        UntangleMesh(mesh, movable, UntangleSettings{}, ThreadedFor(threads), positions);
      EXPECT_EQ(result.InvertedAfter, 0);
      EXPECT_EQ(CountInvertedCells(positions, grid.Quads), 0);
      EXPECT_GT(result.Sweeps, 0);
      EXPECT_EQ(result.ShapeSweeps, UntangleSettings{}.ShapeSweeps);
      ExpectOnlyMovableVerticesMoved(grid.Positions, positions, movable);
      results.push_back(positions);
    }
    EXPECT_EQ(results[0], results[1]);
    EXPECT_EQ(results[0], results[2]);
  }
}

TEST(Untangle, ACellOfFixedVerticesStaysAndTheCountNeverRises)
{
  // Every vertex pinned but one thrown far across the mesh: the pinned ones cannot move, so
  // the stage does what it can and never raises the count.
  const int n = 6;
  PlanarMesh grid = UniformGrid(n, n, 1.0);
  const Index thrown = GridIndex(n, 2, 2);
  grid.Positions[thrown] = Vector2(4.5, 3.7);
  const QuadMesh mesh = BuildMeshOrFail(grid);
  std::vector<std::uint8_t> pinned(mesh.NumberOfPoints, 1);
  pinned[GridIndex(n, 3, 3)] = 0; // one movable vertex, not the thrown one
  const std::vector<std::uint8_t> movable = MovableVertices(mesh, pinned);
  std::vector<Vector2> positions = grid.Positions;
  const UntangleResult result = UntangleMesh(mesh, movable, UntangleSettings{}, ThreadedFor(1), positions);
  EXPECT_LE(result.InvertedAfter, result.InvertedBefore);
  EXPECT_GT(result.InvertedAfter, 0);
  EXPECT_EQ(result.InvertedAfter, CountInvertedCells(positions, grid.Quads));
  ExpectOnlyMovableVerticesMoved(grid.Positions, positions, movable);
}

TEST(Untangle, SmoothMeshUntanglesFirstOnlyWhenAsked)
{
  const int n = 8;
  PlanarMesh grid = UniformGrid(n, n, 1.0);
  grid.Positions[GridIndex(n, 3, 4)] += Vector2(2.2, 0.3);
  grid.Positions[GridIndex(n, 5, 2)] += Vector2(-0.4, 1.9);
  const QuadMesh mesh = BuildMeshOrFail(grid);
  const std::vector<std::uint8_t> movable = MovableVertices(mesh, {});
  SmoothingSettings settings;
  settings.Mode = SweepMode::ColoredGaussSeidel;
  settings.MaximumSweeps = 50;
  std::vector<Vector2> positions = grid.Positions;
  const SmoothingResult on = SmoothMesh(mesh, grid.Size, movable, settings, ThreadedFor(2), nullptr, positions);
  EXPECT_GT(on.UntanglingSweeps, 0);
  EXPECT_EQ(CountInvertedCells(positions, grid.Quads), 0);
  settings.Untangle = false;
  std::vector<Vector2> off = grid.Positions;
  EXPECT_EQ(SmoothMesh(mesh, grid.Size, movable, settings, ThreadedFor(2), nullptr, off).UntanglingSweeps, 0);
}

TEST(Untangle, ScaleInvariantBitForBitForPowersOfTwo)
{
  const int n = 8;
  PlanarMesh grid = UniformGrid(n, n, 1.0);
  PerturbGridInterior(grid, n, n, 1.0, 0.2, 9);
  grid.Positions[GridIndex(n, 2, 5)] += Vector2(1.7, -1.1);
  grid.Positions[GridIndex(n, 6, 3)] += Vector2(-2.3, 0.4);
  const QuadMesh mesh = BuildMeshOrFail(grid);
  const std::vector<std::uint8_t> movable = MovableVertices(mesh, {});
  std::vector<Vector2> reference = grid.Positions;
  ASSERT_GT(UntangleMesh(mesh, movable, UntangleSettings{}, ThreadedFor(1), reference).InvertedBefore, 0);
  for (const int exponent : { -40, -3, 7, 40 })
  {
    SCOPED_TRACE(exponent);
    std::vector<Vector2> scaled = grid.Positions;
    for (Vector2& x : scaled)
    {
      x = std::ldexp(1.0, exponent) * x;
    }
    UntangleMesh(mesh, movable, UntangleSettings{}, ThreadedFor(2), scaled);
    for (std::size_t v = 0; v < scaled.size(); ++v)
    {
      ASSERT_EQ(scaled[v], Vector2(std::ldexp(1.0, exponent) * reference[v])) << v;
    }
  }
}

// The escape phase: three tangles of the 10,000-seed property run (ROBUSTNESS.md §1) that the
// count-keeping sweeps leave tangled come out untangled with it.
TEST(Untangle, EscapePhaseOpensFoldsThatCountKeepingSweepsLeave)
{
  for (const EscapeTangle& tangle : EscapeTangles())
  {
    SCOPED_TRACE("seed " + std::to_string(tangle.Seed));
    const QuadMesh mesh = BuildMeshOrFail(tangle.Mesh);
    const std::vector<std::uint8_t> movable = MovableVertices(mesh, tangle.Pinned);
    UntangleSettings without;
    without.EscapeSweeps = 0;
    std::vector<Vector2> stuck = tangle.Mesh.Positions;
    const UntangleResult before = UntangleMesh(mesh, movable, without, SerialFor, stuck);
    std::vector<Vector2> escaped = tangle.Mesh.Positions;
    const UntangleResult after = UntangleMesh(mesh, movable, UntangleSettings{}, SerialFor, escaped);
    EXPECT_GT(before.InvertedAfter, 0) << "no longer needs the escape";
    EXPECT_EQ(after.InvertedAfter, 0);
    EXPECT_GT(after.EscapeSweeps, 0);
    EXPECT_EQ(CountInvertedQuads(mesh, escaped), 0);
    ExpectOnlyMovableVerticesMoved(tangle.Mesh.Positions, escaped, movable);
  }
}
