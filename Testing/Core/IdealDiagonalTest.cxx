// IdealDiagonal.h: Proposition 3.1 and Appendix B against the paper's own expressions, direct
// geometric evaluation, finite differences and a dense brute-force scan of m.
#include "Elastic/IdealDiagonal.h"

#include "Quality/OddyDistortion.h"
#include "Elastic/PolynomialRoots.h"
#include "TestMeshes.h"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>

using namespace ElasticQuad;
using namespace ElasticQuadTest;

namespace
{
// The quad {P, J, Pi, K} of Appendix B, with the corner curves evaluated directly from the
// geometry of {P_O(m), J, Pi, K}, P_O(m) = P + m (Pi - P). Every corner value is
// Q = N / (2 A), D = 2 (Q^2 - 1), with N the sum of the squared edge lengths and A the signed
// area of the corner's parallelogram (edge to next x edge to previous).
struct Slide
{
  Vector2 P, J, Pi, K;

  Vector2 At(double m) const { return P + m * (Pi - P); }
  // Corner at P_O: edges to J (next) and K (previous).
  double NP(double m) const { return (J - At(m)).squaredNorm() + (K - At(m)).squaredNorm(); }
  double AP(double m) const { return CrossReference(J - At(m), K - At(m)); }
  // Corner at J: edges to Pi (next) and P_O (previous).
  double NJ(double m) const { return (Pi - J).squaredNorm() + (At(m) - J).squaredNorm(); }
  double AJ(double m) const { return CrossReference(Pi - J, At(m) - J); }
  // Corner at K: edges to P_O (next) and Pi (previous).
  double NK(double m) const { return (At(m) - K).squaredNorm() + (Pi - K).squaredNorm(); }
  double AK(double m) const { return CrossReference(At(m) - K, Pi - K); }
  // Corner at Pi: edges to K (next) and J (previous); does not depend on m.
  double APi() const { return CrossReference(K - Pi, J - Pi); }

  static double D(double n, double a) { return 2.0 * (n * n / (4.0 * a * a) - 1.0); }
  double DP(double m) const { return D(NP(m), AP(m)); }
  double DJ(double m) const { return D(NJ(m), AJ(m)); }
  double DK(double m) const { return D(NK(m), AK(m)); }

  bool Feasible(double m) const { return AP(m) > 0 && AJ(m) > 0 && AK(m) > 0 && APi() > 0; }
  // max(D_P, D_J, D_K) where feasible, +infinity elsewhere.
  double Objective(double m) const
  {
    return Feasible(m) ? std::max({ DP(m), DJ(m), DK(m) }) : INFINITY;
  }

  // The interval of m where every corner is valid: A_J, A_K, A_P are linear in m.
  // Returns false when it is empty.
  bool FeasibleInterval(double& lower, double& upper) const
  {
    lower = -INFINITY;
    upper = INFINITY;
    if (!(APi() > 0))
    {
      return false;
    }
    auto restrict = [&](double a0, double a1) { // a0 + a1 m > 0, from values at 0 and 1
      const double slope = a1 - a0;
      if (slope == 0.0)
      {
        if (!(a0 > 0))
        {
          upper = -INFINITY;
        }
        return;
      }
      const double root = -a0 / slope;
      if (slope > 0)
      {
        lower = std::max(lower, root);
      }
      else
      {
        upper = std::min(upper, root);
      }
    };
    restrict(AP(0), AP(1));
    restrict(AJ(0), AJ(1));
    restrict(AK(0), AK(1));
    return lower < upper;
  }
};

Slide MakeSlide(const std::array<Vector2, 4>& quad)
{
  return { quad[0], quad[1], quad[2], quad[3] };
}

// --- (B.1)-(B.3), transcribed literally from the paper's text ---------------------------
struct PaperVectors
{
  double PPix, PPiy, PJx, PJy, PKx, PKy, JPix, JPiy, KPix, KPiy;
};
PaperVectors Vectors(const Slide& s)
{
  return { s.Pi.x() - s.P.x(), s.Pi.y() - s.P.y(), s.J.x() - s.P.x(), s.J.y() - s.P.y(),
    s.K.x() - s.P.x(), s.K.y() - s.P.y(), s.Pi.x() - s.J.x(), s.Pi.y() - s.J.y(),
    s.Pi.x() - s.K.x(), s.Pi.y() - s.K.y() };
}
double Square(double x)
{
  return x * x;
}
double PaperB1(const PaperVectors& v, double m)
{
  const double top = Square(Square(v.PJx - m * v.PPix) + Square(v.PKx - m * v.PPix) +
    Square(v.PJy - m * v.PPiy) + Square(v.PKy - m * v.PPiy));
  const double bottom = 4.0 *
    Square(m * (v.PPix * (v.PJy - v.PKy) + v.PPiy * (v.PKx - v.PJx)) + v.PJx * v.PKy -
      v.PJy * v.PKx);
  return 2.0 * (top / bottom - 1.0);
}
double PaperB2(const PaperVectors& v, double m)
{
  const double JPi2 = v.JPix * v.JPix + v.JPiy * v.JPiy;
  const double top = Square(Square(v.PJx - m * v.PPix) + Square(v.PJy - m * v.PPiy) + JPi2);
  const double bottom = 4.0 *
    Square(-m * v.PPix * v.JPiy + m * v.PPiy * v.JPix - v.JPix * v.PJy + v.JPiy * v.PJx);
  return 2.0 * (top / bottom - 1.0);
}
double PaperB3(const PaperVectors& v, double m)
{
  const double KPi2 = v.KPix * v.KPix + v.KPiy * v.KPiy;
  const double top = Square(Square(v.PKx - m * v.PPix) + Square(v.PKy - m * v.PPiy) + KPi2);
  const double bottom = 4.0 *
    Square(m * v.PPix * v.KPiy - m * v.PPiy * v.KPix + v.KPix * v.PKy - v.KPiy * v.PKx);
  return 2.0 * (top / bottom - 1.0);
}

// Real roots of e m^3 + f m^2 + g m + h by the eigenvalues of the companion matrix, polished
// by Newton steps in long double: independent of PolynomialRoots.
std::vector<double> CompanionRoots(const std::array<double, 4>& c)
{
  std::vector<double> roots;
  const double scale = std::max({ std::abs(c[0]), std::abs(c[1]), std::abs(c[2]), std::abs(c[3]) });
  if (!(std::abs(c[0]) > 1e-9 * scale))
  {
    return roots;
  }
  Eigen::Matrix3d companion = Eigen::Matrix3d::Zero();
  companion(0, 0) = -c[1] / c[0];
  companion(0, 1) = -c[2] / c[0];
  companion(0, 2) = -c[3] / c[0];
  companion(1, 0) = 1.0;
  companion(2, 1) = 1.0;
  const Eigen::EigenSolver<Eigen::Matrix3d> solver(companion, false);
  for (int n = 0; n < 3; ++n)
  {
    const std::complex<double> z = solver.eigenvalues()[n];
    if (std::abs(z.imag()) <= 1e-7 * (1.0 + std::abs(z)))
    {
      long double x = z.real();
      for (int it = 0; it < 3; ++it)
      {
        const long double value = ((c[0] * x + c[1]) * x + c[2]) * x + c[3];
        const long double slope = (3.0L * c[0] * x + 2.0L * c[1]) * x + c[2];
        if (slope != 0)
        {
          x -= value / slope;
        }
      }
      roots.push_back(static_cast<double>(x));
    }
  }
  return roots;
}

// Minimum of Objective over the feasible interval: 20,000 samples, then two rounds of 2,000
// samples around the best one. Returns the best m found; `value` receives the objective.
double BruteForceMinimum(const Slide& s, double lower, double upper, double& value)
{
  // The curves grow like m^2 away from the quad, so a far lower end is never optimal.
  const double from = std::max(lower, -60.0);
  const double to = std::min(upper, 60.0);
  double best = 0.5 * (from + to);
  value = s.Objective(best);
  int samples = 20000;
  double a = from, b = to;
  for (int round = 0; round < 3; ++round)
  {
    const double spacing = (b - a) / samples;
    for (int n = 1; n < samples; ++n)
    {
      const double m = a + spacing * n;
      const double d = s.Objective(m);
      if (d < value)
      {
        value = d;
        best = m;
      }
    }
    a = std::max(from, best - 2 * spacing);
    b = std::min(to, best + 2 * spacing);
    samples = 2000;
  }
  return best;
}

// A random convex quad, or (sometimes) one whose corner at P is reflex: P pulled inside the
// triangle J Pi K. The slide can still make it valid.
std::array<Vector2, 4> RandomQuadForSlide(std::mt19937_64& random, bool reflexAtP)
{
  std::array<Vector2, 4> quad = RandomConvexQuad(random, 0.05);
  if (reflexAtP)
  {
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    // A point of triangle J Pi K near the J-K side, P on the far side of the J-K line.
    const double alpha = 0.2 + 0.6 * unit(random);
    const double depth = 0.05 + 0.3 * unit(random);
    const Vector2 onJK = quad[1] + alpha * (quad[3] - quad[1]);
    quad[0] = onJK + depth * (quad[2] - onJK);
  }
  return quad;
}
} // namespace

// (a) The paper's B.1-B.3 equal the per-corner values of the slid quad and their max equals
// DiagonalSlideDistortion, for random m where the slid quad is valid.
TEST(IdealDiagonal, PaperCurvesB1ToB3MatchDirectEvaluation)
{
  const std::uint64_t seed = TestSeed(301);
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int compared = 0;
  for (int sample = 0; sample < 2000; ++sample)
  {
    SCOPED_TRACE(CaseLabel(seed, sample));
    const Slide s = MakeSlide(RandomConvexQuad(random, 0.05));
    const PaperVectors v = Vectors(s);
    double lower, upper;
    ASSERT_TRUE(s.FeasibleInterval(lower, upper));
    for (int k = 0; k < 5; ++k)
    {
      const double m = std::max(lower, -3.0) + (std::min(upper, 3.0) - std::max(lower, -3.0)) *
          (0.02 + 0.96 * unit(random));
      const Vector2 o = s.At(m);
      const double atP = CornerDistortion(s.J - o, s.K - o);
      const double atJ = CornerDistortion(s.Pi - s.J, o - s.J);
      const double atK = CornerDistortion(o - s.K, s.Pi - s.K);
      const double b1 = PaperB1(v, m), b2 = PaperB2(v, m), b3 = PaperB3(v, m);
      if (std::max({ b1, b2, b3 }) > 1e5)
      {
        continue; // too close to the clamp at InvertedCornerDistortion
      }
      ++compared;
      EXPECT_NEAR(b1, atP, 1e-9 * (1.0 + b1)) << "m=" << m;
      EXPECT_NEAR(b2, atJ, 1e-9 * (1.0 + b2)) << "m=" << m;
      EXPECT_NEAR(b3, atK, 1e-9 * (1.0 + b3)) << "m=" << m;
      const double largest = std::max({ b1, b2, b3 });
      EXPECT_NEAR(DiagonalSlideDistortion(s.P, s.J, s.Pi, s.K, m), largest, 1e-9 * (1.0 + largest))
        << "m=" << m;
    }
  }
  EXPECT_GT(compared, 9000);
}

// DiagonalSlideDistortion reports the cap wherever some corner of the slid quad is invalid.
TEST(IdealDiagonal, SlideDistortionIsCappedOutsideTheFeasibleInterval)
{
  const std::uint64_t seed = TestSeed(302);
  std::mt19937_64 random(seed);
  for (int sample = 0; sample < 500; ++sample)
  {
    SCOPED_TRACE(CaseLabel(seed, sample));
    const Slide s = MakeSlide(RandomConvexQuad(random, 0.05));
    double lower, upper;
    ASSERT_TRUE(s.FeasibleInterval(lower, upper));
    for (const double m : { upper + 1e-6, upper + 0.5, 1.0, 1.5, lower - 0.5 })
    {
      if (std::isfinite(m) && !s.Feasible(m))
      {
        EXPECT_EQ(DiagonalSlideDistortion(s.P, s.J, s.Pi, s.K, m), InvertedCornerDistortion)
          << "m=" << m;
      }
    }
  }
}

// (b) The cubics are the cross-multiplied intersection conditions: their values equal
// N_J A_K - N_K A_J (B.5), N_J A_P - N_P A_J (B.7), N_K A_P - N_P A_K (B.9) evaluated from the
// geometry; their real roots are true intersections; B.5 always has the root m = 1.
TEST(IdealDiagonal, CubicsAreTheCurveIntersections)
{
  const std::uint64_t seed = TestSeed(303);
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(-3.0, 3.0);
  int checkedRoots = 0;
  for (int sample = 0; sample < 2000; ++sample)
  {
    SCOPED_TRACE(CaseLabel(seed, sample));
    const Slide s = MakeSlide(RandomConvexQuad(random, 0.05));
    const AppendixBTerms terms = ComputeAppendixBTerms(s.P, s.J, s.Pi, s.K);
    const std::array<double, 4> jk = CubicJK(terms);
    const std::array<double, 4> jp = CubicJP(terms);
    const std::array<double, 4> kp = CubicKP(terms);
    auto value = [](const std::array<double, 4>& c, double m) {
      return ((c[0] * m + c[1]) * m + c[2]) * m + c[3];
    };
    for (int k = 0; k < 4; ++k)
    {
      const double m = unit(random);
      const double directJK = s.NJ(m) * s.AK(m) - s.NK(m) * s.AJ(m);
      const double scaleJK = std::abs(s.NJ(m) * s.AK(m)) + std::abs(s.NK(m) * s.AJ(m));
      EXPECT_NEAR(value(jk, m), directJK, 1e-11 * scaleJK) << "B.5 at m=" << m;
      const double directJP = s.NJ(m) * s.AP(m) - s.NP(m) * s.AJ(m);
      const double scaleJP = std::abs(s.NJ(m) * s.AP(m)) + std::abs(s.NP(m) * s.AJ(m));
      EXPECT_NEAR(value(jp, m), directJP, 1e-11 * scaleJP) << "B.7 at m=" << m;
      const double directKP = s.NK(m) * s.AP(m) - s.NP(m) * s.AK(m);
      const double scaleKP = std::abs(s.NK(m) * s.AP(m)) + std::abs(s.NP(m) * s.AK(m));
      EXPECT_NEAR(value(kp, m), directKP, 1e-11 * scaleKP) << "B.9 at m=" << m;
    }

    // m = 1 is a root of B.5 (both A_J and A_K vanish with P_O on Pi).
    const double scale1 = std::abs(jk[0]) + std::abs(jk[1]) + std::abs(jk[2]) + std::abs(jk[3]);
    EXPECT_LE(std::abs(value(jk, 1.0)), 1e-12 * scale1);
    bool foundOne = false;
    for (const double m : RealCubicRoots(jk[0], jk[1], jk[2], jk[3]))
    {
      foundOne = foundOne || std::abs(m - 1.0) <= 1e-7;
    }
    EXPECT_TRUE(foundOne) << "RealCubicRoots misses m = 1 of B.5";

    // Every real root where the two corners are valid is a true intersection.
    const struct
    {
      const std::array<double, 4>* Cubic;
      double (Slide::*First)(double) const;
      double (Slide::*Second)(double) const;
      double (Slide::*FirstArea)(double) const;
      double (Slide::*SecondArea)(double) const;
      const char* Name;
    } pairs[] = { { &jk, &Slide::DJ, &Slide::DK, &Slide::AJ, &Slide::AK, "B.5 J=K" },
      { &jp, &Slide::DJ, &Slide::DP, &Slide::AJ, &Slide::AP, "B.7 J=P" },
      { &kp, &Slide::DK, &Slide::DP, &Slide::AK, &Slide::AP, "B.9 K=P" } };
    for (const auto& pair : pairs)
    {
      std::vector<double> roots = CompanionRoots(*pair.Cubic);
      const std::vector<double> coreRoots =
        RealCubicRoots((*pair.Cubic)[0], (*pair.Cubic)[1], (*pair.Cubic)[2], (*pair.Cubic)[3]);
      roots.insert(roots.end(), coreRoots.begin(), coreRoots.end());
      for (const double m : roots)
      {
        const double areaFirst = (s.*pair.FirstArea)(m);
        const double areaSecond = (s.*pair.SecondArea)(m);
        const double size = (s.Pi - s.P).squaredNorm() + (s.K - s.J).squaredNorm();
        if (!(areaFirst > 1e-3 * size && areaSecond > 1e-3 * size))
        {
          continue;
        }
        const double first = (s.*pair.First)(m);
        const double second = (s.*pair.Second)(m);
        ++checkedRoots;
        EXPECT_NEAR(first, second, 1e-7 * (1.0 + first + second)) << pair.Name << " m=" << m;
      }
    }
  }
  EXPECT_GT(checkedRoots, 2000);
}

// (c) The stationary points of B.10-B.15 have zero derivative on their curve.
TEST(IdealDiagonal, StationaryPointsHaveZeroDerivative)
{
  const std::uint64_t seed = TestSeed(304);
  std::mt19937_64 random(seed);
  int checked = 0;
  for (int sample = 0; sample < 2000; ++sample)
  {
    SCOPED_TRACE(CaseLabel(seed, sample));
    const Slide s = MakeSlide(RandomConvexQuad(random, 0.05));
    const AppendixBTerms terms = ComputeAppendixBTerms(s.P, s.J, s.Pi, s.K);
    // The first branches (B.10, B.12, B.14) never apply to a real quad (Cauchy-Schwarz):
    EXPECT_LT(terms.a * terms.a - terms.c * terms.PPiSquared, 0.0);
    EXPECT_LT(terms.b * terms.b - terms.d * terms.PPiSquared, 0.0);
    EXPECT_LT(Square(terms.a + terms.b) - 2.0 * terms.PPiSquared * terms.PJPKSquared, 0.0);
    const struct
    {
      std::vector<double> Points;
      double (Slide::*Curve)(double) const;
      double (Slide::*Area)(double) const;
      const char* Name;
    } curves[] = { { StationaryPointsJ(terms), &Slide::DJ, &Slide::AJ, "J" },
      { StationaryPointsK(terms), &Slide::DK, &Slide::AK, "K" },
      { StationaryPointsP(terms), &Slide::DP, &Slide::AP, "P" } };
    for (const auto& curve : curves)
    {
      EXPECT_EQ(curve.Points.size(), 2u) << curve.Name;
      for (const double m : curve.Points)
      {
        ASSERT_TRUE(std::isfinite(m)) << curve.Name;
        // Where the curve is smooth (its corner area away from 0) and not absurdly large.
        const double size = (s.Pi - s.P).squaredNorm() + (s.K - s.J).squaredNorm();
        const double area = (s.*curve.Area)(m);
        const double d = (s.*curve.Curve)(m);
        if (!(std::abs(area) > 1e-2 * size) || d > 1e6)
        {
          continue;
        }
        const double h = 1e-5 * (1.0 + std::abs(m));
        const double slope = ((s.*curve.Curve)(m + h) - (s.*curve.Curve)(m - h)) / (2 * h);
        // The same difference one step of 0.01 away, as the scale of a nonzero slope.
        const double away =
          std::abs(((s.*curve.Curve)(m + 0.01 + h) - (s.*curve.Curve)(m + 0.01 - h)) / (2 * h)) +
          std::abs(((s.*curve.Curve)(m - 0.01 + h) - (s.*curve.Curve)(m - 0.01 - h)) / (2 * h));
        ++checked;
        EXPECT_LE(std::abs(slope), 1e-5 * away + 1e-7 * (1.0 + d))
          << curve.Name << " m=" << m << " D=" << d << " slope " << slope << " nearby " << away;
      }
    }
  }
  EXPECT_GT(checked, 4000);
}

// B.15 with the diagonal parallel to J-K (z = 0): the stationary point is still found,
// m = (a + b) / (2 |PPi|^2), and is finite.
TEST(IdealDiagonal, StationaryPointOfPWhenDiagonalIsParallelToJK)
{
  // J and K on the same side of the diagonal (so not a convex quad: z = 0 never happens for
  // one), with K - J parallel to Pi - P.
  const Slide s{ Vector2(0, 0), Vector2(1, -1), Vector2(3, 0), Vector2(2, -1) };
  const AppendixBTerms terms = ComputeAppendixBTerms(s.P, s.J, s.Pi, s.K);
  ASSERT_EQ(terms.z, 0.0);
  const std::vector<double> points = StationaryPointsP(terms);
  ASSERT_FALSE(points.empty());
  const double expected = (terms.a + terms.b) / (2.0 * terms.PPiSquared);
  bool found = false;
  for (const double m : points)
  {
    ASSERT_TRUE(std::isfinite(m));
    found = found || std::abs(m - expected) <= 1e-12;
  }
  EXPECT_TRUE(found);
  // And it is where D_P is stationary.
  const double h = 1e-6;
  EXPECT_NEAR((s.DP(expected + h) - s.DP(expected - h)) / (2 * h), 0.0, 1e-6);
}

// (d) The key one: ComputeIdealDiagonal finds the minimum of a dense brute-force scan.
TEST(IdealDiagonal, MatchesBruteForceScan)
{
  const std::uint64_t seed = TestSeed(305);
  std::mt19937_64 random(seed);
  int reflexCases = 0;
  double worstGap = 0.0;
  for (int sample = 0; sample < 2500; ++sample)
  {
    SCOPED_TRACE(CaseLabel(seed, sample));
    const bool reflex = sample >= 2000; // 2,000 convex quads, then 500 reflex at P
    const Slide s = MakeSlide(RandomQuadForSlide(random, reflex));
    double lower, upper;
    if (!s.FeasibleInterval(lower, upper))
    {
      continue;
    }
    reflexCases += reflex ? 1 : 0;
    double scanValue;
    const double scanM = BruteForceMinimum(s, lower, upper, scanValue);
    ASSERT_TRUE(std::isfinite(scanValue));
    ASSERT_GT(scanM, -59.0) << "scan range too short";
    const IdealDiagonal ideal = ComputeIdealDiagonal(s.P, s.J, s.Pi, s.K);
    ASSERT_TRUE(ideal.Feasible) << "scan found D=" << scanValue << " at m=" << scanM;
    EXPECT_TRUE(s.Feasible(ideal.M)) << "m*=" << ideal.M;
    // Its reported distortion is the objective at its m (independent evaluation) ...
    const double atM = s.Objective(ideal.M);
    EXPECT_NEAR(ideal.Distortion, atM, 1e-9 * (1.0 + atM)) << "m*=" << ideal.M;
    // ... and no sample of the scan does better (the scan is an upper bound of the minimum;
    // the kink at an intersection makes the scan slightly worse than the exact minimum).
    const double gap = ideal.Distortion - scanValue;
    worstGap = std::max(worstGap, gap / (1.0 + scanValue));
    EXPECT_LE(gap, 1e-9 * (1.0 + scanValue))
      << "m*=" << ideal.M << " D*=" << ideal.Distortion << " scan m=" << scanM
      << " D=" << scanValue << " interval [" << lower << ", " << upper << "]";
    EXPECT_GE(gap, -1e-6 * (1.0 + scanValue))
      << "reported minimum below the scan: m*=" << ideal.M << " scan m=" << scanM;
    // Length = |1 - m| |PPi|.
    const double expectedLength = std::abs(1.0 - ideal.M) * (s.Pi - s.P).norm();
    EXPECT_NEAR(ideal.Length, expectedLength, 1e-12 * expectedLength);
    EXPECT_NEAR(ideal.Length, (s.Pi - s.At(ideal.M)).norm(), 1e-9 * expectedLength);
  }
  EXPECT_GT(reflexCases, 300);
  RecordProperty("WorstRelativeGap", std::to_string(worstGap));
}

// The same scan on thin and sharp quads: a random convex quad stretched 3 to 30 times along a
// random direction, corners down to sin = 0.01.
TEST(IdealDiagonal, MatchesBruteForceScanOnThinQuads)
{
  const std::uint64_t seed = TestSeed(307);
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int failures = 0, checked = 0;
  for (int sample = 0; sample < 600; ++sample)
  {
    SCOPED_TRACE(CaseLabel(seed, sample));
    std::array<Vector2, 4> quad = RandomConvexQuad(random, 0.01);
    const double stretch = 3.0 + 27.0 * unit(random);
    const double direction = 3.141592653589793 * unit(random);
    const Vector2 axis(std::cos(direction), std::sin(direction));
    for (Vector2& point : quad)
    {
      point += (stretch - 1.0) * point.dot(axis) * axis;
    }
    const Slide s = MakeSlide(quad);
    double lower, upper;
    if (!s.FeasibleInterval(lower, upper))
    {
      continue;
    }
    double scanValue;
    const double scanM = BruteForceMinimum(s, lower, upper, scanValue);
    if (!(scanValue < 1e5))
    {
      continue; // hopeless shapes near the cap
    }
    ++checked;
    const IdealDiagonal ideal = ComputeIdealDiagonal(s.P, s.J, s.Pi, s.K);
    ASSERT_TRUE(ideal.Feasible);
    const bool ok = ideal.Distortion - scanValue <= 1e-9 * (1.0 + scanValue);
    failures += ok ? 0 : 1;
    EXPECT_TRUE(ok || failures > 5) << "m*=" << ideal.M << " D*=" << ideal.Distortion
                                    << " but the scan finds D=" << scanValue << " at m=" << scanM;
  }
  EXPECT_EQ(failures, 0) << "of " << checked << " thin quads (first 5 shown)";
  EXPECT_GT(checked, 400);
}

// The same scan on nearly-parallelogram quads, the cells of a nearly structured mesh: the
// leading coefficient of B.5, |PPi|^2 (s - r), vanishes when PPi passes through the midpoint
// of JK, so B.5 is then nearly quadratic.
TEST(IdealDiagonal, MatchesBruteForceScanOnNearParallelograms)
{
  const std::uint64_t seed = TestSeed(306);
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int failures = 0, missedOne = 0;
  for (int sample = 0; sample < 600; ++sample)
  {
    SCOPED_TRACE(CaseLabel(seed, sample));
    // A random parallelogram P, J, J + K - P, K, then Pi nudged by 10^-12 .. 10^-4 of its size.
    const double angle = 0.3 + 2.5 * unit(random);
    const double lengthJ = 0.5 + unit(random), lengthK = 0.5 + unit(random);
    const double turn = 6.283185307179586 * unit(random);
    const Vector2 p(unit(random), unit(random));
    const Vector2 j = p + lengthJ * Vector2(std::cos(turn), std::sin(turn));
    const Vector2 k = p + lengthK * Vector2(std::cos(turn + angle), std::sin(turn + angle));
    const double nudge = std::pow(10.0, -12.0 + 8.0 * unit(random));
    const double direction = 6.283185307179586 * unit(random);
    const Vector2 pi = j + k - p + nudge * Vector2(std::cos(direction), std::sin(direction));
    const Slide s{ p, j, pi, k };
    double lower, upper;
    ASSERT_TRUE(s.FeasibleInterval(lower, upper));
    double scanValue;
    const double scanM = BruteForceMinimum(s, lower, upper, scanValue);
    const IdealDiagonal ideal = ComputeIdealDiagonal(s.P, s.J, s.Pi, s.K);
    ASSERT_TRUE(ideal.Feasible);
    const double gap = ideal.Distortion - scanValue;
    const bool ok = gap <= 1e-9 * (1.0 + scanValue);
    failures += ok ? 0 : 1;
    EXPECT_TRUE(ok || failures > 5) << std::setprecision(17) << "nudge " << nudge << ": m*="
                                    << ideal.M << " D*=" << ideal.Distortion
                                    << " but the scan finds D=" << scanValue << " at m=" << scanM
                                    << " for P=(" << p.transpose() << ") J=(" << j.transpose()
                                    << ") Pi=(" << pi.transpose() << ") K=(" << k.transpose()
                                    << ")";
    // And the cubic B.5 keeps its root m = 1.
    const AppendixBTerms terms = ComputeAppendixBTerms(s.P, s.J, s.Pi, s.K);
    const std::array<double, 4> jk = CubicJK(terms);
    bool foundOne = false;
    for (const double m : RealCubicRoots(jk[0], jk[1], jk[2], jk[3]))
    {
      foundOne = foundOne || std::abs(m - 1.0) <= 1e-7;
    }
    missedOne += foundOne ? 0 : 1;
    EXPECT_TRUE(foundOne || missedOne > 5) << "nudge " << nudge
                          << ": RealCubicRoots misses m = 1 of B.5 ("
                          << jk[0] << ", " << jk[1] << ", " << jk[2] << ", " << jk[3] << ")";
  }
  EXPECT_EQ(failures, 0) << "quads of 600 whose ideal diagonal is not the minimum (first 5 shown)";
  EXPECT_EQ(missedOne, 0) << "quads of 600 whose B.5 root m = 1 is missed (first 5 shown)";
}

// (e) A square with P displaced along its diagonal: m* puts P_O back on the square's corner.
TEST(IdealDiagonal, SquareWithDisplacedCornerGetsItsDiagonalBack)
{
  for (const double shift : { -0.5, -0.3, -0.1, 0.1, 0.25, 0.5 })
  {
    for (const double angle : { 0.0, 0.3, 2.0 })
    {
      for (const double scale : { 1e-3, 1.0, 7.0 })
      {
        SCOPED_TRACE("shift=" + std::to_string(shift) + " angle=" + std::to_string(angle) +
          " scale=" + std::to_string(scale));
        const Vector2 axisX(std::cos(angle), std::sin(angle));
        const Vector2 axisY(-std::sin(angle), std::cos(angle));
        const Vector2 origin(3.0 * scale, -1.0 * scale);
        auto place = [&](double x, double y) { return origin + scale * (x * axisX + y * axisY); };
        // Square (0,0), (1,0), (1,1), (0,1); P = (shift, shift).
        const Vector2 p = place(shift, shift);
        const Vector2 j = place(1, 0);
        const Vector2 pi2 = place(1, 1);
        const Vector2 k = place(0, 1);
        const IdealDiagonal ideal = ComputeIdealDiagonal(p, j, pi2, k);
        ASSERT_TRUE(ideal.Feasible);
        // P + m (Pi - P) = corner: shift + m (1 - shift) = 0.
        const double expectedM = -shift / (1.0 - shift);
        // All three curves touch 0 at m* (quadratic minima), so candidates within
        // sqrt(machine epsilon) of m* have equal distortion up to rounding: m* is only
        // determined to about 1e-8.
        EXPECT_NEAR(ideal.M, expectedM, 5e-8);
        EXPECT_NEAR(ideal.Length, std::sqrt(2.0) * scale, 5e-8 * scale);
        EXPECT_NEAR(ideal.Distortion, 0.0, 1e-9);
      }
    }
  }
}

// An r:1 rectangle sliding P along its diagonal: the optimum is no worse than the rectangle
// itself, (r^2 - 1)^2 / (2 r^2), and equals the brute-force minimum.
TEST(IdealDiagonal, RectangleIsNeverImprovedUpon)
{
  for (const double r : { 1.5, 2.0, 4.0 })
  {
    SCOPED_TRACE("r=" + std::to_string(r));
    const Slide s{ Vector2(0, 0), Vector2(r, 0), Vector2(r, 1), Vector2(0, 1) };
    const IdealDiagonal ideal = ComputeIdealDiagonal(s.P, s.J, s.Pi, s.K);
    ASSERT_TRUE(ideal.Feasible);
    const double rectangle = (r * r - 1) * (r * r - 1) / (2 * r * r);
    EXPECT_LE(ideal.Distortion, rectangle + 1e-12);
    double lower, upper, scanValue;
    ASSERT_TRUE(s.FeasibleInterval(lower, upper));
    BruteForceMinimum(s, lower, upper, scanValue);
    EXPECT_NEAR(ideal.Distortion, scanValue, 1e-8 * (1 + scanValue));
  }
}

// (f) An inverted corner at Pi makes every slide infeasible.
TEST(IdealDiagonal, InvertedCornerAtPiIsInfeasible)
{
  // Corner at Pi = (0.3, 0.3): edges to K = (0, 1) and J = (1, 0) have negative cross product.
  const Vector2 p(0, 0), j(1, 0), pi(0.3, 0.3), k(0, 1);
  ASSERT_LT(CrossReference(k - pi, j - pi), 0.0);
  const IdealDiagonal ideal = ComputeIdealDiagonal(p, j, pi, k);
  EXPECT_FALSE(ideal.Feasible);
  for (const double m : { -2.0, -0.5, 0.0, 0.5, 0.9 })
  {
    EXPECT_EQ(DiagonalSlideDistortion(p, j, pi, k, m), InvertedCornerDistortion) << "m=" << m;
  }
  // A clockwise quad: Pi's corner inverted as well.
  const IdealDiagonal clockwise =
    ComputeIdealDiagonal(Vector2(0, 0), Vector2(0, 1), Vector2(1, 1), Vector2(1, 0));
  EXPECT_FALSE(clockwise.Feasible);
  // P on Pi: no diagonal at all.
  const IdealDiagonal collapsed =
    ComputeIdealDiagonal(Vector2(1, 1), Vector2(1, 0), Vector2(1, 1), Vector2(0, 1));
  EXPECT_FALSE(collapsed.Feasible);
}
