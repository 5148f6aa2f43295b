#include "Solve/ShapePhase.h"

#include "Mesh/VertexColoring.h"
#include "Quality/OddyDistortion.h"
#include "Quality/QualityMeasures.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>

namespace ElasticQuad
{
namespace
{
constexpr double StepFractions[] = { 0.1, 0.05, 0.02, 0.01 };
constexpr int Directions = 16;

struct PhaseState
{
  const QuadMesh& Mesh;
  const std::vector<double>& Size;
  std::vector<std::vector<std::pair<Index, Index>>> Pairs; ///< OppositeNeighbourPairs
  std::vector<Vector2>& Positions;
};

double EdgeErrorSum(const PhaseState& s, Index v)
{
  double sum = 0.0;
  for (Index n = s.Mesh.NeighbourOffsets[v]; n < s.Mesh.NeighbourOffsets[v + 1]; ++n)
  {
    const Index w = s.Mesh.Neighbours[n];
    sum += SideSizeError(s.Positions[v], s.Positions[w], s.Size[v], s.Size[w]);
  }
  return sum;
}

double GrowthErrorAt(const PhaseState& s, Index u)
{
  double sum = 0.0;
  for (const auto& [a, c] : s.Pairs[u])
  {
    sum += std::abs(GrowthSlopeError(
      s.Positions[a], s.Positions[u], s.Positions[c], s.Size[a], s.Size[u], s.Size[c]));
  }
  return sum;
}

double GrowthErrorSum(const PhaseState& s, Index v)
{
  double sum = GrowthErrorAt(s, v);
  for (Index n = s.Mesh.NeighbourOffsets[v]; n < s.Mesh.NeighbourOffsets[v + 1]; ++n)
  {
    sum += GrowthErrorAt(s, s.Mesh.Neighbours[n]);
  }
  return sum;
}

// The quads around one vertex v, each as its three other corners in the quad's order after v
// (J, Pi, K) with the distortion at Pi, which a move of v does not change.
struct Star
{
  struct Corners
  {
    Index J, Pi, K;
    double AtPi;
  };
  std::vector<Corners> Quads;
};

void GatherStar(const PhaseState& s, Index v, Star& star)
{
  star.Quads.clear();
  for (Index n = s.Mesh.VertexQuadOffsets[v]; n < s.Mesh.VertexQuadOffsets[v + 1]; ++n)
  {
    const Quad& quad = s.Mesh.Quads[s.Mesh.VertexQuads[n]];
    const int corner = s.Mesh.VertexQuadCorners[n];
    const Index j = quad[(corner + 1) % 4];
    const Index pi = quad[(corner + 2) % 4];
    const Index k = quad[(corner + 3) % 4];
    const Vector2& atPi = s.Positions[pi];
    star.Quads.push_back(
      { j, pi, k, CornerDistortion(s.Positions[k] - atPi, s.Positions[j] - atPi) });
  }
}

// The worst distortion of v's quads with v at p when that is below `below` (infinity: the
// worst itself); otherwise some value at or above it (a trial is taken only when it beats
// the best so far, so the first quad at or above that decides). Each corner is the one
// QuadCornerDistortions computes, bit for bit.
double WorstAroundBelow(const PhaseState& s, const Star& star, const Vector2& p, double below)
{
  double worst = 0.0;
  for (const Star::Corners& quad : star.Quads)
  {
    const Vector2& j = s.Positions[quad.J];
    const Vector2& pi = s.Positions[quad.Pi];
    const Vector2& k = s.Positions[quad.K];
    worst = std::max({ worst, quad.AtPi, CornerDistortion(j - p, k - p),
      CornerDistortion(pi - j, p - j), CornerDistortion(p - k, pi - k) });
    if (!(worst < below))
    {
      return worst;
    }
  }
  return worst;
}

// The 16 directions of the trial moves, computed once.
const std::array<Vector2, Directions>& TrialDirections()
{
  static const std::array<Vector2, Directions> directions = [] {
    std::array<Vector2, Directions> table;
    for (int k = 0; k < Directions; ++k)
    {
      const double angle = 2.0 * 3.14159265358979323846 * k / Directions;
      table[k] = Vector2(std::cos(angle), std::sin(angle));
    }
    return table;
  }();
  return directions;
}

// One vertex, whose quads are `star` and whose worst distortion where it stands is `worstHere`:
// the best admissible move, if any (true when v moved). Most trials do not lower the worst
// distortion, so that test comes first and the error sums of v where it stands are computed
// only once a trial passes it.
bool ImproveVertex(PhaseState& s, Index v, const Star& star, double worstHere, double allowance)
{
  const bool bounded = std::isfinite(allowance);
  const Index first = s.Mesh.NeighbourOffsets[v], last = s.Mesh.NeighbourOffsets[v + 1];
  if (first == last)
  {
    return false;
  }
  double meanEdge = 0.0;
  for (Index n = first; n < last; ++n)
  {
    meanEdge += (s.Positions[v] - s.Positions[s.Mesh.Neighbours[n]]).norm();
  }
  meanEdge /= static_cast<double>(last - first);
  const Vector2 start = s.Positions[v];
  std::optional<std::pair<double, double>> errorsHere; // edge and growth error sums at start
  double best = worstHere;
  Vector2 bestPosition = start;
  bool found = false;
  for (const double fraction : StepFractions)
  {
    for (const Vector2& direction : TrialDirections())
    {
      const Vector2 trial = start + fraction * meanEdge * direction;
      const double worst = WorstAroundBelow(s, star, trial, best);
      if (worst >= best)
      {
        continue;
      }
      if (bounded)
      {
        if (!errorsHere)
        {
          // (1 + 0) x is x: with no allowance the test is the plain "does not rise".
          errorsHere.emplace((1.0 + allowance) * EdgeErrorSum(s, v),
            (1.0 + allowance) * GrowthErrorSum(s, v));
        }
        s.Positions[v] = trial;
        const bool admissible = !(EdgeErrorSum(s, v) > errorsHere->first) &&
          !(GrowthErrorSum(s, v) > errorsHere->second);
        s.Positions[v] = start;
        if (!admissible)
        {
          continue;
        }
      }
      best = worst;
      bestPosition = trial;
      found = true;
    }
    if (found)
    {
      break;
    }
  }
  s.Positions[v] = bestPosition;
  return found;
}
} // namespace

Index RunShapePhase(const QuadMesh& mesh, const std::vector<double>& size,
  const std::vector<std::uint8_t>& movable, const ShapePhaseSettings& settings,
  std::vector<Vector2>& positions, const StageProgress& progress, const ParallelFor& parallelFor)
{
  if (settings.Sweeps <= 0)
  {
    return 0;
  }
  PhaseState state{ mesh, size, {}, positions };
  state.Pairs.resize(static_cast<std::size_t>(mesh.NumberOfPoints));
  for (Index v = 0; v < mesh.NumberOfPoints; ++v)
  {
    state.Pairs[v] = OppositeNeighbourPairs(mesh, v);
  }
  // A vertex's attempt reads the corners of its quads, its side neighbours and theirs (the
  // opposite pairs at them), and its move changes only the sides and pairs among those. Two
  // vertices of one class of this colouring are never within two sides of each other, so
  // neither reads what the other writes, no side or pair is changed by both, and a class can
  // move at once: each move is judged exactly as it would be alone, in any order and on any
  // number of threads, and the errors of the mesh are the sum of those the moves left.
  const std::vector<std::vector<Index>> classes =
    GroupByColor(ColorMovableVerticesAtDistanceTwo(mesh, movable));
  Index movableCount = 0;
  for (const auto& members : classes)
  {
    movableCount += static_cast<Index>(members.size());
  }
  // When nothing an attempt reads moved since the vertex's last attempt it would fail again,
  // so only vertices marked here are tried: the same moves, without the repeats. The marks of
  // a class's moves are made after the class, on this thread (they fall on other classes and
  // on the mover itself only).
  std::vector<std::uint8_t> changed(movable.begin(), movable.end());
  std::vector<std::uint8_t> moved(static_cast<std::size_t>(mesh.NumberOfPoints), 0);
  const auto markAround = [&](Index v) {
    for (Index n = mesh.VertexQuadOffsets[v]; n < mesh.VertexQuadOffsets[v + 1]; ++n)
    {
      for (const Index corner : mesh.Quads[mesh.VertexQuads[n]])
      {
        changed[corner] = 1;
      }
    }
    for (Index n = mesh.NeighbourOffsets[v]; n < mesh.NeighbourOffsets[v + 1]; ++n)
    {
      const Index u = mesh.Neighbours[n];
      changed[u] = 1; // a side neighbour through a triangle shares no quad with v
      for (Index m = mesh.NeighbourOffsets[u]; m < mesh.NeighbourOffsets[u + 1]; ++m)
      {
        changed[mesh.Neighbours[m]] = 1;
      }
    }
  };
  const auto attempt = [&](const std::vector<Index>& members, Index begin, Index end) {
    Star star; // one per range: the body may run on several threads at once
    for (Index i = begin; i < end; ++i)
    {
      const Index v = members[i];
      if (!changed[v])
      {
        continue;
      }
      changed[v] = 0;
      GatherStar(state, v, star);
      const double worstHere = WorstAroundBelow(
        state, star, positions[v], std::numeric_limits<double>::infinity());
      if (worstHere > settings.Threshold &&
        ImproveVertex(state, v, star, worstHere, settings.ErrorAllowance))
      {
        moved[v] = 1;
      }
    }
  };
  const int sweeps = std::min(settings.Sweeps, MaximumShapePhaseSweeps);
  Index moves = 0;
  for (int sweep = 0; sweep < sweeps; ++sweep)
  {
    Index movesThisSweep = 0;
    Index done = 0, nextReport = VerticesPerReport;
    for (const std::vector<Index>& members : classes)
    {
      const Index count = static_cast<Index>(members.size());
      // Blocks end where the next report is due, so it comes every VerticesPerReport
      // vertices whatever the sizes of the classes.
      for (Index begin = 0, blockEnd = 0; begin < count; begin = blockEnd)
      {
        blockEnd = std::min(count, begin + (nextReport - done));
        parallelFor(blockEnd - begin, [&](Index from, Index to) {
          attempt(members, begin + from, begin + to);
        });
        for (Index i = begin; i < blockEnd; ++i)
        {
          const Index v = members[i];
          if (moved[v])
          {
            moved[v] = 0;
            ++movesThisSweep;
            markAround(v); // v's own quads include v
          }
        }
        done += blockEnd - begin;
        if (done == nextReport)
        {
          nextReport = done + VerticesPerReport;
          if (progress && done < movableCount && !progress(RunStage::ShapePhase,
                (sweep + static_cast<double>(done) / movableCount) / sweeps))
          {
            return moves + movesThisSweep;
          }
        }
      }
    }
    moves += movesThisSweep;
    if (movesThisSweep == 0)
    {
      break;
    }
  }
  return moves;
}
} // namespace ElasticQuad
