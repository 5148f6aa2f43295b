#include "Elastic/PolynomialRoots.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ElasticQuad
{
namespace
{
struct Cubic
{
  double C3, C2, C1, C0;
  double Value(double x) const { return ((this->C3 * x + this->C2) * x + this->C1) * x + this->C0; }
  double Slope(double x) const { return (3.0 * this->C3 * x + 2.0 * this->C2) * x + this->C1; }
  /// Size of the terms at x: what "zero" is measured against.
  double Scale(double x) const
  {
    const double ax = std::abs(x);
    return ((std::abs(this->C3) * ax + std::abs(this->C2)) * ax + std::abs(this->C1)) * ax +
      std::abs(this->C0);
  }
};

// The root in [lo, hi] where p changes sign: Newton steps, falling back to bisection whenever
// a step leaves the bracket or stalls (rtsafe, Numerical Recipes 9.4). Converges for any
// scaling of the coefficients, which the closed forms do not.
//
// It stops as soon as |p(x)| is within the rounding error of evaluating p at x (Horner's
// error bound is about 3 eps Scale(x) for a cubic; eps Scale(x) is inside it): there the sign
// of p(x), and so every further step, is noise. Without that test a root the steps could not
// pin to 4 ulp (one near 0, or an ill-conditioned one) was bisected down to the resolution,
// 50-60 iterations instead of 1-3: a fifth of the brackets of a sweep, and most of the time of
// the ideal diagonals (BENCHMARKS.md, "Cost per sweep").
double RootInBracket(const Cubic& p, double lo, double hi, double guess)
{
  double valueLo = p.Value(lo);
  if (valueLo == 0.0)
  {
    return lo;
  }
  if (p.Value(hi) == 0.0)
  {
    return hi;
  }
  double x = (guess > lo && guess < hi) ? guess : 0.5 * (lo + hi);
  double previousStep = hi - lo;
  for (int iteration = 0; iteration < 200; ++iteration)
  {
    const double value = p.Value(x);
    if (std::abs(value) <= std::numeric_limits<double>::epsilon() * p.Scale(x))
    {
      return x;
    }
    if ((value < 0.0) == (valueLo < 0.0))
    {
      lo = x;
      valueLo = value;
    }
    else
    {
      hi = x;
    }
    const double slope = p.Slope(x);
    double next = (slope != 0.0) ? x - value / slope : 0.5 * (lo + hi);
    if (!(next > lo && next < hi) || std::abs(next - x) > 0.5 * std::abs(previousStep))
    {
      next = 0.5 * (lo + hi); // bisect
    }
    previousStep = next - x;
    const double resolution = 4.0 * std::numeric_limits<double>::epsilon() * std::abs(next);
    if (std::abs(next - x) <= resolution || hi - lo <= resolution)
    {
      return next;
    }
    x = next;
  }
  return x;
}
} // namespace

int RealQuadraticRoots(double c2, double c1, double c0, double (&roots)[2])
{
  const double scale = std::max({ std::abs(c2), std::abs(c1), std::abs(c0) });
  if (scale == 0.0 || !std::isfinite(scale))
  {
    return 0;
  }
  c2 /= scale;
  c1 /= scale;
  c0 /= scale;
  if (c2 == 0.0)
  {
    if (c1 == 0.0)
    {
      return 0;
    }
    roots[0] = -c0 / c1;
    return 1;
  }
  const double discriminant = c1 * c1 - 4.0 * c2 * c0;
  if (discriminant < 0.0)
  {
    return 0;
  }
  const double q = -0.5 * (c1 + std::copysign(std::sqrt(discriminant), c1));
  if (q == 0.0)
  {
    roots[0] = 0.0; // c1 = c0 = 0: double root at the origin
    return 1;
  }
  roots[0] = q / c2;
  roots[1] = c0 / q;
  return 2;
}

std::vector<double> RealQuadraticRoots(double c2, double c1, double c0)
{
  double roots[2];
  const int count = RealQuadraticRoots(c2, c1, c0, roots);
  return std::vector<double>(roots, roots + count);
}

namespace
{
// Closed-form roots of the monic cubic (Numerical Recipes 5.6): accurate when the
// coefficients are well scaled, and then a starting point from which the safeguarded Newton
// needs a step or two; a poor guess only costs bisection steps.
int ClosedFormCubicGuesses(const Cubic& p, double (&guesses)[3])
{
  const double a = p.C2 / p.C3;
  const double b = p.C1 / p.C3;
  const double c = p.C0 / p.C3;
  const double q = (a * a - 3.0 * b) / 9.0;
  const double r = (2.0 * a * a * a - 9.0 * a * b + 27.0 * c) / 54.0;
  if (r * r < q * q * q)
  {
    const double theta = std::acos(std::clamp(r / std::sqrt(q * q * q), -1.0, 1.0));
    const double twoSqrtQ = -2.0 * std::sqrt(q);
    // cos((theta +- 2 pi) / 3) by the angle-sum formula from cos and sin of theta / 3: two
    // trigonometric calls instead of three (they were a tenth of the root finding).
    const double cosine = std::cos(theta / 3.0);
    const double sine = std::sin(theta / 3.0);
    const double halfSqrt3 = 0.86602540378443864676;
    guesses[0] = twoSqrtQ * cosine - a / 3.0;
    guesses[1] = twoSqrtQ * (-0.5 * cosine - halfSqrt3 * sine) - a / 3.0;
    guesses[2] = twoSqrtQ * (-0.5 * cosine + halfSqrt3 * sine) - a / 3.0;
    return 3;
  }
  const double s = -std::copysign(std::cbrt(std::abs(r) + std::sqrt(r * r - q * q * q)), r);
  guesses[0] = s + ((s == 0.0) ? 0.0 : q / s) - a / 3.0;
  return 1;
}
} // namespace

int RealCubicRoots(double c3, double c2, double c1, double c0, double (&roots)[3])
{
  const double scale = std::max({ std::abs(c3), std::abs(c2), std::abs(c1), std::abs(c0) });
  if (scale == 0.0 || !std::isfinite(scale))
  {
    return 0;
  }
  const Cubic p{ c3 / scale, c2 / scale, c1 / scale, c0 / scale };
  int count = 0;
  if (p.C3 == 0.0)
  {
    double quadratic[2];
    const int found = RealQuadraticRoots(p.C2, p.C1, p.C0, quadratic);
    for (int i = 0; i < found; ++i)
    {
      roots[count++] = quadratic[i];
    }
    return count;
  }
  // The critical points split the line into monotone pieces, each holding at most one root;
  // every root lies within Cauchy's bound 1 + max|c_i / c3|.
  const double bound = 1.0 + std::max({ std::abs(p.C2), std::abs(p.C1), std::abs(p.C0) }) /
      std::abs(p.C3);
  double breaks[4];
  int numberOfBreaks = 0;
  breaks[numberOfBreaks++] = -bound;
  double criticals[2];
  const int numberOfCriticals = RealQuadraticRoots(3.0 * p.C3, 2.0 * p.C2, p.C1, criticals);
  for (int i = 0; i < numberOfCriticals; ++i)
  {
    if (std::abs(criticals[i]) < bound)
    {
      breaks[numberOfBreaks++] = criticals[i];
    }
  }
  breaks[numberOfBreaks++] = bound;
  std::sort(breaks, breaks + numberOfBreaks);
  double guesses[3];
  const int numberOfGuesses = ClosedFormCubicGuesses(p, guesses);
  for (int i = 0; i + 1 < numberOfBreaks; ++i)
  {
    const double lo = breaks[i];
    const double hi = breaks[i + 1];
    const double valueLo = p.Value(lo);
    const double valueHi = p.Value(hi);
    if ((valueLo < 0.0) != (valueHi < 0.0) || valueHi == 0.0)
    {
      double guess = 0.5 * (lo + hi);
      for (int g = 0; g < numberOfGuesses; ++g)
      {
        if (guesses[g] > lo && guesses[g] < hi)
        {
          guess = guesses[g];
        }
      }
      roots[count++] = RootInBracket(p, lo, hi, guess);
    }
  }
  // A double (or triple) root touches zero at a critical point without a sign change.
  for (int i = 1; i + 1 < numberOfBreaks && count < 3; ++i)
  {
    const double x = breaks[i];
    if (std::abs(p.Value(x)) <= 1e-12 * p.Scale(x))
    {
      bool known = false;
      for (int k = 0; k < count; ++k)
      {
        known = known || std::abs(roots[k] - x) <= 1e-7 * (1.0 + std::abs(x));
      }
      if (!known)
      {
        roots[count++] = x;
      }
    }
  }
  return count;
}

std::vector<double> RealCubicRoots(double c3, double c2, double c1, double c0)
{
  double roots[3];
  const int count = RealCubicRoots(c3, c2, c1, c0, roots);
  return std::vector<double>(roots, roots + count);
}
} // namespace ElasticQuad
