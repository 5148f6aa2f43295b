// Springs.h: forces of eqs. (7), (8), (14) written independently, Jacobians (Lemma 2.1,
// eq. 9, eq. 15) against central finite differences, and the paper's secant matrix of
// section 4 written out.
#include "Elastic/Springs.h"

#include "Quality/OddyDistortion.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

using namespace ElasticQuad;
using namespace ElasticQuadTest;

namespace
{
// Central differences of a map R^2 -> R^2; column k is d/dx_k.
Matrix2 NumericJacobian(const std::function<Vector2(const Vector2&)>& f, const Vector2& x, double h)
{
  Matrix2 jacobian;
  for (int k = 0; k < 2; ++k)
  {
    Vector2 plus = x, minus = x;
    plus[k] += h;
    minus[k] -= h;
    jacobian.col(k) = (f(plus) - f(minus)) / (2.0 * h);
  }
  return jacobian;
}

// g(w) = w / L - w / |w|, which equals w (|w| - L) / (L |w|).
Vector2 ReferenceStrain(const Vector2& w, double L)
{
  return w / L - w / w.norm();
}

// Eq. (7) with (8): w/|w| (|w| - L)/L (1 + exp(c (| |w| - L | / |w| - d))).
Vector2 ReferenceSideForce(const Vector2& w, double L, double c, double d)
{
  const double l = std::sqrt(w[0] * w[0] + w[1] * w[1]);
  const double stiffness = 1.0 + std::exp(c * (std::abs(l - L) / l - d));
  return (w / l) * ((l - L) / L) * stiffness;
}

double Largest(const std::array<double, 4>& v)
{
  return std::max({ v[0], v[1], v[2], v[3] });
}

// True when the largest corner value beats the second largest by `margin` (relative) and the
// quad is valid: the max is then a smooth function of P nearby.
bool UniqueActiveCorner(const std::array<double, 4>& v, double margin)
{
  std::array<double, 4> sorted = v;
  std::sort(sorted.begin(), sorted.end());
  return sorted[3] < 1e4 && sorted[3] - sorted[2] > margin * (1.0 + sorted[3]);
}

// Random convex quad {P, J, Pi, K} of moderate shape.
std::array<Vector2, 4> RandomSpringQuad(std::mt19937_64& random)
{
  return RandomConvexQuad(random, 0.2);
}
// The diagonal spring at corner 0 of a random quad: rest length 0.5-1.5 times the diagonal
// (returned in `size`), m_d in [0.1, 2).
DiagonalSpringInput RandomDiagonalSpring(std::mt19937_64& random, double& size)
{
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const std::array<Vector2, 4> q = RandomSpringQuad(random);
  size = (q[2] - q[0]).norm();
  DiagonalSpringInput input;
  input.P = q[0];
  input.J = q[1];
  input.Pi = q[2];
  input.K = q[3];
  input.RestLength = size * (0.5 + unit(random));
  input.DiagonalWeight = 0.1 + 1.9 * unit(random);
  return input;
}

} // namespace

TEST(Springs, StrainDirectionMatchesLemma21)
{
  const std::uint64_t seed = TestSeed(401);
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int sample = 0; sample < 2000; ++sample)
  {
    SCOPED_TRACE(CaseLabel(seed, sample));
    const double scale = std::pow(10.0, 3.0 * unit(random));
    const Vector2 w = scale * Vector2(unit(random), unit(random));
    const double L = scale * (0.3 + 1.5 * (unit(random) + 1.0));
    if (w.norm() < 0.05 * scale)
    {
      continue;
    }
    const SpringForce g = StrainDirection(w, L);
    const Vector2 expected = ReferenceStrain(w, L);
    EXPECT_LE((g.Force - expected).norm(), 1e-13 * (1.0 + expected.norm()));
    const Matrix2 numeric = NumericJacobian(
      [L](const Vector2& x) { return ReferenceStrain(x, L); }, w, 1e-6 * w.norm());
    EXPECT_LE((g.Jacobian - numeric).norm(), 1e-6 * numeric.norm())
      << "analytic\n" << g.Jacobian << "\nnumeric\n" << numeric;
    // Lemma 2.1 has a symmetric Jacobian.
    EXPECT_NEAR(g.Jacobian(0, 1), g.Jacobian(1, 0), 1e-15 * g.Jacobian.norm());
  }
  // At the rest length g = 0 and Dg = w w^T / l^3.
  const SpringForce rest = StrainDirection(Vector2(3, 4), 5.0);
  EXPECT_NEAR(rest.Force.norm(), 0.0, 1e-16);
  Matrix2 expected;
  expected << 9.0 / 125.0, 12.0 / 125.0, 12.0 / 125.0, 16.0 / 125.0;
  EXPECT_LE((rest.Jacobian - expected).norm(), 1e-16);
}

TEST(Springs, SideStiffnessIsEquation8)
{
  // E = 1 + exp(c (|1 - L/l| - d)), by hand.
  EXPECT_DOUBLE_EQ(SideStiffness(2.0, 2.0, 1.0, 0.0), 2.0);
  EXPECT_DOUBLE_EQ(SideStiffness(4.0, 2.0, 1.0, 0.0), 1.0 + std::exp(0.5));
  EXPECT_DOUBLE_EQ(SideStiffness(1.0, 2.0, 1.0, 0.0), 1.0 + std::exp(1.0));
  EXPECT_DOUBLE_EQ(SideStiffness(1.0, 2.0, 3.0, 0.5), 1.0 + std::exp(1.5));
  EXPECT_DOUBLE_EQ(SideStiffness(5.0, 4.0, 2.0, -1.0), 1.0 + std::exp(2.4)); // 2 (0.2 + 1)
}

TEST(Springs, SideSpringMatchesEquations7And8And9)
{
  const std::uint64_t seed = TestSeed(402);
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int checked = 0;
  for (int sample = 0; sample < 3000; ++sample)
  {
    SCOPED_TRACE(CaseLabel(seed, sample));
    const double scale = std::pow(10.0, 6.0 * unit(random) - 3.0);
    const double angle = 6.283185307179586 * unit(random);
    const double L = scale * (0.2 + 2.0 * unit(random));
    const double length = L * (0.3 + 2.5 * unit(random));
    const Vector2 w = length * Vector2(std::cos(angle), std::sin(angle));
    const double c = 0.2 + 2.8 * unit(random);
    const double d = 2.0 * unit(random) - 1.0;
    // Away from the kink of |1 - L/l| at l = L (g = 0 there, so the kink is harmless).
    if (std::abs(length - L) < 1e-3 * L)
    {
      continue;
    }
    ++checked;
    const SpringForce side = SideSpring(w, L, c, d);
    const Vector2 expected = ReferenceSideForce(w, L, c, d);
    EXPECT_LE((side.Force - expected).norm(), 1e-12 * (1.0 + expected.norm()))
      << "force " << side.Force.transpose() << " expected " << expected.transpose();
    const Matrix2 numeric = NumericJacobian(
      [&](const Vector2& x) { return ReferenceSideForce(x, L, c, d); }, w, 1e-7 * length);
    EXPECT_LE((side.Jacobian - numeric).norm(), 1e-6 * numeric.norm())
      << "analytic\n" << side.Jacobian << "\nnumeric\n" << numeric;
  }
  EXPECT_GT(checked, 2500);
}

TEST(Springs, ScaledSideSpringIsEMinusKTimesTheSpring)
{
  // SideSpring(..., k) = e^-k SideSpring(...), force and Jacobian, where both are finite; k = 0
  // is the unscaled spring bit for bit. Where the unscaled stiffness overflows (exponent
  // c (|1 - L/l| - d) = 2000 here), the scaled spring with k = that exponent is finite and
  // has the direction of the spring's pull: the stiffness is then e^-k + 1 ~ 1.
  const std::uint64_t seed = TestSeed(408);
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int sample = 0; sample < 500; ++sample)
  {
    SCOPED_TRACE(CaseLabel(seed, sample));
    const double angle = 6.283185307179586 * unit(random);
    const double L = 0.2 + 2.0 * unit(random);
    const Vector2 w = L * (0.3 + 2.5 * unit(random)) * Vector2(std::cos(angle), std::sin(angle));
    const double c = 0.2 + 50.0 * unit(random);
    const double d = unit(random);
    const double k = 300.0 * unit(random);
    const SpringForce plain = SideSpring(w, L, c, d);
    const SpringForce zero = SideSpring(w, L, c, d, 0.0);
    EXPECT_EQ(zero.Force, plain.Force);
    EXPECT_EQ(zero.Jacobian, plain.Jacobian);
    const SpringForce scaled = SideSpring(w, L, c, d, k);
    const double factor = std::exp(-k);
    EXPECT_LE((scaled.Force - factor * plain.Force).norm(), 1e-12 * factor * plain.Force.norm());
    EXPECT_LE(
      (scaled.Jacobian - factor * plain.Jacobian).norm(), 1e-10 * factor * plain.Jacobian.norm());
  }
  const Vector2 w(0.3, 0.4); // l = 0.5, L = 1.5: |1 - L/l| = 2
  const double c = 1000.0, d = 0.0;
  const double exponent = SideStiffnessExponent(w.norm(), 1.5, c, d);
  EXPECT_DOUBLE_EQ(exponent, 2000.0);
  EXPECT_FALSE(SideSpring(w, 1.5, c, d).Force.allFinite());
  const SpringForce scaled = SideSpring(w, 1.5, c, d, exponent);
  ASSERT_TRUE(scaled.Force.allFinite());
  ASSERT_TRUE(scaled.Jacobian.allFinite());
  // g(w) = w (l - L) / (L l) = -(4/3) w, times e^-k + 1.
  EXPECT_LE((scaled.Force - (-4.0 / 3.0) * w).norm(), 1e-15);
}

TEST(Springs, SideSpringAtRestLength)
{
  // l = L: no force, and the Jacobian is E w w^T / l^3 with E = 1 + exp(-c d).
  const Vector2 w(0.6, 0.8);
  const double c = 1.3, d = 0.4;
  const SpringForce side = SideSpring(w, 1.0, c, d);
  EXPECT_LE(side.Force.norm(), 1e-16);
  const Matrix2 expected = (1.0 + std::exp(-c * d)) * w * w.transpose();
  EXPECT_LE((side.Jacobian - expected).norm(), 1e-14);
}

TEST(Springs, DistortionOfMovedQuadGradientMatchesFiniteDifferences)
{
  const std::uint64_t seed = TestSeed(403);
  std::mt19937_64 random(seed);
  int checked = 0;
  int activeAt[4] = { 0, 0, 0, 0 };
  for (int sample = 0; sample < 3000; ++sample)
  {
    SCOPED_TRACE(CaseLabel(seed, sample));
    const std::array<Vector2, 4> q = RandomSpringQuad(random);
    const std::array<double, 4> corners = ReferenceCorners(q[0], q[1], q[2], q[3]);
    const MovingQuadDistortion moved = DistortionOfMovedQuad(q[0], q[1], q[2], q[3]);
    EXPECT_NEAR(moved.Value, Largest(corners), 1e-11 * (1.0 + Largest(corners)));
    if (!UniqueActiveCorner(corners, 1e-3))
    {
      continue;
    }
    ++checked;
    ++activeAt[std::max_element(corners.begin(), corners.end()) - corners.begin()];
    const double size = (q[2] - q[0]).norm();
    const double h = 1e-7 * size;
    Vector2 numeric;
    for (int k = 0; k < 2; ++k)
    {
      Vector2 plus = q[0], minus = q[0];
      plus[k] += h;
      minus[k] -= h;
      numeric[k] = (Largest(ReferenceCorners(plus, q[1], q[2], q[3])) -
                     Largest(ReferenceCorners(minus, q[1], q[2], q[3]))) /
        (2 * h);
    }
    EXPECT_LE((moved.Gradient - numeric).norm(), 1e-5 * numeric.norm() + 1e-9 / size)
      << "analytic " << moved.Gradient.transpose() << " numeric " << numeric.transpose();
  }
  EXPECT_GT(checked, 2000);
  // Every corner is the active one in some sample (Pi's has zero gradient).
  for (int i = 0; i < 4; ++i)
  {
    EXPECT_GT(activeAt[i], 50) << "corner " << i;
  }
}

TEST(Springs, DiagonalSpringActiveCornerJacobianMatchesFiniteDifferences)
{
  const std::uint64_t seed = TestSeed(404);
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int checked = 0;
  for (int sample = 0; sample < 3000; ++sample)
  {
    SCOPED_TRACE(CaseLabel(seed, sample));
    double size = 0.0;
    DiagonalSpringInput input = RandomDiagonalSpring(random, size);
    input.Jacobian = DiagonalJacobian::ActiveCorner;
    input.ShapeExponent = 1.0; // the paper's (14); the other exponents are checked below
    const Vector2 t = 0.05 * size * Vector2(unit(random) - 0.5, unit(random) - 0.5);
    auto reference = [&](const Vector2& tt) {
      const Vector2 moved = input.P + tt;
      const double distortion = Largest(ReferenceCorners(moved, input.J, input.Pi, input.K));
      return Vector2(ReferenceStrain(moved - input.Pi, input.RestLength) *
        (input.DiagonalWeight * distortion + 1.0));
    };
    const SpringForce spring = DiagonalSpring(input, t);
    const Vector2 expected = reference(t);
    EXPECT_LE((spring.Force - expected).norm(), 1e-11 * (1.0 + expected.norm()));
    const std::array<double, 4> corners = ReferenceCorners(input.P + t, input.J, input.Pi, input.K);
    if (!UniqueActiveCorner(corners, 1e-3) ||
      std::abs((input.P + t - input.Pi).norm() - input.RestLength) < 1e-3 * input.RestLength)
    {
      continue;
    }
    ++checked;
    const Matrix2 numeric = NumericJacobian(reference, t, 1e-7 * size);
    EXPECT_LE((spring.Jacobian - numeric).norm(), 1e-5 * numeric.norm())
      << "analytic\n" << spring.Jacobian << "\nnumeric\n" << numeric;
  }
  EXPECT_GT(checked, 2000);
}

TEST(Springs, DiagonalShapeTermJacobianMatchesFiniteDifferences)
{
  // E = (m_d + m_s) D^p + 1 (the law since issue 26, p = 2 by default): force against the
  // reference formula and the Jacobian against central differences, for p = 1.5, 2, 3, with
  // and without m_s.
  const std::uint64_t seed = TestSeed(406);
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int checked = 0;
  for (int sample = 0; sample < 3000; ++sample)
  {
    SCOPED_TRACE(CaseLabel(seed, sample));
    double size = 0.0;
    DiagonalSpringInput input = RandomDiagonalSpring(random, size);
    input.ShapeWeight = sample % 2 == 0 ? 0.0 : 0.05 + 2.0 * unit(random);
    input.ShapeExponent = sample % 3 == 0 ? 1.5 : sample % 3 == 1 ? 2.0 : 3.0;
    input.Jacobian = DiagonalJacobian::ActiveCorner;
    const Vector2 t = 0.05 * size * Vector2(unit(random) - 0.5, unit(random) - 0.5);
    auto reference = [&](const Vector2& tt) {
      const Vector2 moved = input.P + tt;
      const double distortion = Largest(ReferenceCorners(moved, input.J, input.Pi, input.K));
      const double stiffness =
        (input.DiagonalWeight + input.ShapeWeight) * std::pow(distortion, input.ShapeExponent) +
        1.0;
      return Vector2(ReferenceStrain(moved - input.Pi, input.RestLength) * stiffness);
    };
    const SpringForce spring = DiagonalSpring(input, t);
    const Vector2 expected = reference(t);
    EXPECT_LE((spring.Force - expected).norm(), 1e-10 * (1.0 + expected.norm()));
    const std::array<double, 4> corners = ReferenceCorners(input.P + t, input.J, input.Pi, input.K);
    if (!UniqueActiveCorner(corners, 1e-3) || Largest(corners) > 1e3 ||
      std::abs((input.P + t - input.Pi).norm() - input.RestLength) < 1e-3 * input.RestLength)
    {
      continue;
    }
    ++checked;
    const Matrix2 numeric = NumericJacobian(reference, t, 1e-7 * size);
    EXPECT_LE((spring.Jacobian - numeric).norm(), 1e-5 * numeric.norm())
      << "analytic\n" << spring.Jacobian << "\nnumeric\n" << numeric;
  }
  EXPECT_GT(checked, 2000);
}

TEST(Springs, ExponentOneIsThePapersStiffnessAndTheDefaultIsTheMeasuredSetting)
{
  // p = 1 with m_s = 0 gives the bits of eq. (14), E = m_d D + 1 times g, computed here from
  // the same g and D; and the default (m_d 0.5, p 2) gives the stiffness of the setting issue
  // 18 measured under the old law m_d D + 1 + m_s D^p, with m_d 0, m_s 0.5, p 2: 1 + 0.5 D^2.
  const std::uint64_t seed = TestSeed(407);
  std::mt19937_64 random(seed);
  for (int sample = 0; sample < 200; ++sample)
  {
    SCOPED_TRACE(CaseLabel(seed, sample));
    const std::array<Vector2, 4> q = RandomSpringQuad(random);
    DiagonalSpringInput input;
    input.P = q[0];
    input.J = q[1];
    input.Pi = q[2];
    input.K = q[3];
    input.RestLength = 0.9 * (q[2] - q[0]).norm();
    const Vector2 t(0.01, -0.02);
    const SpringForce g = StrainDirection(input.P + t - input.Pi, input.RestLength);
    const double D = DistortionOfMovedQuad(input.P + t, input.J, input.Pi, input.K).Value;
    ASSERT_EQ(input.ShapeExponent, 2.0) << "the default exponent";
    ASSERT_EQ(input.DiagonalWeight, 0.5);
    const SpringForce byDefault = DiagonalSpring(input, t);
    const Vector2 measured = g.Force * (1.0 + 0.5 * D * D);
    EXPECT_LE((byDefault.Force - measured).norm(), 1e-15 * (1.0 + measured.norm()));
    DiagonalSpringInput paper = input;
    paper.ShapeExponent = 1.0;
    const SpringForce a = DiagonalSpring(paper, t);
    EXPECT_EQ(a.Force, Vector2(g.Force * (paper.DiagonalWeight * D + 1.0)));
  }
}

TEST(Springs, DiagonalSpringPaperSecantIsSection4Matrix)
{
  const std::uint64_t seed = TestSeed(405);
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int sample = 0; sample < 2000; ++sample)
  {
    SCOPED_TRACE(CaseLabel(seed, sample));
    double size = 0.0;
    DiagonalSpringInput input = RandomDiagonalSpring(random, size);
    input.Jacobian = DiagonalJacobian::PaperSecant;
    input.ShapeExponent = sample % 2 == 0 ? 1.0 : 2.0;
    input.OptimalPosition = input.P + (unit(random) - 0.5) * (input.Pi - input.P);
    input.OptimalDistortion = 0.5 * unit(random);
    const Vector2 t = 0.05 * size * Vector2(unit(random) - 0.5, unit(random) - 0.5);
    const SpringForce spring = DiagonalSpring(input, t);

    // M = E Dg + g E'(D) deltaD t^T, deltaD = (D(Q(m*)) - D(Q(t))) / |P_O(m*) P_S(t)|, with
    // E = m_d D^p + 1 (p = 1: the paper's m_d D + 1, E' = m_d).
    const Vector2 moved = input.P + t;
    const Vector2 w = moved - input.Pi;
    const double l = w.norm();
    const double L = input.RestLength;
    const Matrix2 dg = (1.0 / L - 1.0 / l) * Matrix2::Identity() + w * w.transpose() / (l * l * l);
    const Vector2 g = ReferenceStrain(w, L);
    const double distortion = Largest(ReferenceCorners(moved, input.J, input.Pi, input.K));
    const double p = input.ShapeExponent;
    const double E = input.DiagonalWeight * std::pow(distortion, p) + 1.0;
    const double slope = input.DiagonalWeight * p * std::pow(distortion, p - 1.0);
    const double deltaD =
      (input.OptimalDistortion - distortion) / (input.OptimalPosition - moved).norm();
    const Matrix2 expected = E * dg + g * (slope * deltaD) * t.transpose();
    EXPECT_LE((spring.Jacobian - expected).norm(), 1e-10 * (1.0 + expected.norm()))
      << "got\n" << spring.Jacobian << "\nexpected\n" << expected;
    EXPECT_LE((spring.Force - E * g).norm(), 1e-11 * (1.0 + (E * g).norm()));
  }
  // At t = 0 the secant term vanishes (t^T = 0): M = E Dg.
  DiagonalSpringInput input;
  input.P = Vector2(0, 0);
  input.J = Vector2(1, 0.1);
  input.Pi = Vector2(1.2, 1.1);
  input.K = Vector2(-0.1, 0.9);
  input.RestLength = 1.0;
  input.Jacobian = DiagonalJacobian::PaperSecant;
  input.OptimalPosition = Vector2(0.1, 0.1);
  input.OptimalDistortion = 0.01;
  const SpringForce atZero = DiagonalSpring(input, Vector2::Zero());
  const Vector2 w = input.P - input.Pi;
  const double l = w.norm();
  const Matrix2 dg = (1.0 - 1.0 / l) * Matrix2::Identity() + w * w.transpose() / (l * l * l);
  const double E = input.DiagonalWeight *
      std::pow(Largest(ReferenceCorners(input.P, input.J, input.Pi, input.K)), 2.0) + 1.0;
  EXPECT_LE((atZero.Jacobian - E * dg).norm(), 1e-12);
}
