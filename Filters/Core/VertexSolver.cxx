#include "VertexSolver.h"

#include "IdealDiagonal.h"
#include "OddyDistortion.h"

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

// The quad's moving corners (Springs.h) with P at p.
MovingCorners MovingCornersAt(const DiagonalSpringInput& quad, const Vector2& p)
{
  return MovingCornersOf(p, quad.J, quad.Pi, quad.K);
}

// The corner at Pi, which does not move with P.
double FixedCornerDistortion(const DiagonalSpringInput& quad)
{
  return CornerDistortion(quad.K - quad.Pi, quad.J - quad.Pi);
}
} // namespace

DiagonalSpringInput MakeDiagonalSpring(const Vector2& p, const Vector2& j, const Vector2& pi,
  const Vector2& k, double desiredSides, double actualSides, const SpringParameters& parameters)
{
  DiagonalSpringInput diagonal;
  diagonal.P = p;
  diagonal.J = j;
  diagonal.Pi = pi;
  diagonal.K = k;
  diagonal.DiagonalWeight = parameters.DiagonalWeight;
  diagonal.Jacobian = parameters.Jacobian;
  const IdealDiagonal ideal = ComputeIdealDiagonal(p, j, pi, k);
  if (ideal.Feasible)
  {
    diagonal.RestLength = ideal.Length;
    diagonal.OptimalPosition = p + ideal.M * (pi - p);
    diagonal.OptimalDistortion = ideal.Distortion;
    if (parameters.DiagonalRescaling && actualSides > 0.0) // Listing 1, line 21
    {
      diagonal.RestLength *= desiredSides / actualSides;
    }
  }
  else
  {
    // No slide along the diagonal gives a valid quad (its corner at Pi is inverted): aim
    // for the diagonal of a square of the desired size, which needs no rescaling.
    diagonal.RestLength = std::sqrt(2.0) * desiredSides / 4.0;
    diagonal.OptimalPosition = pi + (p - pi).normalized() * diagonal.RestLength;
    diagonal.OptimalDistortion = 0.0;
  }
  return diagonal;
}

void GatherVertexSprings(const QuadMesh& mesh, const std::vector<Vector2>& positions,
  const std::vector<double>& size, const SpringParameters& parameters, Index v,
  VertexSprings& springs)
{
  springs.Position = positions[v];
  springs.Size = size[v];
  springs.SideEnds.clear();
  springs.SideRestLengths.clear();
  springs.Diagonals.clear();
  for (Index n = mesh.NeighbourOffsets[v]; n < mesh.NeighbourOffsets[v + 1]; ++n)
  {
    const Index other = mesh.Neighbours[n];
    springs.SideEnds.push_back(positions[other]);
    springs.SideRestLengths.push_back(0.5 * (size[other] + size[v])); // section 3.1
  }
  for (Index n = mesh.VertexQuadOffsets[v]; n < mesh.VertexQuadOffsets[v + 1]; ++n)
  {
    const Quad& quad = mesh.Quads[mesh.VertexQuads[n]];
    const int corner = mesh.VertexQuadCorners[n];
    const Index j = quad[(corner + 1) % 4];
    const Index pi = quad[(corner + 2) % 4];
    const Index k = quad[(corner + 3) % 4];
    double desiredSides = 0.0;
    double actualSides = 0.0;
    for (int i = 0; i < 4; ++i)
    {
      const Index a = quad[i];
      const Index b = quad[(i + 1) % 4];
      desiredSides += 0.5 * (size[a] + size[b]);
      actualSides += (positions[a] - positions[b]).norm();
    }
    const DiagonalSpringInput diagonal = MakeDiagonalSpring(
      positions[v], positions[j], positions[pi], positions[k], desiredSides, actualSides, parameters);
    springs.Diagonals.push_back(diagonal);
  }
}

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
  return total;
}

double QuadDistortionWithVertexAt(const DiagonalSpringInput& quad, const Vector2& p)
{
  // QuadDistortion({P, J, Pi, K}) written out (eq. 13, the corners of QuadCornerDistortions
  // with the same edges): called for every quad of every vertex solve, and the generic loop
  // over a copied array cost a tenth of a sweep.
  const MovingCorners corners = MovingCornersAt(quad, p);
  return std::max({ CornerDistortion(corners.Next[0], corners.Previous[0]),
    CornerDistortion(corners.Next[1], corners.Previous[1]), FixedCornerDistortion(quad),
    CornerDistortion(corners.Next[2], corners.Previous[2]) });
}

namespace
{
// The largest distortion among the vertex's quads with the vertex at `p`.
double WorstDistortionAround(const VertexSprings& springs, const Vector2& p)
{
  double worst = 0.0;
  for (const DiagonalSpringInput& quad : springs.Diagonals)
  {
    worst = std::max(worst, QuadDistortionWithVertexAt(quad, p));
  }
  return worst;
}

// KeepsQuadsAcceptable with the allowed distortion already known (it is the same for every
// trial of one line search). When the move is acceptable, *worstAtTo is the largest quad
// distortion with the vertex at `to`: the next Newton iteration's WorstDistortionAround,
// which it therefore need not compute again.
//
// Most trials are rejected (in the first sweep from a raw mesh, 88 % of all trials, nearly
// all for the distortion bound), so a rejection is made cheap without changing any decision:
// - a trial is rejected at the first moving corner that is lost or above `allowed`: the
//   verdict is an "or" over the corners, whichever is found first;
// - the check starts at the quad that rejected the previous trial of this solve
//   (*firstQuad, updated), as a step halved keeps mostly the same quad above the bound; the
//   verdict is an "and" over the quads and *worstAtTo a maximum, neither depends on order;
// - the corner at Pi, which P does not move, never decides: `allowed` is at least the worst
//   quad where the vertex stands, that corner's value included, so it enters only
//   *worstAtTo of an accepted move, as the largest of them (worstFixedCorner).
bool KeepsQuadsWithin(const VertexSprings& springs, double worstFixedCorner, const Vector2& from,
  const Vector2& to, double allowed, std::size_t* firstQuad, double* worstAtTo)
{
  const std::size_t count = springs.Diagonals.size();
  double worst = 0.0;
  for (std::size_t n = 0, q = *firstQuad; n < count; ++n, q = q + 1 == count ? 0 : q + 1)
  {
    const DiagonalSpringInput& quad = springs.Diagonals[q];
    // A corner valid before the move must stay valid. Each moving corner's area and
    // distortion at `to` come from one evaluation (written out for the three corners: this
    // runs for every quad of every line-search trial, and a loop over the corners measured
    // 4 % slower).
    const MovingCorners after = MovingCornersAt(quad, to);
    const auto keepsCorner = [&](int i) {
      const CornerAreaAndDistortion corner =
        CornerDistortionAndArea(after.Next[i], after.Previous[i]);
      worst = std::max(worst, corner.Distortion);
      if (corner.Area > 0.0)
      {
        return !(corner.Distortion > allowed);
      }
      const MovingCorners before = MovingCornersAt(quad, from);
      return !IsValidCorner(before.Next[i], before.Previous[i]) && !(corner.Distortion > allowed);
    };
    if (!keepsCorner(0) || !keepsCorner(1) || !keepsCorner(2))
    {
      *firstQuad = q;
      return false;
    }
  }
  if (worstAtTo != nullptr)
  {
    *worstAtTo = std::max(worst, worstFixedCorner);
  }
  return true;
}

// The largest distortion of the quads' corners at Pi, which no move of P changes.
double WorstFixedCorner(const VertexSprings& springs)
{
  double worst = 0.0;
  for (const DiagonalSpringInput& quad : springs.Diagonals)
  {
    worst = std::max(worst, FixedCornerDistortion(quad));
  }
  return worst;
}
} // namespace

bool KeepsQuadsAcceptable(const VertexSprings& springs, const Vector2& from, const Vector2& to,
  double distortionBound)
{
  std::size_t firstQuad = 0;
  return KeepsQuadsWithin(springs, 0.0, from, to,
    std::max(WorstDistortionAround(springs, from), distortionBound), &firstQuad, nullptr);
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
