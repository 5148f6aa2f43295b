// The triangles of a quad-dominant mesh: their distortion against the mean-ratio closed form,
// their place in the topology and the orientation, their shape spring against finite
// differences, the solve of a vertex among triangles against a brute-force minimiser of the
// springs' energy, and whole-mesh smoothing that moves their vertices without inverting any
// cell.
#include "Elastic/Guard.h"
#include "Elastic/VertexSolver.h"
#include "Mesh/Orientation.h"
#include "Quality/OddyDistortion.h"
#include "Quality/QualityMeasures.h"
#include "Solve/Sweeps.h"

#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

using namespace ElasticQuad;
using namespace ElasticQuadTest;

namespace
{
// Oddy's value through the mean ratio eta = 4 sqrt(3) A / (l1^2 + l2^2 + l3^2), the
// triangle quality of the literature: Q = 1/eta, D = 2 (Q^2 - 1).
double MeanRatioDistortion(const std::array<Vector2, 3>& t)
{
  const double area = 0.5 * CrossReference(t[1] - t[0], t[2] - t[0]);
  const double squares =
    (t[1] - t[0]).squaredNorm() + (t[2] - t[1]).squaredNorm() + (t[0] - t[2]).squaredNorm();
  const double q = squares / (4.0 * std::sqrt(3.0) * area);
  return 2.0 * (q * q - 1.0);
}

// An n x n UniformGrid with the quads of `split` cut into two triangles along the diagonal
// from their first corner: a quad-dominant mesh like gmsh's recombination leaves.
struct MixedMesh
{
  PlanarMesh Grid;
  std::vector<Triangle> Triangles;
};
MixedMesh SplitGrid(int n, const std::vector<int>& split)
{
  MixedMesh mixed{ UniformGrid(n, n, 1.0), {} };
  std::vector<Quad> kept;
  for (int q = 0; q < static_cast<int>(mixed.Grid.Quads.size()); ++q)
  {
    const Quad& quad = mixed.Grid.Quads[q];
    if (std::find(split.begin(), split.end(), q) == split.end())
    {
      kept.push_back(quad);
      continue;
    }
    mixed.Triangles.push_back({ quad[0], quad[1], quad[2] });
    mixed.Triangles.push_back({ quad[0], quad[2], quad[3] });
  }
  mixed.Grid.Quads = kept;
  return mixed;
}

QuadMesh BuildOrFail(const MixedMesh& mixed)
{
  QuadMeshOrError built = BuildQuadMesh(
    static_cast<Index>(mixed.Grid.Positions.size()), mixed.Grid.Quads, mixed.Triangles);
  EXPECT_EQ(built.Error, "");
  return built.Mesh;
}

// The energy whose gradient VertexForce is, for a vertex with side and triangle springs only:
// a side's force phi(l) w/l, phi(l) = (l - L)/L E(l), has the potential int_L^l phi (Simpson
// with 200 panels); a triangle spring's E g(w) has E (l - L)^2 / (2L).
double ReferenceEnergy(const VertexSprings& springs, const SpringParameters& parameters,
  const Vector2& p)
{
  double energy = 0.0;
  for (std::size_t i = 0; i < springs.SideEnds.size(); ++i)
  {
    const double rest = springs.SideRestLengths[i];
    const double length = (p - springs.SideEnds[i]).norm();
    const auto phi = [&](double l) {
      const double c = parameters.SideStiffnessC;
      const double d = parameters.SideStiffnessD;
      return (l - rest) / rest * (1.0 + std::exp(c * (std::abs(1.0 - rest / l) - d)));
    };
    const int panels = 200;
    const double h = (length - rest) / panels;
    double sum = phi(rest) + phi(length);
    for (int k = 1; k < panels; ++k)
    {
      sum += (k % 2 == 1 ? 4.0 : 2.0) * phi(rest + k * h);
    }
    energy += sum * h / 3.0;
  }
  for (const TriangleSpringInput& triangle : springs.Triangles)
  {
    const double l = (p - 0.5 * (triangle.B + triangle.C)).norm();
    energy += triangle.Stiffness * (l - triangle.RestLength) * (l - triangle.RestLength) /
      (2.0 * triangle.RestLength);
  }
  return energy;
}
} // namespace

TEST(Triangle, DistortionIsTheMeanRatioFormAndZeroForEquilateral)
{
  std::mt19937_64 random(TestSeed(41));
  SCOPED_TRACE(TestSeed(41));
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  const double pi = std::acos(-1.0);
  for (const double angle : { 0.0, 0.3, 2.0 })
  {
    const Vector2 o(uniform(random), uniform(random));
    const double s = std::exp(uniform(random) * 5.0);
    std::array<Vector2, 3> equilateral;
    for (int i = 0; i < 3; ++i)
    {
      equilateral[i] = o + s * Vector2(std::cos(angle + 2.0 * pi * i / 3.0),
                                 std::sin(angle + 2.0 * pi * i / 3.0));
    }
    EXPECT_NEAR(TriangleDistortion(equilateral), 0.0, 1e-12);
  }
  for (int sample = 0; sample < 200; ++sample)
  {
    std::array<Vector2, 3> t{ Vector2(uniform(random), uniform(random)),
      Vector2(uniform(random), uniform(random)), Vector2(uniform(random), uniform(random)) };
    if (CrossReference(t[1] - t[0], t[2] - t[0]) < 0.0)
    {
      std::swap(t[1], t[2]);
    }
    const double reference = MeanRatioDistortion(t);
    if (!(reference < 1e5))
    {
      continue; // nearly flat: the clamp decides
    }
    // The same at every corner: the rotated vertex orders are the same triangle.
    for (const std::array<Vector2, 3>& rotated :
      { t, std::array<Vector2, 3>{ t[1], t[2], t[0] }, std::array<Vector2, 3>{ t[2], t[0], t[1] } })
    {
      EXPECT_NEAR(TriangleDistortion(rotated), reference, 1e-9 * (1.0 + reference)) << sample;
    }
    EXPECT_FALSE(IsInvertedTriangle(t));
    const std::array<Vector2, 3> clockwise{ t[0], t[2], t[1] };
    EXPECT_TRUE(IsInvertedTriangle(clockwise));
    EXPECT_EQ(TriangleDistortion(clockwise), InvertedCornerDistortion);
  }
  // The right isosceles triangle: sides 1, 1, sqrt(2), eta = sqrt(3)/2, D = 2 (4/3 - 1).
  EXPECT_NEAR(
    TriangleDistortion({ Vector2(0, 0), Vector2(1, 0), Vector2(0, 1) }), 2.0 / 3.0, 1e-14);
}

TEST(Triangle, MeshTopologyCountsTriangleSides)
{
  // A 2 x 2 grid whose lower-left cell is two triangles: the diagonal 0-4 is a side, the
  // centre 4 is interior, the outer ring is boundary.
  const MixedMesh mixed = SplitGrid(2, { 0 });
  const QuadMesh mesh = BuildOrFail(mixed);
  ASSERT_EQ(mesh.Triangles.size(), 2u);
  EXPECT_EQ(mesh.NumberOfTrianglesAt(4), 2);
  EXPECT_EQ(mesh.NumberOfTrianglesAt(0), 2);
  EXPECT_EQ(mesh.NumberOfQuadsAt(0), 0);
  EXPECT_TRUE(mesh.IsUsed(0));
  EXPECT_EQ(mesh.NumberOfNeighboursOf(4), 5); // 1, 3, 5, 7 and the diagonal's 0
  EXPECT_EQ(mesh.NumberOfEdges(), 13u);       // the 12 grid edges and the diagonal
  for (Index v = 0; v < 9; ++v)
  {
    EXPECT_EQ(mesh.OnBoundary[v], v == 4 ? 0 : 1) << v;
  }
  const std::vector<std::uint8_t> onTriangle = TriangleVertices(mesh);
  EXPECT_EQ(onTriangle, (std::vector<std::uint8_t>{ 1, 1, 0, 1, 1, 0, 0, 0, 0 }));

  EXPECT_TRUE(ContainsText(BuildQuadMesh(9, mixed.Grid.Quads, { { 0, 1, 1 } }).Error,
    "cell 3 uses point 1 twice (a degenerate triangle)"));
  EXPECT_TRUE(ContainsText(BuildQuadMesh(9, mixed.Grid.Quads, { { 0, 1, 9 } }).Error,
    "cell 3 refers to point 9, which does not exist"));
  std::vector<Triangle> third = mixed.Triangles;
  third.push_back({ 1, 4, 2 }); // the side 1-4 once more
  EXPECT_TRUE(ContainsText(BuildQuadMesh(9, mixed.Grid.Quads, third).Error,
    "the edge between points 1 and 4 is shared by 3 cells (at most 2 allowed)"));
}

TEST(Triangle, OrientationFollowsTheQuadsAndTheTrianglesOwnArea)
{
  MixedMesh mixed = SplitGrid(3, { 4 });
  mixed.Triangles[0] = { mixed.Triangles[0][0], mixed.Triangles[0][2], mixed.Triangles[0][1] };
  QuadMesh mesh = BuildOrFail(mixed);
  OrientationResult result = OrientQuadsCounterClockwise(mesh, mixed.Grid.Positions);
  EXPECT_EQ(result.Error, "");
  EXPECT_EQ(result.FlippedTriangles, 1);
  for (const Triangle& t : mesh.Triangles)
  {
    EXPECT_FALSE(IsInvertedTriangle(TriangleCorners(mixed.Grid.Positions, t)));
  }
  // The corners of the vertex lists follow the flip.
  for (Index v = 0; v < mesh.NumberOfPoints; ++v)
  {
    for (Index n = mesh.VertexTriangleOffsets[v]; n < mesh.VertexTriangleOffsets[v + 1]; ++n)
    {
      EXPECT_EQ(mesh.Triangles[mesh.VertexTriangles[n]][mesh.VertexTriangleCorners[n]], v);
    }
  }
  // A triangle inverted with its neighbours is left inverted (not "repaired"), like a quad.
  std::vector<Vector2> folded = mixed.Grid.Positions;
  const Index apex = 5; // vertex (1, 1) of the 3 x 3 grid, a corner of the split cell 4
  folded[apex] = Vector2(2.4, 2.4);
  QuadMesh again = BuildOrFail(mixed);
  EXPECT_EQ(OrientQuadsCounterClockwise(again, folded).Error, "");
  Index inverted = 0;
  for (const Triangle& t : again.Triangles)
  {
    inverted += IsInvertedTriangle(TriangleCorners(folded, t)) ? 1 : 0;
  }
  EXPECT_GT(inverted, 0);
}

TEST(Triangle, ShapeSpringAndVertexForceJacobiansMatchFiniteDifferences)
{
  // The centre of a 2 x 2 grid with all four cells split: a vertex of six of the eight triangles.
  MixedMesh mixed = SplitGrid(2, { 0, 1, 2, 3 });
  PerturbGridInterior(mixed.Grid, 2, 2, 1.0, 0.2, TestSeed(7));
  mixed.Grid.Size = { 1.0, 1.1, 1.2, 0.9, 1.0, 1.3, 1.1, 0.8, 1.0 };
  const QuadMesh mesh = BuildOrFail(mixed);
  SpringParameters parameters;
  VertexSprings springs;
  GatherVertexSprings(mesh, mixed.Grid.Positions, mixed.Grid.Size, parameters, 4, springs);
  ASSERT_EQ(springs.Triangles.size(), 6u); // the centre is a corner of 6 of the 8 triangles
  EXPECT_TRUE(springs.Diagonals.empty());
  for (const TriangleSpringInput& triangle : springs.Triangles)
  {
    EXPECT_GE(triangle.Stiffness, 1.0);
    EXPECT_GT(triangle.RestLength, 0.0);
  }
  const double h = 1e-6;
  for (const Vector2& t : { Vector2(0.0, 0.0), Vector2(0.05, -0.03), Vector2(-0.1, 0.08) })
  {
    const SpringForce one = TriangleSpring(springs.Triangles[0], springs.Position + t);
    const SpringForce all = VertexForce(springs, parameters, t);
    for (int k = 0; k < 2; ++k)
    {
      Vector2 dt = Vector2::Zero();
      dt[k] = h;
      const TriangleSpringInput& first = springs.Triangles[0];
      const Vector2 dOne = (TriangleSpring(first, springs.Position + t + dt).Force -
                             TriangleSpring(first, springs.Position + t - dt).Force) /
        (2.0 * h);
      const Vector2 dAll = (VertexForce(springs, parameters, t + dt).Force -
                             VertexForce(springs, parameters, t - dt).Force) /
        (2.0 * h);
      EXPECT_NEAR((one.Jacobian.col(k) - dOne).norm(), 0.0, 1e-6);
      EXPECT_NEAR((all.Jacobian.col(k) - dAll).norm(), 0.0, 1e-5);
    }
  }
}

TEST(Triangle, VertexAmongTrianglesSolvesToTheBruteForceEnergyMinimum)
{
  const std::uint64_t seed = TestSeed(11);
  SCOPED_TRACE(seed);
  for (int sample = 0; sample < 3; ++sample)
  {
    MixedMesh mixed = SplitGrid(2, { 0, 1, 2, 3 });
    PerturbGridInterior(mixed.Grid, 2, 2, 1.0, 0.25, seed + sample);
    std::mt19937_64 random(seed + 100 + sample);
    std::uniform_real_distribution<double> uniform(0.8, 1.25);
    for (double& s : mixed.Grid.Size)
    {
      s = uniform(random);
    }
    const QuadMesh mesh = BuildOrFail(mixed);
    SpringParameters parameters;
    NewtonSettings newton;
    newton.MaximumIterations = 100;
    newton.DistortionBound = std::numeric_limits<double>::infinity();
    VertexSprings springs;
    GatherVertexSprings(mesh, mixed.Grid.Positions, mixed.Grid.Size, parameters, 4, springs);
    const Vector2 solved = springs.Position + SolveVertex(springs, parameters, newton).Displacement;
    // Scan a 101 x 101 grid of half-width 0.5, then twice a grid of a tenth of the width
    // around the best point found.
    Vector2 best = springs.Position;
    double bestEnergy = ReferenceEnergy(springs, parameters, best);
    for (double width = 0.5; width > 1e-3; width *= 0.1)
    {
      const Vector2 centre = best;
      for (int i = -50; i <= 50; ++i)
      {
        for (int j = -50; j <= 50; ++j)
        {
          const Vector2 p = centre + width / 50.0 * Vector2(i, j);
          const double energy = ReferenceEnergy(springs, parameters, p);
          if (energy < bestEnergy)
          {
            bestEnergy = energy;
            best = p;
          }
        }
      }
    }
    EXPECT_LT((solved - best).norm(), 2e-4)
      << "sample " << sample << " solved " << solved.transpose() << " brute force "
      << best.transpose();
    EXPECT_LE(ReferenceEnergy(springs, parameters, solved), bestEnergy + 1e-9) << sample;
  }
}

TEST(Triangle, GuardRejectsAMoveThatInvertsATriangle)
{
  MixedMesh mixed = SplitGrid(2, { 0, 1, 2, 3 });
  const QuadMesh mesh = BuildOrFail(mixed);
  VertexSprings springs;
  GatherVertexSprings(mesh, mixed.Grid.Positions, mixed.Grid.Size, SpringParameters{}, 4, springs);
  const Vector2 from = springs.Position;
  const double off = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(KeepsQuadsAcceptable(springs, from, from + Vector2(0.2, 0.1), off));
  // Below the side 0-1 (y < 0) the triangle {0, 1, 4} is inverted; on vertex 1 it is flat.
  EXPECT_FALSE(KeepsQuadsAcceptable(springs, from, Vector2(1.2, -0.1), off));
  EXPECT_FALSE(KeepsQuadsAcceptable(springs, from, Vector2(1.0, 0.0), off));
  // The distortion guard counts triangles: beside the side 1-5, {1, 5, 4} is a valid sliver
  // (area 0.025, distortion about 600), refused under the default bound only.
  EXPECT_TRUE(KeepsQuadsAcceptable(springs, from, Vector2(1.4, 0.45), off));
  EXPECT_FALSE(KeepsQuadsAcceptable(springs, from, Vector2(1.4, 0.45), 2.0));
}

TEST(Triangle, QuadDominantMeshIsSmoothedWithoutInversionAndTrianglesMove)
{
  const int n = 8;
  for (const SweepMode mode : { SweepMode::ColoredGaussSeidel, SweepMode::Jacobi })
  {
    SCOPED_TRACE(static_cast<int>(mode));
    MixedMesh mixed = SplitGrid(n, { 9, 10, 20, 27, 36, 45, 46, 53 });
    PerturbGridInterior(mixed.Grid, n, n, 1.0, 0.3, TestSeed(23));
    const QuadMesh mesh = BuildOrFail(mixed);
    const std::vector<std::uint8_t> movable = MovableVertices(mesh, {});
    const std::vector<std::uint8_t> onTriangle = TriangleVertices(mesh);
    SmoothingSettings settings;
    settings.Mode = mode;
    settings.MaximumSweeps = 200;
    std::vector<Vector2> one = mixed.Grid.Positions;
    SmoothMesh(mesh, mixed.Grid.Size, movable, settings, ThreadedFor(1), nullptr, one);
    std::vector<Vector2> two = mixed.Grid.Positions;
    SmoothMesh(mesh, mixed.Grid.Size, movable, settings, ThreadedFor(2), nullptr, two);
    EXPECT_EQ(one, two);
    ExpectOnlyMovableVerticesMoved(mixed.Grid.Positions, one, movable);
    int trianglesMoved = 0;
    for (Index v = 0; v < mesh.NumberOfPoints; ++v)
    {
      trianglesMoved += onTriangle[v] && movable[v] && one[v] != mixed.Grid.Positions[v] ? 1 : 0;
    }
    EXPECT_GT(trianglesMoved, 10);
    const QualitySummary before = SummarizeQuality(mesh, mixed.Grid.Positions, mixed.Grid.Size);
    const QualitySummary after = SummarizeQuality(mesh, one, mixed.Grid.Size);
    EXPECT_EQ(before.InvertedCells, 0);
    EXPECT_EQ(after.InvertedCells, 0);
    EXPECT_LT(after.P99OddyDistortion, 0.8 * before.P99OddyDistortion);
    EXPECT_LT(after.MeanSideSizeError, before.MeanSideSizeError);
    // The triangles themselves improve: their worst distortion falls.
    double worstBefore = 0.0;
    double worstAfter = 0.0;
    for (const Triangle& t : mesh.Triangles)
    {
      worstBefore =
        std::max(worstBefore, TriangleDistortion(TriangleCorners(mixed.Grid.Positions, t)));
      worstAfter = std::max(worstAfter, TriangleDistortion(TriangleCorners(one, t)));
    }
    EXPECT_LT(worstAfter, worstBefore);
  }
}

TEST(Triangle, BaselinesAndUntanglingLeaveTriangleVerticesWhereTheyAre)
{
  const int n = 6;
  MixedMesh mixed = SplitGrid(n, { 14, 15 });
  PerturbGridInterior(mixed.Grid, n, n, 1.0, 0.3, TestSeed(5));
  const QuadMesh mesh = BuildOrFail(mixed);
  const std::vector<std::uint8_t> movable = MovableVertices(mesh, {});
  const std::vector<std::uint8_t> onTriangle = TriangleVertices(mesh);
  for (const SmoothingMethod method : { SmoothingMethod::Laplacian, SmoothingMethod::Product })
  {
    SmoothingSettings settings;
    settings.Method = method;
    settings.MaximumSweeps = 20;
    std::vector<Vector2> positions = mixed.Grid.Positions;
    SmoothMesh(mesh, mixed.Grid.Size, movable, settings, ThreadedFor(2), nullptr, positions);
    int moved = 0;
    for (Index v = 0; v < mesh.NumberOfPoints; ++v)
    {
      if (onTriangle[v])
      {
        EXPECT_EQ(positions[v], mixed.Grid.Positions[v]) << v;
      }
      moved += positions[v] != mixed.Grid.Positions[v] ? 1 : 0;
    }
    EXPECT_GT(moved, 0);
  }
  const MovableByPhase phases = SplitMovable(mesh, movable, SmoothingMethod::Elastic);
  for (Index v = 0; v < mesh.NumberOfPoints; ++v)
  {
    EXPECT_EQ(phases.Sweeps[v], movable[v]);
    EXPECT_EQ(phases.QuadsOnly[v], onTriangle[v] ? 0 : movable[v]);
  }
}

TEST(Triangle, ColoursNeverRepeatInATriangle)
{
  MixedMesh mixed = SplitGrid(6, { 0, 7, 14, 21, 28, 35, 8, 15 });
  const QuadMesh mesh = BuildOrFail(mixed);
  const std::vector<std::uint8_t> movable = MovableVertices(mesh, {});
  const std::vector<int> colour = ColorMovableVertices(mesh, movable);
  for (const Triangle& t : mesh.Triangles)
  {
    for (int i = 0; i < 3; ++i)
    {
      const Index a = t[i];
      const Index b = t[(i + 1) % 3];
      if (movable[a] && movable[b])
      {
        EXPECT_NE(colour[a], colour[b]);
      }
    }
  }
}

TEST(Triangle, CellQualityGivesTrianglesTheirDistortionAndNoGrowthError)
{
  MixedMesh mixed = SplitGrid(3, { 4 });
  const QuadMesh mesh = BuildOrFail(mixed);
  const CellQuality cells = MeasureCells(mesh, mixed.Grid.Positions, mixed.Grid.Size);
  ASSERT_EQ(cells.OddyDistortion.size(), 10u); // 8 quads, then 2 triangles
  for (std::size_t c = 8; c < 10; ++c)
  {
    EXPECT_NEAR(cells.OddyDistortion[c], 2.0 / 3.0, 1e-14); // right isosceles halves
    EXPECT_TRUE(std::isnan(cells.GrowthError[c]));
    EXPECT_NEAR(cells.SideSizeError[c], std::sqrt(2.0) - 1.0, 1e-14); // the diagonal
  }
  const QualitySummary summary = SummarizeQuality(mesh, mixed.Grid.Positions, mixed.Grid.Size);
  EXPECT_NEAR(summary.MeanOddyDistortion, 2.0 * (2.0 / 3.0) / 10.0, 1e-14);
}
