#include "Elastic/Springs.h"

#include "Quality/OddyDistortion.h"

#include <cmath>

namespace ElasticQuad
{
SpringForce StrainDirection(const Vector2& w, double restLength)
{
  SpringForce result;
  const double length = w.norm();
  if (!(length > 0.0))
  {
    return result; // g is undefined at w = 0 (Lemma 2.1's open set excludes it)
  }
  const double factor = (length - restLength) / (restLength * length);
  result.Force = factor * w;
  result.Jacobian = factor * Matrix2::Identity() + w * w.transpose() / (length * length * length);
  return result;
}

double SideStiffnessExponent(double length, double restLength, double c, double d)
{
  return c * (std::abs(1.0 - restLength / length) - d);
}

double SideStiffness(double length, double restLength, double c, double d)
{
  return 1.0 + std::exp(SideStiffnessExponent(length, restLength, c, d));
}

SpringForce SideSpring(const Vector2& w, double restLength, double c, double d, double scale)
{
  SpringForce result;
  const double length = w.norm();
  if (!(length > 0.0))
  {
    return result;
  }
  // E e^-k = e^-k + e^(exponent - k): with k = 0, unit is 1 exactly and this is (8) bit for
  // bit; with k > 0 the exponential no longer overflows where the exponent passes ~709.
  const double unit = std::exp(-scale);
  const double stiffness =
    unit + std::exp(SideStiffnessExponent(length, restLength, c, d) - scale);
  result.Force = w * ((length - restLength) / (restLength * length) * stiffness);
  // Eq. (9), with s = c |1 - L/l|, q = L s w_y^2, r = L s w_x^2.
  const double s = c * std::abs(1.0 - restLength / length);
  const double q = restLength * s * w.y() * w.y();
  const double r = restLength * s * w.x() * w.x();
  const double length3 = length * length * length;
  const double denominator = restLength * length3;
  // (the paper's 1 and E - 1 scaled like E: unit and stiffness - unit)
  result.Jacobian(0, 0) =
    ((length3 + r - restLength * w.y() * w.y()) * stiffness - r * unit) / denominator;
  result.Jacobian(1, 1) =
    ((length3 + q - restLength * w.x() * w.x()) * stiffness - q * unit) / denominator;
  result.Jacobian(0, 1) = result.Jacobian(1, 0) =
    (stiffness + s * (stiffness - unit)) * w.x() * w.y() / length3;
  return result;
}

MovingQuadDistortion DistortionOfMovedQuad(
  const Vector2& p, const Vector2& j, const Vector2& pi, const Vector2& k)
{
  // The corners of {P, J, Pi, K} in the order of the paper's list in 3.2.3 (with J and Pi
  // as in Appendix B): Pi, then P, J and K. The values first, the gradient of the active
  // corner alone after (every spring force of every line-search trial comes here; the two
  // unused gradients were a sixth of the spring forces' instructions).
  const MovingCorners corners = MovingCornersOf(p, j, pi, k);
  MovingQuadDistortion result;
  result.Value = CornerDistortion(k - pi, j - pi);
  int active = -1; // the corner at Pi, which does not move with P
  const auto consider = [&](int i) {
    const double value = CornerDistortion(corners.Next[i], corners.Previous[i]);
    if (value > result.Value)
    {
      result.Value = value;
      active = i;
    }
  };
  // Written out, not a loop: the loop measured 2 % more instructions in the spring forces.
  consider(0);
  consider(1);
  consider(2);
  if (active >= 0)
  {
    // P is both edges' start at its own corner, the previous edge's end at J's and the next
    // edge's end at K's.
    const CornerDistortionGradient corner =
      CornerDistortionWithGradient(corners.Next[active], corners.Previous[active]);
    result.Gradient = active == 0 ? Vector2(-(corner.WithRespectToA + corner.WithRespectToB))
      : active == 1              ? corner.WithRespectToB
                                 : corner.WithRespectToA;
  }
  return result;
}

DistortionStiffness DiagonalStiffness(double weight, double exponent, double distortion)
{
  // (14) at p = 1 to the bit: no pow there; nor at the default p = 2, where pow(D, 1) is D
  // exactly (and the pow was 5 % of a run's time).
  const double power = exponent == 1.0 ? 1.0
    : exponent == 2.0                  ? distortion
                                       : std::pow(distortion, exponent - 1.0);
  return { weight * power * distortion + 1.0, weight * exponent * power };
}

SpringForce DiagonalSpring(const DiagonalSpringInput& input, const Vector2& t)
{
  const Vector2 moved = input.P + t;
  const SpringForce g = StrainDirection(moved - input.Pi, input.RestLength);
  const MovingQuadDistortion distortion =
    DistortionOfMovedQuad(moved, input.J, input.Pi, input.K);
  const DistortionStiffness law = DiagonalStiffness(
    input.DiagonalWeight + input.ShapeWeight, input.ShapeExponent, distortion.Value);
  const double stiffness = law.Value;
  const double stiffnessSlope = law.Slope;
  SpringForce result;
  result.Force = g.Force * stiffness;
  // (15): E Dg + g DE^T, with DE replaced by a generalized derivative.
  Vector2 stiffnessDerivative;
  if (input.Jacobian == DiagonalJacobian::ActiveCorner)
  {
    stiffnessDerivative = stiffnessSlope * distortion.Gradient;
  }
  else
  {
    const double distance = (input.OptimalPosition - moved).norm();
    const double secant =
      distance > 0.0 ? (input.OptimalDistortion - distortion.Value) / distance : 0.0;
    stiffnessDerivative = stiffnessSlope * secant * t;
  }
  result.Jacobian = stiffness * g.Jacobian + g.Force * stiffnessDerivative.transpose();
  return result;
}
SpringForce TriangleSpring(const TriangleSpringInput& input, const Vector2& moved)
{
  SpringForce spring = StrainDirection(moved - 0.5 * (input.B + input.C), input.RestLength);
  spring.Force *= input.Stiffness;
  spring.Jacobian *= input.Stiffness;
  return spring;
}
} // namespace ElasticQuad
