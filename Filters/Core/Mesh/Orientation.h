// Making every quad counter-clockwise before smoothing.
//
// Flipping each clockwise cell on its own would "repair" a genuinely inverted cell of a
// tangled mesh into a cell that disagrees with its neighbours. Instead, cells are oriented
// consistently through their shared edges (a shared edge is walked in opposite directions by
// its two quads), and then each connected piece is turned so that its total signed area is
// positive. An inverted cell that agrees with its neighbours stays inverted. The triangles of a
// quad-dominant mesh follow: each like an oriented neighbour across a side, and a piece of
// triangles that touches no quad by its first triangle's own area.
#ifndef ElasticQuad_Orientation_h
#define ElasticQuad_Orientation_h

#include "Base/Geometry.h"
#include "Mesh/QuadMesh.h"

#include <string>
#include <vector>

namespace ElasticQuad
{
struct OrientationResult
{
  Index FlippedQuads = 0;
  Index FlippedTriangles = 0;
  std::string Error; ///< set when the quads cannot be oriented consistently
};

/// Reorders the vertices of the mesh's quads in place ({a, b, c, d} -> {a, d, c, b}) where
/// needed and keeps VertexQuadCorners in step, so the mesh stays what BuildQuadMesh would
/// build from the reoriented quads (the other arrays do not depend on the order); the same for
/// the triangles ({a, b, c} -> {a, c, b}). Quads that
/// share an edge are found through the mesh's vertex -> quad lists: no second edge list, which
/// set the filter's peak memory when this step sorted one of its own (BENCHMARKS.md, memory).
/// On error the mesh is left partly reoriented; callers discard it.
OrientationResult OrientQuadsCounterClockwise(
  QuadMesh& mesh, const std::vector<Vector2>& positions);
/// The same for a mesh on a curved surface, which has no plane to be counter-clockwise in:
/// the cells are oriented consistently through their shared edges as above, and each
/// connected piece keeps the orientation most of its input quads had (a piece of triangles
/// alone: its first triangle's). A non-orientable surface (a Moebius strip) is an error.
OrientationResult OrientSurfaceCells(QuadMesh& mesh);
} // namespace ElasticQuad

#endif
