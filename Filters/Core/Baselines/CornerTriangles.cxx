#include "Baselines/CornerTriangles.h"

#include <limits>

namespace ElasticQuad
{
namespace
{
// c and Q of the corner with edges a, b, and their partial derivatives with respect to a
// and to b.
struct CornerPartials
{
  double C, Q;
  Vector2 CbyA, CbyB, QbyA, QbyB;
};

CornerPartials Partials(const Vector2& a, const Vector2& b)
{
  CornerPartials d;
  d.C = Cross(a, b);
  d.CbyA = Vector2(b.y(), -b.x());
  d.CbyB = Vector2(-a.y(), a.x());
  if (d.C > 0.0)
  {
    d.Q = (a.squaredNorm() + b.squaredNorm()) / (2.0 * d.C);
    d.QbyA = (a - d.Q * d.CbyA) / d.C;
    d.QbyB = (b - d.Q * d.CbyB) / d.C;
  }
  else
  {
    d.Q = std::numeric_limits<double>::infinity();
    d.QbyA = d.QbyB = Vector2::Zero();
  }
  return d;
}
} // namespace

std::array<CornerTriangle, 4> QuadCornerTriangles(const DiagonalSpringInput& quad, const Vector2& p)
{
  const std::array<Vector2, 4> v = { p, quad.J, quad.Pi, quad.K };
  std::array<CornerTriangle, 4> corners;
  for (int i = 0; i < 4; ++i)
  {
    const Vector2& next = v[(i + 1) % 4];
    const Vector2& previous = v[(i + 3) % 4];
    const CornerPartials d = Partials(next - v[i], previous - v[i]);
    corners[i].Area = d.C;
    corners[i].Shape = d.Q;
    // p enters corner 0 as the corner itself (a = J - p, b = K - p), corner 1 as J's
    // previous vertex (b = p - J), corner 3 as K's next vertex (a = p - K).
    if (i == 0)
    {
      corners[i].AreaGradient = -(d.CbyA + d.CbyB);
      corners[i].ShapeGradient = -(d.QbyA + d.QbyB);
    }
    else if (i == 1)
    {
      corners[i].AreaGradient = d.CbyB;
      corners[i].ShapeGradient = d.QbyB;
    }
    else if (i == 3)
    {
      corners[i].AreaGradient = d.CbyA;
      corners[i].ShapeGradient = d.QbyA;
    }
  }
  return corners;
}

QuadArea QuadAreaWithVertexAt(const DiagonalSpringInput& quad, const Vector2& p)
{
  QuadArea area;
  area.Value = 0.5 * SignedDoubleArea({ p, quad.J, quad.Pi, quad.K });
  // d/dp of (1/2)(K x p + p x J).
  area.Gradient = 0.5 * Vector2(quad.J.y() - quad.K.y(), quad.K.x() - quad.J.x());
  return area;
}
} // namespace ElasticQuad
