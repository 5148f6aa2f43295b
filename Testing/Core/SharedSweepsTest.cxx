// Sweeps.h with a RankLink, Solve/SweepPartition.h: the sweeps shared by 2-4 ranks (threads
// linked through a mailbox here, MPI in the filter) give the serial result bit for bit, on
// random valid, tangled and quad-dominant meshes and on meshes large enough that the quality
// objective's blocks are shared too; the ranks really exchange, and all stop together.
#include "Quality/StoppingRule.h"
#include "Solve/BoundarySliding.h"
#include "Solve/SweepPartition.h"
#include "Solve/Sweeps.h"

#include "RandomMeshes.h"
#include "TestMeshes.h"
#include "ThreadRanks.h"

#include <gtest/gtest.h>

#include <thread>

using namespace ElasticQuad;
using namespace ElasticQuadTest;

namespace
{
struct Problem
{
  QuadMesh Mesh;
  std::vector<Vector2> Positions;
  std::vector<double> Size;
  std::vector<std::uint8_t> Movable;
  std::string Description;
};

Problem MakeProblem(const PlanarMesh& planar, const std::vector<std::uint8_t>& pinned,
  std::vector<Triangle> triangles, std::vector<Quad> quads, const std::string& description)
{
  QuadMeshOrError built = BuildQuadMesh(
    static_cast<Index>(planar.Positions.size()), std::move(quads), std::move(triangles));
  EXPECT_EQ(built.Error, "") << description;
  Problem problem{ std::move(built.Mesh), planar.Positions, planar.Size, {}, description };
  problem.Movable = MovableVertices(problem.Mesh, pinned);
  return problem;
}

Problem FromRandom(const RandomMesh& random)
{
  return MakeProblem(random.Mesh, random.Pinned, {}, random.Mesh.Quads, random.Description);
}

// Every fifth quad {a, b, c, d} split into {a, b, c} and {a, c, d}: a quad-dominant mesh.
Problem QuadDominant(const RandomMesh& random)
{
  std::vector<Quad> quads;
  std::vector<Triangle> triangles;
  for (std::size_t q = 0; q < random.Mesh.Quads.size(); ++q)
  {
    const Quad& quad = random.Mesh.Quads[q];
    if (q % 5 == 2)
    {
      triangles.push_back({ quad[0], quad[1], quad[2] });
      triangles.push_back({ quad[0], quad[2], quad[3] });
    }
    else
    {
      quads.push_back(quad);
    }
  }
  return MakeProblem(random.Mesh, random.Pinned, std::move(triangles), std::move(quads),
    random.Description + ", every fifth quad split");
}

// A perturbed n x n grid with a size grading by 3 across it: 2 and more objective blocks.
Problem LargeGrid(int n)
{
  PlanarMesh planar = UniformGrid(n, n, 1.0);
  PerturbGridInterior(planar, n, n, 1.0, 0.3, 7);
  for (std::size_t v = 0; v < planar.Positions.size(); ++v)
  {
    planar.Size[v] = 0.6 + 1.2 * planar.Positions[v].x() / n;
  }
  return MakeProblem(planar, {}, {}, planar.Quads,
    std::to_string(n) + " x " + std::to_string(n) + " perturbed grid");
}

// The filter's defaults as the core sees them, and variants that reach the other paths.
std::vector<std::pair<std::string, SmoothingSettings>> Configurations()
{
  SmoothingSettings defaults;
  defaults.Mode = SweepMode::ColoredGaussSeidel;
  defaults.QualityPatience = 10;
  defaults.MaximumSweeps = 60;
  SmoothingSettings shape = defaults;
  shape.Springs.DiagonalWeight = 0.0;
  shape.Springs.ShapeWeight = 0.5;
  shape.ShapePhase.Sweeps = 5;
  SmoothingSettings paper = defaults;
  paper.QualityPatience = 0;
  paper.Damping.Enabled = false;
  paper.MaximumSweeps = 25;
  SmoothingSettings laplacian = defaults;
  laplacian.Method = SmoothingMethod::Laplacian;
  return { { "defaults", defaults }, { "shape term and phase", shape },
    { "no quality stop, no damping", paper }, { "laplacian", laplacian } };
}

struct RankOutcome
{
  std::vector<Vector2> Positions;
  SmoothingResult Result;
};

// Runs SmoothMesh on `ranks` linked threads (one worker thread each); returns every rank's
// outcome and the number of messages they sent.
std::vector<RankOutcome> RunShared(
  const Problem& problem, const SmoothingSettings& settings, int ranks, long& messages)
{
  Hub hub(ranks);
  std::vector<RankOutcome> outcomes(ranks, RankOutcome{ problem.Positions, {} });
  std::vector<std::thread> threads;
  for (int r = 0; r < ranks; ++r)
  {
    threads.emplace_back([&, r] {
      ThreadLink link(hub, r, ranks);
      outcomes[r].Result = SmoothMesh(problem.Mesh, problem.Size, problem.Movable, settings,
        SerialFor, nullptr, outcomes[r].Positions, &link);
    });
  }
  for (std::thread& thread : threads)
  {
    thread.join();
  }
  messages = hub.Messages;
  return outcomes;
}

void ExpectSerialBits(const Problem& problem, std::size_t configurations = 4)
{
  const auto all = Configurations();
  for (std::size_t c = 0; c < std::min(configurations, all.size()); ++c)
  {
    const auto& [name, settings] = all[c];
    std::vector<Vector2> serial = problem.Positions;
    const SmoothingResult expected = SmoothMesh(
      problem.Mesh, problem.Size, problem.Movable, settings, SerialFor, nullptr, serial);
    for (int ranks = 2; ranks <= 4; ++ranks)
    {
      long messages = 0;
      const std::vector<RankOutcome> outcomes = RunShared(problem, settings, ranks, messages);
      const std::string what = problem.Description + ", " + name + ", " +
        std::to_string(ranks) + " ranks";
      EXPECT_TRUE(IdenticalPositions(outcomes[0].Positions, serial)) << what;
      EXPECT_GT(messages, 0) << what;
      for (int r = 0; r < ranks; ++r)
      {
        const SmoothingResult& result = outcomes[r].Result;
        EXPECT_EQ(result.Sweeps, expected.Sweeps) << what << ", rank " << r;
        EXPECT_EQ(result.BestSweep, expected.BestSweep) << what << ", rank " << r;
        EXPECT_EQ(result.Converged, expected.Converged) << what << ", rank " << r;
        EXPECT_EQ(result.StoppedOnQuality, expected.StoppedOnQuality) << what << ", rank " << r;
        EXPECT_EQ(result.UntanglingSweeps, expected.UntanglingSweeps) << what << ", rank " << r;
        EXPECT_EQ(result.LargestRelativeMove, expected.LargestRelativeMove) << what;
      }
      EXPECT_EQ(outcomes[0].Result.ShapePhaseMoves, expected.ShapePhaseMoves) << what;
    }
  }
}
} // namespace

TEST(SharedSweeps, RandomValidMeshesGiveTheSerialBits)
{
  for (std::uint64_t seed = 1; seed <= 12; ++seed)
  {
    ExpectSerialBits(FromRandom(RandomValidMesh(seed)));
  }
}

TEST(SharedSweeps, TangledMeshesGiveTheSerialBits)
{
  for (std::uint64_t seed = 1; seed <= 6; ++seed)
  {
    ExpectSerialBits(FromRandom(RandomTangledMesh(seed)));
  }
}

TEST(SharedSweeps, QuadDominantMeshesGiveTheSerialBits)
{
  for (std::uint64_t seed = 1; seed <= 6; ++seed)
  {
    ExpectSerialBits(QuadDominant(RandomValidMesh(seed)));
  }
}

TEST(SharedSweeps, SharedObjectiveBlocksGiveTheSerialBits)
{
  // 121 x 121 = 14,641 vertices: 4 vertex blocks and 4 cell blocks of the objective, so with
  // 2-4 ranks every rank sums some of them. The defaults only (the quality stop is what
  // reads the blocks).
  ExpectSerialBits(LargeGrid(120), 1);
}

TEST(SharedSweeps, AnAbortOnOneRankStopsEveryRank)
{
  const Problem problem = LargeGrid(20);
  SmoothingSettings settings = Configurations()[0].second;
  const int ranks = 3;
  Hub hub(ranks);
  std::vector<SmoothingResult> results(ranks);
  std::vector<std::thread> threads;
  for (int r = 0; r < ranks; ++r)
  {
    threads.emplace_back([&, r] {
      ThreadLink link(hub, r, ranks);
      std::vector<Vector2> positions = problem.Positions;
      // Rank 1 asks to stop after sweep 3; the others would go on.
      const SweepObserver observer = [r](int sweep, double, double) { return r != 1 || sweep < 3; };
      results[r] = SmoothMesh(problem.Mesh, problem.Size, problem.Movable, settings, SerialFor,
        observer, positions, &link);
    });
  }
  for (std::thread& thread : threads)
  {
    thread.join();
  }
  for (int r = 0; r < ranks; ++r)
  {
    EXPECT_TRUE(results[r].Aborted) << "rank " << r;
    EXPECT_EQ(results[r].Sweeps, 3) << "rank " << r;
  }
}

TEST(SharedSweeps, OnlyColouredGaussSeidelWithoutSlidingIsShared)
{
  const Problem problem = LargeGrid(6);
  Hub hub(1);
  ThreadLink link(hub, 0, 1);
  SmoothingSettings settings;
  settings.Mode = SweepMode::Jacobi;
  std::vector<Vector2> positions = problem.Positions;
  EXPECT_THROW(SmoothMesh(problem.Mesh, problem.Size, problem.Movable, settings, SerialFor,
                 nullptr, positions, &link),
    std::invalid_argument);
  EXPECT_FALSE(CanShareSweeps(problem.Movable, settings));
  settings.Mode = SweepMode::ColoredGaussSeidel;
  EXPECT_TRUE(CanShareSweeps(problem.Movable, settings));
  std::vector<std::uint8_t> sliding = problem.Movable;
  sliding[0] = SlidesAlongBoundary;
  EXPECT_FALSE(CanShareSweeps(sliding, settings));
}

TEST(SharedSweeps, EveryReaderOfAMemberIsSentIt)
{
  // Brute force: for each rank, every vertex its members' cells touch (their steps) and
  // every corner of its objective cells, when a member of another rank, is in the class's
  // receive list from that rank; and the send lists mirror the receive lists.
  const Problem problem = LargeGrid(120);
  const std::vector<int> color = ColorMovableVertices(problem.Mesh, problem.Movable);
  const std::vector<std::vector<Index>> classes = GroupByColor(color);
  const int ranks = 3;
  std::vector<SweepPartition> partitions;
  for (int r = 0; r < ranks; ++r)
  {
    partitions.push_back(PartitionSweeps(problem.Mesh, color, classes, r, ranks));
  }
  const QuadMesh& mesh = problem.Mesh;
  auto owner = [&](Index v) { return ShareOwner(v, ranks, mesh.NumberOfPoints); };
  for (int r = 0; r < ranks; ++r)
  {
    std::vector<std::uint8_t> reads(mesh.NumberOfPoints, 0);
    for (std::size_t q = 0; q < mesh.Quads.size(); ++q)
    {
      bool read = ObjectiveCellRank(mesh, q, ranks) == r;
      for (const Index w : mesh.Quads[q])
      {
        read = read || (color[w] >= 0 && owner(w) == r) || ObjectiveVertexRank(mesh, w, ranks) == r;
      }
      for (const Index w : mesh.Quads[q])
      {
        reads[w] = reads[w] || read;
      }
    }
    for (Index v = 0; v < mesh.NumberOfPoints; ++v)
    {
      if (color[v] < 0 || owner(v) == r)
      {
        continue;
      }
      const std::vector<Index>& list = partitions[r].Receive[color[v]][owner(v)];
      const bool listed = std::binary_search(list.begin(), list.end(), v);
      EXPECT_EQ(listed, reads[v] != 0) << "vertex " << v << ", rank " << r;
    }
    for (std::size_t k = 0; k < classes.size(); ++k)
    {
      for (int s = 0; s < ranks; ++s)
      {
        EXPECT_EQ(partitions[r].Send[k][s], partitions[s].Receive[k][r])
          << "class " << k << ", from rank " << r << " to " << s;
      }
    }
  }
}
