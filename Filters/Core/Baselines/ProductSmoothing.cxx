#include "Baselines/ProductSmoothing.h"

#include "Baselines/CornerTriangles.h"

#include <limits>

namespace ElasticQuad
{
ElementProduct ProductOfElement(const DiagonalSpringInput& quad, double desiredSide, const Vector2& p)
{
  ElementProduct element;
  element.Shape.Value = 1.0;
  for (const CornerTriangle& t : QuadCornerTriangles(quad, p))
  {
    // (1/4) d/dp 2(Q^2 - 1) = Q dQ/dp.
    element.Shape.Value += 0.5 * (t.Shape * t.Shape - 1.0);
    element.Shape.Gradient += t.Shape * t.ShapeGradient;
  }
  const QuadArea area = QuadAreaWithVertexAt(quad, p);
  const double target = desiredSide * desiredSide;
  const double sigma = area.Value / target;
  element.Size.Value = 0.5 * (sigma + 1.0 / sigma);
  element.Size.Gradient = 0.5 * (1.0 - 1.0 / (sigma * sigma)) * area.Gradient / target;
  element.Product.Value = element.Shape.Value * element.Size.Value;
  element.Product.Gradient =
    element.Shape.Gradient * element.Size.Value + element.Shape.Value * element.Size.Gradient;
  return element;
}

ObjectiveValue ProductObjective(const VertexSprings& star, const Vector2& p)
{
  if (!StarIsValidAt(star, p))
  {
    return { std::numeric_limits<double>::infinity(), Vector2::Zero() };
  }
  ObjectiveValue total;
  for (std::size_t q = 0; q < star.Diagonals.size(); ++q)
  {
    const ObjectiveValue product = ProductOfElement(star.Diagonals[q], star.QuadSizes[q], p).Product;
    total.Value += product.Value;
    total.Gradient += product.Gradient;
  }
  return total;
}
} // namespace ElasticQuad
