// PolynomialRoots.h: tables of polynomials built from known roots, residuals, and a
// sign-change scan that no real root may escape.
#include "Elastic/PolynomialRoots.h"

#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

using namespace ElasticQuad;
using namespace ElasticQuadTest;

namespace
{
std::string Show(const std::vector<double>& values)
{
  std::ostringstream text;
  text.precision(17);
  text << "{";
  for (const double v : values)
  {
    text << " " << v;
  }
  text << " }";
  return text.str();
}

// Value of the cubic in long double, and a bound on the rounding error of evaluating it in
// double (the backward-error scale sum |c_i| |x|^i).
long double CubicValue(const std::array<double, 4>& c, long double x)
{
  return ((static_cast<long double>(c[0]) * x + c[1]) * x + c[2]) * x + c[3];
}
double CubicScale(const std::array<double, 4>& c, double x)
{
  const double ax = std::abs(x);
  return ((std::abs(c[0]) * ax + std::abs(c[1])) * ax + std::abs(c[2])) * ax + std::abs(c[3]);
}

// Every expected root is matched by a returned root, and every returned root is close to an
// expected one (no spurious root): |x - root| <= tolerance (1 + |root|).
void ExpectSameRoots(const std::vector<double>& found, const std::vector<double>& expected,
  double tolerance)
{
  SCOPED_TRACE("found " + Show(found) + " expected " + Show(expected));
  for (const double root : expected)
  {
    double best = INFINITY;
    for (const double x : found)
    {
      best = std::min(best, std::abs(x - root));
    }
    EXPECT_LE(best, tolerance * (1.0 + std::abs(root))) << "missed root " << root;
  }
  for (const double x : found)
  {
    double best = INFINITY;
    for (const double root : expected)
    {
      best = std::min(best, std::abs(x - root));
    }
    EXPECT_LE(best, tolerance * (1.0 + std::abs(x))) << "spurious root " << x;
  }
}

// Coefficients of k (x - r1)(x - r2)(x - r3), expanded by hand.
std::array<double, 4> FromRoots(double k, double r1, double r2, double r3)
{
  return { k, -k * (r1 + r2 + r3), k * (r1 * r2 + r2 * r3 + r3 * r1), -k * r1 * r2 * r3 };
}
} // namespace

TEST(PolynomialRoots, CubicTable)
{
  const struct
  {
    const char* Name;
    std::array<double, 4> Coefficients;
    std::vector<double> Roots;
    double Tolerance;
  } table[] = {
    { "three distinct", FromRoots(1, 1, 2, 3), { 1, 2, 3 }, 1e-13 },
    { "three distinct, negative leading", FromRoots(-2.5, -4, 0.5, 7), { -4, 0.5, 7 }, 1e-13 },
    { "spread roots", FromRoots(1, 1e-3, 1, 1e3), { 1e-3, 1, 1e3 }, 1e-12 },
    { "root at zero", FromRoots(3, 0, -1, 2), { 0, -1, 2 }, 1e-13 },
    { "double root", FromRoots(1, 1, 1, 2), { 1, 2 }, 1e-7 },
    { "double root, larger first", FromRoots(1, 2, -1, -1), { 2, -1 }, 1e-7 },
    { "triple root", FromRoots(1, 2, 2, 2), { 2 }, 1e-5 },
    { "triple root at zero", { 4, 0, 0, 0 }, { 0 }, 1e-12 },
    // (x - 2)(x^2 + x + 1) = x^3 - x^2 - x - 2: one real root and a complex pair.
    { "one real, complex pair", { 1, -1, -1, -2 }, { 2 }, 1e-13 },
    // (x + 0.5)(x^2 - 2x + 5)
    { "one real, complex pair (2)", { 1, -1.5, 4, 2.5 }, { -0.5 }, 1e-13 },
    { "x^3 + x", { 1, 0, 1, 0 }, { 0 }, 1e-13 },
    { "tiny scale", { 1e-30, -6e-30, 11e-30, -6e-30 }, { 1, 2, 3 }, 1e-13 },
    { "huge scale", { 1e30, -6e30, 11e30, -6e30 }, { 1, 2, 3 }, 1e-13 },
    { "tiny scale, complex pair", { 1e-30, -1e-30, -1e-30, -2e-30 }, { 2 }, 1e-13 },
    { "huge scale, double root", { 1e30, -4e30, 5e30, -2e30 }, { 1, 2 }, 1e-7 },
    { "leading zero -> quadratic", { 0, 1, -3, 2 }, { 1, 2 }, 1e-14 },
    { "leading zero -> quadratic, no roots", { 0, 1, 0, 1 }, {}, 1e-14 },
    { "leading zero -> linear", { 0, 0, 2, -3 }, { 1.5 }, 1e-14 },
    { "leading zero, huge scale", { 0, 1e30, -3e30, 2e30 }, { 1, 2 }, 1e-14 },
    { "all zero", { 0, 0, 0, 0 }, {}, 0 },
    // Nearly quadratic: (x - 1)(x - 2)(e x + 1) = e x^3 + (1 - 3e) x^2 + (2e - 3) x + 2 has
    // the roots 1, 2 and -1/e. The Appendix B cubic B.5 is of this kind for a nearly
    // parallelogram quad (its leading coefficient |PPi|^2 (s - r) vanishes when the diagonal
    // PPi passes through the midpoint of JK).
    { "nearly quadratic e=1e-6", { 1e-6, 1 - 3e-6, 2e-6 - 3, 2 }, { 1, 2, -1e6 }, 1e-12 },
    { "nearly quadratic e=1e-8", { 1e-8, 1 - 3e-8, 2e-8 - 3, 2 }, { 1, 2, -1e8 }, 1e-12 },
    { "nearly quadratic e=1e-10", { 1e-10, 1 - 3e-10, 2e-10 - 3, 2 }, { 1, 2, -1e10 }, 1e-12 },
    { "nearly quadratic e=1e-11", { 1e-11, 1 - 3e-11, 2e-11 - 3, 2 }, { 1, 2, -1e11 }, 1e-12 },
    { "nearly quadratic e=1e-12", { 1e-12, 1 - 3e-12, 2e-12 - 3, 2 }, { 1, 2, -1e12 }, 1e-12 },
    // A small leading coefficient with no other terms: the root is (1e14)^(1/3), not large
    // at all. Below the documented 1e-13 cut-off the cubic is treated as the constant -1 and
    // the root is lost (the header promises "any degenerate leading coefficients handled").
    { "1e-14 x^3 - 1", { 1e-14, 0, 0, -1 }, { 46415.888336127789 }, 1e-14 },
    { "1e-12 x^3 - 1", { 1e-12, 0, 0, -1 }, { 10000 }, 1e-14 },
  };
  for (const auto& row : table)
  {
    SCOPED_TRACE(row.Name);
    const auto& c = row.Coefficients;
    const std::vector<double> roots = RealCubicRoots(c[0], c[1], c[2], c[3]);
    ExpectSameRoots(roots, row.Roots, row.Tolerance);
    for (const double x : roots)
    {
      EXPECT_LE(std::abs(static_cast<double>(CubicValue(c, x))), 1e-13 * CubicScale(c, x))
        << "residual at " << x;
    }
  }
}

TEST(PolynomialRoots, QuadraticTable)
{
  const struct
  {
    const char* Name;
    double C2, C1, C0;
    std::vector<double> Roots;
    double Tolerance;
  } table[] = {
    { "two roots", 1, -3, 2, { 1, 2 }, 1e-15 },
    { "negative leading", -2, 2, 4, { -1, 2 }, 1e-15 },
    { "double root", 1, -2, 1, { 1 }, 1e-15 },
    { "no real root", 1, 0, 1, {}, 0 },
    { "root at zero", 1, -5, 0, { 0, 5 }, 1e-15 },
    { "x^2", 3, 0, 0, { 0 }, 1e-15 },
    // Catastrophic cancellation: x^2 - 1e8 x + 1 has roots 1e8 and 1e-8 (to 1e-16 relative);
    // the textbook formula gets the small one wrong by about 25 %.
    { "cancellation", 1, -1e8, 1, { 1e8, 1e-8 }, 1e-15 },
    { "cancellation, other sign", 1, 1e8, 1, { -1e8, -1e-8 }, 1e-15 },
    { "cancellation, scaled", 1e-20, -1e-12, 1e-20, { 1e8, 1e-8 }, 1e-15 },
    { "linear", 0, 4, -1, { 0.25 }, 1e-15 },
    { "constant", 0, 0, 5, {}, 0 },
    { "tiny scale", 1e-300, -3e-300, 2e-300, { 1, 2 }, 1e-15 },
    { "huge scale", 1e300, -3e300, 2e300, { 1, 2 }, 1e-15 },
    // Small leading and middle coefficients: x^2 + x - 1e14 scaled by 1e-14; the roots are
    // about +-1e7 and perfectly well conditioned.
    { "small c2 and c1", 1e-14, 1e-14, -1, { 9999999.5000000125, -10000000.5000000125 }, 1e-15 },
  };
  for (const auto& row : table)
  {
    SCOPED_TRACE(row.Name);
    const std::vector<double> roots = RealQuadraticRoots(row.C2, row.C1, row.C0);
    // Relative accuracy on each root, so the small root of the cancellation case counts.
    for (const double root : row.Roots)
    {
      double best = INFINITY;
      for (const double x : roots)
      {
        best = std::min(best, std::abs(x - root));
      }
      EXPECT_LE(best, row.Tolerance * std::max(std::abs(root), 1e-300))
        << "missed root " << root << " in " << Show(roots);
    }
    for (const double x : roots)
    {
      double best = INFINITY;
      for (const double root : row.Roots)
      {
        best = std::min(best, std::abs(x - root));
      }
      EXPECT_LE(best, row.Tolerance * std::max(std::abs(x), 1e-300))
        << "spurious root " << x << " in " << Show(roots);
    }
  }
}

// Random cubics (normal coefficients, random scale; every fourth one built from three real
// roots in [-3, 3], every fourth one nearly quadratic with c3 = 10^-13 .. 10^-6 of the rest):
// every root has a small residual, and every sign change of a dense scan holds a returned
// root. Two scans: over the Cauchy bound, and fine over [-10, 10] where large roots would
// hide small ones at the coarse spacing.
TEST(PolynomialRoots, RandomCubicsResidualAndSignChangeScan)
{
  const std::uint64_t seed = TestSeed(201);
  std::mt19937_64 random(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  constexpr int Samples = 4000;
  constexpr int ScanPoints = 4000;
  int missed = 0, badResiduals = 0;
  for (int sample = 0; sample < Samples; ++sample)
  {
    SCOPED_TRACE(CaseLabel(seed, sample));
    std::array<double, 4> c;
    const double scale = std::pow(10.0, 40.0 * unit(random) - 20.0);
    for (double& value : c)
    {
      value = scale * normal(random);
    }
    if (sample % 4 == 1)
    {
      c = FromRoots(scale, 6 * unit(random) - 3, 6 * unit(random) - 3, 6 * unit(random) - 3);
    }
    else if (sample % 4 == 3)
    {
      c[0] = scale * std::pow(10.0, -13.0 + 7.0 * unit(random));
    }
    const std::vector<double> roots = RealCubicRoots(c[0], c[1], c[2], c[3]);
    ASSERT_LE(roots.size(), 3u);
    std::ostringstream polynomial;
    polynomial.precision(17);
    polynomial << c[0] << " x^3 + " << c[1] << " x^2 + " << c[2] << " x + " << c[3];
    for (const double x : roots)
    {
      ASSERT_TRUE(std::isfinite(x));
      const bool good =
        std::abs(static_cast<double>(CubicValue(c, x))) <= 1e-12 * CubicScale(c, x);
      badResiduals += good ? 0 : 1;
      EXPECT_TRUE(good || badResiduals > 5)
        << "residual " << static_cast<double>(CubicValue(c, x)) << " at " << x << " of "
        << polynomial.str();
    }
    // Cauchy bound: every root lies in |x| <= 1 + max |c_i / c_3|.
    const double bound =
      1.0 + std::max({ std::abs(c[1] / c[0]), std::abs(c[2] / c[0]), std::abs(c[3] / c[0]) });
    // Below the documented cut-off (|c3| <= 1e-13 max |c_i|) the cubic is solved as the
    // quadratic, so its huge root is not expected: only the fine scan applies.
    const double largest = std::max({ std::abs(c[0]), std::abs(c[1]), std::abs(c[2]), std::abs(c[3]) });
    const bool treatedAsQuadratic = std::abs(c[0]) <= 1e-13 * largest;
    for (const double range : { bound, std::min(bound, 10.0) })
    {
      if (treatedAsQuadratic && range == bound && bound > 10.0)
      {
        continue;
      }
      long double previous = CubicValue(c, -range);
      for (int n = 1; n <= ScanPoints; ++n)
      {
        const double lower = -range + 2.0 * range * (n - 1) / ScanPoints;
        const double upper = -range + 2.0 * range * n / ScanPoints;
        const long double value = CubicValue(c, upper);
        if ((previous < 0) != (value < 0) && previous != 0 && value != 0)
        {
          bool found = false;
          for (const double x : roots)
          {
            found = found || (x >= lower - 1e-9 * range && x <= upper + 1e-9 * range);
          }
          missed += found ? 0 : 1;
          EXPECT_TRUE(found || missed > 5)
            << "sign change in [" << lower << ", " << upper << "] with no root in "
            << Show(roots) << " for " << polynomial.str();
        }
        previous = value;
      }
    }
  }
  EXPECT_EQ(missed, 0) << "real roots missed (first 5 shown)";
  EXPECT_EQ(badResiduals, 0) << "roots with a large residual (first 5 shown)";
}
