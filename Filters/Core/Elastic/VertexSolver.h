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
  double Residual = 0.0; ///< |f(t*)|
};

/// f_P(t) (eq. 7) and its generalized Jacobian (9) + (15).
SpringForce VertexForce(const VertexSprings& springs, const SpringParameters& parameters,
  const Vector2& t);

/// Semi-smooth Newton from t = 0. Each step is cut back (halved) until the residual decreases
/// and KeepsQuadsAcceptable (Elastic/Guard.h) holds: that safeguard is what keeps a valid mesh valid, since a
/// full Newton step can jump across a neighbour.
VertexSolution SolveVertex(const VertexSprings& springs, const SpringParameters& parameters,
  const NewtonSettings& settings);

} // namespace ElasticQuad

#endif
