#include "PolynomialRoots.h"

#include <algorithm>
#include <cmath>

namespace ElasticQuad
{
namespace
{
// Coefficients below this fraction of the largest one count as zero.
constexpr double NegligibleCoefficient = 1e-13;

void PolishCubicRoot(double c3, double c2, double c1, double c0, double& x)
{
  for (int iteration = 0; iteration < 4; ++iteration)
  {
    const double value = ((c3 * x + c2) * x + c1) * x + c0;
    const double slope = (3.0 * c3 * x + 2.0 * c2) * x + c1;
    if (slope == 0.0 || !std::isfinite(slope))
    {
      return;
    }
    const double next = x - value / slope;
    if (!std::isfinite(next))
    {
      return;
    }
    x = next;
  }
}
} // namespace

std::vector<double> RealQuadraticRoots(double c2, double c1, double c0)
{
  const double scale = std::max({ std::abs(c2), std::abs(c1), std::abs(c0) });
  if (scale == 0.0 || !std::isfinite(scale))
  {
    return {};
  }
  c2 /= scale;
  c1 /= scale;
  c0 /= scale;
  if (std::abs(c2) <= NegligibleCoefficient)
  {
    if (std::abs(c1) <= NegligibleCoefficient)
    {
      return {};
    }
    return { -c0 / c1 };
  }
  const double discriminant = c1 * c1 - 4.0 * c2 * c0;
  if (discriminant < 0.0)
  {
    return {};
  }
  const double q = -0.5 * (c1 + std::copysign(std::sqrt(discriminant), c1));
  if (q == 0.0)
  {
    return { 0.0 }; // c1 = c0 = 0: double root at the origin
  }
  return { q / c2, c0 / q };
}

std::vector<double> RealCubicRoots(double c3, double c2, double c1, double c0)
{
  const double scale = std::max({ std::abs(c3), std::abs(c2), std::abs(c1), std::abs(c0) });
  if (scale == 0.0 || !std::isfinite(scale))
  {
    return {};
  }
  c3 /= scale;
  c2 /= scale;
  c1 /= scale;
  c0 /= scale;
  if (std::abs(c3) <= NegligibleCoefficient)
  {
    return RealQuadraticRoots(c2, c1, c0);
  }
  // Monic form x^3 + a x^2 + b x + c, solved as in Numerical Recipes (5.6).
  const double a = c2 / c3;
  const double b = c1 / c3;
  const double c = c0 / c3;
  const double q = (a * a - 3.0 * b) / 9.0;
  const double r = (2.0 * a * a * a - 9.0 * a * b + 27.0 * c) / 54.0;
  std::vector<double> roots;
  if (r * r < q * q * q)
  {
    const double theta = std::acos(std::clamp(r / std::sqrt(q * q * q), -1.0, 1.0));
    const double twoSqrtQ = -2.0 * std::sqrt(q);
    const double pi = 3.14159265358979323846;
    roots = { twoSqrtQ * std::cos(theta / 3.0) - a / 3.0,
      twoSqrtQ * std::cos((theta + 2.0 * pi) / 3.0) - a / 3.0,
      twoSqrtQ * std::cos((theta - 2.0 * pi) / 3.0) - a / 3.0 };
  }
  else
  {
    const double s = -std::copysign(std::cbrt(std::abs(r) + std::sqrt(r * r - q * q * q)), r);
    const double t = (s == 0.0) ? 0.0 : q / s;
    roots = { s + t - a / 3.0 };
    // A (near) double root: the complex pair's real part is then a real root too.
    if (std::abs(s - t) <= 1e-7 * std::max(1.0, std::abs(s) + std::abs(t)))
    {
      roots.push_back(-0.5 * (s + t) - a / 3.0);
    }
  }
  for (double& root : roots)
  {
    PolishCubicRoot(c3, c2, c1, c0, root);
  }
  return roots;
}
} // namespace ElasticQuad
