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

} // namespace

SpringForce VertexForce(const VertexSprings& springs, const SpringParameters& parameters,
  const Vector2& t)
{
  SpringForce total;
  const Vector2 moved = springs.Position + t;
  for (std::size_t i = 0; i < springs.SideEnds.size(); ++i)
  {
    const SpringForce side = SideSpring(moved - springs.SideEnds[i], springs.SideRestLengths[i],
      parameters.SideStiffnessC, parameters.SideStiffnessD);
    total.Force += side.Force;
    total.Jacobian += side.Jacobian;
  }
  for (const DiagonalSpringInput& diagonal : springs.Diagonals)
  {
    const SpringForce spring = DiagonalSpring(diagonal, t);
    total.Force += spring.Force;
    total.Jacobian += spring.Jacobian;
  }
  for (const TriangleSpringInput& triangle : springs.Triangles)
  {
    const SpringForce spring = TriangleSpring(triangle, moved);
    total.Force += spring.Force;
    total.Jacobian += spring.Jacobian;
  }
  return total;
}

VertexSolution SolveVertex(const VertexSprings& springs, const SpringParameters& parameters,
  const NewtonSettings& settings)
{
  VertexSolution solution;
  Vector2 t = Vector2::Zero();
  SpringForce current = VertexForce(springs, parameters, t);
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
    Vector2 step;
    const double determinant = current.Jacobian.determinant();
    if (std::isfinite(determinant) && determinant != 0.0)
    {
      step = -current.Jacobian.inverse() * current.Force;
    }
    if (!(determinant != 0.0) || !step.allFinite())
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
      const SpringForce next = VertexForce(springs, parameters, trial);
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
