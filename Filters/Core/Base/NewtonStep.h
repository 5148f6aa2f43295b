// The step of a safeguarded 2x2 Newton iteration, shared by the baselines' per-vertex
// minimiser (Baselines/VertexStar) and the untangling stage's (Untangle/Untangling): both
// then search along it by halving.
#ifndef ElasticQuad_NewtonStep_h
#define ElasticQuad_NewtonStep_h

#include "Base/Geometry.h"

#include <Eigen/Eigenvalues>

namespace ElasticQuad
{
/// The Newton step -H⁻¹g when the Hessian is finite and positive definite and the step goes
/// downhill; otherwise steepest descent of length `descentLength`; either capped at
/// `maximumLength`. `gradient` must be non-zero.
inline Vector2 SafeguardedNewtonStep(const Matrix2& hessian, bool hessianFinite,
  const Vector2& gradient, double descentLength, double maximumLength)
{
  Vector2 step = Vector2::Zero();
  const Eigen::SelfAdjointEigenSolver<Matrix2> eigen(hessian);
  if (hessianFinite && eigen.info() == Eigen::Success && eigen.eigenvalues().minCoeff() > 0.0)
  {
    step = -hessian.ldlt().solve(gradient);
  }
  if (!(gradient.dot(step) < 0.0) || !step.allFinite())
  {
    step = -gradient * (descentLength / gradient.norm());
  }
  if (step.norm() > maximumLength)
  {
    step *= maximumLength / step.norm();
  }
  return step;
}
} // namespace ElasticQuad

#endif
