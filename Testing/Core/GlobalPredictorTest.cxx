// The global predictor (Solve/GlobalPredictor.h) against independent computations: the
// square grid it must return to (closed form), the frozen-direction spring energy it must
// minimise (written out here from the model's definition, its gradient by central
// differences), and the promises of every move: no inverted cell, no distortion raised above
// both its own and the bound, fixed points bit for bit, the same bits on any thread count.
#include "Mesh/VertexColoring.h"
#include "Solve/GlobalPredictor.h"
#include "Solve/Sweeps.h"

#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

using namespace ElasticQuad;
using namespace ElasticQuadTest;

namespace
{
GlobalPredictorSettings TightSettings(int rounds)
{
  GlobalPredictorSettings settings;
  settings.Enabled = true;
  settings.Rounds = rounds;
  settings.Tolerance = 1e-14;
  settings.Iterations = 100000;
  return settings;
}

// The model's springs written out from its definition (GlobalPredictor.h), each once: the
// unique sides of the quads, rest length the mean of the two end sizes, and both diagonals of
// every quad, rest length sqrt(2) times the mean of the quad's four corner sizes; stiffness
// 1 / rest length.
struct ReferenceSpring
{
  Index A, B;
  double Rest;
};
std::vector<ReferenceSpring> ReferenceSprings(const PlanarMesh& mesh)
{
  std::map<std::pair<Index, Index>, double> sides;
  std::vector<ReferenceSpring> springs;
  for (const Quad& quad : mesh.Quads)
  {
    for (int i = 0; i < 4; ++i)
    {
      const Index a = std::min(quad[i], quad[(i + 1) % 4]);
      const Index b = std::max(quad[i], quad[(i + 1) % 4]);
      sides[{ a, b }] = (mesh.Size[a] + mesh.Size[b]) / 2.0;
    }
    const double mean =
      (mesh.Size[quad[0]] + mesh.Size[quad[1]] + mesh.Size[quad[2]] + mesh.Size[quad[3]]) / 4.0;
    springs.push_back({ quad[0], quad[2], std::sqrt(2.0) * mean });
    springs.push_back({ quad[1], quad[3], std::sqrt(2.0) * mean });
  }
  for (const auto& [ends, rest] : sides)
  {
    springs.push_back({ ends.first, ends.second, rest });
  }
  return springs;
}

// The energy of one round: springs with the directions of `start`, plus the regularisation's
// tie of each free vertex to its start position, weighted by the sum of its stiffnesses.
double FrozenEnergy(const std::vector<ReferenceSpring>& springs, const std::vector<Vector2>& start,
  const std::vector<std::uint8_t>& movable, const std::vector<Vector2>& x)
{
  std::vector<double> stiffnessAt(x.size(), 0.0);
  double energy = 0.0;
  for (const ReferenceSpring& s : springs)
  {
    const double k = 1.0 / s.Rest;
    const Vector2 d = (start[s.A] - start[s.B]).normalized();
    energy += k * (x[s.A] - x[s.B] - s.Rest * d).squaredNorm();
    stiffnessAt[s.A] += k;
    stiffnessAt[s.B] += k;
  }
  for (std::size_t v = 0; v < x.size(); ++v)
  {
    if (movable[v])
    {
      energy += PredictorRegularisation * stiffnessAt[v] * (x[v] - start[v]).squaredNorm();
    }
  }
  return energy;
}

// The largest |dE/dx| over the free coordinates, by central differences.
double LargestEnergyGradient(const std::vector<ReferenceSpring>& springs,
  const std::vector<Vector2>& start, const std::vector<std::uint8_t>& movable,
  std::vector<Vector2> x, double step)
{
  double largest = 0.0;
  for (std::size_t v = 0; v < x.size(); ++v)
  {
    if (!movable[v])
    {
      continue;
    }
    for (int axis = 0; axis < 2; ++axis)
    {
      const double kept = x[v][axis];
      x[v][axis] = kept + step;
      const double up = FrozenEnergy(springs, start, movable, x);
      x[v][axis] = kept - step;
      const double down = FrozenEnergy(springs, start, movable, x);
      x[v][axis] = kept;
      largest = std::max(largest, std::abs(up - down) / (2.0 * step));
    }
  }
  return largest;
}
} // namespace

TEST(GlobalPredictor, TheModelsSpringsAreTheWrittenOutOnes)
{
  const PlanarMesh geometry = GradedUnstructuredMesh(4, 0.2, 17);
  const QuadMesh mesh = BuildMeshOrFail(geometry);
  // Each reference spring appears once at each end, with the same rest length and stiffness.
  std::map<std::pair<Index, Index>, std::vector<double>> expected;
  for (const ReferenceSpring& s : ReferenceSprings(geometry))
  {
    expected[{ s.A, s.B }].push_back(s.Rest);
    expected[{ s.B, s.A }].push_back(s.Rest);
  }
  std::map<std::pair<Index, Index>, std::vector<double>> found;
  std::vector<PredictorSpring> springs;
  for (Index v = 0; v < mesh.NumberOfPoints; ++v)
  {
    PredictorSpringsAt(mesh, geometry.Size, v, springs);
    for (const PredictorSpring& s : springs)
    {
      EXPECT_NEAR(s.Stiffness * s.RestLength, 1.0, 1e-15);
      found[{ v, s.Other }].push_back(s.RestLength);
    }
  }
  ASSERT_EQ(found.size(), expected.size());
  for (auto& [ends, rests] : expected)
  {
    std::vector<double>& got = found[ends];
    std::sort(rests.begin(), rests.end());
    std::sort(got.begin(), got.end());
    ASSERT_EQ(got.size(), rests.size()) << ends.first << "-" << ends.second;
    for (std::size_t i = 0; i < rests.size(); ++i)
    {
      EXPECT_NEAR(got[i], rests[i], 1e-14 * rests[i]);
    }
  }
}

TEST(GlobalPredictor, APerturbedUniformGridReturnsToTheSquareGrid)
{
  // Sizes h everywhere: every spring is at rest on the square grid, the energy's minimum, so
  // the local-global rounds must lead back to it.
  const int nx = 12;
  const int ny = 9;
  const double h = 0.5;
  const PlanarMesh grid = UniformGrid(nx, ny, h, Vector2(1.0, -2.0));
  PlanarMesh perturbed = grid;
  PerturbGridInterior(perturbed, nx, ny, h, 0.2, TestSeed(5));
  const QuadMesh mesh = BuildMeshOrFail(perturbed);
  const std::vector<std::uint8_t> movable = MovableVertices(mesh, {});
  std::vector<Vector2> positions = perturbed.Positions;
  const PredictionResult result =
    PredictPositions(mesh, perturbed.Size, movable, 1e300, TightSettings(60), positions);
  EXPECT_EQ(result.Rounds, 60);
  EXPECT_EQ(result.RevertedVertices, 0);
  double largest = 0.0;
  for (Index v = 0; v < mesh.NumberOfPoints; ++v)
  {
    largest = std::max(largest, (positions[v] - grid.Positions[v]).norm());
  }
  EXPECT_LT(largest, 1e-8 * h);
}

TEST(GlobalPredictor, OneRoundMinimisesTheFrozenSpringEnergy)
{
  const PlanarMesh geometry = GradedUnstructuredMesh(4, 0.1, 23);
  const QuadMesh mesh = BuildMeshOrFail(geometry);
  const std::vector<std::uint8_t> movable = MovableVertices(mesh, {});
  std::vector<Vector2> positions = geometry.Positions;
  const PredictionResult result =
    PredictPositions(mesh, geometry.Size, movable, 1e300, TightSettings(1), positions);
  ASSERT_EQ(result.RevertedVertices, 0) << "the energy test needs the solve's own result";
  EXPECT_GT(result.Iterations, 0);
  const std::vector<ReferenceSpring> springs = ReferenceSprings(geometry);
  const double step = 1e-6 * geometry.Size[0];
  const double atStart =
    LargestEnergyGradient(springs, geometry.Positions, movable, geometry.Positions, step);
  const double atResult = LargestEnergyGradient(springs, geometry.Positions, movable, positions, step);
  EXPECT_GT(atStart, 0.1) << "the input must be away from the minimum for the test to mean much";
  EXPECT_LT(atResult, 1e-6 * atStart);
  EXPECT_LT(FrozenEnergy(springs, geometry.Positions, movable, positions),
    FrozenEnergy(springs, geometry.Positions, movable, geometry.Positions));
}

TEST(GlobalPredictor, NeverInvertsNorRaisesTheWorstDistortionAboveTheBoundNorMovesAFixedPoint)
{
  // Sizes far from the mesh's own (random factors 0.1-10 per vertex) ask for moves the mesh
  // cannot make whole: the acceptance test must put some back.
  Index revertedInAll = 0;
  const double bound = 2.0;
  for (int sample = 0; sample < 6; ++sample)
  {
    const std::uint64_t seed = TestSeed(100) + sample;
    SCOPED_TRACE(CaseLabel(seed, sample));
    PlanarMesh geometry = sample % 2 == 0 ? GradedUnstructuredMesh(4, 0.3, seed)
                                          : UniformGrid(10, 8, 1.0);
    if (sample % 2 == 1)
    {
      PerturbGridInterior(geometry, 10, 8, 1.0, 0.3, seed);
    }
    std::mt19937_64 random(seed);
    std::uniform_real_distribution<double> exponent(-1.0, 1.0);
    for (double& s : geometry.Size)
    {
      s *= std::pow(10.0, exponent(random));
    }
    const QuadMesh mesh = BuildMeshOrFail(geometry);
    std::vector<std::uint8_t> pinned(mesh.NumberOfPoints, 0);
    for (Index v = 0; v < mesh.NumberOfPoints; v += 7)
    {
      pinned[v] = 1;
    }
    const std::vector<std::uint8_t> movable = MovableVertices(mesh, pinned);
    GlobalPredictorSettings settings;
    settings.Enabled = true;
    std::vector<Vector2> positions = geometry.Positions;
    const PredictionResult result =
      PredictPositions(mesh, geometry.Size, movable, bound, settings, positions);
    revertedInAll += result.RevertedVertices;
    EXPECT_GT(ExpectOnlyMovableVerticesMoved(geometry.Positions, positions, movable), 0);
    EXPECT_EQ(CountInvertedCells(positions, geometry.Quads), 0);
    const double worstBefore = WorstReferenceOddy(geometry.Positions, geometry.Quads);
    EXPECT_LE(WorstReferenceOddy(positions, geometry.Quads),
      std::max(bound, worstBefore) * (1.0 + 1e-9));
  }
  EXPECT_GT(revertedInAll, 0) << "no case exercised the acceptance test";
}

TEST(GlobalPredictor, ASmoothingRunWithItGivesTheSameBitsOnAnyThreadCount)
{
  const PlanarMesh geometry = GradedUnstructuredMesh(5, 0.3, 41);
  const QuadMesh mesh = BuildMeshOrFail(geometry);
  const std::vector<std::uint8_t> movable = MovableVertices(mesh, {});
  SmoothingSettings settings;
  settings.Mode = SweepMode::ColoredGaussSeidel;
  settings.MaximumSweeps = 8;
  settings.QualityPatience = 3;
  settings.Predictor.Enabled = true;
  std::vector<Vector2> reference = geometry.Positions;
  const SmoothingResult run =
    SmoothMesh(mesh, geometry.Size, movable, settings, SerialFor, nullptr, reference);
  EXPECT_EQ(run.Prediction.Rounds, settings.Predictor.Rounds);
  for (const int threads : { 2, 3 })
  {
    SCOPED_TRACE(std::to_string(threads) + " threads");
    std::vector<Vector2> positions = geometry.Positions;
    SmoothMesh(mesh, geometry.Size, movable, settings, ThreadedFor(threads), nullptr, positions);
    EXPECT_TRUE(IdenticalPositions(positions, reference));
  }
  settings.Predictor.Enabled = false;
  std::vector<Vector2> without = geometry.Positions;
  const SmoothingResult plain =
    SmoothMesh(mesh, geometry.Size, movable, settings, SerialFor, nullptr, without);
  EXPECT_EQ(plain.Prediction.Rounds, 0);
  EXPECT_FALSE(IdenticalPositions(without, reference)) << "the predictor must change the run";
  EXPECT_EQ(CountInvertedCells(reference, geometry.Quads), 0);
}

TEST(GlobalPredictor, AStopBeforeTheFirstSolveLeavesThePositionsAsTheyWere)
{
  const PlanarMesh geometry = GradedUnstructuredMesh(4, 0.3, 7);
  const QuadMesh mesh = BuildMeshOrFail(geometry);
  const std::vector<std::uint8_t> movable = MovableVertices(mesh, {});
  GlobalPredictorSettings settings;
  settings.Enabled = true;
  int reports = 0;
  std::vector<Vector2> positions = geometry.Positions;
  const PredictionResult stopped = PredictPositions(mesh, geometry.Size, movable, 2.0, settings,
    positions, [&](RunStage stage, double) {
      EXPECT_EQ(stage, RunStage::Sweeps);
      return ++reports < 1;
    });
  EXPECT_TRUE(stopped.Stopped);
  EXPECT_EQ(stopped.Rounds, 0);
  EXPECT_TRUE(IdenticalPositions(positions, geometry.Positions));
  // Uninterrupted, it reports before the solve of every round.
  reports = 0;
  const PredictionResult whole = PredictPositions(mesh, geometry.Size, movable, 2.0, settings,
    positions, [&](RunStage, double) { return ++reports > 0; });
  EXPECT_FALSE(whole.Stopped);
  EXPECT_EQ(reports, settings.Rounds);
  EXPECT_FALSE(IdenticalPositions(positions, geometry.Positions));
}
