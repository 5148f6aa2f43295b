// The per-vertex damping of oscillating moves (OscillationDamping.h): the factor rule on its
// own, and on a mesh where the undamped sweeps end in a limit cycle, that the damped sweeps
// reach the tolerance at a true per-vertex equilibrium, identically on 1 and 2 threads.
#include "GradedQuadMesh.h"
#include "Solve/OscillationDamping.h"
#include "Solve/Sweeps.h"
#include "Solve/VertexStep.h"

#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

using namespace ElasticQuad;
using namespace ElasticQuadTest;

TEST(OscillationDamping, HalvesOnAReversalDownToTheFloorAndRecoversOtherwise)
{
  const DampingSettings settings; // 1/16, recovery 1.1
  const Vector2 east(1.0, 0.0);
  EXPECT_DOUBLE_EQ(UpdatedDampingFactor(1.0, -east, east, settings), 0.5);
  EXPECT_DOUBLE_EQ(UpdatedDampingFactor(0.5, Vector2(-1.0, 5.0), east, settings), 0.25);
  EXPECT_DOUBLE_EQ(UpdatedDampingFactor(0.1, -east, east, settings), 1.0 / 16.0);
  EXPECT_DOUBLE_EQ(UpdatedDampingFactor(1.0 / 16.0, -east, east, settings), 1.0 / 16.0);
  // At right angles, the same way, or with no history: no reversal.
  EXPECT_DOUBLE_EQ(UpdatedDampingFactor(0.5, Vector2(0.0, 1.0), east, settings), 0.55);
  EXPECT_DOUBLE_EQ(UpdatedDampingFactor(0.5, east, east, settings), 0.55);
  EXPECT_DOUBLE_EQ(UpdatedDampingFactor(0.5, east, Vector2::Zero(), settings), 0.55);
  EXPECT_DOUBLE_EQ(UpdatedDampingFactor(0.95, east, east, settings), 1.0);
}

TEST(OscillationDamping, OffLeavesEveryStepWhole)
{
  const PlanarMesh grid = UniformGrid(3, 1, 1.0); // vertices 0-3 and 4-7, three quads
  const QuadMesh mesh = BuildMeshOrFail(grid);
  DampingSettings settings;
  settings.Enabled = false;
  OscillationDamping damping(mesh, settings);
  const Vector2 step(0.25, -0.5);
  damping.RecordMove(1, -step);
  EXPECT_EQ(damping.DampedStep(1, step), step);
  EXPECT_EQ(damping.Factor(1), 1.0);
}

TEST(OscillationDamping, AVertexTakesTheSmallestFactorOfItsQuadsFromTheLastSweep)
{
  // Grid 3 x 1: vertex 1 shares quads with 0, 2, 4, 5, 6; vertex 3 only with 2, 6, 7.
  const QuadMesh mesh = BuildMeshOrFail(UniformGrid(3, 1, 1.0));
  OscillationDamping damping(mesh, DampingSettings());
  const Vector2 step(0.25, -0.5);
  damping.RecordMove(1, -step);
  EXPECT_EQ(damping.DampedStep(1, step), 0.5 * step); // its own reversal
  EXPECT_EQ(damping.Factor(1), 0.5);
  // Not committed yet: a neighbour in the same sweep still reads 1.
  EXPECT_EQ(damping.DampedStep(2, step), step);
  damping.EndSweep();
  EXPECT_EQ(damping.DampedStep(2, step), 0.5 * step); // 1 is in one of its quads
  EXPECT_EQ(damping.Factor(2), 1.0);                  // its own factor is untouched
  EXPECT_EQ(damping.DampedStep(3, step), step);       // 1 is in none of its quads
}

namespace
{
struct CycleCase
{
  ElasticQuadMeshes::GradedQuadMesh Geometry;
  QuadMesh Topology;
  std::vector<std::uint8_t> Movable;
};

// The benchmark generator's 2,000-vertex mesh: the undamped colored sweeps cycle on it
// (found with a trace of the largest movers: valence-3 vertices repeating a period-4 orbit).
const CycleCase& Cycling()
{
  static const CycleCase mesh = [] {
    CycleCase c;
    ElasticQuadMeshes::GradedQuadMeshOptions options;
    options.TargetVertices = 2000;
    c.Geometry = ElasticQuadMeshes::MakeGradedQuadMesh(options);
    c.Topology = BuildMeshOrFail(PlanarMesh{ c.Geometry.Positions, c.Geometry.Quads, c.Geometry.Size });
    c.Movable = MovableVertices(c.Topology, {});
    return c;
  }();
  return mesh;
}

// Colored Gauss-Seidel on 2 threads (thread independence is tested on its own below).
SmoothingResult RunColored(bool damped, int sweeps, std::vector<Vector2>& positions)
{
  const CycleCase& mesh = Cycling();
  SmoothingSettings settings;
  settings.Mode = SweepMode::ColoredGaussSeidel;
  settings.MaximumSweeps = sweeps;
  settings.Damping.Enabled = damped;
  positions = mesh.Geometry.Positions;
  return SmoothMesh(mesh.Topology, mesh.Geometry.Size, mesh.Movable, settings,
    ThreadedFor(2), nullptr, positions);
}
} // namespace

TEST(OscillationDamping, EndsTheLimitCycleAtATrueEquilibrium)
{
  // Undamped, the largest step was still 8.4e-3 after 3,000 sweeps; damped, the run
  // converged in 1,233 sweeps when this test was written.
  constexpr int undampedSweeps = 600;
  constexpr int budget = 1400;
  std::vector<Vector2> undamped;
  const SmoothingResult plain = RunColored(false, undampedSweeps, undamped);
  EXPECT_FALSE(plain.Converged) << "the mesh no longer shows the cycle this test is about";
  EXPECT_GT(plain.LargestRelativeMove, 1e-3);

  std::vector<Vector2> damped;
  const SmoothingResult result = RunColored(true, budget, damped);
  ASSERT_TRUE(result.Converged) << "largest move " << result.LargestRelativeMove;
  GTEST_LOG_(INFO) << "limit cycle mesh: undamped largest move " << plain.LargestRelativeMove
                   << " after " << undampedSweeps << " sweeps; damped converged in "
                   << result.Sweeps;

  // Converged means every vertex's full step (not its damped move) was below the
  // tolerance: re-solve every vertex at the output, independently of the sweep's record.
  const CycleCase& mesh = Cycling();
  const SmoothingSettings settings;
  VertexSprings scratch;
  double largest = 0.0;
  for (Index v = 0; v < mesh.Topology.NumberOfPoints; ++v)
  {
    if (mesh.Movable[v])
    {
      const VertexSolution step =
        ComputeVertexStep(mesh.Topology, damped, mesh.Geometry.Size, settings, v, scratch);
      largest = std::max(largest, step.Displacement.norm() / mesh.Geometry.Size[v]);
    }
  }
  // A vertex solved early in the last sweep sees neighbours that moved after it, by less
  // than the tolerance each.
  EXPECT_LT(largest, 3.0 * settings.Tolerance);
  for (Index v = 0; v < mesh.Topology.NumberOfPoints; ++v)
  {
    if (!mesh.Movable[v])
    {
      EXPECT_EQ(std::memcmp(&damped[v], &mesh.Geometry.Positions[v], sizeof(Vector2)), 0);
    }
  }
}

TEST(OscillationDamping, SameResultOnOneAndTwoThreads)
{
  for (const SweepMode mode : { SweepMode::ColoredGaussSeidel, SweepMode::Jacobi })
  {
    const CycleCase& mesh = Cycling();
    SmoothingSettings settings;
    settings.Mode = mode;
    settings.MaximumSweeps = 60;
    std::vector<Vector2> one = mesh.Geometry.Positions;
    std::vector<Vector2> two = mesh.Geometry.Positions;
    SmoothMesh(mesh.Topology, mesh.Geometry.Size, mesh.Movable, settings, SerialFor, nullptr, one);
    SmoothMesh(mesh.Topology, mesh.Geometry.Size, mesh.Movable, settings, ThreadedFor(2), nullptr, two);
    EXPECT_EQ(std::memcmp(one.data(), two.data(), one.size() * sizeof(Vector2)), 0);
  }
}
