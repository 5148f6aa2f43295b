#include "Baselines/VertexStar.h"

#include "Base/NewtonStep.h"
#include "Elastic/Guard.h"
#include "Quality/OddyDistortion.h"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <limits>

namespace ElasticQuad
{
namespace
{
// Halvings of a step before the vertex gives up and stays where it is (as in VertexSolver).
constexpr int MaximumStepHalvings = 30;
// No step is longer than this many local sizes (as in VertexSolver).
constexpr double MaximumStepInSizes = 0.5;
// Armijo's sufficient-decrease constant.
constexpr double SufficientDecrease = 1e-4;
// Relative differencing step for the Hessian: the gradients are analytic, so a central
// difference with h ~ 1e-5 size is accurate to ~1e-10 relative.
constexpr double HessianStepInSizes = 1e-5;
// Steepest-descent steps (indefinite Hessian) start this many local sizes long.
constexpr double DescentStepInSizes = 0.1;
} // namespace

void GatherVertexStar(const QuadMesh& mesh, const std::vector<Vector2>& positions,
  const std::vector<double>& size, Index v, VertexSprings& star)
{
  star.Position = positions[v];
  star.Size = size[v];
  star.SideEnds.clear();
  star.SideRestLengths.clear();
  star.Diagonals.clear();
  star.QuadSizes.clear();
  for (Index n = mesh.NeighbourOffsets[v]; n < mesh.NeighbourOffsets[v + 1]; ++n)
  {
    const Index other = mesh.Neighbours[n];
    star.SideEnds.push_back(positions[other]);
    star.SideRestLengths.push_back(0.5 * (size[other] + size[v]));
  }
  for (Index n = mesh.VertexQuadOffsets[v]; n < mesh.VertexQuadOffsets[v + 1]; ++n)
  {
    const Quad& quad = mesh.Quads[mesh.VertexQuads[n]];
    const int corner = mesh.VertexQuadCorners[n];
    DiagonalSpringInput q;
    q.P = positions[v];
    q.J = positions[quad[(corner + 1) % 4]];
    q.Pi = positions[quad[(corner + 2) % 4]];
    q.K = positions[quad[(corner + 3) % 4]];
    star.Diagonals.push_back(q);
    star.QuadSizes.push_back(0.25 * (size[quad[0]] + size[quad[1]] + size[quad[2]] + size[quad[3]]));
  }
}

bool StarIsValidAt(const VertexSprings& star, const Vector2& p)
{
  for (const DiagonalSpringInput& q : star.Diagonals)
  {
    if (IsInvertedQuad({ p, q.J, q.Pi, q.K }))
    {
      return false;
    }
  }
  return true;
}

VertexSolution GuardedMoveTowards(
  const VertexSprings& star, const Vector2& target, const NewtonSettings& settings)
{
  VertexSolution solution;
  const Vector2 step = target - star.Position;
  double fraction = 1.0;
  for (int halving = 0; halving <= MaximumStepHalvings; ++halving, fraction *= 0.5)
  {
    const Vector2 trial = star.Position + fraction * step;
    if (KeepsQuadsAcceptable(star, star.Position, trial, settings.DistortionBound))
    {
      solution.Displacement = fraction * step;
      break;
    }
  }
  solution.Iterations = 1;
  solution.Residual = (target - star.Position - solution.Displacement).norm() / star.Size;
  return solution;
}

namespace
{
// Central differences of the analytic gradient, symmetrised.
Matrix2 DifferencedHessian(const VertexSprings& star, VertexObjective objective, const Vector2& p,
  bool& finite)
{
  const double h = HessianStepInSizes * star.Size;
  Matrix2 hessian;
  finite = true;
  for (int k = 0; k < 2; ++k)
  {
    const Vector2 e = Vector2::Unit(k) * h;
    const ObjectiveValue plus = objective(star, p + e);
    const ObjectiveValue minus = objective(star, p - e);
    finite = finite && std::isfinite(plus.Value) && std::isfinite(minus.Value);
    hessian.col(k) = (plus.Gradient - minus.Gradient) / (2.0 * h);
  }
  return 0.5 * (hessian + hessian.transpose());
}
} // namespace

Vector2 SideNeighbourMean(const VertexSprings& star)
{
  Vector2 sum = Vector2::Zero();
  for (const Vector2& neighbour : star.SideEnds)
  {
    sum += neighbour;
  }
  return star.SideEnds.empty() ? star.Position : Vector2(sum / double(star.SideEnds.size()));
}

Vector2 QuadraticMinimiser(const VertexSprings& star, VertexObjective objective)
{
  bool finite = false;
  const Matrix2 hessian = DifferencedHessian(star, objective, star.Position, finite);
  const Eigen::SelfAdjointEigenSolver<Matrix2> eigen(hessian);
  if (!finite || eigen.info() != Eigen::Success || !(eigen.eigenvalues().minCoeff() > 0.0))
  {
    return star.Position;
  }
  const Vector2 step = -hessian.ldlt().solve(objective(star, star.Position).Gradient);
  return step.allFinite() ? Vector2(star.Position + step) : star.Position;
}

VertexSolution MinimizeVertexObjective(
  const VertexSprings& star, VertexObjective objective, const NewtonSettings& settings)
{
  ObjectiveValue current = objective(star, star.Position);
  if (!std::isfinite(current.Value))
  {
    return GuardedMoveTowards(star, SideNeighbourMean(star), settings);
  }
  VertexSolution solution;
  Vector2 p = star.Position;
  const double maximumStep = MaximumStepInSizes * star.Size;
  for (int iteration = 0; iteration < settings.MaximumIterations; ++iteration)
  {
    const Vector2 gradient = current.Gradient;
    if (!(gradient.norm() * star.Size > settings.ResidualTolerance))
    {
      break;
    }
    bool finite = false;
    const Matrix2 hessian = DifferencedHessian(star, objective, p, finite);
    const Vector2 step = SafeguardedNewtonStep(
      hessian, finite, gradient, DescentStepInSizes * star.Size, maximumStep);
    bool accepted = false;
    double fraction = 1.0;
    for (int halving = 0; halving <= MaximumStepHalvings; ++halving, fraction *= 0.5)
    {
      const Vector2 trial = p + fraction * step;
      if (!KeepsQuadsAcceptable(star, p, trial, settings.DistortionBound))
      {
        continue;
      }
      const ObjectiveValue next = objective(star, trial);
      if (next.Value <= current.Value + SufficientDecrease * fraction * gradient.dot(step))
      {
        p = trial;
        current = next;
        accepted = true;
        break;
      }
    }
    ++solution.Iterations;
    if (!accepted || fraction * step.norm() <= settings.StepTolerance * star.Size)
    {
      break;
    }
  }
  solution.Displacement = p - star.Position;
  solution.Residual = current.Gradient.norm() * star.Size;
  return solution;
}
} // namespace ElasticQuad
