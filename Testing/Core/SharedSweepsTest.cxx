// Sweeps.h with a RankLink, Solve/SweepPartition.h, Solve/SweepShare.h: the sweeps shared by
// 2-4 ranks (threads linked through a mailbox here, MPI in the filter), rank 0 on the whole
// mesh and every other rank on its own sub-mesh as the filter runs them, give the serial
// result bit for bit, on random valid, tangled and quad-dominant meshes and on meshes large
// enough that the quality objective's blocks are shared too; the sub-meshes hold about their
// rank's share only; the ranks really exchange, and all stop together.
#include "Quality/StoppingRule.h"
#include "Solve/BoundarySliding.h"
#include "Solve/SweepPartition.h"
#include "Solve/SweepShare.h"
#include "Solve/Sweeps.h"
#include "Untangle/Untangling.h"

#include "RandomMeshes.h"
#include "TestMeshes.h"
#include "ThreadRanks.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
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

// The sub-mesh jobs of ranks 1 .. ranks - 1 (index 0 left empty), as the filter's rank 0
// makes them.
std::vector<SubMeshJob> SubMeshJobs(
  const Problem& problem, const SmoothingSettings& settings, int ranks)
{
  std::vector<SubMeshJob> jobs(ranks);
  PrepareSubMeshJobs(problem.Mesh, problem.Positions, problem.Size, problem.Movable, settings,
    SerialFor, ranks, [&](int rank, SubMeshJob& job) { jobs[rank] = std::move(job); });
  return jobs;
}

// Runs SmoothMesh on `ranks` linked threads (one worker thread each), rank 0 on the whole
// mesh and the others on their sub-meshes; returns every rank's outcome (the positions of
// rank 0 only) and the number of messages they sent.
std::vector<RankOutcome> RunShared(
  const Problem& problem, const SmoothingSettings& settings, int ranks, long& messages)
{
  std::vector<SubMeshJob> jobs = SubMeshJobs(problem, settings, ranks);
  std::vector<QuadMesh> subMeshes(ranks);
  for (int r = 1; r < ranks; ++r)
  {
    QuadMeshOrError built = BuildQuadMesh(jobs[r].NumberOfPoints, jobs[r].Quads, jobs[r].Triangles);
    EXPECT_EQ(built.Error, "") << "rank " << r;
    subMeshes[r] = std::move(built.Mesh);
  }
  Hub hub(ranks);
  std::vector<RankOutcome> outcomes(ranks, RankOutcome{ {}, {} });
  outcomes[0].Positions = problem.Positions;
  std::vector<std::thread> threads;
  for (int r = 0; r < ranks; ++r)
  {
    threads.emplace_back([&, r] {
      ThreadLink link(hub, r, ranks);
      if (r == 0)
      {
        outcomes[r].Result = SmoothMesh(problem.Mesh, problem.Size, problem.Movable, settings,
          SerialFor, nullptr, outcomes[r].Positions, &link);
        return;
      }
      SubMeshJob& job = jobs[r];
      outcomes[r].Result = SmoothMesh(subMeshes[r], job.Size, job.Movable, settings, SerialFor,
        nullptr, job.Positions, &link, {}, &job.Share);
    });
  }
  for (std::thread& thread : threads)
  {
    thread.join();
  }
  messages = hub.Messages;
  return outcomes;
}

void ExpectSerialBits(const Problem& problem,
  const std::vector<std::pair<std::string, SmoothingSettings>>& configurations = Configurations())
{
  for (const auto& [name, settings] : configurations)
  {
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
  ExpectSerialBits(LargeGrid(120), { Configurations()[0] });
}

TEST(SharedSweeps, TheGlobalPredictorGivesTheSerialBits)
{
  // Rank 0 predicts the whole mesh (after untangling it) before cutting it into sub-meshes;
  // a sub-mesh alone would predict other positions.
  SmoothingSettings predicted = Configurations()[0].second;
  predicted.Predictor.Enabled = true;
  for (std::uint64_t seed = 1; seed <= 4; ++seed)
  {
    ExpectSerialBits(FromRandom(RandomValidMesh(seed)), { { "global predictor", predicted } });
  }
  for (std::uint64_t seed = 1; seed <= 2; ++seed)
  {
    ExpectSerialBits(FromRandom(RandomTangledMesh(seed)), { { "global predictor", predicted } });
  }
}

TEST(SharedSweeps, ASubMeshHoldsItsRanksShareAndLittleMore)
{
  // 14,641 vertices. A rank's sub-mesh: its members, its objective blocks' vertices (4,096
  // each, so at 4 ranks a block reaches past the rank's share of 3,660) and one ring of
  // cells around them; in the whole mesh's order, with its positions, sizes and mask.
  const Problem problem = LargeGrid(120);
  const Index whole = problem.Mesh.NumberOfPoints;
  SmoothingSettings settings = Configurations()[0].second;
  settings.Untangle = false; // the jobs' positions are then the input's
  for (const int ranks : { 2, 4 })
  {
    const std::vector<SubMeshJob> jobs = SubMeshJobs(problem, settings, ranks);
    for (int r = 1; r < ranks; ++r)
    {
      const SubMeshJob& job = jobs[r];
      const std::string what = std::to_string(ranks) + " ranks, rank " + std::to_string(r);
      EXPECT_GT(job.NumberOfPoints, whole / ranks) << what;
      EXPECT_LT(job.NumberOfPoints, whole * (1.0 / ranks + 0.15)) << what; // 0.36 at 4
      ASSERT_EQ(job.WholeMeshVertex.size(), static_cast<std::size_t>(job.NumberOfPoints));
      EXPECT_TRUE(std::adjacent_find(job.WholeMeshVertex.begin(), job.WholeMeshVertex.end(),
                    std::greater_equal<Index>()) == job.WholeMeshVertex.end())
        << what;
      for (Index v = 0; v < job.NumberOfPoints; ++v)
      {
        const Index w = job.WholeMeshVertex[v];
        ASSERT_EQ(job.Positions[v], problem.Positions[w]) << what;
        ASSERT_EQ(job.Size[v], problem.Size[w]) << what;
        ASSERT_EQ(job.Movable[v], problem.Movable[w]) << what;
      }
      // Every member is in the sub-mesh with all its cells: as many as in the whole mesh.
      QuadMeshOrError built = BuildQuadMesh(job.NumberOfPoints, job.Quads, job.Triangles);
      ASSERT_EQ(built.Error, "");
      for (const Index u : job.Share.Partition.Owned[r])
      {
        ASSERT_EQ(built.Mesh.NumberOfQuadsAt(u),
          problem.Mesh.NumberOfQuadsAt(job.WholeMeshVertex[u])) << what;
      }
    }
  }
}

TEST(SharedSweeps, TheObjectiveOnSubMeshesIsTheSerialOneBitForBit)
{
  // The quality objective summed by rank 0 on the whole mesh and by the others on their
  // sub-meshes (ObjectiveShare) against the serial sum: the same bits on every rank, for the
  // input and for positions moved off it.
  const Problem problem = LargeGrid(120);
  SmoothingSettings settings = Configurations()[0].second;
  settings.Untangle = false;
  std::vector<Vector2> moved = problem.Positions;
  for (std::size_t v = 0; v < moved.size(); ++v)
  {
    moved[v] += Vector2(0.01 * std::sin(0.7 * v), 0.01 * std::cos(1.3 * v));
  }
  const QualityObjective serial(problem.Mesh, problem.Size);
  for (const int ranks : { 2, 3, 4 })
  {
    std::vector<SubMeshJob> jobs = SubMeshJobs(problem, settings, ranks);
    Hub hub(ranks);
    std::vector<std::vector<double>> values(ranks);
    std::vector<std::thread> threads;
    for (int r = 0; r < ranks; ++r)
    {
      threads.emplace_back([&, r] {
        ThreadLink link(hub, r, ranks);
        QuadMesh subMesh;
        if (r > 0)
        {
          subMesh = BuildQuadMesh(jobs[r].NumberOfPoints, jobs[r].Quads, jobs[r].Triangles).Mesh;
        }
        const QuadMesh& mesh = r == 0 ? problem.Mesh : subMesh;
        const std::vector<double>& size = r == 0 ? problem.Size : jobs[r].Size;
        const QualityObjective objective(mesh, size, r == 0 ? nullptr : &jobs[r].Share.Objective);
        const std::vector<Vector2>& shifted = moved;
        for (const std::vector<Vector2>* whole : { &problem.Positions, &shifted })
        {
          std::vector<Vector2> positions = *whole;
          if (r > 0)
          {
            positions.resize(jobs[r].WholeMeshVertex.size());
            for (std::size_t v = 0; v < positions.size(); ++v)
            {
              positions[v] = (*whole)[jobs[r].WholeMeshVertex[v]];
            }
          }
          bool inverted = false;
          values[r].push_back(objective.Evaluate(positions, inverted, SerialFor, &link));
        }
      });
    }
    for (std::thread& thread : threads)
    {
      thread.join();
    }
    for (int r = 0; r < ranks; ++r)
    {
      ASSERT_EQ(values[r].size(), 2u);
      EXPECT_EQ(values[r][0], serial(problem.Positions)) << ranks << " ranks, rank " << r;
      EXPECT_EQ(values[r][1], serial(moved)) << ranks << " ranks, rank " << r << ", moved";
    }
  }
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

TEST(SharedSweeps, AStopAskedInsideASweepOnOneRankStopsEveryRankAtItsEnd)
{
  // A stage report (Base/Progress.h) comes between colour classes, where each rank must still
  // make its exchanges: rank 1's request inside sweep 3 stops every rank after that sweep,
  // and no rank waits for another.
  const Problem problem = LargeGrid(20);
  SmoothingSettings settings = Configurations()[0].second;
  const int ranks = 3;
  Hub hub(ranks);
  std::vector<SmoothingResult> results(ranks);
  std::vector<int> reports(ranks, 0);
  std::vector<std::thread> threads;
  for (int r = 0; r < ranks; ++r)
  {
    threads.emplace_back([&, r] {
      ThreadLink link(hub, r, ranks);
      std::vector<Vector2> positions = problem.Positions;
      const double inSweepThree = 2.0 / settings.MaximumSweeps;
      const StageProgress progress = [&, r](RunStage stage, double fraction) {
        ++reports[r];
        return !(r == 1 && stage == RunStage::Sweeps && fraction > inSweepThree);
      };
      results[r] = SmoothMesh(problem.Mesh, problem.Size, problem.Movable, settings, SerialFor,
        nullptr, positions, &link, progress);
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
    EXPECT_GT(reports[r], 3) << "rank " << r << ": reports come inside the sweeps";
  }
}

// Runs SmoothMesh on `ranks` linked threads whose ParallelFor throws on `failingRank` at its
// `failAtCall`-th call; returns each rank's exception message ("" when none,
// "AnotherRankFailed" for that exception). Ends (no rank waits for another) or the test hangs.
std::vector<std::string> RunWithAFailure(const Problem& problem, int ranks, int failingRank,
  int failAtCall)
{
  SmoothingSettings settings = Configurations()[0].second;
  Hub hub(ranks);
  std::vector<std::string> messages(ranks);
  std::vector<std::thread> threads;
  for (int r = 0; r < ranks; ++r)
  {
    threads.emplace_back([&, r] {
      ThreadLink link(hub, r, ranks);
      int calls = 0;
      const ParallelFor failing = [&](Index n, const std::function<void(Index, Index)>& body) {
        if (r == failingRank && ++calls == failAtCall)
        {
          throw std::runtime_error("injected failure");
        }
        SerialFor(n, body);
      };
      std::vector<Vector2> positions = problem.Positions;
      try
      {
        SmoothMesh(problem.Mesh, problem.Size, problem.Movable, settings, failing, nullptr,
          positions, &link);
      }
      catch (const AnotherRankFailed&)
      {
        messages[r] = "AnotherRankFailed";
      }
      catch (const std::exception& error)
      {
        messages[r] = error.what();
      }
    });
  }
  for (std::thread& thread : threads)
  {
    thread.join();
  }
  return messages;
}

TEST(SharedSweeps, AFailureOnOneRankEndsEveryRankWithAnError)
{
  // In the sweeps (a valid mesh: the 40th ParallelFor call is inside sweep 2 or later) and in
  // the untangling stage (a tangled mesh: the first call is the untangling's).
  const Problem sweeping = LargeGrid(20);
  const Problem tangled = FromRandom(RandomTangledMesh(5));
  for (const auto& [problem, call] :
    { std::pair<const Problem*, int>{ &sweeping, 40 }, { &tangled, 1 } })
  {
    SCOPED_TRACE(problem->Description);
    ASSERT_GT(CountInvertedQuads(tangled.Mesh, tangled.Positions), 0);
    const std::vector<std::string> messages = RunWithAFailure(*problem, 3, 1, call);
    EXPECT_EQ(messages[1], "injected failure");
    EXPECT_EQ(messages[0], "AnotherRankFailed");
    EXPECT_EQ(messages[2], "AnotherRankFailed");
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
