// The baseline methods run through the sweeps (SmoothingSettings::Method): each method's
// defining property at convergence and the guarantees every method shares with the elastic
// one (fixed points, boundary and pinned vertices bit for bit, no inversion, the distortion
// guard, thread-count independence).
#include "Solve/Sweeps.h"

#include "Quality/QualityMeasures.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

using namespace ElasticQuad;
using namespace ElasticQuadTest;

namespace
{
const SmoothingMethod Baselines[] = { SmoothingMethod::Laplacian, SmoothingMethod::Giuliani,
  SmoothingMethod::GiulianiSarrateHuerta, SmoothingMethod::Product };
const SmoothingMethod AllMethods[] = { SmoothingMethod::Elastic, SmoothingMethod::Laplacian,
  SmoothingMethod::Giuliani, SmoothingMethod::GiulianiSarrateHuerta, SmoothingMethod::Product };
const SweepMode AllModes[] = { SweepMode::Jacobi, SweepMode::GaussSeidel,
  SweepMode::ColoredGaussSeidel };

SmoothingSettings Settings(SmoothingMethod method, SweepMode mode)
{
  SmoothingSettings settings;
  settings.Method = method;
  settings.Mode = mode;
  return settings;
}

std::string Label(SmoothingMethod method, SweepMode mode)
{
  return std::string(SmoothingMethodName(method)) + " / " +
    (mode == SweepMode::Jacobi ? "jacobi"
        : mode == SweepMode::GaussSeidel ? "gauss-seidel"
                                         : "colored-gauss-seidel");
}

// The number of vertices whose coordinates differ (bitwise) between a and b.
int CountDifferent(const std::vector<Vector2>& a, const std::vector<Vector2>& b)
{
  int different = 0;
  for (std::size_t v = 0; v < a.size(); ++v)
  {
    different += (a[v].x() == b[v].x() && a[v].y() == b[v].y()) ? 0 : 1;
  }
  return different;
}

} // namespace

TEST(BaselineSweeps, UniformGridIsAFixedPointOfEveryMethodAndSweepMode)
{
  const double h = 0.3;
  const PlanarMesh grid = UniformGrid(5, 4, h, Vector2(-1, 2));
  const QuadMesh mesh = BuildMeshOrFail(grid);
  for (const SmoothingMethod method : AllMethods)
  {
    for (const SweepMode mode : AllModes)
    {
      SCOPED_TRACE(Label(method, mode));
      std::vector<Vector2> positions = grid.Positions;
      const SmoothingResult result = SmoothMesh(mesh, grid.Size, MovableVertices(mesh, {}),
        Settings(method, mode), SerialFor, nullptr, positions);
      EXPECT_TRUE(result.Converged);
      EXPECT_EQ(result.Sweeps, 1);
      double largest = 0.0;
      for (std::size_t v = 0; v < positions.size(); ++v)
      {
        largest = std::max(largest, (positions[v] - grid.Positions[v]).norm());
      }
      EXPECT_LT(largest, 1e-12 * h);
    }
  }
}

TEST(BaselineSweeps, LaplacianConvergesToTheNeighbourAverage)
{
  // A perturbed 6 x 6 grid settles back where the guard never binds (the grid itself), so
  // at convergence every interior vertex is the mean of its four grid neighbours, which the
  // test takes from the grid indices, not from the core's adjacency.
  const int n = 6;
  const double h = 0.5;
  PlanarMesh grid = UniformGrid(n, n, h);
  PerturbGridInterior(grid, n, n, h, 0.25, 703);
  const QuadMesh mesh = BuildMeshOrFail(grid);
  for (const SweepMode mode : AllModes)
  {
    SCOPED_TRACE(Label(SmoothingMethod::Laplacian, mode));
    SmoothingSettings settings = Settings(SmoothingMethod::Laplacian, mode);
    settings.Tolerance = 1e-12;
    settings.MaximumSweeps = 5000;
    std::vector<Vector2> positions = grid.Positions;
    const SmoothingResult result =
      SmoothMesh(mesh, grid.Size, MovableVertices(mesh, {}), settings, SerialFor, nullptr, positions);
    EXPECT_TRUE(result.Converged);
    double largest = 0.0;
    for (int j = 1; j < n; ++j)
    {
      for (int i = 1; i < n; ++i)
      {
        const Vector2 mean = 0.25 *
          (positions[GridIndex(n, i - 1, j)] + positions[GridIndex(n, i + 1, j)] +
            positions[GridIndex(n, i, j - 1)] + positions[GridIndex(n, i, j + 1)]);
        largest = std::max(largest, (positions[GridIndex(n, i, j)] - mean).norm());
      }
    }
    EXPECT_LT(largest, 1e-9 * h);
    // The discrete harmonic map with a uniform boundary is the uniform grid.
    EXPECT_LT(WorstReferenceOddy(positions, grid.Quads), 1e-8);
  }
}

TEST(BaselineSweeps, BoundaryAndPinnedStayBitwiseNoCellInvertsAndTheGuardHolds)
{
  const PlanarMesh& graded = RoughGradedMesh();
  const QuadMesh mesh = BuildMeshOrFail(graded);
  ASSERT_EQ(CountInvertedCells(graded.Positions, graded.Quads), 0);
  std::vector<std::uint8_t> pinned(mesh.NumberOfPoints, 0);
  for (Index v = 0; v < mesh.NumberOfPoints; v += 7)
  {
    pinned[v] = 1;
  }
  const std::vector<std::uint8_t> movable = MovableVertices(mesh, pinned);
  const double worstInput = WorstReferenceOddy(graded.Positions, graded.Quads);
  for (const SmoothingMethod method : Baselines)
  {
    for (const SweepMode mode : AllModes)
    {
      SCOPED_TRACE(Label(method, mode));
      SmoothingSettings settings = Settings(method, mode);
      settings.MaximumSweeps = 300;
      std::vector<Vector2> positions = graded.Positions;
      SmoothMesh(mesh, graded.Size, movable, settings, SerialFor, nullptr, positions);
      const int moved = ExpectOnlyMovableVerticesMoved(graded.Positions, positions, movable);
      const int free = static_cast<int>(std::count(movable.begin(), movable.end(), 1));
      EXPECT_GT(moved, free / 2) << "too few vertices moved for the test to mean anything";
      EXPECT_EQ(CountInvertedCells(positions, graded.Quads), 0);
      EXPECT_LE(WorstReferenceOddy(positions, graded.Quads),
        std::max(worstInput, settings.Newton.DistortionBound) * (1 + 1e-12));
    }
  }
}

TEST(BaselineSweeps, ParallelSweepsAreIndependentOfTheThreadCount)
{
  const PlanarMesh& graded = RoughGradedMesh();
  const QuadMesh mesh = BuildMeshOrFail(graded);
  const std::vector<std::uint8_t> movable = MovableVertices(mesh, {});
  for (const SmoothingMethod method : Baselines)
  {
    for (const SweepMode mode : { SweepMode::Jacobi, SweepMode::ColoredGaussSeidel })
    {
      SCOPED_TRACE(Label(method, mode));
      SmoothingSettings settings = Settings(method, mode);
      settings.MaximumSweeps = 20;
      settings.Tolerance = 0.0;
      std::vector<Vector2> one = graded.Positions;
      const SmoothingResult serial =
        SmoothMesh(mesh, graded.Size, movable, settings, ThreadedFor(1), nullptr, one);
      std::vector<Vector2> two = graded.Positions;
      const SmoothingResult parallel =
        SmoothMesh(mesh, graded.Size, movable, settings, ThreadedFor(2), nullptr, two);
      EXPECT_EQ(CountDifferent(one, two), 0);
      EXPECT_EQ(serial.LargestRelativeMove, parallel.LargestRelativeMove);
      EXPECT_GT(CountDifferent(one, graded.Positions), 0) << "the mesh must have moved";
    }
  }
}

TEST(BaselineSweeps, EveryBaselineConvergesAndImprovesTheWorstCells)
{
  const PlanarMesh& graded = RoughGradedMesh();
  const QuadMesh mesh = BuildMeshOrFail(graded);
  std::vector<double> before;
  for (const Quad& q : graded.Quads)
  {
    before.push_back(ReferenceQuadOddy(CornersOf(graded.Positions, q)));
  }
  for (const SmoothingMethod method : Baselines)
  {
    SCOPED_TRACE(SmoothingMethodName(method));
    SmoothingSettings settings = Settings(method, SweepMode::ColoredGaussSeidel);
    settings.MaximumSweeps = 3000;
    std::vector<Vector2> positions = graded.Positions;
    const SmoothingResult result = SmoothMesh(
      mesh, graded.Size, MovableVertices(mesh, {}), settings, SerialFor, nullptr, positions);
    EXPECT_TRUE(result.Converged) << result.Sweeps << " sweeps, last move " << result.LargestRelativeMove;
    std::vector<double> after;
    for (const Quad& q : graded.Quads)
    {
      after.push_back(ReferenceQuadOddy(CornersOf(positions, q)));
    }
    EXPECT_LT(Percentile(after, 99.0), 0.5 * Percentile(before, 99.0));
  }
}

TEST(BaselineSweeps, NoMethodInvertsAStarWhoseNeighbourMeanWouldInvertIt)
{
  // A valid 2 x 2 block (found by a random search) whose centre's neighbour mean lies outside
  // the region where all four quads stay valid: plain Laplacian would invert a cell, the
  // guard stops every method short of that.
  PlanarMesh block = UniformGrid(2, 2, 1.0);
  const double xy[3][3][2] = { { { 0.626, -0.192 }, { 0.539, 0.29 }, { -1.017, 1.717 } },
    { { 2.059, -0.944 }, { 0.765, 0.968 }, { 1.345, 3.272 } },
    { { 2.332, -0.655 }, { 1.472, 1.531 }, { 3.275, 3.298 } } };
  for (int i = 0; i <= 2; ++i)
  {
    for (int j = 0; j <= 2; ++j)
    {
      block.Positions[GridIndex(2, i, j)] = Vector2(xy[i][j][0], xy[i][j][1]);
    }
  }
  ASSERT_EQ(CountInvertedCells(block.Positions, block.Quads), 0);
  const Index centre = GridIndex(2, 1, 1);
  std::vector<Vector2> atMean = block.Positions;
  atMean[centre] = 0.25 *
    (block.Positions[GridIndex(2, 0, 1)] + block.Positions[GridIndex(2, 2, 1)] +
      block.Positions[GridIndex(2, 1, 0)] + block.Positions[GridIndex(2, 1, 2)]);
  ASSERT_GT(CountInvertedCells(atMean, block.Quads), 0) << "the test needs an inverting mean";
  const QuadMesh mesh = BuildMeshOrFail(block);
  for (const SmoothingMethod method : AllMethods)
  {
    for (const SweepMode mode : AllModes)
    {
      SCOPED_TRACE(Label(method, mode));
      std::vector<Vector2> positions = block.Positions;
      SmoothMesh(mesh, block.Size, MovableVertices(mesh, {}), Settings(method, mode), SerialFor,
        nullptr, positions);
      EXPECT_EQ(CountInvertedCells(positions, block.Quads), 0);
    }
  }
}
