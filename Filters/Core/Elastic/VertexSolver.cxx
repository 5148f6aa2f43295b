#include "Elastic/VertexSolver.h"

#include "Elastic/Guard.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>

namespace ElasticQuad
{
namespace
{
// Halvings of a Newton step before the vertex gives up and stays where it is.
constexpr int MaximumStepHalvings = 30;
// A Newton step is never longer than this many local sizes: a vertex moves within its
// neighbourhood, and the cap keeps a nearly singular Jacobian from throwing it far away.
constexpr double MaximumStepInSizes = 0.5;
// Side stiffness exponents of eq. (8) up to this leave the forces unscaled (bit for bit as
// the paper computes them): E <= e^100 ~ 3e43 keeps f_P, its Jacobian and the Jacobian's
// determinant far from overflow. Above it, the vertex's forces are scaled by e^-k.
constexpr double LargestUnscaledExponent = 100.0;

// The k of the scale e^-k this vertex's forces are computed with: 0, unless a side's
// stiffness exponent at t = 0 passes LargestUnscaledExponent; then that exponent, so that
// the stiffest side has e^-k E ~ 1 and a spring that is not overflowing counts for nothing
// beside it, as it does in exact arithmetic. Positive scaling changes neither the zeros of
// f_P nor its Newton steps, so this is the same solve, kept finite.
double ForceScaleExponent(const VertexSprings& springs, const SpringParameters& parameters)
{
  double largest = 0.0;
  for (std::size_t i = 0; i < springs.SideEnds.size(); ++i)
  {
    const double length = (springs.Position - springs.SideEnds[i]).norm();
    if (length > 0.0)
    {
      largest = std::max(largest, SideStiffnessExponent(length, springs.SideRestLengths[i],
                                    parameters.SideStiffnessC, parameters.SideStiffnessD));
    }
  }
  return largest > LargestUnscaledExponent && std::isfinite(largest) ? largest : 0.0;
}

// The Newton step -J^-1 f, or nothing when J gives none. A determinant that overflows while
// J is finite (large stiffnesses on a small mesh) is no reason to give up: J / m and f / m,
// with m the largest entry of J, have the same step.
bool NewtonStep(const SpringForce& current, Vector2& step)
{
  const double determinant = current.Jacobian.determinant();
  if (std::isfinite(determinant))
  {
    if (determinant == 0.0)
    {
      return false;
    }
    step = -current.Jacobian.inverse() * current.Force;
    return step.allFinite();
  }
  const double largest = current.Jacobian.cwiseAbs().maxCoeff();
  if (!(largest > 0.0) || !std::isfinite(largest))
  {
    return false;
  }
  const Matrix2 scaled = current.Jacobian / largest;
  const double scaledDeterminant = scaled.determinant();
  if (!std::isfinite(scaledDeterminant) || scaledDeterminant == 0.0)
  {
    return false;
  }
  step = -scaled.inverse() * (current.Force / largest);
  return step.allFinite();
}

} // namespace

SpringForce VertexForce(const VertexSprings& springs, const SpringParameters& parameters,
  const Vector2& t, double scale)
{
  SpringForce total;
  const Vector2 moved = springs.Position + t;
  for (std::size_t i = 0; i < springs.SideEnds.size(); ++i)
  {
    const SpringForce side = SideSpring(moved - springs.SideEnds[i], springs.SideRestLengths[i],
      parameters.SideStiffnessC, parameters.SideStiffnessD, scale);
    total.Force += side.Force;
    total.Jacobian += side.Jacobian;
  }
  const double unit = std::exp(-scale); // 1 exactly for scale 0
  const auto add = [&total, scale, unit](const SpringForce& spring) {
    if (scale == 0.0)
    {
      total.Force += spring.Force;
      total.Jacobian += spring.Jacobian;
    }
    else
    {
      total.Force += unit * spring.Force;
      total.Jacobian += unit * spring.Jacobian;
    }
  };
  for (const DiagonalSpringInput& diagonal : springs.Diagonals)
  {
    add(DiagonalSpring(diagonal, t));
  }
  for (const TriangleSpringInput& triangle : springs.Triangles)
  {
    add(TriangleSpring(triangle, moved));
  }
  return total;
}

VertexSolution SolveVertex(const VertexSprings& springs, const SpringParameters& parameters,
  const NewtonSettings& settings)
{
  VertexSolution solution;
  Vector2 t = Vector2::Zero();
  const double scale = ForceScaleExponent(springs, parameters);
  SpringForce current = VertexForce(springs, parameters, t, scale);
  double residual = current.Force.norm();
  const double maximumStep = MaximumStepInSizes * springs.Size;
  // The worst quad around the vertex where it stands (at t), carried from one accepted step
  // to the next instead of recomputed.
  double worstHere = WorstDistortionAround(springs, springs.Position);
  const double worstFixedCorner = WorstFixedCorner(springs);
  std::size_t firstQuad = 0; // the quad that rejected the last trial
  for (int iteration = 0; iteration < settings.MaximumIterations; ++iteration)
  {
    if (!(residual > settings.ResidualTolerance))
    {
      break;
    }
    Vector2 step = Vector2::Zero();
    if (!NewtonStep(current, step))
    {
      // No usable Jacobian: move against the net force, which shortens stretched springs
      // and lengthens compressed ones.
      step = -current.Force * (0.1 * springs.Size / residual);
    }
    if (step.norm() > maximumStep)
    {
      step *= maximumStep / step.norm();
    }
    bool accepted = false;
    double fraction = 1.0;
    const double allowed = std::max(worstHere, settings.DistortionBound);
    double worstAtTrial = 0.0;
    for (int halving = 0; halving <= MaximumStepHalvings; ++halving, fraction *= 0.5)
    {
      const Vector2 trial = t + fraction * step;
      if (!KeepsQuadsWithin(springs, worstFixedCorner, springs.Position + t,
            springs.Position + trial, allowed, &firstQuad, &worstAtTrial))
      {
        continue;
      }
      const SpringForce next = VertexForce(springs, parameters, trial, scale);
      const double nextResidual = next.Force.norm();
      if (nextResidual < (1.0 - 1e-4 * fraction) * residual)
      {
        t = trial;
        current = next;
        residual = nextResidual;
        worstHere = worstAtTrial;
        accepted = true;
        break;
      }
    }
    ++solution.Iterations;
    if (!accepted || fraction * step.norm() <= settings.StepTolerance * springs.Size)
    {
      break;
    }
  }
  solution.Displacement = t;
  solution.Residual = residual;
  return solution;
}
} // namespace ElasticQuad
