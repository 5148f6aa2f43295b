#include "Solve/ShapePhase.h"

#include "Quality/OddyDistortion.h"
#include "Quality/QualityMeasures.h"

#include <algorithm>
#include <cmath>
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

double WorstDistortionAround(const PhaseState& s, Index v)
{
  double worst = 0.0;
  for (Index n = s.Mesh.VertexQuadOffsets[v]; n < s.Mesh.VertexQuadOffsets[v + 1]; ++n)
  {
    worst = std::max(
      worst, QuadDistortion(QuadCorners(s.Positions, s.Mesh.Quads[s.Mesh.VertexQuads[n]])));
  }
  return worst;
}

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

// One vertex: the best admissible move, if any (true when v moved).
bool ImproveVertex(PhaseState& s, Index v)
{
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
  const double edgeErrors = EdgeErrorSum(s, v);
  const double growthErrors = GrowthErrorSum(s, v);
  double best = WorstDistortionAround(s, v);
  Vector2 bestPosition = start;
  bool found = false;
  for (const double fraction : StepFractions)
  {
    for (int k = 0; k < Directions; ++k)
    {
      const double angle = 2.0 * 3.14159265358979323846 * k / Directions;
      s.Positions[v] = start + fraction * meanEdge * Vector2(std::cos(angle), std::sin(angle));
      const double worst = WorstDistortionAround(s, v);
      if (worst >= best || EdgeErrorSum(s, v) > edgeErrors ||
        GrowthErrorSum(s, v) > growthErrors)
      {
        continue;
      }
      best = worst;
      bestPosition = s.Positions[v];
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
  std::vector<Vector2>& positions)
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
  Index moves = 0;
  for (int sweep = 0; sweep < settings.Sweeps; ++sweep)
  {
    Index movesThisSweep = 0;
    for (Index v = 0; v < mesh.NumberOfPoints; ++v)
    {
      if (movable[v] && WorstDistortionAround(state, v) > settings.Threshold &&
        ImproveVertex(state, v))
      {
        ++movesThisSweep;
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
