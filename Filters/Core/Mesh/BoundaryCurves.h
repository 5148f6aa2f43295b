// The mesh boundary as curves: which boundary vertex follows which, and the input's
// boundary polylines between fixed vertices, parametrised by arc length. Boundary sliding
// (Solve/BoundarySliding.h) moves vertices along these polylines.
#ifndef ElasticQuad_BoundaryCurves_h
#define ElasticQuad_BoundaryCurves_h

#include "Mesh/QuadMesh.h"

#include <vector>

namespace ElasticQuad
{
/// For each vertex, the boundary vertex after it and before it going round the boundary with
/// the mesh on the left (quads counter-clockwise): the ends of its one outgoing and its one
/// incoming boundary side. -1 where the vertex has no such side or more than one (interior
/// vertices, and a vertex where two boundary loops touch). Only quad sides are linked: at a
/// triangle's boundary side the link is -1, so the vertices there do not slide.
struct BoundaryLinks
{
  std::vector<Index> Next;
  std::vector<Index> Previous;
};
BoundaryLinks LinkBoundary(const QuadMesh& mesh);

/// The angle in degrees by which the boundary turns at vertex v (0: straight on), from the
/// side arriving at it to the side leaving it; v must have both links.
double TurningAngleDegrees(
  const BoundaryLinks& links, const std::vector<Vector2>& positions, Index v);

/// One boundary polyline between two fixed vertices (its ends), as the input has it.
struct BoundaryCurve
{
  std::vector<Vector2> Points;   ///< in order along the boundary, both ends included
  std::vector<double> ArcLength; ///< at each point, from 0 at the first
  /// The point at arc length s (clamped to the curve), interpolated on its segment; exactly
  /// Points[i] at ArcLength[i].
  Vector2 PointAt(double s) const;
  /// The arc length in [from, to] whose point is nearest to `target` (ties: the smallest).
  double NearestArcLength(const Vector2& target, double from, double to) const;
};
} // namespace ElasticQuad

#endif
