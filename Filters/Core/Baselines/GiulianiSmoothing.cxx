#include "Baselines/GiulianiSmoothing.h"

#include "Baselines/CornerTriangles.h"

#include <limits>

namespace ElasticQuad
{
ObjectiveValue GiulianiDistortion(const VertexSprings& star, const Vector2& p)
{
  if (!StarIsValidAt(star, p))
  {
    return { std::numeric_limits<double>::infinity(), Vector2::Zero() };
  }
  ObjectiveValue distortion;
  for (const DiagonalSpringInput& quad : star.Diagonals)
  {
    for (const CornerTriangle& t : QuadCornerTriangles(quad, p))
    {
      distortion.Value += t.Shape;
      distortion.Gradient += t.ShapeGradient;
    }
  }
  return distortion;
}

ObjectiveValue GiulianiSqueeze(const VertexSprings& star, const Vector2& p)
{
  const double scale = 1.0 / (star.Size * star.Size * star.Size * star.Size);
  ObjectiveValue squeeze;
  for (const DiagonalSpringInput& quad : star.Diagonals)
  {
    for (const CornerTriangle& t : QuadCornerTriangles(quad, p))
    {
      squeeze.Value += t.Area * t.Area * scale;
      squeeze.Gradient += 2.0 * t.Area * t.AreaGradient * scale;
    }
  }
  return squeeze;
}

Vector2 GiulianiDistortionMinimiser(const VertexSprings& star, const NewtonSettings& settings)
{
  NewtonSettings unguarded = settings;
  unguarded.DistortionBound = std::numeric_limits<double>::infinity();
  return star.Position + MinimizeVertexObjective(star, GiulianiDistortion, unguarded).Displacement;
}

VertexSolution AveragedMinimisersStep(
  const VertexSprings& star, const Vector2& squeezeMinimiser, const NewtonSettings& settings)
{
  if (!StarIsValidAt(star, star.Position))
  {
    // f_d cannot measure a tangled star (MinimizeVertexObjective's fallback): untangle first.
    return MinimizeVertexObjective(star, GiulianiDistortion, settings);
  }
  const Vector2 target = 0.5 * (GiulianiDistortionMinimiser(star, settings) + squeezeMinimiser);
  return GuardedMoveTowards(star, target, settings);
}

VertexSolution GiulianiStep(const VertexSprings& star, const NewtonSettings& settings)
{
  return AveragedMinimisersStep(star, QuadraticMinimiser(star, GiulianiSqueeze), settings);
}
} // namespace ElasticQuad
