// StoppingRule.h: the quality objective against a computation from first principles and
// across thread counts, the best-iterate bookkeeping and the plateau stop on hand sequences,
// and SmoothMesh returning the best sweep.
#include "Quality/StoppingRule.h"

#include "GradedQuadMesh.h"
#include "Quality/OddyDistortion.h"
#include "Quality/QualityMeasures.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

using namespace ElasticQuad;
using namespace ElasticQuadTest;

namespace
{
constexpr double Pi = 3.14159265358979323846;

// The objective of a perturbed nx x ny grid computed the long way: every grid edge, every
// interior vertex's two straight-through pairs (left-centre-right, down-centre-up), every
// cell's Oddy distortion from the reference corner formula.
double ReferenceGridObjective(const PlanarMesh& grid, int nx, int ny)
{
  const std::vector<Vector2>& p = grid.Positions;
  const std::vector<double>& s = grid.Size;
  auto length = [&](Index a, Index b) { return std::hypot(p[a].x() - p[b].x(), p[a].y() - p[b].y()); };
  double sizeError = 0.0;
  int edges = 0;
  for (int j = 0; j <= ny; ++j)
  {
    for (int i = 0; i <= nx; ++i)
    {
      const Index v = GridIndex(nx, i, j);
      for (const Index w : { i < nx ? GridIndex(nx, i + 1, j) : Index(-1),
             j < ny ? GridIndex(nx, i, j + 1) : Index(-1) })
      {
        if (w >= 0)
        {
          const double desired = 0.5 * (s[v] + s[w]);
          sizeError += std::abs(length(v, w) - desired) / desired;
          ++edges;
        }
      }
    }
  }
  double growth = 0.0;
  int pairs = 0;
  for (int j = 1; j < ny; ++j)
  {
    for (int i = 1; i < nx; ++i)
    {
      const Index c = GridIndex(nx, i, j);
      for (const auto& [a, b] : { std::pair{ GridIndex(nx, i - 1, j), GridIndex(nx, i + 1, j) },
             std::pair{ GridIndex(nx, i, j - 1), GridIndex(nx, i, j + 1) } })
      {
        const double l1 = length(a, c), l2 = length(c, b);
        const double d1 = 0.5 * (s[a] + s[c]), d2 = 0.5 * (s[c] + s[b]);
        growth += std::abs(std::atan((l2 - l1) / (0.5 * (l1 + l2))) -
          std::atan((d2 - d1) / (0.5 * (d1 + d2))));
        ++pairs;
      }
    }
  }
  double shape = 0.0;
  for (const Quad& q : grid.Quads)
  {
    shape += std::sqrt(std::max(0.0, 0.5 * ReferenceQuadOddy(CornersOf(p, q))));
  }
  return sizeError / edges + growth / pairs + shape / static_cast<double>(grid.Quads.size());
}
} // namespace

TEST(StoppingRule, ObjectiveOfAScaledSquareGridIsItsSizeError)
{
  // Unit squares asked to be 1/1.1: every side is 10 % long, sides grow as asked (not at
  // all), squares have no shape error.
  PlanarMesh grid = UniformGrid(4, 3, 1.0);
  for (double& s : grid.Size)
  {
    s = 1.0 / 1.1;
  }
  const QuadMesh mesh = BuildMeshOrFail(grid);
  EXPECT_NEAR(QualityObjective(mesh, grid.Size)(grid.Positions), 0.1, 1e-14);
}

TEST(StoppingRule, ObjectiveMatchesAComputationFromFirstPrinciples)
{
  const std::uint64_t seed = TestSeed(1201);
  for (int sample = 0; sample < 20; ++sample)
  {
    SCOPED_TRACE(CaseLabel(seed, sample));
    const int nx = 5, ny = 4;
    PlanarMesh grid = UniformGrid(nx, ny, 0.3);
    PerturbGridInterior(grid, nx, ny, 0.3, 0.25, seed + sample);
    std::mt19937_64 random(seed + 1000 + sample);
    std::uniform_real_distribution<double> factor(0.6, 1.6);
    for (double& s : grid.Size)
    {
      s *= factor(random);
    }
    const QuadMesh mesh = BuildMeshOrFail(grid);
    EXPECT_NEAR(QualityObjective(mesh, grid.Size)(grid.Positions),
      ReferenceGridObjective(grid, nx, ny), 1e-12);
  }
}

TEST(StoppingRule, ObjectiveCountsAnInvertedCellAsVeryBad)
{
  PlanarMesh grid = UniformGrid(2, 2, 1.0);
  const QuadMesh mesh = BuildMeshOrFail(grid);
  const QualityObjective objective(mesh, grid.Size);
  const double square = objective(grid.Positions);
  grid.Positions[GridIndex(2, 1, 1)] = Vector2(2.5, 2.5); // beyond the far corner
  EXPECT_GT(objective(grid.Positions), square + 100.0);
}

TEST(StoppingRule, KeeperReturnsTheBestIterateAndStopsAWindowWithoutGainLater)
{
  // A 2 x 2 grid whose centre vertex sits d off its place: the objective grows with |d|.
  const PlanarMesh grid = UniformGrid(2, 2, 1.0);
  const QuadMesh mesh = BuildMeshOrFail(grid);
  auto at = [&](double d) {
    std::vector<Vector2> p = grid.Positions;
    p[GridIndex(2, 1, 1)] += Vector2(d, 0.5 * d);
    return p;
  };
  // A plateau share of 0 leaves only "no improvement over the window" as a stop here.
  BestIterateKeeper keeper(mesh, grid.Size, 3, 0.0, at(0.4));
  const double offsets[] = { 0.3, 0.2, 0.1, 0.15, 0.2 };
  for (int sweep = 1; sweep <= 5; ++sweep)
  {
    EXPECT_FALSE(keeper.Record(sweep, at(offsets[sweep - 1]))) << "sweep " << sweep;
  }
  EXPECT_TRUE(keeper.Record(6, at(0.25))); // a whole window after the best
  EXPECT_EQ(keeper.BestSweep(), 3);
  EXPECT_EQ(keeper.BestPositions(), at(0.1));
  EXPECT_EQ(keeper.BestObjective(), QualityObjective(mesh, grid.Size)(at(0.1)));

  // An input better than every sweep stays the answer.
  BestIterateKeeper stays(mesh, grid.Size, 2, 0.01, at(0.0));
  EXPECT_FALSE(stays.Record(1, at(0.1)));
  EXPECT_TRUE(stays.Record(2, at(0.1)));
  EXPECT_EQ(stays.BestSweep(), 0);
  EXPECT_EQ(stays.BestPositions(), at(0.0));

  // While the best iterate is tangled (the centre beyond the far corner) the keeper never
  // gives up, however long nothing improves; once an untangled iterate is best it does.
  std::vector<Vector2> beyond = grid.Positions;
  beyond[GridIndex(2, 1, 1)] = Vector2(2.5, 2.5);
  ASSERT_TRUE(IsInvertedQuad(CornersOf(beyond, grid.Quads[3]))); // the cell it jumped across
  BestIterateKeeper tangled(mesh, grid.Size, 2, 0.01, beyond);
  for (int sweep = 1; sweep <= 10; ++sweep)
  {
    EXPECT_FALSE(tangled.Record(sweep, beyond)) << "sweep " << sweep;
  }
  EXPECT_FALSE(tangled.Record(11, at(0.1)));
  EXPECT_FALSE(tangled.Record(12, at(0.2)));
  EXPECT_TRUE(tangled.Record(13, at(0.2)));
  EXPECT_EQ(tangled.BestSweep(), 11);
}

TEST(StoppingRule, OnPlateauComparesTheWindowsFallWithTheWholeFall)
{
  EXPECT_FALSE(OnPlateau(0.02, 1.0, 0.01));
  EXPECT_TRUE(OnPlateau(0.01, 1.0, 0.01));
  EXPECT_TRUE(OnPlateau(0.0, 0.0, 0.01)); // nothing gained at all: stop
  EXPECT_FALSE(OnPlateau(1e-9, 1e-9, 0.01)); // all of a tiny fall in the window: go on
}

TEST(StoppingRule, KeeperStopsOnARelativePlateauWhileStillImproving)
{
  // The centre vertex closes in on its place by a tenth of the distance every sweep after a
  // big first step: every sweep improves (the old rule, waiting for no improvement at all,
  // would go on), but the gain of the last window soon is a small share of the whole.
  const PlanarMesh grid = UniformGrid(2, 2, 1.0);
  const QuadMesh mesh = BuildMeshOrFail(grid);
  const QualityObjective objective(mesh, grid.Size);
  auto at = [&](double d) {
    std::vector<Vector2> p = grid.Positions;
    p[GridIndex(2, 1, 1)] += Vector2(d, 0.5 * d);
    return p;
  };
  const int window = 4;
  const double plateau = 0.05;
  BestIterateKeeper keeper(mesh, grid.Size, window, plateau, at(0.4));
  std::vector<double> values{ objective(at(0.4)) };
  double d = 0.1;
  int stop = 0;
  double lastProgress = 0.0;
  for (int sweep = 1; sweep <= 200 && stop == 0; ++sweep, d *= 0.9)
  {
    values.push_back(objective(at(d)));
    ASSERT_LT(values[sweep], values[sweep - 1]) << "sweep " << sweep;
    const bool stopped = keeper.Record(sweep, at(d));
    // The rule's definition, on the values themselves (each is the best so far here).
    const bool expected = sweep >= window &&
      values[sweep - window] - values[sweep] <= plateau * (values[0] - values[sweep]);
    EXPECT_EQ(stopped, expected) << "sweep " << sweep;
    EXPECT_EQ(keeper.BestSweep(), sweep);
    EXPECT_GE(keeper.PlateauProgress(), lastProgress) << "sweep " << sweep;
    EXPECT_LT(keeper.PlateauProgress(), 1.0);
    lastProgress = keeper.PlateauProgress();
    if (stopped)
    {
      stop = sweep;
    }
  }
  EXPECT_GT(stop, window);
  EXPECT_LT(stop, 200);
  EXPECT_GT(lastProgress, 0.5);
}

TEST(StoppingRule, ObjectiveIsTheSameBitForBitOnAnyNumberOfThreads)
{
  // Several blocks of the partial sums: the benchmark generator at 20,000 vertices.
  ElasticQuadMeshes::GradedQuadMeshOptions options;
  options.TargetVertices = 20000;
  const ElasticQuadMeshes::GradedQuadMesh graded =
    ElasticQuadMeshes::MakeGradedQuadMesh(options);
  const QuadMesh mesh = BuildMeshOrFail(PlanarMesh{ graded.Positions, graded.Quads, graded.Size });
  const QualityObjective objective(mesh, graded.Size);
  bool serialInverted = true;
  const double serial = objective.Evaluate(graded.Positions, serialInverted, SerialFor);
  EXPECT_FALSE(serialInverted);
  for (const int threads : { 1, 2, 3, 7 })
  {
    bool inverted = true;
    EXPECT_EQ(objective.Evaluate(graded.Positions, inverted, ThreadedFor(threads)), serial)
      << threads << " threads";
    EXPECT_FALSE(inverted);
  }
  // An inverted cell is found in whichever block and thread it lies.
  std::vector<Vector2> tangled = graded.Positions;
  const Quad& last = graded.Quads.back();
  tangled[last[0]] = tangled[last[2]] + 2.0 * (tangled[last[2]] - tangled[last[0]]);
  for (const int threads : { 1, 2, 3 })
  {
    bool inverted = false;
    objective.Evaluate(tangled, inverted, ThreadedFor(threads));
    EXPECT_TRUE(inverted) << threads << " threads";
  }
}

TEST(StoppingRule, SmoothMeshReturnsTheBestSweepAndStopsOnAPlateau)
{
  const PlanarMesh& graded = RoughGradedMesh();
  const QuadMesh mesh = BuildMeshOrFail(graded);
  const std::vector<std::uint8_t> movable = MovableVertices(mesh, {});
  const QualityObjective objective(mesh, graded.Size);
  for (const SweepMode mode : { SweepMode::ColoredGaussSeidel, SweepMode::Jacobi })
  {
    SCOPED_TRACE(mode == SweepMode::Jacobi ? "Jacobi" : "ColoredGaussSeidel");
    SmoothingSettings settings;
    settings.Mode = mode;
    settings.QualityPatience = 4;
    settings.Tolerance = 0.0; // only the quality rule or the cap can end the run
    settings.MaximumSweeps = 400;
    std::vector<Vector2> positions = graded.Positions;
    // The observer reads the positions SmoothMesh is moving in place.
    std::vector<double> seen{ objective(positions) };
    std::vector<double> progress{ 0.0 };
    const SweepObserver record = [&](int, double, double plateauProgress) {
      seen.push_back(objective(positions));
      progress.push_back(plateauProgress);
      return true;
    };
    const SmoothingResult result =
      SmoothMesh(mesh, graded.Size, movable, settings, SerialFor, record, positions);
    ASSERT_EQ(seen.size(), static_cast<std::size_t>(result.Sweeps) + 1);
    // The best iterate: the first lowest value. The stop: the first sweep a whole window
    // after the start whose best fell over the window by at most the plateau share of its
    // whole fall (the input is untangled).
    int best = 0;
    std::vector<double> bestSoFar{ seen[0] };
    int stop = 0;
    for (int sweep = 1; sweep < static_cast<int>(seen.size()); ++sweep)
    {
      if (seen[sweep] < seen[best])
      {
        best = sweep;
      }
      bestSoFar.push_back(seen[best]);
      const int w = settings.QualityPatience;
      if (stop == 0 && sweep >= w &&
        bestSoFar[sweep - w] - bestSoFar[sweep] <= settings.QualityPlateau * (seen[0] - seen[best]))
      {
        stop = sweep;
      }
    }
    std::cout << "[ info ] stopped after " << result.Sweeps << " sweeps, best " << best
              << ", objective " << seen[0] << " -> " << seen[best] << "\n";
    EXPECT_TRUE(result.StoppedOnQuality);
    EXPECT_FALSE(result.Converged);
    EXPECT_EQ(result.BestSweep, best);
    EXPECT_EQ(result.Sweeps, stop);
    EXPECT_TRUE(std::is_sorted(progress.begin(), progress.end()));
    EXPECT_LT(progress.back(), 1.0);
    EXPECT_GT(progress.back(), 0.0);
    EXPECT_EQ(objective(positions), seen[best]);
    EXPECT_GT(best, 0);
    for (Index v = 0; v < mesh.NumberOfPoints; ++v)
    {
      if (!movable[v])
      {
        EXPECT_EQ(positions[v], graded.Positions[v]) << v;
      }
    }

    // The same with two threads: the rule measures positions that do not depend on them.
    std::vector<Vector2> threaded = graded.Positions;
    const SmoothingResult again =
      SmoothMesh(mesh, graded.Size, movable, settings, ThreadedFor(2), nullptr, threaded);
    EXPECT_EQ(again.BestSweep, result.BestSweep);
    EXPECT_EQ(threaded, positions);
  }
}

TEST(StoppingRule, ZeroPatienceSweepsToTheTolerance)
{
  const PlanarMesh graded = GradedUnstructuredMesh(4, 0.2, 701);
  const QuadMesh mesh = BuildMeshOrFail(graded);
  const std::vector<std::uint8_t> movable = MovableVertices(mesh, {});
  SmoothingSettings settings;
  settings.Mode = SweepMode::ColoredGaussSeidel;
  ASSERT_EQ(settings.QualityPatience, 0); // the core's default is the paper's rule
  std::vector<Vector2> positions = graded.Positions;
  const SmoothingResult result =
    SmoothMesh(mesh, graded.Size, movable, settings, SerialFor, nullptr, positions);
  EXPECT_TRUE(result.Converged);
  EXPECT_FALSE(result.StoppedOnQuality);
  EXPECT_EQ(result.BestSweep, result.Sweeps);
}
