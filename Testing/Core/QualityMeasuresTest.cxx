// QualityMeasures.h: the quality figures of Table 1 against closed forms and hand cases.
#include "Quality/QualityMeasures.h"

#include "GradedQuadMesh.h"
#include "Quality/OddyDistortion.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

using namespace ElasticQuad;
using namespace ElasticQuadTest;

TEST(QualityMeasures, SideSizeErrorClosedForm)
{
  // |5 - 5| / 5 and |5 - 3| / 3.
  EXPECT_EQ(SideSizeError(Vector2(0, 0), Vector2(3, 4), 4.0, 6.0), 0.0);
  EXPECT_DOUBLE_EQ(SideSizeError(Vector2(0, 0), Vector2(3, 4), 2.0, 4.0), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(SideSizeError(Vector2(1, 1), Vector2(1, 2), 3.0, 1.0), 0.5);
  const std::uint64_t seed = TestSeed(801);
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int sample = 0; sample < 200; ++sample)
  {
    SCOPED_TRACE(CaseLabel(seed, sample));
    const Vector2 a(unit(random), unit(random));
    const Vector2 b(unit(random), unit(random));
    const double sa = 0.1 + unit(random), sb = 0.1 + unit(random);
    const double length = std::hypot(b.x() - a.x(), b.y() - a.y());
    const double desired = (sa + sb) / 2;
    EXPECT_NEAR(SideSizeError(a, b, sa, sb), std::abs(length - desired) / desired, 1e-14);
  }
}

TEST(QualityMeasures, GrowthSlopeErrorIsZeroForGeometricSizes)
{
  // Points on a line with edges 1, rho and sizes s0 rho^k: desired lengths (s_k + s_k+1)/2
  // grow by rho exactly as the edges do.
  for (const double rho : { 0.5, 1.0, 1.2, 2.0, 3.5 })
  {
    for (const double s0 : { 0.01, 1.0, 40.0 })
    {
      SCOPED_TRACE("rho=" + std::to_string(rho) + " s0=" + std::to_string(s0));
      const Vector2 direction(0.6, 0.8);
      const Vector2 before(2, 1);
      const Vector2 center = before + 3.0 * direction;
      const Vector2 after = center + 3.0 * rho * direction;
      EXPECT_NEAR(GrowthSlopeError(before, center, after, s0, s0 * rho, s0 * rho * rho), 0.0, 1e-12);
      // Not colinear: only lengths matter.
      const Vector2 bent = center + 3.0 * rho * Vector2(0.8, 0.6);
      EXPECT_NEAR(GrowthSlopeError(before, center, bent, s0, s0 * rho, s0 * rho * rho), 0.0, 1e-12);
    }
  }
}

TEST(QualityMeasures, GrowthSlopeErrorHandCases)
{
  // Edges 1 then 2: actual slope (2 - 1) / 1.5 = 2/3.
  const Vector2 a(0, 0), b(1, 0), c(3, 0);
  // Uniform sizes: desired slope 0, error atan(2/3) = 33.690067525979785 degrees.
  EXPECT_NEAR(GrowthSlopeError(a, b, c, 1, 1, 1), 33.690067525979785, 1e-12);
  // Sizes 1, 2, 3: desired lengths 1.5, 2.5, slope 1/2: atan(2/3) - atan(1/2) = 7.125016... deg.
  EXPECT_NEAR(GrowthSlopeError(a, b, c, 1, 2, 3), 33.690067525979785 - 26.56505117707799, 1e-12);
  // Walking the other way flips the sign.
  EXPECT_NEAR(GrowthSlopeError(c, b, a, 1, 1, 1), -33.690067525979785, 1e-12);
  EXPECT_NEAR(GrowthSlopeError(c, b, a, 3, 2, 1), -(33.690067525979785 - 26.56505117707799), 1e-12);
}

TEST(QualityMeasures, PercentileIsNumpyLinear)
{
  // numpy.percentile(values, p): rank p/100 (n - 1), linear between order statistics.
  EXPECT_DOUBLE_EQ(Percentile({ 1, 2, 3, 4 }, 0), 1.0);
  EXPECT_DOUBLE_EQ(Percentile({ 1, 2, 3, 4 }, 50), 2.5);
  EXPECT_DOUBLE_EQ(Percentile({ 1, 2, 3, 4 }, 99), 3.97);
  EXPECT_DOUBLE_EQ(Percentile({ 1, 2, 3, 4 }, 100), 4.0);
  EXPECT_DOUBLE_EQ(Percentile({ 5, 1, 4, 2, 3 }, 25), 2.0);
  EXPECT_DOUBLE_EQ(Percentile({ 5, 1, 4, 2, 3 }, 90), 4.6);
  EXPECT_NEAR(Percentile({ 30, 10, 20 }, 33.3), 16.66, 1e-12);
  EXPECT_DOUBLE_EQ(Percentile({ 7 }, 99), 7.0);
  EXPECT_DOUBLE_EQ(Percentile({}, 50), 0.0);
  EXPECT_DOUBLE_EQ(Percentile({ 2, 2, 2, 9 }, 99), 2.0 + 0.97 * 7.0);
}

TEST(QualityMeasures, UniformGridHasNoErrors)
{
  const PlanarMesh grid = UniformGrid(5, 4, 0.3, Vector2(1, 1));
  const QuadMesh mesh = BuildMeshOrFail(grid);
  const CellQuality cells = MeasureCells(mesh, grid.Positions, grid.Size);
  ASSERT_EQ(cells.OddyDistortion.size(), grid.Quads.size());
  for (std::size_t q = 0; q < grid.Quads.size(); ++q)
  {
    EXPECT_NEAR(cells.OddyDistortion[q], 0.0, 1e-12);
    EXPECT_NEAR(cells.SideSizeError[q], 0.0, 1e-14);
    ASSERT_FALSE(std::isnan(cells.GrowthError[q])) << "cell " << q;
    EXPECT_NEAR(cells.GrowthError[q], 0.0, 1e-12);
  }
  const QualitySummary summary = SummarizeQuality(mesh, grid.Positions, grid.Size);
  EXPECT_NEAR(summary.MeanOddyDistortion, 0.0, 1e-12);
  EXPECT_NEAR(summary.P99OddyDistortion, 0.0, 1e-12);
  EXPECT_NEAR(summary.MeanSideSizeError, 0.0, 1e-14);
  EXPECT_EQ(summary.SidesWithin10Percent, 1.0);
  EXPECT_NEAR(summary.MaxGrowthError, 0.0, 1e-12);
  EXPECT_NEAR(summary.MeanAbsGrowthError, 0.0, 1e-12);
  EXPECT_EQ(summary.InvertedCells, 0);
  // Two pairs at each of the 4 x 3 interior vertices.
  EXPECT_EQ(summary.GrowthPairs, 2 * 4 * 3);
}

TEST(QualityMeasures, OppositeNeighbourPairsOnAGrid)
{
  const PlanarMesh grid = UniformGrid(3, 3, 1.0);
  const QuadMesh mesh = BuildMeshOrFail(grid);
  const Index v = GridIndex(3, 1, 2);
  auto pairs = OppositeNeighbourPairs(mesh, v);
  ASSERT_EQ(pairs.size(), 2u);
  for (auto& [x, y] : pairs)
  {
    if (x > y)
    {
      std::swap(x, y);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  const std::pair<Index, Index> vertical(GridIndex(3, 1, 1), GridIndex(3, 1, 3));
  const std::pair<Index, Index> horizontal(GridIndex(3, 0, 2), GridIndex(3, 2, 2));
  std::vector<std::pair<Index, Index>> expected{ vertical, horizontal };
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(pairs, expected);
  EXPECT_TRUE(OppositeNeighbourPairs(mesh, GridIndex(3, 0, 2)).empty()); // boundary
}

TEST(QualityMeasures, GrowthErrorOfAStretchedColumn)
{
  // 2 x 2 cells with x = 0, 1, 3 and y = 0, 1, 2, uniform size 1: at the only interior
  // vertex the horizontal pair has edges 1, 2 (error atan(2/3) = 33.69 deg), the vertical
  // pair edges 1, 1 (error 0). Every cell holds 33.69.
  PlanarMesh grid = UniformGrid(2, 2, 1.0);
  for (int j = 0; j <= 2; ++j)
  {
    grid.Positions[GridIndex(2, 2, j)].x() = 3.0;
  }
  const QuadMesh mesh = BuildMeshOrFail(grid);
  const CellQuality cells = MeasureCells(mesh, grid.Positions, grid.Size);
  for (std::size_t q = 0; q < 4; ++q)
  {
    EXPECT_NEAR(cells.GrowthError[q], 33.690067525979785, 1e-12) << "cell " << q;
  }
  // Side size errors per cell: the worst side; cells on the right have a side of 2 (error 1).
  EXPECT_NEAR(cells.SideSizeError[0], 0.0, 1e-15);
  EXPECT_NEAR(cells.SideSizeError[1], 1.0, 1e-15);
  EXPECT_NEAR(cells.SideSizeError[2], 0.0, 1e-15);
  EXPECT_NEAR(cells.SideSizeError[3], 1.0, 1e-15);
  // Oddy of the 2:1 rectangles: (4 - 1)^2 / 8 = 1.125.
  EXPECT_NEAR(cells.OddyDistortion[1], 1.125, 1e-14);
  const QualitySummary summary = SummarizeQuality(mesh, grid.Positions, grid.Size);
  EXPECT_EQ(summary.GrowthPairs, 2);
  EXPECT_NEAR(summary.MaxGrowthError, 33.690067525979785, 1e-12);
  EXPECT_NEAR(summary.MeanAbsGrowthError, 33.690067525979785 / 2, 1e-12);
  EXPECT_NEAR(summary.MeanOddyDistortion, 1.125 / 2, 1e-14);
  // 12 edges: the 3 horizontal ones of the right column have length 2 (error 1), the other
  // 9 length 1 (error 0).
  EXPECT_NEAR(summary.MeanSideSizeError, 3.0 / 12.0, 1e-15);
  EXPECT_NEAR(summary.SidesWithin10Percent, 9.0 / 12.0, 1e-15);
  // P99 of {0, 0, 1.125, 1.125}: rank 2.97 -> 1.125.
  EXPECT_NEAR(summary.P99OddyDistortion, 1.125, 1e-14);
}

TEST(QualityMeasures, GrowthErrorIsNaNWithoutAValence4InteriorCorner)
{
  // A 2 x 2 grid plus one extra cell attached at the bottom right, all of whose corners are
  // on the boundary: the grid cells have the centre vertex, the extra one nothing.
  PlanarMesh grid = UniformGrid(2, 2, 1.0);
  const Index a = static_cast<Index>(grid.Positions.size());
  grid.Positions.emplace_back(3, 0);
  grid.Positions.emplace_back(3, 1);
  grid.Size.push_back(1.0);
  grid.Size.push_back(1.0);
  grid.Quads.push_back({ GridIndex(2, 2, 0), a, a + 1, GridIndex(2, 2, 1) });
  const QuadMesh mesh = BuildMeshOrFail(grid);
  const CellQuality cells = MeasureCells(mesh, grid.Positions, grid.Size);
  for (int q = 0; q < 4; ++q)
  {
    EXPECT_FALSE(std::isnan(cells.GrowthError[q])) << "cell " << q;
  }
  EXPECT_TRUE(std::isnan(cells.GrowthError[4]));

  // A strip of cells: no interior vertex at all.
  const PlanarMesh strip = UniformGrid(4, 1, 1.0);
  const QuadMesh stripMesh = BuildMeshOrFail(strip);
  const CellQuality stripCells = MeasureCells(stripMesh, strip.Positions, strip.Size);
  for (const double g : stripCells.GrowthError)
  {
    EXPECT_TRUE(std::isnan(g));
  }
  const QualitySummary summary = SummarizeQuality(stripMesh, strip.Positions, strip.Size);
  EXPECT_EQ(summary.GrowthPairs, 0);
  EXPECT_EQ(summary.MaxGrowthError, 0.0);
  EXPECT_EQ(summary.MeanAbsGrowthError, 0.0);

  // Interior vertices of valence 3 and 6 define no pairs either: the graded mesh's cells
  // with no interior valence-4 corner (edge midpoints) are NaN, the others are not.
  const PlanarMesh graded = GradedUnstructuredMesh(3, 0.1, 9);
  const QuadMesh gradedMesh = BuildMeshOrFail(graded);
  const CellQuality gradedCells = MeasureCells(gradedMesh, graded.Positions, graded.Size);
  for (std::size_t q = 0; q < graded.Quads.size(); ++q)
  {
    bool hasValence4Interior = false;
    for (const Index v : graded.Quads[q])
    {
      hasValence4Interior = hasValence4Interior ||
        (!gradedMesh.OnBoundary[v] && gradedMesh.NumberOfQuadsAt(v) == 4);
    }
    EXPECT_EQ(std::isnan(gradedCells.GrowthError[q]), !hasValence4Interior) << "cell " << q;
  }
}

TEST(QualityMeasures, SummaryCountsInvertedCells)
{
  // Drag vertex (2,2) of a 4 x 4 grid over its neighbour (3,3): count the cells with an
  // invalid corner independently.
  PlanarMesh grid = UniformGrid(4, 4, 1.0);
  const QuadMesh mesh = BuildMeshOrFail(grid);
  const QualitySummary clean = SummarizeQuality(mesh, grid.Positions, grid.Size);
  EXPECT_EQ(clean.InvertedCells, 0);
  grid.Positions[GridIndex(4, 2, 2)] = Vector2(3.3, 3.4);
  const Index expected = CountInvertedCells(grid.Positions, grid.Quads);
  ASSERT_GE(expected, 2);
  const QualitySummary summary = SummarizeQuality(mesh, grid.Positions, grid.Size);
  EXPECT_EQ(summary.InvertedCells, expected);
  // A concave (dart) cell counts too: pull (1,1) towards (2,2) so cell (1,1) is reflex there.
  PlanarMesh dart = UniformGrid(2, 2, 1.0);
  dart.Positions[GridIndex(2, 1, 1)] = Vector2(1.8, 1.8);
  const QuadMesh dartMesh = BuildMeshOrFail(dart);
  EXPECT_EQ(SummarizeQuality(dartMesh, dart.Positions, dart.Size).InvertedCells,
    CountInvertedCells(dart.Positions, dart.Quads));
  EXPECT_EQ(CountInvertedCells(dart.Positions, dart.Quads), 1);
}

namespace
{
// The growth error figures written out from the quad list alone (no QuadMesh): which
// vertices are on the boundary, their neighbours, which neighbours face each other, which
// vertices are structured, and the slope formula.
struct ReferenceGrowth
{
  double Max = 0.0, Mean = 0.0, MaxStructured = 0.0, MeanStructured = 0.0;
  Index Pairs = 0, StructuredPairs = 0;
};

ReferenceGrowth BruteForceGrowth(const std::vector<Vector2>& positions,
  const std::vector<Quad>& quads, const std::vector<double>& size)
{
  const std::size_t n = positions.size();
  std::map<std::pair<Index, Index>, int> edgeUses;
  std::vector<std::set<Index>> neighbours(n);
  std::vector<std::vector<std::size_t>> quadsAt(n);
  for (std::size_t q = 0; q < quads.size(); ++q)
  {
    for (int i = 0; i < 4; ++i)
    {
      const Index a = quads[q][i], b = quads[q][(i + 1) % 4];
      ++edgeUses[{ std::min(a, b), std::max(a, b) }];
      neighbours[a].insert(b);
      neighbours[b].insert(a);
      quadsAt[a].push_back(q);
    }
  }
  std::vector<bool> boundary(n, false);
  for (const auto& [edge, uses] : edgeUses)
  {
    if (uses == 1)
    {
      boundary[edge.first] = boundary[edge.second] = true;
    }
  }
  // Opposite pairs of v: two neighbours that are never both in one quad with v.
  auto opposite = [&](Index v) {
    std::vector<std::pair<Index, Index>> pairs;
    if (boundary[v] || neighbours[v].size() != 4 || quadsAt[v].size() != 4)
    {
      return pairs;
    }
    const std::vector<Index> around(neighbours[v].begin(), neighbours[v].end());
    for (int i = 0; i < 4; ++i)
    {
      for (int k = i + 1; k < 4; ++k)
      {
        bool together = false;
        for (const std::size_t q : quadsAt[v])
        {
          const Quad& quad = quads[q];
          together = together ||
            (std::count(quad.begin(), quad.end(), around[i]) &&
              std::count(quad.begin(), quad.end(), around[k]));
        }
        if (!together)
        {
          pairs.emplace_back(around[i], around[k]);
        }
      }
    }
    return pairs.size() == 2 ? pairs : std::vector<std::pair<Index, Index>>();
  };
  ReferenceGrowth result;
  double total = 0.0, totalStructured = 0.0;
  for (Index v = 0; v < static_cast<Index>(n); ++v)
  {
    const auto pairs = opposite(v);
    bool structured = !pairs.empty();
    for (const Index w : neighbours[v])
    {
      structured = structured && !opposite(w).empty();
    }
    for (const auto& [a, c] : pairs)
    {
      const double l1 = std::hypot(positions[v].x() - positions[a].x(), positions[v].y() - positions[a].y());
      const double l2 = std::hypot(positions[c].x() - positions[v].x(), positions[c].y() - positions[v].y());
      const double L1 = (size[a] + size[v]) / 2, L2 = (size[v] + size[c]) / 2;
      const double degrees = 180.0 / 3.14159265358979323846;
      const double error = std::abs(std::atan((l2 - l1) / ((l1 + l2) / 2)) -
                             std::atan((L2 - L1) / ((L1 + L2) / 2))) * degrees;
      result.Max = std::max(result.Max, error);
      total += error;
      ++result.Pairs;
      if (structured)
      {
        result.MaxStructured = std::max(result.MaxStructured, error);
        totalStructured += error;
        ++result.StructuredPairs;
      }
    }
  }
  result.Mean = result.Pairs ? total / result.Pairs : 0.0;
  result.MeanStructured = result.StructuredPairs ? totalStructured / result.StructuredPairs : 0.0;
  return result;
}

void ExpectGrowthMatchesBruteForce(const std::vector<Vector2>& positions,
  const std::vector<Quad>& quads, const std::vector<double>& size)
{
  const QuadMesh mesh = BuildMeshOrFail({ positions, quads, size });
  const QualitySummary summary = SummarizeQuality(mesh, positions, size);
  const ReferenceGrowth reference = BruteForceGrowth(positions, quads, size);
  ASSERT_GT(reference.StructuredPairs, 0);
  // The two figures differ on these meshes: some pairs sit beside irregular or boundary
  // vertices.
  ASSERT_LT(reference.StructuredPairs, reference.Pairs);
  ASSERT_NE(reference.MeanStructured, reference.Mean);
  EXPECT_EQ(summary.GrowthPairs, reference.Pairs);
  EXPECT_EQ(summary.StructuredGrowthPairs, reference.StructuredPairs);
  EXPECT_NEAR(summary.MaxGrowthError, reference.Max, 1e-10);
  EXPECT_NEAR(summary.MeanAbsGrowthError, reference.Mean, 1e-10);
  EXPECT_NEAR(summary.MaxGrowthErrorStructured, reference.MaxStructured, 1e-10);
  EXPECT_NEAR(summary.MeanAbsGrowthErrorStructured, reference.MeanStructured, 1e-10);
  Index structured = 0;
  for (Index v = 0; v < mesh.NumberOfPoints; ++v)
  {
    structured += IsStructuredVertex(mesh, v) ? 1 : 0;
  }
  EXPECT_EQ(2 * structured, reference.StructuredPairs);
}
} // namespace

TEST(QualityMeasures, StructuredGrowthErrorMatchesBruteForceOnAPerturbedGrid)
{
  // 7 x 7 grid, interior perturbed, a size field that grows along x: the vertices next to
  // the boundary have four edges but a boundary neighbour, so only the inner 4 x 4 block is
  // structured.
  PlanarMesh grid = UniformGrid(7, 7, 1.0);
  PerturbGridInterior(grid, 7, 7, 1.0, 0.2, TestSeed(1801));
  for (std::size_t v = 0; v < grid.Size.size(); ++v)
  {
    grid.Size[v] = 0.8 + 0.1 * grid.Positions[v].x();
  }
  ExpectGrowthMatchesBruteForce(grid.Positions, grid.Quads, grid.Size);
  const QuadMesh mesh = BuildMeshOrFail(grid);
  Index structured = 0;
  for (Index v = 0; v < mesh.NumberOfPoints; ++v)
  {
    structured += IsStructuredVertex(mesh, v) ? 1 : 0;
  }
  EXPECT_EQ(structured, 16);
}

TEST(QualityMeasures, StructuredGrowthErrorMatchesBruteForceOnAnUnstructuredMesh)
{
  // The benchmark generator's mesh: valence 3-6 mixed, structured patches at the centres of
  // merged quads.
  ElasticQuadMeshes::GradedQuadMeshOptions options;
  options.TargetVertices = 3000;
  options.MergeProbability = 0.6;
  options.Seed = TestSeed(1802);
  const ElasticQuadMeshes::GradedQuadMesh graded =
    ElasticQuadMeshes::MakeGradedQuadMesh(options);
  ExpectGrowthMatchesBruteForce(graded.Positions, graded.Quads, graded.Size);
}
