#include "Quality/StoppingRule.h"

#include "Quality/OddyDistortion.h"
#include "Quality/QualityMeasures.h"

#include <algorithm>
#include <cmath>

namespace ElasticQuad
{
namespace
{
constexpr double RadiansPerDegree = 0.017453292519943295769236907684886;
// An iterate counts as better only when it lowers the objective by more than this fraction:
// near equilibrium the sweeps go on shaving off rounding-sized amounts, which must not keep
// a run going that has in effect stopped improving.
constexpr double MinimumRelativeImprovement = 1e-4;
} // namespace

QualityObjective::QualityObjective(const QuadMesh& mesh, const std::vector<double>& size)
  : Mesh(mesh)
  , Size(size)
{
  this->OppositeOfFirst.assign(mesh.NumberOfPoints, 0);
  for (Index v = 0; v < mesh.NumberOfPoints; ++v)
  {
    const auto pairs = OppositeNeighbourPairs(mesh, v);
    if (!pairs.empty())
    {
      // The first pair holds the first neighbour (OppositeNeighbourPairs scans in order).
      const Index* around = mesh.Neighbours.data() + mesh.NeighbourOffsets[v];
      this->OppositeOfFirst[v] =
        static_cast<std::uint8_t>(std::find(around, around + 4, pairs[0].second) - around);
      this->NumberOfGrowthPairs += 2;
    }
  }
}

double QualityObjective::operator()(const std::vector<Vector2>& positions) const
{
  bool anyInverted = false;
  return this->Evaluate(positions, anyInverted);
}

double QualityObjective::Evaluate(const std::vector<Vector2>& positions, bool& anyInverted) const
{
  anyInverted = false;
  const std::vector<double>& size = this->Size;
  double sizeError = 0.0;
  ForEachEdge(this->Mesh, [&](Index a, Index b) {
    sizeError += SideSizeError(positions[a], positions[b], size[a], size[b]);
  });
  double growthError = 0.0;
  auto addGrowth = [&](Index a, Index v, Index c) {
    growthError += std::abs(
      GrowthSlopeError(positions[a], positions[v], positions[c], size[a], size[v], size[c]));
  };
  for (Index v = 0; v < this->Mesh.NumberOfPoints; ++v)
  {
    const int opposite = this->OppositeOfFirst[v];
    if (opposite != 0)
    {
      // The pairs in OppositeNeighbourPairs' order: the first neighbour's, then the other
      // two ascending, so the sum is the same as over its list.
      const Index* around = this->Mesh.Neighbours.data() + this->Mesh.NeighbourOffsets[v];
      const int first = opposite == 1 ? 2 : 1;
      const int second = opposite == 3 ? 2 : 3;
      addGrowth(around[0], v, around[opposite]);
      addGrowth(around[first], v, around[second]);
    }
  }
  double shapeError = 0.0;
  for (const Quad& quad : this->Mesh.Quads)
  {
    // D >= 0 in exact arithmetic (AM-GM); rounding can give -1e-16 on a perfect square.
    const std::array<Vector2, 4> corners = QuadCorners(positions, quad);
    shapeError += std::sqrt(std::max(0.0, 0.5 * QuadDistortion(corners)));
    anyInverted = anyInverted || IsInvertedQuad(corners);
  }
  auto mean = [](double total, std::size_t count) {
    return count > 0 ? total / static_cast<double>(count) : 0.0;
  };
  return mean(sizeError, this->Mesh.NumberOfEdges()) +
    mean(growthError, this->NumberOfGrowthPairs) * RadiansPerDegree +
    mean(shapeError, this->Mesh.Quads.size());
}

BestIterateKeeper::BestIterateKeeper(const QuadMesh& mesh, const std::vector<double>& size,
  int patience, const std::vector<Vector2>& start)
  : Objective(mesh, size)
  , Patience(patience)
  , Positions(start)
{
  this->BestValue = this->Objective.Evaluate(start, this->BestInverted);
}

bool BestIterateKeeper::Record(int sweep, const std::vector<Vector2>& positions)
{
  bool inverted = false;
  const double value = this->Objective.Evaluate(positions, inverted);
  if (value < (1.0 - MinimumRelativeImprovement) * this->BestValue)
  {
    this->BestValue = value;
    this->BestInverted = inverted;
    this->Best = sweep;
    this->Positions = positions;
  }
  return !this->BestInverted && sweep - this->Best >= this->Patience;
}
} // namespace ElasticQuad
