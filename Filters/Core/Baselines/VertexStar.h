// The star of an interior vertex (its side neighbours and the quads around it) as the
// baseline methods see it, and the minimiser they share.
//
// The star is stored in a VertexSprings so that every baseline move goes through the same
// safeguard as the elastic one (KeepsQuadsAcceptable: no valid corner becomes invalid, no
// quad rises above the distortion guard). Only the geometry is filled: the ideal diagonals
// of the elastic method are not computed.
#ifndef ElasticQuad_VertexStar_h
#define ElasticQuad_VertexStar_h

#include "Elastic/VertexSolver.h"

namespace ElasticQuad
{
/// Fills Position, Size, SideEnds, SideRestLengths (mean size of the side's ends), the quads
/// as Diagonals (P, J, Pi, K only) and QuadSizes.
void GatherVertexStar(const QuadMesh& mesh, const std::vector<Vector2>& positions,
  const std::vector<double>& size, Index v, VertexSprings& star);

/// A per-vertex objective with its gradient with respect to the vertex position.
/// Value is +infinity where some corner of the star's quads has a x b <= 0.
struct ObjectiveValue
{
  double Value = 0.0;
  Vector2 Gradient = Vector2::Zero();
};
using VertexObjective = ObjectiveValue (*)(const VertexSprings& star, const Vector2& p);

/// True when every corner of every quad of the star, with the vertex at p, has a x b > 0.
bool StarIsValidAt(const VertexSprings& star, const Vector2& p);

/// Minimises `objective` over the vertex position, starting where the vertex is: Newton steps
/// on a Hessian differenced from the analytic gradient (steepest descent where that is not
/// positive definite), each capped at half the local size and backtracked (halved) until the
/// objective decreases enough (Armijo) and KeepsQuadsAcceptable holds. Stops after
/// settings.MaximumIterations, or when a step is below settings.StepTolerance x size.
/// Displacement is the total move; Residual the final gradient norm x size.
///
/// Where the objective is undefined at the start (a corner of the star is inverted, which
/// these barrier objectives cannot measure), the vertex takes the guarded Laplacian step
/// instead, so a tangled input star can still be untangled (our choice; the sources do not
/// say what their methods do there).
VertexSolution MinimizeVertexObjective(
  const VertexSprings& star, VertexObjective objective, const NewtonSettings& settings);

/// The minimiser of an objective that is exactly quadratic in p (the squeeze terms): one
/// Newton step from the vertex with the Hessian differenced from the analytic gradient, which
/// is exact up to rounding for a quadratic. The vertex itself where that Hessian is not
/// positive definite.
Vector2 QuadraticMinimiser(const VertexSprings& star, VertexObjective objective);

/// The mean of the star's side neighbours (SideEnds); the vertex itself when it has none.
Vector2 SideNeighbourMean(const VertexSprings& star);

/// Moves from the vertex towards `target`: the whole way if KeepsQuadsAcceptable allows,
/// otherwise the largest of 1/2, 1/4, ... (30 halvings) that it allows, otherwise nowhere.
VertexSolution GuardedMoveTowards(
  const VertexSprings& star, const Vector2& target, const NewtonSettings& settings);
} // namespace ElasticQuad

#endif
