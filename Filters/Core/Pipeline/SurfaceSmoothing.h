// The run of SmoothPieces (Pipeline/PieceSmoothing.h) for a mesh that does not lie in one
// plane: the mesh is smoothed on its own input surface (Solve/SurfaceSweeps.h).
//
// On top of the planar run's checks, a surface must be orientable (a Moebius strip is an
// error) and have no degenerate cell (Mesh/SurfaceFeatures.h); inconsistently oriented cells
// are re-oriented with a warning, each connected piece keeping the orientation most of its
// cells had. The edges whose cells meet at more than FeatureAngle form feature curves; their
// vertices and corners stay where they are, like the boundary and the pinned points.
//
// What the surface run does not do yet says so: another method than the elastic one, and
// boundary sliding, are errors; Jacobi sweeps run as coloured Gauss-Seidel sweeps, and the
// shape phase and untangling are left out, each with a warning.
// A distributed run smooths the whole surface on rank 0 (no sweeps are shared).
#ifndef ElasticQuad_SurfaceSmoothing_h
#define ElasticQuad_SurfaceSmoothing_h

#include "Mesh/QuadMesh.h"
#include "Pipeline/PieceSmoothing.h"

#include <string>

namespace ElasticQuad
{
/// Smooths the merged mesh `merged` (built into `mesh`, not oriented yet) on its surface and
/// fills `smoothed` (whose Pieces have their Moved arrays) as SmoothPieces does; `where`
/// prefixes an error.
void SmoothSurfacePieces(MergedMesh& merged, QuadMesh& mesh, const PieceSmoothingOptions& options,
  const PieceSmoothingCallbacks& callbacks, const std::string& where, SmoothedPieces& smoothed);

/// The settings a surface run cannot honour yet: an error ("" if none), and the warnings of
/// the ones it leaves out.
std::string UnsupportedOnSurfaces(
  const PieceSmoothingOptions& options, std::vector<std::string>& warnings);
} // namespace ElasticQuad

#endif
