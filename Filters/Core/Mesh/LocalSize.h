// The mesh's own local size, for meshes that come without a size field (gmsh writes none):
// the desired side length at a vertex is taken from the sides it already has.
//
// Mean incident side length alone follows every irregularity of the input (one short side
// makes its two ends "small"), and a smoother that reproduces those sizes preserves the
// irregularity. Averaging the field over a few rings of side neighbours keeps the grading
// of the mesh (a size that changes over many cells) while removing the cell-to-cell noise.
#ifndef ElasticQuad_LocalSize_h
#define ElasticQuad_LocalSize_h

#include "Mesh/QuadMesh.h"

#include <vector>

namespace ElasticQuad
{
/// Per vertex, the mean length of its sides (0 for a vertex no quad uses).
std::vector<double> MeanIncidentSideLength(
  const QuadMesh& mesh, const std::vector<Vector2>& positions);
/// The same for a mesh on a surface, with the side lengths in space.
std::vector<double> MeanIncidentSideLength(
  const QuadMesh& mesh, const std::vector<Vector3>& points);

/// `rings` passes of: each used vertex takes the mean of its own value and its side
/// neighbours' values (all from the previous pass). A constant field stays constant; unused
/// vertices keep their value. Deterministic (Jacobi passes, neighbours in index order).
std::vector<double> SmoothOverRings(const QuadMesh& mesh, std::vector<double> values, int rings);

/// MeanIncidentSideLength smoothed over `rings` rings: the default size field of a bare mesh.
std::vector<double> MeshLocalSize(
  const QuadMesh& mesh, const std::vector<Vector2>& positions, int rings);
std::vector<double> MeshLocalSize(
  const QuadMesh& mesh, const std::vector<Vector3>& points, int rings);
} // namespace ElasticQuad

#endif
