// Solve/ShapePhase: the final shape phase lowers the worst distortion and never raises the
// mean side size error or the mean |growth error|; it moves only movable vertices and never
// inverts a quad.
#include "Solve/ShapePhase.h"

#include "Quality/QualityMeasures.h"
#include "Solve/Sweeps.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

using namespace ElasticQuad;
using namespace ElasticQuadTest;

TEST(ShapePhase, LowersTheWorstDistortionAndRaisesNoError)
{
  const PlanarMesh& rough = RoughGradedMesh();
  const QuadMesh mesh = BuildMeshOrFail(rough);
  std::vector<std::uint8_t> pinned(rough.Positions.size(), 0);
  for (std::size_t v = 0; v < pinned.size(); v += 7)
  {
    pinned[v] = 1;
  }
  const std::vector<std::uint8_t> movable = MovableVertices(mesh, pinned);
  const QualitySummary before = SummarizeQuality(mesh, rough.Positions, rough.Size);
  ASSERT_EQ(before.InvertedCells, 0);
  std::vector<Vector2> positions = rough.Positions;
  ShapePhaseSettings settings;
  settings.Sweeps = 10;
  settings.Threshold = 0.5;
  const Index moves = RunShapePhase(mesh, rough.Size, movable, settings, positions);
  EXPECT_GT(moves, 0);
  const QualitySummary after = SummarizeQuality(mesh, positions, rough.Size);
  EXPECT_EQ(after.InvertedCells, 0);
  EXPECT_LE(after.MeanSideSizeError, before.MeanSideSizeError + 1e-14);
  EXPECT_LE(after.MeanAbsGrowthError, before.MeanAbsGrowthError + 1e-12);
  EXPECT_LT(after.P99OddyDistortion, before.P99OddyDistortion);
  EXPECT_EQ(CountInvertedCells(positions, rough.Quads), 0);
  EXPECT_GT(ExpectOnlyMovableVerticesMoved(rough.Positions, positions, movable), 0);

  // The same run again gives the same bits (one thread, vertex order).
  std::vector<Vector2> again = rough.Positions;
  RunShapePhase(mesh, rough.Size, movable, settings, again);
  for (std::size_t v = 0; v < positions.size(); ++v)
  {
    EXPECT_EQ(positions[v], again[v]) << "vertex " << v;
  }
}

TEST(ShapePhase, OffMovesNothingAndSmoothMeshRunsIt)
{
  const PlanarMesh& rough = RoughGradedMesh();
  const QuadMesh mesh = BuildMeshOrFail(rough);
  const std::vector<std::uint8_t> movable =
    MovableVertices(mesh, std::vector<std::uint8_t>(rough.Positions.size(), 0));
  std::vector<Vector2> positions = rough.Positions;
  EXPECT_EQ(RunShapePhase(mesh, rough.Size, movable, ShapePhaseSettings(), positions), 0);
  for (std::size_t v = 0; v < positions.size(); ++v)
  {
    EXPECT_EQ(positions[v], rough.Positions[v]);
  }
  // Inside SmoothMesh it runs after the sweeps: the result is the sweeps' followed by it.
  SmoothingSettings settings;
  settings.Mode = SweepMode::GaussSeidel;
  settings.MaximumSweeps = 20;
  std::vector<Vector2> swept = rough.Positions;
  const ParallelFor serial = SerialFor;
  SmoothMesh(mesh, rough.Size, movable, settings, serial, {}, swept);
  settings.ShapePhase.Sweeps = 5;
  std::vector<Vector2> phased = rough.Positions;
  const SmoothingResult result = SmoothMesh(mesh, rough.Size, movable, settings, serial, {}, phased);
  EXPECT_GT(result.ShapePhaseMoves, 0);
  std::vector<Vector2> byHand = swept;
  EXPECT_EQ(RunShapePhase(mesh, rough.Size, movable, settings.ShapePhase, byHand),
    result.ShapePhaseMoves);
  for (std::size_t v = 0; v < phased.size(); ++v)
  {
    EXPECT_EQ(phased[v], byHand[v]) << "vertex " << v;
  }
}

// The phase tries a vertex again only when something its attempt reads has moved since its
// last one. Run one sweep per call instead (each call tries every vertex, as a phase without
// that bookkeeping would) and the result must be the same bits: a dependency the bookkeeping
// missed would leave a vertex untried that the one-sweep calls move.
TEST(ShapePhase, TryingOnlyChangedVerticesGivesTheMovesOfTryingAll)
{
  for (const PlanarMesh& input : { RoughGradedMesh(), GradedUnstructuredMesh(14, 0.35, 5) })
  {
    const QuadMesh mesh = BuildMeshOrFail(input);
    const std::vector<std::uint8_t> movable =
      MovableVertices(mesh, std::vector<std::uint8_t>(input.Positions.size(), 0));
    ShapePhaseSettings settings;
    settings.Sweeps = 12;
    settings.Threshold = 0.3;
    std::vector<Vector2> together = input.Positions;
    const Index moves = RunShapePhase(mesh, input.Size, movable, settings, together);
    EXPECT_GT(moves, 0);

    ShapePhaseSettings one = settings;
    one.Sweeps = 1;
    std::vector<Vector2> oneByOne = input.Positions;
    Index movesOneByOne = 0;
    for (int sweep = 0; sweep < settings.Sweeps; ++sweep)
    {
      const Index movesThisSweep = RunShapePhase(mesh, input.Size, movable, one, oneByOne);
      movesOneByOne += movesThisSweep;
      if (movesThisSweep == 0)
      {
        break;
      }
    }
    EXPECT_EQ(moves, movesOneByOne);
    for (std::size_t v = 0; v < together.size(); ++v)
    {
      ASSERT_EQ(together[v], oneByOne[v]) << "vertex " << v;
    }
  }
}
