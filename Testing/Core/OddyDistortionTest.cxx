// OddyDistortion.h: eqs. (10)-(13) against closed forms and Verdict's form of the metric.
#include "Quality/OddyDistortion.h"

#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace ElasticQuad;
using namespace ElasticQuadTest;

namespace
{
const double Pi = std::acos(-1.0);

Vector2 Rotate(const Vector2& v, double angle)
{
  return { std::cos(angle) * v[0] - std::sin(angle) * v[1],
    std::sin(angle) * v[0] + std::cos(angle) * v[1] };
}

// The quad rotated by `angle`, scaled by `scale`, shifted by `shift`, and with its vertex list
// started at vertex `start` (same cyclic order).
std::array<Vector2, 4> Transform(const std::array<Vector2, 4>& quad, double angle, double scale,
  const Vector2& shift, int start)
{
  std::array<Vector2, 4> result;
  for (int i = 0; i < 4; ++i)
  {
    result[i] = scale * Rotate(quad[(i + start) % 4], angle) + shift;
  }
  return result;
}
} // namespace

TEST(OddyDistortion, UnitSquareIsZero)
{
  const std::array<Vector2, 4> square{ Vector2(0, 0), Vector2(1, 0), Vector2(1, 1),
    Vector2(0, 1) };
  EXPECT_EQ(QuadDistortion(square), 0.0);
  for (const double value : QuadCornerDistortions(square))
  {
    EXPECT_EQ(value, 0.0);
  }
  EXPECT_FALSE(IsInvertedQuad(square));
}

TEST(OddyDistortion, RectangleTableUnderSimilarityTransforms)
{
  // (r^2 - 1)^2 / (2 r^2), evaluated by hand.
  const struct
  {
    double Ratio;
    double Expected;
  } table[] = { { 1.5, 1.5625 / 4.5 }, { 2.0, 9.0 / 8.0 }, { 3.0, 64.0 / 18.0 },
    { 10.0, 9801.0 / 200.0 } };
  const std::uint64_t seed = TestSeed(101);
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const auto& row : table)
  {
    const std::array<Vector2, 4> rectangle{ Vector2(0, 0), Vector2(row.Ratio, 0),
      Vector2(row.Ratio, 1), Vector2(0, 1) };
    SCOPED_TRACE("r=" + std::to_string(row.Ratio));
    EXPECT_NEAR(QuadDistortion(rectangle), row.Expected, 1e-14 * row.Expected);
    for (int sample = 0; sample < 50; ++sample)
    {
      SCOPED_TRACE(CaseLabel(seed, sample));
      const double angle = 2.0 * Pi * unit(random);
      const double scale = std::pow(10.0, 6.0 * unit(random) - 3.0);
      const Vector2 shift(1e3 * (unit(random) - 0.5), 1e3 * (unit(random) - 0.5));
      const auto moved = Transform(rectangle, angle, scale, shift * scale, sample % 4);
      EXPECT_NEAR(QuadDistortion(moved), row.Expected, 1e-9 * row.Expected);
      for (const double corner : QuadCornerDistortions(moved))
      {
        EXPECT_NEAR(corner, row.Expected, 1e-9 * row.Expected);
      }
    }
  }
}

TEST(OddyDistortion, RhombusIsTwiceCotangentSquared)
{
  for (const double degrees : { 20.0, 30.0, 45.0, 60.0, 75.0, 89.0, 90.0 })
  {
    SCOPED_TRACE("theta=" + std::to_string(degrees));
    const double theta = degrees * Pi / 180.0;
    const Vector2 side(std::cos(theta), std::sin(theta));
    const double side2 = 1.7;
    const std::array<Vector2, 4> rhombus{ Vector2(0, 0), Vector2(side2, 0),
      Vector2(side2, 0) + side2 * side, side2 * side };
    const double cot = std::cos(theta) / std::sin(theta);
    const double expected = 2.0 * cot * cot;
    EXPECT_NEAR(QuadDistortion(rhombus), expected, 1e-12 * (1.0 + expected));
    for (const double corner : QuadCornerDistortions(rhombus))
    {
      EXPECT_NEAR(corner, expected, 1e-12 * (1.0 + expected));
    }
  }
}

TEST(OddyDistortion, RandomConvexQuadsMatchVerdictForm)
{
  const std::uint64_t seed = TestSeed(102);
  std::mt19937_64 random(seed);
  for (int sample = 0; sample < 2000; ++sample)
  {
    SCOPED_TRACE(CaseLabel(seed, sample));
    const std::array<Vector2, 4> quad = RandomConvexQuad(random, 0.02);
    const std::array<double, 4> corners = QuadCornerDistortions(quad);
    double largest = 0.0;
    for (int i = 0; i < 4; ++i)
    {
      const double expected =
        VerdictCornerOddy(quad[(i + 1) % 4] - quad[i], quad[(i + 3) % 4] - quad[i]);
      largest = std::max(largest, expected);
      EXPECT_NEAR(corners[i], expected, 1e-11 * (1.0 + expected)) << "corner " << i;
    }
    EXPECT_NEAR(QuadDistortion(quad), largest, 1e-11 * (1.0 + largest));
    EXPECT_FALSE(IsInvertedQuad(quad));
  }
}

TEST(OddyDistortion, InvertedCornersGetTheCap)
{
  // Clockwise corner, flat corner (area exactly 0), a reflex corner, a zero edge.
  EXPECT_EQ(CornerDistortion(Vector2(1, 0), Vector2(0, -1)), InvertedCornerDistortion);
  EXPECT_EQ(CornerDistortion(Vector2(1, 0), Vector2(2, 0)), InvertedCornerDistortion);
  EXPECT_EQ(CornerDistortion(Vector2(1, 0), Vector2(-2, 0)), InvertedCornerDistortion);
  EXPECT_EQ(CornerDistortion(Vector2(0, 0), Vector2(0, 1)), InvertedCornerDistortion);
  EXPECT_FALSE(IsValidCorner(Vector2(1, 0), Vector2(0, -1)));
  EXPECT_FALSE(IsValidCorner(Vector2(1, 0), Vector2(2, 0)));
  EXPECT_TRUE(IsValidCorner(Vector2(1, 0), Vector2(0, 1)));
  const CornerDistortionGradient inverted =
    CornerDistortionWithGradient(Vector2(1, 0), Vector2(0, -1));
  EXPECT_EQ(inverted.Value, InvertedCornerDistortion);
  EXPECT_EQ(inverted.WithRespectToA, Vector2::Zero());
  EXPECT_EQ(inverted.WithRespectToB, Vector2::Zero());

  // A dart: the corner at (0.5, 0.2) is reflex.
  const std::array<Vector2, 4> dart{ Vector2(0, 0), Vector2(1, 0), Vector2(0.5, 0.2),
    Vector2(0.5, 1) };
  EXPECT_TRUE(IsInvertedQuad(dart));
  EXPECT_EQ(InvalidCornerCount(dart), 1);
  EXPECT_EQ(QuadDistortion(dart), InvertedCornerDistortion);
  EXPECT_EQ(QuadCornerDistortions(dart)[2], InvertedCornerDistortion);
  EXPECT_LT(QuadCornerDistortions(dart)[0], InvertedCornerDistortion);

  // A clockwise unit square: all four corners inverted.
  const std::array<Vector2, 4> clockwise{ Vector2(0, 0), Vector2(0, 1), Vector2(1, 1),
    Vector2(1, 0) };
  EXPECT_TRUE(IsInvertedQuad(clockwise));
  for (const double value : QuadCornerDistortions(clockwise))
  {
    EXPECT_EQ(value, InvertedCornerDistortion);
  }
}

// The guard takes validity and distortion from CornerDistortionAndArea in one evaluation; it
// must give exactly the bits of Cross (what IsValidCorner tests) and CornerDistortion, for
// valid, flat and inverted corners alike.
TEST(OddyDistortion, AreaAndDistortionTogetherAreTheSameBits)
{
  const std::uint64_t seed = TestSeed(103);
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> coordinate(-2.0, 2.0);
  int inverted = 0;
  for (int sample = 0; sample < 4000; ++sample)
  {
    SCOPED_TRACE(CaseLabel(seed, sample));
    const Vector2 a(coordinate(random), coordinate(random));
    // Every fourth sample a flat corner (b parallel to a, area exactly 0).
    const Vector2 b = sample % 4 == 0 ? Vector2(-0.5 * a) :
                                        Vector2(coordinate(random), coordinate(random));
    const CornerAreaAndDistortion both = CornerDistortionAndArea(a, b);
    EXPECT_EQ(both.Area, Cross(a, b));
    EXPECT_EQ(both.Area > 0.0, IsValidCorner(a, b));
    EXPECT_EQ(both.Distortion, CornerDistortion(a, b));
    inverted += both.Distortion == InvertedCornerDistortion ? 1 : 0;
  }
  EXPECT_GT(inverted, 1000); // a flat quarter and about half of the rest
}

TEST(OddyDistortion, NearlyFlatCornersAreClampedToTheCap)
{
  // D = ((|a|^2-|b|^2)^2 + 4(a.b)^2)/(2 A^2) ~ 2 / A^2 for a = (1,0), b = (1, A): above the
  // cap once A < sqrt(2e-6); a valid corner never scores worse than an inverted one.
  for (const double height : { 1e-4, 1e-6, 1e-9, 1e-200 })
  {
    SCOPED_TRACE("height=" + std::to_string(height));
    const Vector2 a(1, 0);
    const Vector2 b(1, height);
    ASSERT_GT(VerdictCornerOddy(a, b), InvertedCornerDistortion);
    EXPECT_EQ(CornerDistortion(a, b), InvertedCornerDistortion);
    const CornerDistortionGradient clamped = CornerDistortionWithGradient(a, b);
    EXPECT_EQ(clamped.Value, InvertedCornerDistortion);
    EXPECT_EQ(clamped.WithRespectToA, Vector2::Zero());
    EXPECT_EQ(clamped.WithRespectToB, Vector2::Zero());
  }
  // Just below the cap the value is the formula's.
  const Vector2 a(1, 0);
  const Vector2 b(1, 0.01);
  const double expected = VerdictCornerOddy(a, b);
  ASSERT_LT(expected, InvertedCornerDistortion);
  EXPECT_NEAR(CornerDistortion(a, b), expected, 1e-12 * expected);
}

TEST(OddyDistortion, GradientMatchesCentralDifferences)
{
  const std::uint64_t seed = TestSeed(103);
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int checked = 0;
  for (int sample = 0; sample < 2000; ++sample)
  {
    SCOPED_TRACE(CaseLabel(seed, sample));
    const double scale = std::pow(10.0, 2.0 * unit(random));
    const Vector2 a = scale * Vector2(unit(random), unit(random));
    const Vector2 b = scale * Vector2(unit(random), unit(random));
    const double area = CrossReference(a, b);
    if (!(area > 0.05 * a.norm() * b.norm()))
    {
      continue; // valid corners only, away from the clamp
    }
    ++checked;
    const CornerDistortionGradient analytic = CornerDistortionWithGradient(a, b);
    EXPECT_NEAR(analytic.Value, VerdictCornerOddy(a, b), 1e-11 * (1.0 + analytic.Value));
    const double h = 1e-6 * std::max(a.norm(), b.norm());
    Eigen::Vector4d numeric;
    for (int k = 0; k < 4; ++k)
    {
      Vector2 aPlus = a, aMinus = a, bPlus = b, bMinus = b;
      if (k < 2)
      {
        aPlus[k] += h;
        aMinus[k] -= h;
      }
      else
      {
        bPlus[k - 2] += h;
        bMinus[k - 2] -= h;
      }
      numeric[k] = (VerdictCornerOddy(aPlus, bPlus) - VerdictCornerOddy(aMinus, bMinus)) / (2 * h);
    }
    Eigen::Vector4d exact;
    exact << analytic.WithRespectToA, analytic.WithRespectToB;
    EXPECT_LE((exact - numeric).norm(), 1e-6 * numeric.norm() + 1e-9 / scale)
      << "analytic " << exact.transpose() << " numeric " << numeric.transpose();
  }
  EXPECT_GT(checked, 500);
}
