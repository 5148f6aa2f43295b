#include "Solve/ShapeEmphasis.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ElasticQuad
{
ShapeEmphasisKnobs ShapeEmphasisSettings(double emphasis)
{
  const double e = std::isnan(emphasis) ? DefaultShapeEmphasis : std::clamp(emphasis, 0.0, 1.0);
  ShapeEmphasisKnobs knobs;
  knobs.Phase.Sweeps = 20;
  knobs.Phase.Threshold = 0.5;
  if (e <= DefaultShapeEmphasis)
  {
    knobs.ShapeExponent = 1.0 + 2.0 * e;
    return knobs;
  }
  const double s = 2.0 * (e - DefaultShapeEmphasis); // 0 to 1 over the shape half
  knobs.ShapeExponent = 2.0;
  knobs.ShapeWeight = s;
  knobs.Phase.ErrorAllowance =
    s < 1.0 ? 0.1 * s / (1.0 - s) : std::numeric_limits<double>::infinity();
  knobs.Phase.Sweeps = 20 + static_cast<int>(std::lround(80.0 * s));
  return knobs;
}
} // namespace ElasticQuad
