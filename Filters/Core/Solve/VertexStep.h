// One vertex's step, whichever method is chosen (SmoothingSettings::Method): the one call the
// sweeps make per vertex, so every method gets the same sweep modes, convergence test
// (|Displacement| / size), boundary and pinning rules, and no-inversion safeguard.
#ifndef ElasticQuad_VertexStep_h
#define ElasticQuad_VertexStep_h

#include "Solve/SmoothingSettings.h"

namespace ElasticQuad
{
/// The displacement vertex v would take against `positions`. `scratch` is reused between
/// calls to avoid allocations (one per thread).
VertexSolution ComputeVertexStep(const QuadMesh& mesh, const std::vector<Vector2>& positions,
  const std::vector<double>& size, const SmoothingSettings& settings, Index v,
  VertexSprings& scratch);
} // namespace ElasticQuad

#endif
