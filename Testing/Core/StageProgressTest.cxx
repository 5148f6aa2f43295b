// Progress and abort inside the stages (Base/Progress.h): reports come between blocks of
// VerticesPerReport vertices, not only between sweeps; a stop asked inside a sweep, in the
// untangling stage or in the shape phase ends the run there with a valid mesh; and reports
// that never stop the run change nothing, bit for bit.
#include "Base/Progress.h"
#include "Mesh/VertexColoring.h"
#include "Solve/ShapePhase.h"
#include "Solve/Sweeps.h"
#include "Untangle/Untangling.h"

#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <vector>

using namespace ElasticQuad;
using namespace ElasticQuadTest;

namespace
{
// A perturbed grid with more interior vertices than VerticesPerReport (188 x 188 = 35,344),
// so one sweep holds more than one block.
const int GridCells = 189;
const PlanarMesh& LargeGrid()
{
  static const PlanarMesh mesh = [] {
    PlanarMesh grid = UniformGrid(GridCells, GridCells, 1.0);
    PerturbGridInterior(grid, GridCells, GridCells, 1.0, 0.3, 11);
    return grid;
  }();
  return mesh;
}

// Records every report; stops (returns false) at the `stopAt`-th report of `stage`.
struct Recorder
{
  RunStage StopStage = RunStage::Sweeps;
  int StopAt = -1;
  std::map<RunStage, std::vector<double>> Seen;
  StageProgress Progress()
  {
    return [this](RunStage stage, double fraction) {
      Seen[stage].push_back(fraction);
      return !(stage == StopStage && static_cast<int>(Seen[stage].size()) == StopAt);
    };
  }
};

bool NonDecreasing(const std::vector<double>& values)
{
  for (std::size_t i = 1; i < values.size(); ++i)
  {
    if (values[i] < values[i - 1])
    {
      return false;
    }
  }
  return true;
}
} // namespace

TEST(StageProgress, EveryStageHasAName)
{
  for (const RunStage stage : { RunStage::Merging, RunStage::Preparing, RunStage::Untangling,
         RunStage::Sweeps, RunStage::ShapePhase, RunStage::Measuring })
  {
    EXPECT_STRNE(RunStageName(stage), "an unknown stage");
  }
  EXPECT_STREQ(RunStageName(RunStage::Sweeps), "sweeping");
}

TEST(StageProgress, BlocksCoverTheRangeOnceAndStopWhenAsked)
{
  for (const Index n : { 0, 1, 99, 100, 101, 1000 })
  {
    SCOPED_TRACE(n);
    std::vector<int> hits(n, 0);
    std::vector<Index> between;
    const auto body = [&](Index begin, Index end) {
      for (Index i = begin; i < end; ++i)
      {
        ++hits[i];
      }
    };
    EXPECT_TRUE(ParallelForInBlocks(n, 100, ThreadedFor(3), body, [&](Index done) {
      between.push_back(done);
      return true;
    }));
    EXPECT_EQ(std::count(hits.begin(), hits.end(), 1), n);
    std::vector<Index> expected;
    for (Index done = 100; done < n; done += 100)
    {
      expected.push_back(done);
    }
    EXPECT_EQ(between, expected);
  }
  // Stopped after the second block: exactly two blocks ran.
  std::vector<int> hits(1000, 0);
  int calls = 0;
  EXPECT_FALSE(ParallelForInBlocks(1000, 100, SerialFor,
    [&](Index begin, Index end) {
      for (Index i = begin; i < end; ++i)
      {
        ++hits[i];
      }
    },
    [&](Index) { return ++calls < 2; }));
  EXPECT_EQ(std::count(hits.begin(), hits.end(), 1), 200);
}

TEST(StageProgress, ReportsThatNeverStopChangeNothingInAnyMode)
{
  const PlanarMesh& grid = LargeGrid();
  const QuadMesh mesh = BuildMeshOrFail(grid);
  const std::vector<std::uint8_t> movable = MovableVertices(mesh, {});
  ASSERT_GT(std::count(movable.begin(), movable.end(), 1), VerticesPerReport);
  for (const SweepMode mode :
    { SweepMode::Jacobi, SweepMode::GaussSeidel, SweepMode::ColoredGaussSeidel })
  {
    SCOPED_TRACE(static_cast<int>(mode));
    SmoothingSettings settings;
    settings.Mode = mode;
    settings.MaximumSweeps = 2;
    std::vector<Vector2> plain = grid.Positions;
    const SmoothingResult without =
      SmoothMesh(mesh, grid.Size, movable, settings, ThreadedFor(2), nullptr, plain);
    Recorder recorder;
    std::vector<Vector2> reported = grid.Positions;
    const SmoothingResult with = SmoothMesh(mesh, grid.Size, movable, settings, ThreadedFor(2),
      nullptr, reported, nullptr, recorder.Progress());
    EXPECT_TRUE(IdenticalPositions(plain, reported));
    EXPECT_EQ(with.Sweeps, without.Sweeps);
    EXPECT_FALSE(with.Aborted);
    // A report inside every sweep, rising, within [0, 1].
    const std::vector<double>& seen = recorder.Seen[RunStage::Sweeps];
    EXPECT_GE(seen.size(), static_cast<std::size_t>(settings.MaximumSweeps));
    EXPECT_TRUE(NonDecreasing(seen));
    ASSERT_FALSE(seen.empty());
    EXPECT_GT(seen.front(), 0.0);
    EXPECT_LE(seen.back(), 1.0);
  }
}

TEST(StageProgress, AStopInsideTheFirstSweepEndsTheRunThereWithAValidMesh)
{
  const PlanarMesh& grid = LargeGrid();
  const QuadMesh mesh = BuildMeshOrFail(grid);
  const std::vector<std::uint8_t> movable = MovableVertices(mesh, {});
  for (const SweepMode mode :
    { SweepMode::Jacobi, SweepMode::GaussSeidel, SweepMode::ColoredGaussSeidel })
  {
    SCOPED_TRACE(static_cast<int>(mode));
    SmoothingSettings settings;
    settings.Mode = mode;
    settings.MaximumSweeps = 50;
    Recorder recorder;
    recorder.StopAt = 1;
    int observed = 0;
    std::vector<Vector2> positions = grid.Positions;
    const SmoothingResult result = SmoothMesh(mesh, grid.Size, movable, settings, ThreadedFor(2),
      [&](int, double, double) {
        ++observed;
        return true;
      },
      positions, nullptr, recorder.Progress());
    EXPECT_TRUE(result.Aborted);
    EXPECT_EQ(observed, 0) << "the run went on to the end of the sweep";
    EXPECT_EQ(recorder.Seen[RunStage::Sweeps].size(), 1u);
    EXPECT_EQ(CountInvertedCells(positions, grid.Quads), 0);
    ExpectOnlyMovableVerticesMoved(grid.Positions, positions, movable);
  }
}

TEST(StageProgress, UntanglingReportsEverySweepAndAStopKeepsTheCountFromRising)
{
  const int n = 12;
  PlanarMesh grid = UniformGrid(n, n, 1.0);
  PerturbGridInterior(grid, n, n, 1.0, 0.25, 4);
  grid.Positions[GridIndex(n, 4, 4)] += Vector2(2.6, 1.9);
  grid.Positions[GridIndex(n, 8, 7)] += Vector2(-2.2, 2.4);
  const QuadMesh mesh = BuildMeshOrFail(grid);
  const std::vector<std::uint8_t> movable = MovableVertices(mesh, {});
  const Index before = CountInvertedQuads(mesh, grid.Positions);
  ASSERT_GT(before, 0);

  Recorder all;
  std::vector<Vector2> full = grid.Positions;
  const UntangleResult whole =
    UntangleMesh(mesh, movable, UntangleSettings{}, SerialFor, full, all.Progress());
  const std::vector<double>& seen = all.Seen[RunStage::Untangling];
  EXPECT_EQ(static_cast<int>(seen.size()), whole.Sweeps + whole.EscapeSweeps + whole.ShapeSweeps);
  EXPECT_TRUE(NonDecreasing(seen));
  std::vector<Vector2> unreported = grid.Positions;
  UntangleMesh(mesh, movable, UntangleSettings{}, SerialFor, unreported);
  EXPECT_TRUE(IdenticalPositions(full, unreported));

  Recorder first;
  first.StopStage = RunStage::Untangling;
  first.StopAt = 1;
  std::vector<Vector2> stopped = grid.Positions;
  const UntangleResult early =
    UntangleMesh(mesh, movable, UntangleSettings{}, SerialFor, stopped, first.Progress());
  EXPECT_EQ(early.Sweeps, 1);
  EXPECT_EQ(early.ShapeSweeps, 0);
  EXPECT_LE(CountInvertedQuads(mesh, stopped), before);
  EXPECT_EQ(first.Seen[RunStage::Untangling].size(), 1u);

  // Through SmoothMesh: the stop there is an abort before any sweep.
  SmoothingSettings settings;
  settings.Mode = SweepMode::ColoredGaussSeidel;
  Recorder viaRun;
  viaRun.StopStage = RunStage::Untangling;
  viaRun.StopAt = 1;
  std::vector<Vector2> run = grid.Positions;
  const SmoothingResult result = SmoothMesh(
    mesh, grid.Size, movable, settings, SerialFor, nullptr, run, nullptr, viaRun.Progress());
  EXPECT_TRUE(result.Aborted);
  EXPECT_EQ(result.Sweeps, 0);
  EXPECT_TRUE(viaRun.Seen[RunStage::Sweeps].empty());
}

TEST(StageProgress, TheShapePhaseReportsAndStops)
{
  const PlanarMesh& grid = LargeGrid();
  const QuadMesh mesh = BuildMeshOrFail(grid);
  const std::vector<std::uint8_t> movable = MovableVertices(mesh, {});
  ShapePhaseSettings settings;
  settings.Sweeps = 2;
  settings.Threshold = 0.0; // every vertex tries
  std::vector<Vector2> plain = grid.Positions;
  const Index allMoves = RunShapePhase(mesh, grid.Size, movable, settings, plain);
  ASSERT_GT(allMoves, 0);

  Recorder all;
  std::vector<Vector2> reported = grid.Positions;
  EXPECT_EQ(RunShapePhase(mesh, grid.Size, movable, settings, reported, all.Progress()), allMoves);
  EXPECT_TRUE(IdenticalPositions(plain, reported));
  EXPECT_GE(all.Seen[RunStage::ShapePhase].size(), 2u);
  EXPECT_TRUE(NonDecreasing(all.Seen[RunStage::ShapePhase]));

  Recorder first;
  first.StopStage = RunStage::ShapePhase;
  first.StopAt = 1;
  std::vector<Vector2> stopped = grid.Positions;
  const Index someMoves =
    RunShapePhase(mesh, grid.Size, movable, settings, stopped, first.Progress());
  EXPECT_LT(someMoves, allMoves);
  EXPECT_EQ(first.Seen[RunStage::ShapePhase].size(), 1u);
  EXPECT_EQ(CountInvertedCells(stopped, grid.Quads), 0);
  ExpectOnlyMovableVerticesMoved(grid.Positions, stopped, movable);
}
