// The checks and the features of a quad mesh on a curved surface: degenerate cells, and the
// feature curves, made of the edges whose two cells meet at more than a feature angle.
//
// A cell's normal is, for a quad, the cross product of its diagonals (half the sum of its four
// corner cross products: the same for any first corner, the plane's normal for a planar
// quad), for a triangle the cross product of two sides.
#ifndef ElasticQuad_SurfaceFeatures_h
#define ElasticQuad_SurfaceFeatures_h

#include "Mesh/QuadMesh.h"

#include <cstdint>
#include <string>
#include <vector>

namespace ElasticQuad
{
Vector3 QuadNormal(const std::vector<Vector3>& points, const Quad& quad);
Vector3 TriangleNormal(const std::vector<Vector3>& points, const Triangle& triangle);

/// "" or a message naming the first cell (quads first, then triangles) with no area: a
/// triangle, or one of the four triangles from a quad's sides to its centroid (the surface's
/// own representation of the quad, Mesh/ReferenceSurface.h), with an area at most 1e-12 of
/// its longest side squared (two corners at one point, a quad folded flat onto a line).
std::string DegenerateCellError(const std::vector<Vector3>& points, const QuadMesh& mesh);

/// What a vertex is to the feature curves.
enum class FeatureKind : std::uint8_t
{
  None = 0,   ///< on no feature edge
  Curve = 1,  ///< inside a feature curve: exactly two feature edges, not on the boundary
  Corner = 2, ///< where a curve ends, or three or more feature edges meet, or one meets the boundary
};

struct SurfaceFeatures
{
  /// The feature edges (a < b, ascending): edges of two cells whose normals (of consistently
  /// oriented cells) make an angle above the feature angle.
  std::vector<std::pair<Index, Index>> Edges;
  std::vector<FeatureKind> Kind; ///< per vertex
};

/// The features of a consistently oriented mesh at `points` for `featureAngle` degrees.
SurfaceFeatures FindSurfaceFeatures(
  const std::vector<Vector3>& points, const QuadMesh& mesh, double featureAngle);
} // namespace ElasticQuad

#endif
