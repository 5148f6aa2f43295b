#include "OddyDistortion.h"

#include <algorithm>
#include <cmath>

namespace ElasticQuad
{
double CornerDistortion(const Vector2& a, const Vector2& b)
{
  return CornerDistortionWithGradient(a, b).Value;
}

CornerDistortionGradient CornerDistortionWithGradient(const Vector2& a, const Vector2& b)
{
  CornerDistortionGradient result;
  const double area = Cross(a, b);
  if (!(area > 0.0))
  {
    result.Value = InvertedCornerDistortion;
    return result;
  }
  const double sumOfSquares = a.squaredNorm() + b.squaredNorm();
  const double q = sumOfSquares / (2.0 * area);
  const double value = 2.0 * (q * q - 1.0);
  if (!(value < InvertedCornerDistortion))
  {
    result.Value = InvertedCornerDistortion;
    return result;
  }
  result.Value = value;
  // dD = 4 Q dQ with dQ/da = a/A - S/(2A^2) dA/da, dA/da = (b_y, -b_x), dA/db = (-a_y, a_x).
  const double areaFactor = sumOfSquares / (2.0 * area * area);
  const Vector2 dQda = a / area - areaFactor * Vector2(b.y(), -b.x());
  const Vector2 dQdb = b / area - areaFactor * Vector2(-a.y(), a.x());
  result.WithRespectToA = 4.0 * q * dQda;
  result.WithRespectToB = 4.0 * q * dQdb;
  return result;
}

std::array<double, 4> QuadCornerDistortions(const std::array<Vector2, 4>& corners)
{
  std::array<double, 4> values{};
  for (int i = 0; i < 4; ++i)
  {
    const Vector2& here = corners[i];
    values[i] = CornerDistortion(corners[(i + 1) % 4] - here, corners[(i + 3) % 4] - here);
  }
  return values;
}

double QuadDistortion(const std::array<Vector2, 4>& corners)
{
  const std::array<double, 4> values = QuadCornerDistortions(corners);
  return *std::max_element(values.begin(), values.end());
}

bool IsInvertedQuad(const std::array<Vector2, 4>& corners)
{
  for (int i = 0; i < 4; ++i)
  {
    const Vector2& here = corners[i];
    if (!IsValidCorner(corners[(i + 1) % 4] - here, corners[(i + 3) % 4] - here))
    {
      return true;
    }
  }
  return false;
}
} // namespace ElasticQuad
