// Sweeps.h: the whole-mesh procedures (Jacobi = Listing 2 under-relaxed, Gauss-Seidel =
// Listing 1): fixed points, return to the grid, validity, fixed vertices, thread-count
// independence, settling on a graded unstructured mesh, abort, scale invariance.
#include "Elastic/Guard.h"
#include "Solve/Sweeps.h"

#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "Quality/QualityMeasures.h"

using namespace ElasticQuad;
using namespace ElasticQuadTest;

namespace
{
double LargestDistance(const std::vector<Vector2>& a, const std::vector<Vector2>& b)
{
  double largest = 0.0;
  for (std::size_t v = 0; v < a.size(); ++v)
  {
    largest = std::max(largest, (a[v] - b[v]).norm());
  }
  return largest;
}


SmoothingSettings Settings(SweepMode mode)
{
  SmoothingSettings settings;
  settings.Mode = mode;
  return settings;
}

const char* Name(SweepMode mode)
{
  return mode == SweepMode::Jacobi ? "Jacobi"
    : mode == SweepMode::GaussSeidel ? "GaussSeidel"
                                     : "ColoredGaussSeidel";
}

// The graded unstructured test mesh used by several tests (139 vertices, 103 interior).
const PlanarMesh& GradedMesh()
{
  static const PlanarMesh mesh = GradedUnstructuredMesh(4, 0.2, 701);
  return mesh;
}

double WorstOddy(const PlanarMesh& geometry, const std::vector<Vector2>& positions)
{
  return WorstReferenceOddy(positions, geometry.Quads);
}

double P99Oddy(const PlanarMesh& geometry, const std::vector<Vector2>& positions)
{
  std::vector<double> values;
  for (const Quad& q : geometry.Quads)
  {
    values.push_back(ReferenceQuadOddy(CornersOf(positions, q)));
  }
  return Percentile(values, 99.0);
}

// A perturbed uniform grid (25 interior vertices) that takes tens of sweeps in both modes.
const PlanarMesh& PerturbedGrid()
{
  static const PlanarMesh mesh = [] {
    PlanarMesh grid = UniformGrid(6, 6, 0.5);
    PerturbGridInterior(grid, 6, 6, 0.5, 0.25, 703);
    return grid;
  }();
  return mesh;
}

// The largest ISP residual |f_P(0)| over the movable vertices at the given positions.
double LargestResidual(const QuadMesh& mesh, const PlanarMesh& geometry,
  const std::vector<std::uint8_t>& movable, const SmoothingSettings& settings,
  const std::vector<Vector2>& positions, Index* worst = nullptr)
{
  double largest = 0.0;
  VertexSprings springs;
  for (Index v = 0; v < mesh.NumberOfPoints; ++v)
  {
    if (!movable[v])
    {
      continue;
    }
    GatherVertexSprings(mesh, positions, geometry.Size, settings.Springs, v, springs);
    const double residual = VertexForce(springs, settings.Springs, Vector2::Zero()).Force.norm();
    if (residual > largest)
    {
      largest = residual;
      if (worst != nullptr)
      {
        *worst = v;
      }
    }
  }
  return largest;
}
} // namespace

TEST(Sweeps, GradedTestMeshHasTheAdvertisedValences)
{
  const PlanarMesh& graded = GradedMesh();
  const QuadMesh mesh = BuildMeshOrFail(graded);
  ASSERT_EQ(CountInvertedCells(graded.Positions, graded.Quads), 0);
  int valence[10] = {};
  for (Index v = 0; v < mesh.NumberOfPoints; ++v)
  {
    if (!mesh.OnBoundary[v])
    {
      ++valence[std::min<Index>(mesh.NumberOfQuadsAt(v), 9)];
    }
  }
  EXPECT_GT(valence[3], 0);
  EXPECT_GT(valence[4], 0);
  EXPECT_GT(valence[6], 0);
  EXPECT_EQ(valence[3] + valence[4] + valence[6], mesh.NumberOfPoints - [&] {
    Index boundary = 0;
    for (const auto b : mesh.OnBoundary)
    {
      boundary += b;
    }
    return boundary;
  }());
  // The size field doubles across the domain (a little more: odd lattice rows stick out by
  // half a spacing).
  const auto [smallest, largest] = std::minmax_element(graded.Size.begin(), graded.Size.end());
  EXPECT_GT(*largest / *smallest, 1.9);
  EXPECT_LT(*largest / *smallest, 2.5);
}

TEST(Sweeps, MovableVerticesAreInteriorUsedAndNotPinned)
{
  PlanarMesh grid = UniformGrid(4, 3, 1.0);
  grid.Positions.emplace_back(9, 9); // an unused point
  grid.Size.push_back(1.0);
  const QuadMesh mesh = BuildMeshOrFail(grid);
  std::vector<std::uint8_t> pinned(mesh.NumberOfPoints, 0);
  pinned[GridIndex(4, 2, 1)] = 1;
  pinned[GridIndex(4, 0, 0)] = 1; // pinned and on the boundary
  const std::vector<std::uint8_t> movable = MovableVertices(mesh, pinned);
  const std::vector<std::uint8_t> movableNoPins = MovableVertices(mesh, {});
  ASSERT_EQ(movable.size(), static_cast<std::size_t>(mesh.NumberOfPoints));
  for (int j = 0; j <= 3; ++j)
  {
    for (int i = 0; i <= 4; ++i)
    {
      const Index v = GridIndex(4, i, j);
      const bool interior = !OnGridRing(4, 3, i, j);
      EXPECT_EQ(movableNoPins[v], interior ? 1 : 0) << v;
      EXPECT_EQ(movable[v], interior && !(i == 2 && j == 1) ? 1 : 0) << v;
    }
  }
  EXPECT_EQ(movable.back(), 0);
}

TEST(Sweeps, UniformGridIsAFixedPoint)
{
  for (const SweepMode mode : { SweepMode::Jacobi, SweepMode::GaussSeidel, SweepMode::ColoredGaussSeidel })
  {
    SCOPED_TRACE(Name(mode));
    const PlanarMesh grid = UniformGrid(5, 4, 0.3, Vector2(-1, 2));
    const QuadMesh mesh = BuildMeshOrFail(grid);
    std::vector<Vector2> positions = grid.Positions;
    const SmoothingResult result = SmoothMesh(mesh, grid.Size, MovableVertices(mesh, {}),
      Settings(mode), SerialFor, nullptr, positions);
    EXPECT_EQ(result.Sweeps, 1);
    EXPECT_TRUE(result.Converged);
    EXPECT_FALSE(result.Aborted);
    EXPECT_EQ(result.LargestRelativeMove, 0.0);
    EXPECT_EQ(result.PulledBackMoves, 0);
    EXPECT_TRUE(IdenticalPositions(positions, grid.Positions));
  }
}

TEST(Sweeps, PerturbedGridReturnsToTheGrid)
{
  const std::uint64_t seed = TestSeed(702);
  for (const SweepMode mode : { SweepMode::Jacobi, SweepMode::GaussSeidel, SweepMode::ColoredGaussSeidel })
  {
    for (int sample = 0; sample < 3; ++sample)
    {
      SCOPED_TRACE(std::string(Name(mode)) + " " + CaseLabel(seed, sample));
      const int n = 6;
      const double h = 0.5;
      const PlanarMesh grid = UniformGrid(n, n, h);
      PlanarMesh perturbed = grid;
      PerturbGridInterior(perturbed, n, n, h, 0.25, seed + sample);
      ASSERT_EQ(CountInvertedCells(perturbed.Positions, perturbed.Quads), 0);
      const QuadMesh mesh = BuildMeshOrFail(perturbed);
      SmoothingSettings settings = Settings(mode);
      settings.Tolerance = 1e-10;
      std::vector<Vector2> positions = perturbed.Positions;
      const SmoothingResult result = SmoothMesh(mesh, grid.Size, MovableVertices(mesh, {}),
        settings, SerialFor, nullptr, positions);
      EXPECT_TRUE(result.Converged) << result.Sweeps << " sweeps, last move "
                                    << result.LargestRelativeMove;
      EXPECT_LE(LargestDistance(positions, grid.Positions), 1e-7 * h)
        << "after " << result.Sweeps << " sweeps";
      EXPECT_EQ(CountInvertedCells(positions, grid.Quads), 0);
      std::cout << "[ info ] perturbed 6x6 grid, " << Name(mode) << ": " << result.Sweeps
                << " sweeps to 1e-10\n";
    }
  }
}

TEST(Sweeps, BoundaryAndPinnedVerticesDoNotMoveAndNoCellInverts)
{
  const PlanarMesh& graded = GradedMesh();
  const QuadMesh mesh = BuildMeshOrFail(graded);
  std::vector<std::uint8_t> pinned(mesh.NumberOfPoints, 0);
  for (Index v = 0; v < mesh.NumberOfPoints; v += 7)
  {
    pinned[v] = 1;
  }
  const std::vector<std::uint8_t> movable = MovableVertices(mesh, pinned);
  for (const SweepMode mode : { SweepMode::Jacobi, SweepMode::GaussSeidel, SweepMode::ColoredGaussSeidel })
  {
    SCOPED_TRACE(Name(mode));
    SmoothingSettings settings = Settings(mode);
    settings.MaximumSweeps = 40;
    std::vector<Vector2> positions = graded.Positions;
    SmoothMesh(mesh, graded.Size, movable, settings, SerialFor, nullptr, positions);
    const int moved = ExpectOnlyMovableVerticesMoved(graded.Positions, positions, movable);
    const int free = static_cast<int>(std::count(movable.begin(), movable.end(), 1));
    EXPECT_GT(moved, free / 4) << "too few vertices moved for the test to mean anything";
    EXPECT_EQ(CountInvertedCells(positions, graded.Quads), 0);
  }
}

TEST(Sweeps, JacobiIsIndependentOfTheThreadCount)
{
  const PlanarMesh& graded = GradedMesh();
  const QuadMesh mesh = BuildMeshOrFail(graded);
  const std::vector<std::uint8_t> movable = MovableVertices(mesh, {});
  for (const double relaxation : { 0.5, 1.0 })
  {
    SCOPED_TRACE("relaxation " + std::to_string(relaxation));
    SmoothingSettings settings = Settings(SweepMode::Jacobi);
    settings.RelaxationFactor = relaxation;
    settings.MaximumSweeps = 15;
    settings.Tolerance = 0.0;
    std::vector<Vector2> reference = graded.Positions;
    const SmoothingResult serial =
      SmoothMesh(mesh, graded.Size, movable, settings, SerialFor, nullptr, reference);
    for (const int threads : { 1, 2, 3, 7 })
    {
      SCOPED_TRACE(std::to_string(threads) + " threads");
      std::vector<Vector2> positions = graded.Positions;
      const SmoothingResult result = SmoothMesh(
        mesh, graded.Size, movable, settings, ThreadedFor(threads), nullptr, positions);
      EXPECT_TRUE(IdenticalPositions(positions, reference));
      EXPECT_EQ(result.Sweeps, serial.Sweeps);
      EXPECT_EQ(result.LargestRelativeMove, serial.LargestRelativeMove);
      EXPECT_EQ(result.PulledBackMoves, serial.PulledBackMoves);
    }
  }
}

TEST(Sweeps, ColoredGaussSeidelIsIndependentOfTheThreadCount)
{
  const PlanarMesh& graded = GradedMesh();
  const QuadMesh mesh = BuildMeshOrFail(graded);
  const std::vector<std::uint8_t> movable = MovableVertices(mesh, {});
  SmoothingSettings settings = Settings(SweepMode::ColoredGaussSeidel);
  settings.MaximumSweeps = 15;
  settings.Tolerance = 0.0;
  std::vector<Vector2> reference = graded.Positions;
  SmoothMesh(mesh, graded.Size, movable, settings, SerialFor, nullptr, reference);
  for (const int threads : { 2, 3, 7 })
  {
    SCOPED_TRACE(std::to_string(threads) + " threads");
    std::vector<Vector2> positions = graded.Positions;
    SmoothMesh(mesh, graded.Size, movable, settings, ThreadedFor(threads), nullptr, positions);
    EXPECT_TRUE(IdenticalPositions(positions, reference));
  }
  EXPECT_FALSE(IdenticalPositions(reference, graded.Positions)) << "the mesh must have moved";
}

TEST(Sweeps, ColoringSeparatesVerticesOfOneQuad)
{
  const PlanarMesh& graded = GradedMesh();
  const QuadMesh mesh = BuildMeshOrFail(graded);
  const std::vector<std::uint8_t> movable = MovableVertices(mesh, {});
  const std::vector<int> color = ColorMovableVertices(mesh, movable);
  int colors = 0;
  for (Index v = 0; v < mesh.NumberOfPoints; ++v)
  {
    EXPECT_EQ(color[v] >= 0, movable[v] != 0) << "vertex " << v;
    colors = std::max(colors, color[v] + 1);
  }
  for (const Quad& quad : mesh.Quads)
  {
    for (int i = 0; i < 4; ++i)
    {
      for (int k = i + 1; k < 4; ++k)
      {
        if (color[quad[i]] >= 0)
        {
          EXPECT_NE(color[quad[i]], color[quad[k]]) << quad[i] << " and " << quad[k];
        }
      }
    }
  }
  EXPECT_LE(colors, 12) << "greedy colouring of a valence <= 6 mesh stays small";
}

TEST(Sweeps, DefaultJacobiSettlesOnAGradedUnstructuredMesh)
{
  const PlanarMesh& graded = GradedMesh();
  const QuadMesh mesh = BuildMeshOrFail(graded);
  const std::vector<std::uint8_t> movable = MovableVertices(mesh, {});
  const SmoothingSettings settings; // Jacobi, RelaxationFactor 0.5, Tolerance 1e-4
  ASSERT_EQ(settings.Mode, SweepMode::Jacobi);
  ASSERT_EQ(settings.RelaxationFactor, 0.5);
  std::vector<Vector2> positions = graded.Positions;
  const SmoothingResult result =
    SmoothMesh(mesh, graded.Size, movable, settings, ThreadedFor(2), nullptr, positions);
  EXPECT_TRUE(result.Converged) << "last move " << result.LargestRelativeMove << " after "
                                << result.Sweeps << " sweeps";
  EXPECT_LE(result.Sweeps, settings.MaximumSweeps);
  EXPECT_EQ(CountInvertedCells(positions, graded.Quads), 0);
  std::cout << "[ info ] graded mesh (" << mesh.NumberOfPoints << " points), default Jacobi: "
            << result.Sweeps << " sweeps, converged " << result.Converged << ", pulled back "
            << result.PulledBackMoves << "\n";
}

// The same with the paper's ISP alone (no distortion guard: DistortionBound = infinity).
TEST(Sweeps, UnguardedJacobiSettlesOnAGradedUnstructuredMesh)
{
  const PlanarMesh& graded = GradedMesh();
  const QuadMesh mesh = BuildMeshOrFail(graded);
  SmoothingSettings settings;
  settings.Newton.DistortionBound = INFINITY;
  std::vector<Vector2> positions = graded.Positions;
  const SmoothingResult result = SmoothMesh(
    mesh, graded.Size, MovableVertices(mesh, {}), settings, ThreadedFor(2), nullptr, positions);
  EXPECT_TRUE(result.Converged) << "last move " << result.LargestRelativeMove;
  EXPECT_EQ(CountInvertedCells(positions, graded.Quads), 0);
  std::cout << "[ info ] graded mesh, unguarded Jacobi 0.5: " << result.Sweeps << " sweeps\n";
}

// "Converged" should mean that every movable vertex is (nearly) at its equilibrium f_P = 0:
// the sweeps stop when the ISP displacements are small, and a small Newton displacement
// should come from a small force, not from a refused step. Checked on two graded meshes,
// Jacobi and Gauss-Seidel. With the guard off the largest residual is about 1e-3 (Tolerance
// 1e-4 on |t|/size); 1e-2 is asserted.
void ExpectConvergedMeansEquilibrium(double distortionBound)
{
  const struct
  {
    const char* Name;
    const PlanarMesh& Geometry;
  } meshes[] = { { "graded", GradedMesh() }, { "rough graded", RoughGradedMesh() } };
  for (const auto& entry : meshes)
  {
    const PlanarMesh& graded = entry.Geometry;
    const QuadMesh mesh = BuildMeshOrFail(graded);
    const std::vector<std::uint8_t> movable = MovableVertices(mesh, {});
    for (const SweepMode mode : { SweepMode::Jacobi, SweepMode::GaussSeidel, SweepMode::ColoredGaussSeidel })
    {
      SCOPED_TRACE(std::string(entry.Name) + " mesh, " + Name(mode) + ", DistortionBound " +
        std::to_string(distortionBound));
      SmoothingSettings settings = Settings(mode);
      settings.Newton.DistortionBound = distortionBound;
      std::vector<Vector2> positions = graded.Positions;
      const SmoothingResult result =
        SmoothMesh(mesh, graded.Size, movable, settings, SerialFor, nullptr, positions);
      EXPECT_TRUE(result.Converged) << "not converged after " << result.Sweeps
                                    << " sweeps, last largest |t|/size "
                                    << result.LargestRelativeMove;
      Index worst = -1;
      const double residual = LargestResidual(mesh, graded, movable, settings, positions, &worst);
      int stuck = 0;
      double largestFreeStep = 0.0; // the ISP's step from there without the guard
      NewtonSettings unguarded = settings.Newton;
      unguarded.DistortionBound = INFINITY;
      VertexSprings springs;
      for (Index v = 0; v < mesh.NumberOfPoints; ++v)
      {
        if (movable[v])
        {
          GatherVertexSprings(mesh, positions, graded.Size, settings.Springs, v, springs);
          stuck += VertexForce(springs, settings.Springs, Vector2::Zero()).Force.norm() > 1e-2;
          largestFreeStep = std::max(largestFreeStep,
            SolveVertex(springs, settings.Springs, unguarded).Displacement.norm() / graded.Size[v]);
        }
      }
      EXPECT_LE(residual, 1e-2) << "Converged " << result.Converged << " after " << result.Sweeps << " sweeps, but vertex "
                                << worst << " has |f_P(0)| = " << residual << "; " << stuck
                                << " movable vertices have |f_P(0)| > 1e-2; without the guard "
                                << "the ISP would move a vertex by " << largestFreeStep
                                << " x size; p99 Oddy " << P99Oddy(graded, positions)
                                << " (start " << P99Oddy(graded, graded.Positions) << ")";
      std::cout << "[ info ] " << entry.Name << ", " << Name(mode) << ", DistortionBound "
                << distortionBound << ": " << result.Sweeps << " sweeps, largest |f_P(0)| "
                << residual << ", " << stuck << " vertices above 1e-2, p99 Oddy "
                << P99Oddy(graded, graded.Positions) << " -> " << P99Oddy(graded, positions)
                << "\n";
    }
  }
}

TEST(Sweeps, ConvergedMeansEquilibriumWithoutTheGuard)
{
  ExpectConvergedMeansEquilibrium(INFINITY);
}

// With the guard on, "converged" means no vertex moves more than the tolerance: a vertex can
// rest away from its unconstrained equilibrium because the guard refuses every step towards
// it. Every vertex with a large residual must be one the guard holds (its unguarded ISP step
// is larger than the tolerance), never one where Newton simply failed.
TEST(Sweeps, ConvergedWithTheDefaultGuardLeavesOnlyGuardHeldVerticesOffEquilibrium)
{
  for (const PlanarMesh* geometry : { &GradedMesh(), &RoughGradedMesh() })
  {
    const QuadMesh mesh = BuildMeshOrFail(*geometry);
    const std::vector<std::uint8_t> movable = MovableVertices(mesh, {});
    for (const SweepMode mode : { SweepMode::Jacobi, SweepMode::ColoredGaussSeidel })
    {
      SCOPED_TRACE(Name(mode));
      SmoothingSettings settings = Settings(mode);
      std::vector<Vector2> positions = geometry->Positions;
      const SmoothingResult result =
        SmoothMesh(mesh, geometry->Size, movable, settings, SerialFor, nullptr, positions);
      if (!result.Converged)
      {
        continue; // nothing is claimed
      }
      NewtonSettings unguarded = settings.Newton;
      unguarded.DistortionBound = INFINITY;
      VertexSprings springs;
      int held = 0;
      for (Index v = 0; v < mesh.NumberOfPoints; ++v)
      {
        if (!movable[v])
        {
          continue;
        }
        GatherVertexSprings(mesh, positions, geometry->Size, settings.Springs, v, springs);
        if (VertexForce(springs, settings.Springs, Vector2::Zero()).Force.norm() > 1e-2)
        {
          ++held;
          const double freeStep =
            SolveVertex(springs, settings.Springs, unguarded).Displacement.norm() /
            geometry->Size[v];
          EXPECT_GT(freeStep, settings.Tolerance) << "vertex " << v << " is off equilibrium "
                                                  << "but not held by the guard";
        }
      }
      std::cout << "[ info ] " << Name(mode) << ": " << held
                << " guard-held vertices off equilibrium after " << result.Sweeps
                << " sweeps, p99 Oddy " << P99Oddy(*geometry, geometry->Positions) << " -> "
                << P99Oddy(*geometry, positions) << "\n";
    }
  }
}

// The guarantee VertexSolver.h states for the distortion guard: the worst cell of the output
// is never worse than max(worst cell of the input, DistortionBound).
TEST(Sweeps, WorstCellNeverExceedsTheGuardBound)
{
  for (const PlanarMesh* geometry : { &GradedMesh(), &RoughGradedMesh() })
  {
    const QuadMesh mesh = BuildMeshOrFail(*geometry);
    for (const SweepMode mode : { SweepMode::Jacobi, SweepMode::GaussSeidel, SweepMode::ColoredGaussSeidel })
    {
      SCOPED_TRACE(Name(mode));
      SmoothingSettings settings = Settings(mode);
      settings.MaximumSweeps = 60;
      std::vector<Vector2> positions = geometry->Positions;
      SmoothMesh(mesh, geometry->Size, MovableVertices(mesh, {}), settings, SerialFor, nullptr,
        positions);
      const double limit =
        std::max(WorstOddy(*geometry, geometry->Positions), settings.Newton.DistortionBound);
      EXPECT_LE(WorstOddy(*geometry, positions), limit * (1.0 + 1e-12));
      EXPECT_EQ(CountInvertedCells(positions, geometry->Quads), 0);
    }
  }
}

// Records what full-step Jacobi (Listing 2 as printed) does on the graded mesh; method.md
// reports oscillation on graded unstructured meshes. Only validity is asserted.
TEST(Sweeps, FullStepJacobiBehaviourIsRecorded)
{
  const PlanarMesh& graded = GradedMesh();
  const QuadMesh mesh = BuildMeshOrFail(graded);
  for (const double bound : { SmoothingSettings{}.Newton.DistortionBound, double(INFINITY) })
  {
    SCOPED_TRACE("DistortionBound " + std::to_string(bound));
    SmoothingSettings settings = Settings(SweepMode::Jacobi);
    settings.RelaxationFactor = 1.0;
    settings.MaximumSweeps = 100;
    settings.Newton.DistortionBound = bound;
    std::vector<Vector2> positions = graded.Positions;
    std::vector<double> history;
    const SmoothingResult result = SmoothMesh(mesh, graded.Size, MovableVertices(mesh, {}),
      settings, ThreadedFor(2), [&](int, double move, double) {
        history.push_back(move);
        return true;
      },
      positions);
    EXPECT_EQ(CountInvertedCells(positions, graded.Quads), 0);
    std::cout << "[ info ] full-step Jacobi, DistortionBound " << bound << ": " << result.Sweeps
              << " sweeps, converged " << result.Converged << ", last move "
              << result.LargestRelativeMove << ", pulled back " << result.PulledBackMoves
              << "; largest |t|/size at sweeps";
    for (std::size_t n = 0; n < history.size();
         n += std::max<std::size_t>(1, history.size() / 10))
    {
      std::cout << " " << n + 1 << ":" << history[n];
    }
    std::cout << "\n";
  }
}

TEST(Sweeps, ObserverReturningFalseAbortsAfterThatSweep)
{
  const PlanarMesh& graded = PerturbedGrid();
  const QuadMesh mesh = BuildMeshOrFail(graded);
  const std::vector<std::uint8_t> movable = MovableVertices(mesh, {});
  for (const SweepMode mode : { SweepMode::Jacobi, SweepMode::GaussSeidel, SweepMode::ColoredGaussSeidel })
  {
    SCOPED_TRACE(Name(mode));
    SmoothingSettings settings = Settings(mode);
    std::vector<int> seen;
    std::vector<Vector2> positions = graded.Positions;
    const SmoothingResult result = SmoothMesh(mesh, graded.Size, movable, settings, SerialFor,
      [&](int sweep, double move, double) {
        seen.push_back(sweep);
        EXPECT_GT(move, 0.0);
        return sweep < 3;
      },
      positions);
    EXPECT_TRUE(result.Aborted);
    EXPECT_FALSE(result.Converged);
    EXPECT_EQ(result.Sweeps, 3);
    EXPECT_EQ(seen, (std::vector<int>{ 1, 2, 3 }));
    // The positions are those of exactly three sweeps.
    settings.MaximumSweeps = 3;
    std::vector<Vector2> three = graded.Positions;
    const SmoothingResult plain =
      SmoothMesh(mesh, graded.Size, movable, settings, SerialFor, nullptr, three);
    EXPECT_FALSE(plain.Aborted);
    EXPECT_EQ(plain.Sweeps, 3);
    EXPECT_TRUE(IdenticalPositions(positions, three));
  }
}

TEST(Sweeps, ScaleInvariance)
{
  const PlanarMesh& graded = GradedMesh();
  const QuadMesh mesh = BuildMeshOrFail(graded);
  const std::vector<std::uint8_t> movable = MovableVertices(mesh, {});
  for (const SweepMode mode : { SweepMode::Jacobi, SweepMode::GaussSeidel, SweepMode::ColoredGaussSeidel })
  {
    SCOPED_TRACE(Name(mode));
    SmoothingSettings settings = Settings(mode);
    settings.MaximumSweeps = 30;
    settings.Tolerance = 0.0;
    std::vector<Vector2> reference = graded.Positions;
    SmoothMesh(mesh, graded.Size, movable, settings, SerialFor, nullptr, reference);
    for (const double scale : { 1.0 / 1024, 1024.0, 1e-3, 1e3 })
    {
      SCOPED_TRACE("scale " + std::to_string(scale));
      std::vector<Vector2> positions;
      std::vector<double> size;
      for (const Vector2& p : graded.Positions)
      {
        positions.push_back(scale * p);
      }
      for (const double s : graded.Size)
      {
        size.push_back(scale * s);
      }
      const SmoothingResult result =
        SmoothMesh(mesh, size, movable, settings, SerialFor, nullptr, positions);
      EXPECT_EQ(result.Sweeps, 30);
      double largest = 0.0;
      for (std::size_t v = 0; v < positions.size(); ++v)
      {
        largest = std::max(largest, (positions[v] / scale - reference[v]).norm());
      }
      // Relative to the domain size (about 1). A power of two scales every operation exactly,
      // so any length the code took as absolute would show: the same bits. 1e-3 and 1e3
      // round differently, and a decision near its threshold (a guard halving, the damping)
      // may then go the other way: with the default p = 2 one such flip in Gauss-Seidel
      // leaves 1.4e-6 after 30 sweeps (both scales alike; below 1e-9 with p = 1).
      const bool exact = std::exp2(std::round(std::log2(scale))) == scale;
      EXPECT_LE(largest, exact ? 0.0 : 1e-5) << "largest difference of positions / scale";
    }
  }
}

TEST(Sweeps, NothingMovableConvergesAtOnce)
{
  const PlanarMesh grid = UniformGrid(2, 1, 1.0); // every vertex on the boundary
  const QuadMesh mesh = BuildMeshOrFail(grid);
  std::vector<Vector2> positions = grid.Positions;
  int calls = 0;
  const SmoothingResult result = SmoothMesh(mesh, grid.Size, MovableVertices(mesh, {}),
    SmoothingSettings{}, SerialFor, [&](int, double, double) { return ++calls > 0; }, positions);
  EXPECT_TRUE(result.Converged);
  EXPECT_EQ(result.Sweeps, 0);
  EXPECT_EQ(calls, 0);
  EXPECT_TRUE(IdenticalPositions(positions, grid.Positions));
}

TEST(Sweeps, MaximumSweepsIsRespected)
{
  const PlanarMesh& grid = PerturbedGrid();
  const QuadMesh mesh = BuildMeshOrFail(grid);
  for (const SweepMode mode : { SweepMode::Jacobi, SweepMode::GaussSeidel, SweepMode::ColoredGaussSeidel })
  {
    SCOPED_TRACE(Name(mode));
    SmoothingSettings settings = Settings(mode);
    settings.MaximumSweeps = 4;
    settings.Tolerance = 0.0;
    std::vector<Vector2> positions = grid.Positions;
    int calls = 0;
    const SmoothingResult result = SmoothMesh(mesh, grid.Size, MovableVertices(mesh, {}),
      settings, SerialFor, [&](int, double, double) { return ++calls > 0; }, positions);
    EXPECT_EQ(result.Sweeps, 4);
    EXPECT_EQ(calls, 4);
    EXPECT_FALSE(result.Converged);
    EXPECT_FALSE(result.Aborted);
    EXPECT_GT(result.LargestRelativeMove, 0.0);
  }
}

// Listing 2 (Jacobi) keeps a symmetric mesh symmetric (the paper, section 4): a perturbed
// grid mirrored about y = 0 stays mirrored, to rounding.
TEST(Sweeps, JacobiKeepsAMirrorSymmetricMeshSymmetric)
{
  const int n = 6; // 6 x 6 cells on [-3h, 3h] x [-3h, 3h]
  const double h = 1.0;
  PlanarMesh grid = UniformGrid(n, n, h, Vector2(-3 * h, -3 * h));
  const std::uint64_t seed = TestSeed(704);
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(-0.2 * h, 0.2 * h);
  for (int j = 3; j < n; ++j)
  {
    for (int i = 1; i < n; ++i)
    {
      Vector2& p = grid.Positions[GridIndex(n, i, j)];
      p.x() += unit(random);
      if (j > 3)
      {
        p.y() += unit(random);
        grid.Positions[GridIndex(n, i, n - j)] = Vector2(p.x(), -p.y());
      }
    }
  }
  const QuadMesh mesh = BuildMeshOrFail(grid);
  SmoothingSettings settings = Settings(SweepMode::Jacobi);
  settings.MaximumSweeps = 40;
  settings.Tolerance = 0.0;
  std::vector<Vector2> positions = grid.Positions;
  SmoothMesh(mesh, grid.Size, MovableVertices(mesh, {}), settings, SerialFor, nullptr, positions);
  double asymmetry = 0.0;
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      const Vector2& p = positions[GridIndex(n, i, j)];
      const Vector2& q = positions[GridIndex(n, i, n - j)];
      asymmetry = std::max(asymmetry, (p - Vector2(q.x(), -q.y())).norm());
    }
  }
  // The asymmetry stays at rounding level (1e-14) for about 30 sweeps and then settles near
  // 1e-9 h, whatever the Newton tolerances: once the cells are within about 1e-6 of squares,
  // the three corner curves of Appendix B touch at their common minimum, m* is determined only
  // to about sqrt(epsilon) (see IdealDiagonal.SquareWithDisplacedCornerGetsItsDiagonalBack),
  // and a quad and its mirror image get m* differing by about 1e-8.
  EXPECT_LE(asymmetry, 1e-7 * h);
  EXPECT_GT(LargestDistance(positions, grid.Positions), 0.01 * h); // it did smooth
}
