#include "Elastic/IdealDiagonal.h"

#include "Quality/OddyDistortion.h"
#include "Elastic/PolynomialRoots.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ElasticQuad
{
AppendixBTerms ComputeAppendixBTerms(
  const Vector2& p, const Vector2& j, const Vector2& pi, const Vector2& k)
{
  AppendixBTerms x;
  x.PPi = pi - p;
  x.PJ = j - p;
  x.PK = k - p;
  x.JPi = pi - j;
  x.KPi = pi - k;
  x.JK = k - j;
  x.PPiSquared = x.PPi.squaredNorm();
  x.PJPKSquared = x.PJ.squaredNorm() + x.PK.squaredNorm();
  // The names of the list under (B.5).
  x.a = x.PPi.dot(x.PJ);
  x.b = x.PPi.dot(x.PK);
  x.c = x.JPi.squaredNorm() + x.PJ.squaredNorm();
  x.d = x.KPi.squaredNorm() + x.PK.squaredNorm();
  x.r = x.PPi.y() * x.JPi.x() - x.PPi.x() * x.JPi.y();
  x.s = x.PPi.x() * x.KPi.y() - x.PPi.y() * x.KPi.x();
  x.t = x.KPi.x() * x.PK.y() - x.KPi.y() * x.PK.x();
  x.u = x.JPi.y() * x.PJ.x() - x.JPi.x() * x.PJ.y();
  // Under (B.7).
  x.w = x.PJ.x() * x.PK.y() - x.PJ.y() * x.PK.x();
  x.z = x.PPi.y() * x.JK.x() - x.PPi.x() * x.JK.y();
  return x;
}

std::array<double, 4> CubicJK(const AppendixBTerms& x) // (B.5)
{
  return { x.PPiSquared * (x.s - x.r), 2.0 * (x.b * x.r - x.a * x.s) + x.PPiSquared * (x.t - x.u),
    2.0 * (x.b * x.u - x.a * x.t) - x.d * x.r + x.c * x.s, x.c * x.t - x.d * x.u };
}

std::array<double, 4> CubicJP(const AppendixBTerms& x) // (B.7)
{
  return { x.PPiSquared * (x.z - 2.0 * x.r),
    2.0 * (x.a * x.r + x.b * x.r - x.a * x.z) + x.PPiSquared * (x.w - 2.0 * x.u),
    2.0 * (x.a * x.u + x.b * x.u - x.a * x.w) + x.c * x.z - x.r * x.PJPKSquared,
    x.c * x.w - x.u * x.PJPKSquared };
}

std::array<double, 4> CubicKP(const AppendixBTerms& x) // (B.9)
{
  return { x.PPiSquared * (x.z - 2.0 * x.s),
    2.0 * (x.a * x.s + x.b * x.s - x.b * x.z) + x.PPiSquared * (x.w - 2.0 * x.t),
    2.0 * (x.a * x.t + x.b * x.t - x.b * x.w) + x.d * x.z - x.s * x.PJPKSquared,
    x.d * x.w - x.t * x.PJPKSquared };
}

namespace
{
// At most two stationary points per curve, on the stack: the candidate scan runs for every
// quad of every vertex solve, and heap vectors here were a measurable share of a sweep.
struct TwoPoints
{
  double Values[2];
  int Count = 0;
  std::vector<double> ToVector() const { return std::vector<double>(Values, Values + Count); }
};

// (B.10)/(B.11) and (B.12)/(B.13) share one form, with (a, c) for J and (b, d) for K.
TwoPoints StationaryPointsOfFixedCorner(double dot, double sum, double ppiSquared)
{
  TwoPoints points;
  points.Count = 2;
  const double discriminant = dot * dot - sum * ppiSquared;
  if (discriminant >= 0.0) // (B.10), (B.12)
  {
    const double root = std::sqrt(discriminant);
    points.Values[0] = (dot + root) / ppiSquared;
    points.Values[1] = (dot - root) / ppiSquared;
    return points;
  }
  const double radicand = -2.0 * dot + sum + ppiSquared; // (B.11), (B.13): 2 |JPi|^2 >= 0
  const double offset = std::sqrt(std::max(radicand, 0.0) / ppiSquared);
  points.Values[0] = 1.0 + offset;
  points.Values[1] = 1.0 - offset;
  return points;
}

TwoPoints StationaryPointsOfJ(const AppendixBTerms& x)
{
  return StationaryPointsOfFixedCorner(x.a, x.c, x.PPiSquared);
}

TwoPoints StationaryPointsOfK(const AppendixBTerms& x)
{
  return StationaryPointsOfFixedCorner(x.b, x.d, x.PPiSquared);
}

TwoPoints StationaryPointsOfP(const AppendixBTerms& x)
{
  TwoPoints points;
  const double sumAB = x.a + x.b;
  const double discriminant = sumAB * sumAB - 2.0 * x.PPiSquared * x.PJPKSquared;
  if (discriminant >= 0.0) // (B.14)
  {
    const double root = std::sqrt(discriminant);
    points.Values[0] = (sumAB + root) / (2.0 * x.PPiSquared);
    points.Values[1] = (sumAB - root) / (2.0 * x.PPiSquared);
    points.Count = 2;
    return points;
  }
  // (B.15) is the root pair of 2|PPi|^2 z m^2 + 4|PPi|^2 w m - (2(a+b) w + (|PJ|^2+|PK|^2) z);
  // solving that quadratic stably gives the same roots without dividing by a vanishing z.
  points.Count = RealQuadraticRoots(2.0 * x.PPiSquared * x.z, 4.0 * x.PPiSquared * x.w,
    -(2.0 * sumAB * x.w + x.PJPKSquared * x.z), points.Values);
  return points;
}
} // namespace

std::vector<double> StationaryPointsJ(const AppendixBTerms& x)
{
  return StationaryPointsOfJ(x).ToVector();
}

std::vector<double> StationaryPointsK(const AppendixBTerms& x)
{
  return StationaryPointsOfK(x).ToVector();
}

std::vector<double> StationaryPointsP(const AppendixBTerms& x)
{
  return StationaryPointsOfP(x).ToVector();
}

namespace
{
// DiagonalSlideDistortion where that is below `below`, else some corner's value that is not:
// the candidate scan keeps a candidate only when it beats the best so far, so the first
// corner at or above the best ends its evaluation (the same choice; this scan is most of the
// ideal diagonal's cost).
double SlideDistortionBelow(const Vector2& p, const Vector2& j, const Vector2& pi,
  const Vector2& k, double m, double below)
{
  const Vector2 slid = p + m * (pi - p);
  if (!IsValidCorner(k - pi, j - pi))
  {
    return InvertedCornerDistortion;
  }
  const double atP = CornerDistortion(j - slid, k - slid);
  if (atP >= InvertedCornerDistortion || !(atP < below))
  {
    // A clamped value is the largest any corner can have, so with it the result is known
    // without the two other corners. About 45 % of the candidates (the roots and stationary
    // points beyond the line JK) end here.
    return atP;
  }
  const double atJ = CornerDistortion(pi - j, slid - j);
  if (!(atJ < below))
  {
    return atJ;
  }
  const double atK = CornerDistortion(slid - k, pi - k);
  return std::max({ atP, atJ, atK });
}
} // namespace

double DiagonalSlideDistortion(
  const Vector2& p, const Vector2& j, const Vector2& pi, const Vector2& k, double m)
{
  return SlideDistortionBelow(p, j, pi, k, m, std::numeric_limits<double>::infinity());
}

IdealDiagonal ComputeIdealDiagonal(
  const Vector2& p, const Vector2& j, const Vector2& pi, const Vector2& k)
{
  IdealDiagonal best;
  const AppendixBTerms terms = ComputeAppendixBTerms(p, j, pi, k);
  if (!(terms.PPiSquared > 0.0))
  {
    return best;
  }
  // Up to 9 intersections and 6 stationary points, kept on the stack: this runs for every
  // quad of every vertex in every sweep.
  double candidates[15];
  int numberOfCandidates = 0;
  for (const std::array<double, 4>& cubic : { CubicJK(terms), CubicJP(terms), CubicKP(terms) })
  {
    double roots[3];
    const int count = RealCubicRoots(cubic[0], cubic[1], cubic[2], cubic[3], roots);
    for (int i = 0; i < count; ++i)
    {
      candidates[numberOfCandidates++] = roots[i];
    }
  }
  for (const TwoPoints& points :
    { StationaryPointsOfJ(terms), StationaryPointsOfK(terms), StationaryPointsOfP(terms) })
  {
    for (int i = 0; i < points.Count; ++i)
    {
      candidates[numberOfCandidates++] = points.Values[i];
    }
  }
  best.Distortion = InvertedCornerDistortion;
  for (int i = 0; i < numberOfCandidates; ++i)
  {
    const double m = candidates[i];
    if (!std::isfinite(m))
    {
      continue;
    }
    const double distortion = SlideDistortionBelow(p, j, pi, k, m, best.Distortion);
    if (distortion < best.Distortion)
    {
      best.Feasible = true;
      best.M = m;
      best.Distortion = distortion;
    }
  }
  best.Length = std::abs(1.0 - best.M) * std::sqrt(terms.PPiSquared);
  return best;
}
} // namespace ElasticQuad
