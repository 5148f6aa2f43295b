// The Individual Smoothing Procedure (ISP) of one vertex: find t with f_P(t) = 0 (eq. 6) by a
// safeguarded semi-smooth Newton method (section 4).
#ifndef ElasticQuad_VertexSolver_h
#define ElasticQuad_VertexSolver_h

#include "Elastic/VertexSprings.h"

#include <vector>

namespace ElasticQuad
{
struct NewtonSettings
{
  int MaximumIterations = 20;
  double ResidualTolerance = 1e-10; ///< on |f|, which is dimensionless
  double StepTolerance = 1e-8;      ///< on |step| / size_P
  /// A move may not raise a quad's Oddy distortion above both the worst distortion around the
  /// vertex before the move and this bound (see KeepsQuadsAcceptable in Elastic/Guard.h). Infinity turns the
  /// guard off (validity only).
  double DistortionBound = 2.0;
};

struct VertexSolution
{
  Vector2 Displacement = Vector2::Zero(); ///< t*
  int Iterations = 0;
  /// |f(t*)|, times the solve's scale e^-k (1 unless a side stiffness would overflow)
  double Residual = 0.0;
};

/// f_P(t) (eq. 7) and its generalized Jacobian (9) + (15), both times e^-k for k = `scale`
/// (SideSpring); k = 0 is the paper's f_P.
SpringForce VertexForce(const VertexSprings& springs, const SpringParameters& parameters,
  const Vector2& t, double scale = 0.0);

/// Semi-smooth Newton from t = 0. Each step is cut back (halved) until the residual decreases
/// and KeepsQuadsAcceptable (Elastic/Guard.h) holds: that safeguard is what keeps a valid mesh valid, since a
/// full Newton step can jump across a neighbour. Where a side stiffness of eq. (8) would
/// overflow at t = 0 (exponent above 100), the whole solve runs on e^-k f_P, k the largest
/// exponent: the same zeros and Newton steps, finite; a trial where a spring overflows even
/// so has a residual astronomically above the current one and is cut back like any other.
VertexSolution SolveVertex(const VertexSprings& springs, const SpringParameters& parameters,
  const NewtonSettings& settings);

} // namespace ElasticQuad

#endif
