#include "Baselines/LaplacianSmoothing.h"

namespace ElasticQuad
{
Vector2 LaplacianTarget(const VertexSprings& star)
{
  return SideNeighbourMean(star);
}

ObjectiveValue LaplacianObjective(const VertexSprings& star, const Vector2& p)
{
  ObjectiveValue result;
  const double scale = 1.0 / (star.Size * star.Size);
  for (const Vector2& neighbour : star.SideEnds)
  {
    result.Value += 0.5 * (p - neighbour).squaredNorm() * scale;
    result.Gradient += (p - neighbour) * scale;
  }
  return result;
}

VertexSolution LaplacianStep(const VertexSprings& star, const NewtonSettings& settings)
{
  return GuardedMoveTowards(star, LaplacianTarget(star), settings);
}
} // namespace ElasticQuad
