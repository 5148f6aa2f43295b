#include "Solve/OscillationDamping.h"

#include <algorithm>

namespace ElasticQuad
{
double UpdatedDampingFactor(
  double factor, const Vector2& step, const Vector2& lastMove, const DampingSettings& settings)
{
  if (step.dot(lastMove) < 0.0)
  {
    return std::max(settings.MinimumFactor, 0.5 * factor);
  }
  return std::min(1.0, factor * settings.Recovery);
}

OscillationDamping::OscillationDamping(const QuadMesh& mesh, const DampingSettings& settings)
  : Mesh(mesh)
  , Settings(settings)
{
  if (this->Settings.Enabled)
  {
    this->OwnFactors.assign(mesh.NumberOfPoints, 1.0);
    this->CommittedFactors.assign(mesh.NumberOfPoints, 1.0);
    this->LastMove.assign(mesh.NumberOfPoints, Eigen::Vector2f::Zero());
  }
}

Vector2 OscillationDamping::DampedStep(Index v, const Vector2& step)
{
  if (!this->Settings.Enabled)
  {
    return step;
  }
  double& own = this->OwnFactors[v];
  own = UpdatedDampingFactor(own, step, this->LastMove[v].cast<double>(), this->Settings);
  double factor = own;
  for (Index n = this->Mesh.VertexQuadOffsets[v]; n < this->Mesh.VertexQuadOffsets[v + 1]; ++n)
  {
    for (const Index corner : this->Mesh.Quads[this->Mesh.VertexQuads[n]])
    {
      if (corner != v)
      {
        factor = std::min(factor, this->CommittedFactors[corner]);
      }
    }
  }
  for (Index n = this->Mesh.VertexTriangleOffsets[v]; n < this->Mesh.VertexTriangleOffsets[v + 1];
       ++n)
  {
    for (const Index corner : this->Mesh.Triangles[this->Mesh.VertexTriangles[n]])
    {
      if (corner != v)
      {
        factor = std::min(factor, this->CommittedFactors[corner]);
      }
    }
  }
  return factor * step;
}

void OscillationDamping::EndSweep(const ParallelFor& parallelFor)
{
  if (this->Settings.Enabled)
  {
    parallelFor(static_cast<Index>(this->OwnFactors.size()), [&](Index begin, Index end) {
      std::copy(this->OwnFactors.begin() + begin, this->OwnFactors.begin() + end,
        this->CommittedFactors.begin() + begin);
    });
  }
}
} // namespace ElasticQuad
