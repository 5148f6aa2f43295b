// Solve/ShapePhase: the final shape phase lowers the worst distortion and never raises the
// mean side size error or the mean |growth error|; it moves only movable vertices and never
// inverts a quad.
#include "Solve/ShapePhase.h"
#include "Solve/ShapeEmphasis.h"

#include "Quality/QualityMeasures.h"
#include "Solve/Sweeps.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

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

  // The same run again gives the same bits.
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

// Two vertices of one class of the phase's colouring are never within two sides of each other
// (checked by a breadth-first walk of two steps from every vertex, independent of the
// colouring's own loops), nor corners of one quad.
TEST(ShapePhase, ItsColouringSeparatesVerticesWithinTwoSides)
{
  for (const PlanarMesh& input : { RoughGradedMesh(), GradedUnstructuredMesh(14, 0.35, 5) })
  {
    const QuadMesh mesh = BuildMeshOrFail(input);
    const std::vector<std::uint8_t> movable = MovableVertices(mesh, {});
    const std::vector<int> color = ColorMovableVerticesAtDistanceTwo(mesh, movable);
    int colors = 0;
    for (Index v = 0; v < mesh.NumberOfPoints; ++v)
    {
      ASSERT_EQ(color[v] >= 0, movable[v] != 0) << "vertex " << v;
      colors = std::max(colors, color[v] + 1);
      if (color[v] < 0)
      {
        continue;
      }
      std::vector<int> steps(mesh.NumberOfPoints, -1);
      std::vector<Index> frontier{ v };
      steps[v] = 0;
      for (int step = 1; step <= 2; ++step)
      {
        std::vector<Index> next;
        for (const Index u : frontier)
        {
          for (Index n = mesh.NeighbourOffsets[u]; n < mesh.NeighbourOffsets[u + 1]; ++n)
          {
            const Index w = mesh.Neighbours[n];
            if (steps[w] < 0)
            {
              steps[w] = step;
              next.push_back(w);
            }
          }
        }
        frontier = next;
      }
      for (Index w = 0; w < mesh.NumberOfPoints; ++w)
      {
        if (w != v && steps[w] >= 0)
        {
          EXPECT_NE(color[v], color[w]) << v << " and " << w << ", " << steps[w] << " sides apart";
        }
      }
    }
    for (const Quad& quad : mesh.Quads)
    {
      for (int i = 0; i < 4; ++i)
      {
        for (int k = i + 1; k < 4; ++k)
        {
          if (color[quad[i]] >= 0)
          {
            EXPECT_NE(color[quad[i]], color[quad[k]]);
          }
        }
      }
    }
    EXPECT_LE(colors, 40) << "a valence <= 6 mesh has at most 36 vertices within two sides";
  }
}

// The classes move in parallel: 1, 2 and 3 threads give the same bits and the same moves, and
// every sweep (one call each) keeps the guarantee on the whole mesh, measured independently
// by SummarizeQuality: the mean side size error and the mean |growth error| do not rise, no
// quad is inverted, only movable vertices move.
TEST(ShapePhase, SameBitsOnAnyThreadCountAndNoErrorRisesPerSweep)
{
  for (const PlanarMesh& input : { RoughGradedMesh(), GradedUnstructuredMesh(14, 0.35, 5) })
  {
    const QuadMesh mesh = BuildMeshOrFail(input);
    std::vector<std::uint8_t> pinned(input.Positions.size(), 0);
    for (std::size_t v = 3; v < pinned.size(); v += 11)
    {
      pinned[v] = 1;
    }
    const std::vector<std::uint8_t> movable = MovableVertices(mesh, pinned);
    ShapePhaseSettings settings;
    settings.Sweeps = 15;
    settings.Threshold = 0.2;
    std::vector<Vector2> one = input.Positions;
    const Index moves = RunShapePhase(mesh, input.Size, movable, settings, one, {}, ThreadedFor(1));
    EXPECT_GT(moves, 0);
    for (const int threads : { 2, 3 })
    {
      std::vector<Vector2> many = input.Positions;
      EXPECT_EQ(
        RunShapePhase(mesh, input.Size, movable, settings, many, {}, ThreadedFor(threads)), moves);
      EXPECT_TRUE(IdenticalPositions(one, many)) << threads << " threads";
    }

    ShapePhaseSettings single = settings;
    single.Sweeps = 1;
    std::vector<Vector2> positions = input.Positions;
    QualitySummary before = SummarizeQuality(mesh, positions, input.Size);
    ASSERT_EQ(before.InvertedCells, 0);
    const double startP99 = before.P99OddyDistortion;
    for (int sweep = 0; sweep < settings.Sweeps; ++sweep)
    {
      if (RunShapePhase(mesh, input.Size, movable, single, positions, {}, ThreadedFor(2)) == 0)
      {
        break;
      }
      const QualitySummary after = SummarizeQuality(mesh, positions, input.Size);
      EXPECT_EQ(after.InvertedCells, 0) << "sweep " << sweep;
      EXPECT_LE(after.MeanSideSizeError, before.MeanSideSizeError * (1 + 1e-13)) << "sweep " << sweep;
      EXPECT_LE(after.MeanAbsGrowthError, before.MeanAbsGrowthError * (1 + 1e-12)) << "sweep " << sweep;
      before = after;
    }
    EXPECT_LT(before.P99OddyDistortion, startP99);
    EXPECT_EQ(CountInvertedCells(positions, input.Quads), 0);
    ExpectOnlyMovableVerticesMoved(input.Positions, positions, movable);
  }
}

// Shape Emphasis's mapping: its default is the phase and law of the default settings, 0 the
// paper's law, and every knob moves one way from 0 to 1 (p up to 2, then m_s and the phase's
// allowance and sweeps up), the allowance infinite at 1 only; out of range clamps, NaN is
// the default.
TEST(ShapeEmphasis, WalksFromThePapersLawToShapeFirst)
{
  const ShapeEmphasisKnobs balanced = ShapeEmphasisSettings(DefaultShapeEmphasis);
  EXPECT_EQ(balanced.ShapeExponent, SpringParameters().ShapeExponent);
  EXPECT_EQ(balanced.ShapeWeight, 0.0);
  EXPECT_EQ(balanced.Phase.Sweeps, 20);
  EXPECT_EQ(balanced.Phase.Threshold, ShapePhaseSettings().Threshold);
  EXPECT_EQ(balanced.Phase.ErrorAllowance, 0.0);
  EXPECT_EQ(ShapeEmphasisSettings(0.0).ShapeExponent, 1.0);
  EXPECT_EQ(ShapeEmphasisSettings(0.0).Phase.ErrorAllowance, 0.0);
  EXPECT_EQ(ShapeEmphasisSettings(1.0).ShapeWeight, 1.0);
  EXPECT_TRUE(std::isinf(ShapeEmphasisSettings(1.0).Phase.ErrorAllowance));
  EXPECT_EQ(ShapeEmphasisSettings(-3.0).ShapeExponent, 1.0);
  EXPECT_TRUE(std::isinf(ShapeEmphasisSettings(7.0).Phase.ErrorAllowance));
  EXPECT_EQ(ShapeEmphasisSettings(std::nan("")).ShapeExponent, balanced.ShapeExponent);
  ShapeEmphasisKnobs previous = ShapeEmphasisSettings(0.0);
  for (int step = 1; step <= 100; ++step)
  {
    const double e = step / 100.0;
    const ShapeEmphasisKnobs knobs = ShapeEmphasisSettings(e);
    SCOPED_TRACE(e);
    EXPECT_GE(knobs.ShapeExponent, previous.ShapeExponent);
    EXPECT_GE(knobs.ShapeWeight, previous.ShapeWeight);
    EXPECT_GE(knobs.Phase.ErrorAllowance, previous.Phase.ErrorAllowance);
    EXPECT_GE(knobs.Phase.Sweeps, previous.Phase.Sweeps);
    EXPECT_LE(knobs.Phase.Sweeps, MaximumShapePhaseSweeps);
    EXPECT_EQ(std::isinf(knobs.Phase.ErrorAllowance), step == 100);
    previous = knobs;
  }
}

// The shape end's phase, where the worst distortion alone decides: it lowers the p99 below
// what the phase that raises no error reaches, inverts nothing, and keeps the same bits on
// 1 and 2 threads; an allowance of 0 is the guaranteed phase to the bit.
TEST(ShapeEmphasis, TheShapeEndsPhaseTradesErrorsForShape)
{
  const PlanarMesh& rough = RoughGradedMesh();
  const QuadMesh mesh = BuildMeshOrFail(rough);
  const std::vector<std::uint8_t> movable = MovableVertices(mesh, {});
  ShapePhaseSettings guaranteed;
  guaranteed.Sweeps = 20;
  ShapePhaseSettings zero = guaranteed;
  zero.ErrorAllowance = 0.0;
  const ShapePhaseSettings free = ShapeEmphasisSettings(1.0).Phase;
  std::vector<Vector2> kept = rough.Positions, keptAgain = rough.Positions;
  RunShapePhase(mesh, rough.Size, movable, guaranteed, kept);
  RunShapePhase(mesh, rough.Size, movable, zero, keptAgain);
  EXPECT_TRUE(IdenticalPositions(kept, keptAgain));
  std::vector<Vector2> one = rough.Positions, two = rough.Positions;
  EXPECT_GT(RunShapePhase(mesh, rough.Size, movable, free, one, {}, ThreadedFor(1)), 0);
  RunShapePhase(mesh, rough.Size, movable, free, two, {}, ThreadedFor(2));
  EXPECT_TRUE(IdenticalPositions(one, two));
  EXPECT_EQ(CountInvertedCells(one, rough.Quads), 0);
  ExpectOnlyMovableVerticesMoved(rough.Positions, one, movable);
  const QualitySummary keptQuality = SummarizeQuality(mesh, kept, rough.Size);
  const QualitySummary freeQuality = SummarizeQuality(mesh, one, rough.Size);
  EXPECT_LT(freeQuality.P99OddyDistortion, keptQuality.P99OddyDistortion);
  EXPECT_LT(WorstReferenceOddy(one, rough.Quads), WorstReferenceOddy(kept, rough.Quads));
}
