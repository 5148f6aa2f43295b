#include "Solve/Sweeps.h"

#include "Elastic/Guard.h"
#include "Quality/StoppingRule.h"
#include "Solve/BoundarySliding.h"
#include "Solve/OscillationDamping.h"
#include "Solve/SweepPartition.h"
#include "Solve/SweepShare.h"
#include "Solve/VertexStep.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <optional>
#include <stdexcept>

namespace ElasticQuad
{
namespace
{
// Vertices are compared by their Newton displacement relative to their own size, so the
// threshold means the same in metres and in millimetres.
double RelativeMove(const VertexSolution& solution, double size)
{
  return solution.Displacement.norm() / size;
}

// The reports inside one sweep (RunStage::Sweeps): the share of the sweep cap done, counted
// in vertices.
class SweepHeartbeat
{
public:
  SweepHeartbeat(const StageProgress& report, Index verticesPerSweep, int maximumSweeps)
    : Report(report)
    , VerticesPerSweep(std::max<Index>(1, verticesPerSweep))
    , MaximumSweeps(std::max(1, maximumSweeps))
  {
  }
  void StartSweep(int sweep)
  {
    this->Sweep = sweep;
    this->Done = 0;
  }
  /// ParallelForInBlocks' `between` for the next `count` vertices of the sweep (empty without
  /// a report); the vertices count as done once the call returns.
  std::function<bool(Index)> Next(Index count)
  {
    const Index before = this->Done;
    this->Done += count;
    if (!this->Report)
    {
      return {};
    }
    return [this, before](Index done) { return this->Tell(before + done); };
  }
  /// Tells the report of the vertices counted as done so far; false to stop.
  bool TellDone() const
  {
    return this->Tell(this->Done);
  }
  /// Tells the report of `done` vertices of this sweep; false to stop.
  bool Tell(Index done) const
  {
    const double share = static_cast<double>(done) / this->VerticesPerSweep;
    return !this->Report ||
      this->Report(RunStage::Sweeps, std::min(1.0, (this->Sweep - 1 + share) / this->MaximumSweeps));
  }

private:
  const StageProgress& Report;
  const Index VerticesPerSweep;
  const int MaximumSweeps;
  int Sweep = 1;
  Index Done = 0;
};

struct SweepState
{
  const QuadMesh& Mesh;
  const std::vector<double>& Size;
  const SmoothingSettings& Settings;
  /// The movable vertices, ascending; empty for ColoredGaussSeidel, whose classes hold them.
  const std::vector<Index>& MovableList;
  /// For ColoredGaussSeidel: the movable vertices grouped by colour.
  const std::vector<std::vector<Index>>& ColorClasses;
  /// Written only in each vertex's own slots.
  OscillationDamping& Damping;
  /// A distributed run's link and this rank's share; both null in a serial run.
  RankLink* Ranks;
  const SweepPartition* Partition;
  SweepHeartbeat& Heartbeat;
};

// The Gauss-Seidel step of one vertex: solve against the positions as they are now and
// move at once; returns |t| / size. The solve kept every quad around v acceptable with the
// neighbours where they are, and they do not move while v does, so the full step needs no
// further check. A damped step (OscillationDamping.h) is a point on the segment to it: every
// corner area is affine in v's position, so no valid corner is lost, but the distortion
// guard was checked at the full step only; where the damped point breaks it the full step
// is taken.
double SolveAndMove(
  const SweepState& state, Index v, VertexSprings& springs, std::vector<Vector2>& positions)
{
  const VertexSolution solution =
    ComputeVertexStep(state.Mesh, positions, state.Size, state.Settings, v, springs);
  Vector2 move = state.Damping.DampedStep(v, solution.Displacement);
  if (move != solution.Displacement &&
    !KeepsQuadsAcceptable(springs, positions[v], positions[v] + move,
      state.Settings.Newton.DistortionBound))
  {
    move = solution.Displacement;
  }
  positions[v] += move;
  state.Damping.RecordMove(v, move);
  return RelativeMove(solution, state.Size[v]);
}

// Raises `largest` to `value` if that is larger, from any thread. The maximum does not depend
// on the order the ranges finish in, so neither does the result.
void RaiseTo(std::atomic<double>& largest, double value)
{
  double seen = largest.load();
  while (value > seen && !largest.compare_exchange_weak(seen, value))
  {
  }
}

double ColoredGaussSeidelSweep(
  const SweepState& state, const ParallelFor& parallelFor, std::vector<Vector2>& positions)
{
  std::atomic<double> largest{ 0.0 };
  for (std::size_t k = 0; k < state.ColorClasses.size(); ++k)
  {
    const std::vector<Index>& members =
      state.Partition ? state.Partition->OwnedClasses[k] : state.ColorClasses[k];
    // No two members share a quad, so each reads only resting neighbours and writes only its
    // own position: no races, and the same result for any split of the range (the blocks of
    // the reports included).
    const Index count = static_cast<Index>(members.size());
    const bool finished = ParallelForInBlocks(count, VerticesPerReport, parallelFor,
      [&](Index begin, Index end) {
        VertexSprings springs;
        double largestHere = 0.0;
        for (Index n = begin; n < end; ++n)
        {
          largestHere = std::max(largestHere, SolveAndMove(state, members[n], springs, positions));
        }
        RaiseTo(largest, largestHere);
      },
      state.Heartbeat.Next(count));
    if (!finished)
    {
      break; // asked to stop (a serial run only: the ranks' reports never stop a sweep)
    }
    if (state.Partition)
    {
      ExchangeClass(*state.Partition, k, *state.Ranks, positions, state.Damping);
    }
    if (k + 1 < state.ColorClasses.size() && !state.Heartbeat.TellDone())
    {
      break;
    }
  }
  return state.Ranks ? state.Ranks->MaximumOverRanks(largest.load()) : largest.load();
}

double GaussSeidelSweep(const SweepState& state, std::vector<Vector2>& positions)
{
  VertexSprings springs;
  double largest = 0.0;
  const Index count = static_cast<Index>(state.MovableList.size());
  for (Index n = 0; n < count; ++n)
  {
    if (n > 0 && n % VerticesPerReport == 0 && !state.Heartbeat.Tell(n))
    {
      break;
    }
    largest = std::max(largest, SolveAndMove(state, state.MovableList[n], springs, positions));
  }
  return largest;
}

double JacobiSweep(const SweepState& state, const ParallelFor& parallelFor,
  std::vector<Vector2>& positions, std::vector<Vector2>& next, Index& pulledBack)
{
  const Index count = static_cast<Index>(state.MovableList.size());
  std::vector<double> relativeMoves(count, 0.0);
  // Double buffering: every vertex reads `positions` and writes only its own slot of `next`,
  // which is what keeps the parallel sweep free of races and independent of thread count.
  const bool finished = ParallelForInBlocks(count, VerticesPerReport, parallelFor,
    [&](Index begin, Index end) {
      VertexSprings springs;
      for (Index n = begin; n < end; ++n)
      {
        const Index v = state.MovableList[n];
        const VertexSolution solution =
          ComputeVertexStep(state.Mesh, positions, state.Size, state.Settings, v, springs);
        next[v] = positions[v] +
          state.Settings.RelaxationFactor * state.Damping.DampedStep(v, solution.Displacement);
        relativeMoves[n] = RelativeMove(solution, state.Size[v]);
      }
    },
    state.Heartbeat.Next(count));
  if (!finished)
  {
    return 0.0; // asked to stop: no vertex moves in this sweep
  }

  // Each move alone keeps its quads acceptable (valid, and within the distortion guard), but
  // two neighbours moving at once can still spoil a quad they share.
  pulledBack += PullBackSpoilingMoves(state.Mesh, state.MovableList,
    state.Settings.Newton.DistortionBound, parallelFor, positions, next);

  parallelFor(count, [&](Index begin, Index end) {
    for (Index n = begin; n < end; ++n)
    {
      const Index v = state.MovableList[n];
      state.Damping.RecordMove(v, next[v] - positions[v]);
      positions[v] = next[v];
    }
  });
  return relativeMoves.empty() ? 0.0
                               : *std::max_element(relativeMoves.begin(), relativeMoves.end());
}
} // namespace

MovableByPhase SplitMovable(const QuadMesh& mesh, const std::vector<std::uint8_t>& movable,
  SmoothingMethod method)
{
  MovableByPhase phases;
  phases.Sliding = movable;
  if (!mesh.Triangles.empty())
  {
    const std::vector<std::uint8_t> onTriangle = TriangleVertices(mesh);
    for (Index v = 0; v < mesh.NumberOfPoints; ++v)
    {
      phases.Sliding[v] = onTriangle[v] ? 0 : movable[v];
    }
  }
  phases.QuadsOnly = phases.Sliding;
  std::replace(
    phases.QuadsOnly.begin(), phases.QuadsOnly.end(), SlidesAlongBoundary, std::uint8_t(0));
  phases.Sweeps = movable;
  std::replace(phases.Sweeps.begin(), phases.Sweeps.end(), SlidesAlongBoundary, std::uint8_t(0));
  if (method != SmoothingMethod::Elastic)
  {
    phases.Sweeps = phases.QuadsOnly;
  }
  return phases;
}

bool CanShareSweeps(const std::vector<std::uint8_t>& movable, const SmoothingSettings& settings)
{
  return settings.Mode == SweepMode::ColoredGaussSeidel &&
    std::find(movable.begin(), movable.end(), SlidesAlongBoundary) == movable.end();
}

bool RunEndsAfterSweep(bool stop, bool qualityStalled, SmoothingResult& result)
{
  if (stop)
  {
    result.Aborted = true;
    return true;
  }
  if (qualityStalled && !result.Converged)
  {
    result.StoppedOnQuality = true;
  }
  return result.Converged || qualityStalled;
}

SmoothingResult SmoothMesh(const QuadMesh& mesh, const std::vector<double>& size,
  const std::vector<std::uint8_t>& movable, const SmoothingSettings& settings,
  const ParallelFor& parallelFor, const SweepObserver& observer, std::vector<Vector2>& positions,
  RankLink* ranks, const StageProgress& progress, const SweepShare* share)
{
  if ((ranks || share) && !CanShareSweeps(movable, settings))
  {
    throw std::invalid_argument("SmoothMesh: only coloured Gauss-Seidel sweeps without sliding "
                                "vertices can be shared by ranks");
  }
  SmoothingResult result;
  // The stages' reports go to `progress`; a request to stop is remembered. A serial run stops
  // at once; the ranks only where they agree (after a sweep), until rank 0 runs the shape
  // phase alone.
  bool stopRequested = false;
  bool stopAtOnce = ranks == nullptr;
  StageProgress report;
  if (progress)
  {
    report = [&](RunStage stage, double fraction) {
      stopRequested = !progress(stage, fraction) || stopRequested;
      return !(stopRequested && stopAtOnce);
    };
  }
  // On a quad-dominant mesh only the elastic sweeps know triangles (their springs and guard):
  // the baselines, untangling, the shape phase and boundary sliding leave the vertices of
  // triangles where they are.
  const MovableByPhase phases = SplitMovable(mesh, movable, settings.Method);
  // The sliding boundary vertices get their own pass after each sweep (BoundarySliding.h);
  // everything else sees them as fixed.
  BoundarySlider slider(mesh, positions, phases.Sliding);
  const std::vector<std::uint8_t>& freeVertices = phases.Sweeps;
  // A distributed run: a failure inside this rank's loops must not leave the other ranks
  // waiting in an exchange or a reduction. It is kept, every loop after it does nothing, and
  // the ranks learn of it at the end of the sweep.
  std::exception_ptr failure;
  ParallelFor guardedFor;
  if (ranks)
  {
    guardedFor = [&](Index n, const std::function<void(Index, Index)>& body) {
      if (failure)
      {
        return;
      }
      try
      {
        parallelFor(n, body);
      }
      catch (...)
      {
        failure = std::current_exception();
      }
    };
  }
  const ParallelFor& loops = ranks ? guardedFor : parallelFor;
  if (share)
  {
    result.UntanglingSweeps = share->UntanglingSweeps; // rank 0 untangled the whole mesh
  }
  else if (settings.Untangle) // does nothing on a mesh without inverted cells
  {
    result.UntanglingSweeps =
      UntangleMesh(mesh, phases.QuadsOnly, settings.Untangling, loops, positions, report).Sweeps;
    if (stopRequested && stopAtOnce)
    {
      result.Aborted = true;
      return result;
    }
  }
  // The lists get their exact sizes (counted first): growing by doubling would leave up to
  // half of each unused for the whole run.
  std::vector<Index> movableList;
  movableList.reserve(std::count_if(
    freeVertices.begin(), freeVertices.end(), [](std::uint8_t m) { return m != 0; }));
  for (Index v = 0; v < mesh.NumberOfPoints; ++v)
  {
    if (freeVertices[v])
    {
      movableList.push_back(v);
    }
  }
  // A share's sub-mesh holds the whole mesh's movable vertices only where it sweeps or reads.
  const bool anyMovable =
    share ? share->VerticesPerSweep > 0 : !movableList.empty() || !slider.Empty();
  std::vector<std::vector<Index>> colorClasses;
  std::optional<SweepPartition> partition;
  if (share)
  {
    std::vector<Index>().swap(movableList);
    partition = share->Partition;
    colorClasses = share->Partition.OwnedClasses; // only their number is read besides
  }
  else if (settings.Mode == SweepMode::ColoredGaussSeidel)
  {
    const std::vector<int> color = ColorMovableVertices(mesh, freeVertices);
    colorClasses = GroupByColor(color);
    std::vector<Index>().swap(movableList); // the classes hold the same vertices
    if (ranks)
    {
      partition =
        PartitionSweeps(mesh, color, colorClasses, ranks->Rank(), ranks->NumberOfRanks());
    }
  }
  OscillationDamping damping(mesh, settings.Damping);
  Index verticesPerSweep = static_cast<Index>(movableList.size());
  for (const std::vector<Index>& members : colorClasses)
  {
    verticesPerSweep += static_cast<Index>(members.size());
  }
  verticesPerSweep = share ? share->VerticesPerSweep : verticesPerSweep;
  SweepHeartbeat heartbeat(report, verticesPerSweep, settings.MaximumSweeps);
  const SweepState state{ mesh, size, settings, movableList, colorClasses, damping, ranks,
    partition ? &*partition : nullptr, heartbeat };
  std::vector<Vector2> next;
  if (settings.Mode == SweepMode::Jacobi)
  {
    next = positions;
  }
  // Every rank of a distributed run sees the same global figures and stops at the same sweep.
  // The ranks agree after every sweep on whether to stop: 1 when a rank asked to, 2 when one
  // failed (then every rank throws, the failed one its own exception).
  const auto agreeToStop = [&](bool abort) {
    const double reason = ranks->MaximumOverRanks(failure ? 2.0 : abort ? 1.0 : 0.0);
    if (reason == 2.0)
    {
      if (failure)
      {
        std::rethrow_exception(failure);
      }
      throw AnotherRankFailed();
    }
    return reason > 0.0;
  };
  if (!anyMovable)
  {
    if (failure)
    {
      std::rethrow_exception(failure); // no rank waits here: none has anything to sweep
    }
    result.Converged = true;
    return result;
  }
  // The predictor first, then the keeper scores its result as sweep 0: the quality rule then
  // measures the sweeps' own progress. (Scored from the input instead, the predictor's large
  // first fall made the 1 % plateau come after 14 sweeps, with p99 Oddy up to 1.2 times the
  // 500-sweep reference's on the sample meshes: BENCHMARKS.md.) A share's sub-mesh starts
  // from the predicted positions: rank 0 predicted the whole mesh before cutting it
  // (PrepareSubMeshJobs), serially, so with the bits of its own run here and of a serial run.
  if (!share && RunsGlobalPredictor(settings))
  {
    result.Prediction = PredictPositions(mesh, size, freeVertices,
      settings.Newton.DistortionBound, settings.Predictor, positions, report);
    if (stopRequested && stopAtOnce)
    {
      result.Aborted = true; // the positions of the rounds done, each one accepted
      return result;
    }
  }
  std::optional<BestIterateKeeper> keeper;
  if (settings.QualityPatience > 0)
  {
    keeper.emplace(mesh, size, settings.QualityPatience, settings.QualityPlateau, positions,
      loops, ranks, share ? &share->Objective : nullptr);
  }
  VertexSprings sliderSprings;
  for (int sweep = 1; sweep <= settings.MaximumSweeps; ++sweep)
  {
    heartbeat.StartSweep(sweep);
    switch (settings.Mode)
    {
      case SweepMode::Jacobi:
        result.LargestRelativeMove =
          JacobiSweep(state, loops, positions, next, result.PulledBackMoves);
        break;
      case SweepMode::GaussSeidel:
        result.LargestRelativeMove = GaussSeidelSweep(state, positions);
        break;
      case SweepMode::ColoredGaussSeidel:
        result.LargestRelativeMove = ColoredGaussSeidelSweep(state, loops, positions);
        break;
    }
    if (stopRequested && stopAtOnce)
    {
      result.Aborted = true; // inside the sweep: its moves so far stay, each one guarded
      break;
    }
    if (!slider.Empty())
    {
      result.LargestRelativeMove = std::max(result.LargestRelativeMove,
        slider.Sweep(mesh, size, settings, sliderSprings, positions));
      if (settings.Mode == SweepMode::Jacobi)
      {
        slider.CopyPositions(positions, next);
      }
    }
    damping.EndSweep(loops);
    result.Sweeps = sweep;
    result.BestSweep = sweep;
    result.Converged = result.LargestRelativeMove < settings.Tolerance;
    const bool qualityStalled = keeper && keeper->Record(sweep, positions);
    bool abort = stopRequested ||
      (observer &&
        !observer(sweep, result.LargestRelativeMove, keeper ? keeper->PlateauProgress() : 0.0));
    if (ranks)
    {
      abort = agreeToStop(abort);
    }
    if (RunEndsAfterSweep(abort, qualityStalled, result))
    {
      break;
    }
  }
  if (ranks && result.Sweeps == 0)
  {
    agreeToStop(false); // no sweep ran (MaximumSweeps 0): a failure is still shared
  }
  if (keeper)
  {
    positions = keeper->BestPositions();
    result.BestSweep = keeper->BestSweep();
  }
  if (partition)
  {
    GatherOnFirstRank(*partition, *ranks, positions);
    if (ranks->Rank() != 0)
    {
      return result;
    }
  }
  if (!result.Aborted && settings.MaximumSweeps > 0)
  {
    stopAtOnce = true; // rank 0 runs the shape phase alone
    result.ShapePhaseMoves = RunShapePhase(
      mesh, size, phases.QuadsOnly, settings.ShapePhase, positions, report, parallelFor);
    result.Aborted = stopRequested;
  }
  return result;
}
} // namespace ElasticQuad
