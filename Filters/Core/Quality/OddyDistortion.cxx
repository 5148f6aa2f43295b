#include "Quality/OddyDistortion.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ElasticQuad
{
namespace
{
// Q_i and D_i of eq. (12), shared by the value-only and the gradient form so that both give
// the same bits. Valid is false for an inverted or clamped corner.
struct CornerTerms
{
  double Area;
  double SumOfSquares;
  double Q;
  double Value;
  bool Valid;
};

CornerTerms ComputeCornerTerms(const Vector2& a, const Vector2& b)
{
  CornerTerms terms{ Cross(a, b), 0.0, 0.0, InvertedCornerDistortion, false };
  if (!(terms.Area > 0.0))
  {
    return terms;
  }
  terms.SumOfSquares = a.squaredNorm() + b.squaredNorm();
  terms.Q = terms.SumOfSquares / (2.0 * terms.Area);
  const double value = 2.0 * (terms.Q * terms.Q - 1.0);
  terms.Valid = value < InvertedCornerDistortion;
  terms.Value = terms.Valid ? value : InvertedCornerDistortion;
  return terms;
}
} // namespace

// The value alone: the distortion guard and the ideal-diagonal candidate scan call this tens
// of times per vertex solve and need no gradient (the profile in BENCHMARKS.md).
double CornerDistortion(const Vector2& a, const Vector2& b)
{
  return ComputeCornerTerms(a, b).Value;
}

CornerAreaAndDistortion CornerDistortionAndArea(const Vector2& a, const Vector2& b)
{
  const CornerTerms terms = ComputeCornerTerms(a, b);
  return { terms.Area, terms.Value };
}

CornerDistortionGradient CornerDistortionWithGradient(const Vector2& a, const Vector2& b)
{
  CornerDistortionGradient result;
  const CornerTerms terms = ComputeCornerTerms(a, b);
  result.Value = terms.Value;
  if (!terms.Valid)
  {
    return result;
  }
  const double area = terms.Area;
  const double q = terms.Q;
  // dD = 4 Q dQ with dQ/da = a/A - S/(2A^2) dA/da, dA/da = (b_y, -b_x), dA/db = (-a_y, a_x).
  const double areaFactor = terms.SumOfSquares / (2.0 * area * area);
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

CornerAreaAndDistortion TriangleDistortionAndArea(const std::array<Vector2, 3>& corners)
{
  // Each corner from its own two edges, as for a quad: the triangle is valid when all three
  // say so, and the value is the largest of the three, so the result does not depend on which
  // vertex comes first (the guard puts the moving vertex first, the quality arrays the cell's
  // own first point). In exact arithmetic the three agree; near a flat triangle their rounding
  // does not.
  CornerAreaAndDistortion result{ std::numeric_limits<double>::infinity(), 0.0 };
  for (int i = 0; i < 3; ++i)
  {
    const Vector2 a = corners[(i + 1) % 3] - corners[i];
    const Vector2 b = corners[(i + 2) % 3] - corners[i];
    result.Area = std::min(result.Area, Cross(a, b));
    if (!(result.Area > 0.0))
    {
      return { result.Area, InvertedCornerDistortion };
    }
    // Cross(a, (2b - a)/sqrt(3)) = 2/sqrt(3) Cross(a, b): the mapped corner has the sign of
    // the triangle's area.
    result.Distortion =
      std::max(result.Distortion, CornerDistortion(a, (2.0 * b - a) / std::sqrt(3.0)));
  }
  return result;
}

double TriangleDistortion(const std::array<Vector2, 3>& corners)
{
  return TriangleDistortionAndArea(corners).Distortion;
}

bool IsInvertedTriangle(const std::array<Vector2, 3>& corners)
{
  for (int i = 0; i < 3; ++i)
  {
    if (!IsValidCorner(corners[(i + 1) % 3] - corners[i], corners[(i + 2) % 3] - corners[i]))
    {
      return true;
    }
  }
  return false;
}
} // namespace ElasticQuad
