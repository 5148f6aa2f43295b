#include "Baselines/SarrateHuertaSmoothing.h"

#include "Baselines/CornerTriangles.h"
#include "Baselines/GiulianiSmoothing.h"

namespace ElasticQuad
{
ObjectiveValue SarrateHuertaSqueeze(const VertexSprings& star, const Vector2& p)
{
  ObjectiveValue squeeze;
  for (const DiagonalSpringInput& quad : star.Diagonals)
  {
    double reference = 0.0;
    for (const CornerTriangle& t : QuadCornerTriangles(quad, quad.P))
    {
      reference += 0.25 * t.Area;
    }
    const double scale = 1.0 / (reference * star.Size * star.Size);
    for (const CornerTriangle& t : QuadCornerTriangles(quad, p))
    {
      squeeze.Value += t.Area * t.Area * scale;
      squeeze.Gradient += 2.0 * t.Area * t.AreaGradient * scale;
    }
  }
  return squeeze;
}

VertexSolution SarrateHuertaStep(const VertexSprings& star, const NewtonSettings& settings)
{
  return AveragedMinimisersStep(star, QuadraticMinimiser(star, SarrateHuertaSqueeze), settings);
}
} // namespace ElasticQuad
