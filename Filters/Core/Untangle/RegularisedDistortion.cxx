#include "Untangle/RegularisedDistortion.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ElasticQuad
{
double RegularisedArea(double sigma, double delta)
{
  const double root = std::sqrt(sigma * sigma + 4.0 * delta * delta);
  // For sigma < 0 the textbook form subtracts two nearly equal numbers; the conjugate form
  // 2 delta^2 / (root - sigma) is the same value without the cancellation.
  return sigma >= 0.0 ? 0.5 * (sigma + root) : (root - sigma > 0.0 ? 2.0 * delta * delta / (root - sigma) : 0.0);
}

RegularisedCorner RegularisedCornerDistortion(const Vector2& a, const Vector2& b, double delta)
{
  RegularisedCorner corner;
  corner.Area = Cross(a, b);
  const double h = RegularisedArea(corner.Area, delta);
  if (!(h > 0.0))
  {
    corner.Value = std::numeric_limits<double>::infinity();
    return corner;
  }
  const double norm2 = a.squaredNorm() + b.squaredNorm();
  corner.Value = norm2 / (2.0 * h);
  // dh/dsigma = (1 + sigma / root) / 2 = h / root, root = sqrt(sigma^2 + 4 delta^2) = 2h - sigma.
  const double root = 2.0 * h - corner.Area;
  const double dEtaDSigma = -corner.Value / root; // -(norm2 / (2 h^2)) (h / root)
  const Vector2 dSigmaDA(b.y(), -b.x());
  const Vector2 dSigmaDB(-a.y(), a.x());
  corner.WithRespectToA = a / h + dEtaDSigma * dSigmaDA;
  corner.WithRespectToB = b / h + dEtaDSigma * dSigmaDB;
  return corner;
}

ObjectiveValue RegularisedStarDistortion(const VertexSprings& star, const Vector2& p, double delta)
{
  ObjectiveValue total;
  for (const DiagonalSpringInput& q : star.Diagonals)
  {
    // Corner at p: a = J - p, b = K - p (both move with -p).
    const RegularisedCorner atP = RegularisedCornerDistortion(q.J - p, q.K - p, delta);
    // Corner at J: a = Pi - J, b = p - J (b moves with p).
    const RegularisedCorner atJ = RegularisedCornerDistortion(q.Pi - q.J, p - q.J, delta);
    // Corner at K: a = p - K (moves with p), b = Pi - K.
    const RegularisedCorner atK = RegularisedCornerDistortion(p - q.K, q.Pi - q.K, delta);
    total.Value += atP.Value + atJ.Value + atK.Value;
    total.Gradient += -atP.WithRespectToA - atP.WithRespectToB + atJ.WithRespectToB + atK.WithRespectToA;
  }
  if (!std::isfinite(total.Value))
  {
    total.Value = std::numeric_limits<double>::infinity();
    total.Gradient = Vector2::Zero();
  }
  return total;
}

StarAreas MovingCornerAreas(const VertexSprings& star, const Vector2& p)
{
  StarAreas areas;
  areas.SmallestArea = std::numeric_limits<double>::infinity();
  double scaleSum = 0.0;
  int corners = 0;
  const auto add = [&](const Vector2& a, const Vector2& b) {
    areas.SmallestArea = std::min(areas.SmallestArea, Cross(a, b));
    scaleSum += 0.5 * (a.squaredNorm() + b.squaredNorm());
    ++corners;
  };
  for (const DiagonalSpringInput& q : star.Diagonals)
  {
    add(q.J - p, q.K - p);
    add(q.Pi - q.J, p - q.J);
    add(p - q.K, q.Pi - q.K);
  }
  areas.AreaScale = corners > 0 ? scaleSum / corners : 0.0;
  if (corners == 0)
  {
    areas.SmallestArea = 0.0;
  }
  return areas;
}

double StarRegularisation(const StarAreas& areas, double epsilonFactor)
{
  const double epsilon = epsilonFactor * areas.AreaScale;
  return areas.SmallestArea < epsilon ? std::sqrt(epsilon * (epsilon - areas.SmallestArea)) : 0.0;
}
} // namespace ElasticQuad
