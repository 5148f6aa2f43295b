#include "Solve/VertexStep.h"

#include "Baselines/GiulianiSmoothing.h"
#include "Baselines/LaplacianSmoothing.h"
#include "Baselines/ProductSmoothing.h"
#include "Baselines/SarrateHuertaSmoothing.h"
#include "Baselines/VertexStar.h"

namespace ElasticQuad
{
VertexSolution ComputeVertexStep(const QuadMesh& mesh, const std::vector<Vector2>& positions,
  const std::vector<double>& size, const SmoothingSettings& settings, Index v,
  VertexSprings& scratch)
{
  if (settings.Method == SmoothingMethod::Elastic)
  {
    GatherVertexSprings(mesh, positions, size, settings.Springs, v, scratch);
    return SolveVertex(scratch, settings.Springs, settings.Newton);
  }
  GatherVertexStar(mesh, positions, size, v, scratch);
  switch (settings.Method)
  {
    case SmoothingMethod::Laplacian:
      return LaplacianStep(scratch, settings.Newton);
    case SmoothingMethod::Giuliani:
      return GiulianiStep(scratch, settings.Newton);
    case SmoothingMethod::GiulianiSarrateHuerta:
      return SarrateHuertaStep(scratch, settings.Newton);
    case SmoothingMethod::Product:
      return MinimizeVertexObjective(scratch, ProductObjective, settings.Newton);
    case SmoothingMethod::Elastic:
      break;
  }
  return VertexSolution();
}
} // namespace ElasticQuad
