// The safeguard every move passes (not in the paper): no valid corner becomes invalid, and no
// quad rises above the distortion bound. One vertex at a time for the sweeps that move
// vertices one by one (and the line searches inside a vertex solve); the whole mesh at once
// for a Jacobi sweep, whose neighbours move together.
#ifndef ElasticQuad_Guard_h
#define ElasticQuad_Guard_h

#include "Base/ParallelFor.h"
#include "Elastic/VertexSprings.h"

#include <cstddef>
#include <vector>

namespace ElasticQuad
{
/// True when moving the vertex from `from` to `to` keeps, in every quad at the vertex,
/// (1) every corner with positive area positive, and (2) the quad's Oddy distortion at most
/// max(the worst distortion among the vertex's quads before the move, distortionBound). The
/// triangles at the vertex (springs.Triangles) count as cells with one corner: a triangle
/// with positive area keeps it, and its distortion (TriangleDistortion) joins both sides of (2).
///
/// (2) is not in the paper. Without it, on rough graded meshes (thin cells along a wall) the
/// sweeps drift: the springs trade shape for size a little more every sweep until cells
/// collapse to slivers with a positive but vanishing area, which (1) alone allows. With it the
/// worst cell of the output is never worse than max(worst cell of the input, bound). Bounding
/// by the neighbourhood's worst rather than each quad's own value lets a move improve a bad
/// quad at a moderate cost to a good neighbour, so cells do not pile up at the bound.
bool KeepsQuadsAcceptable(const VertexSprings& springs, const Vector2& from, const Vector2& to,
  double distortionBound);

/// Oddy distortion of quad {P, J, Pi, K} with P at `p`.
double QuadDistortionWithVertexAt(const DiagonalSpringInput& quad, const Vector2& p);

/// The largest distortion among the vertex's quads and triangles with the vertex at `p`.
double WorstDistortionAround(const VertexSprings& springs, const Vector2& p);

/// The largest distortion of the quads' corners at Pi (opposite the vertex), which no move of
/// the vertex changes.
double WorstFixedCorner(const VertexSprings& springs);

/// KeepsQuadsAcceptable for a line search, whose allowed distortion is the same for every
/// trial (max(WorstDistortionAround(from), bound), passed as `allowed`). `*firstQuad` is where
/// the check starts and is set to the quad that rejected the trial; when the move is
/// acceptable and `worstAtTo` is not null, *worstAtTo is the largest quad distortion with the
/// vertex at `to` (worstFixedCorner from WorstFixedCorner).
bool KeepsQuadsWithin(const VertexSprings& springs, double worstFixedCorner, const Vector2& from,
  const Vector2& to, double allowed, std::size_t* firstQuad, double* worstAtTo);

/// The mesh-wide guard of a simultaneous move from `positions` to `next` (the form of
/// KeepsQuadsAcceptable for many vertices at once): every quad or triangle that would lose a
/// valid corner or rise above the bound, or above the worst cell around any of its vertices
/// before the move, has its movable vertices' moves halved a few times, then undone. Returns
/// how many moves were cut back; `next` is changed in place.
Index PullBackSpoilingMoves(const QuadMesh& mesh, const std::vector<Index>& movableList,
  double distortionBound, const ParallelFor& parallelFor, const std::vector<Vector2>& positions,
  std::vector<Vector2>& next);

} // namespace ElasticQuad

#endif
