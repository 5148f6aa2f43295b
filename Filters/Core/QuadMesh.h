// Quad mesh topology in flat arrays (CSR adjacency), built once and read by every sweep.
#ifndef ElasticQuad_QuadMesh_h
#define ElasticQuad_QuadMesh_h

#include "Geometry.h"

#include <string>
#include <utility>
#include <vector>

namespace ElasticQuad
{
struct QuadMesh
{
  Index NumberOfPoints = 0;
  std::vector<Quad> Quads;

  /// Vertex v's incident quads are VertexQuads[VertexQuadOffsets[v] .. VertexQuadOffsets[v+1]),
  /// each with the corner (0-3) at which v stands.
  std::vector<Index> VertexQuadOffsets;
  std::vector<Index> VertexQuads;
  std::vector<std::uint8_t> VertexQuadCorners;

  /// Vertex v's side neighbours (unique, ascending) in the same CSR form.
  std::vector<Index> NeighbourOffsets;
  std::vector<Index> Neighbours;

  /// Unique edges (first < second) and how many quads use each (1 = boundary).
  std::vector<std::pair<Index, Index>> Edges;
  std::vector<std::uint8_t> EdgeQuadCounts;

  /// 1 for a vertex on an edge used by exactly one quad.
  std::vector<std::uint8_t> OnBoundary;

  Index NumberOfQuadsAt(Index v) const { return VertexQuadOffsets[v + 1] - VertexQuadOffsets[v]; }
  Index NumberOfNeighboursOf(Index v) const { return NeighbourOffsets[v + 1] - NeighbourOffsets[v]; }
  /// True when some quad uses the vertex.
  bool IsUsed(Index v) const { return NumberOfQuadsAt(v) > 0; }
};

/// The mesh, or a message saying why the quads do not form a valid quad mesh (an index out
/// of range, a quad naming a vertex twice, an edge shared by more than two quads).
struct QuadMeshOrError
{
  QuadMesh Mesh;
  std::string Error;
};
QuadMeshOrError BuildQuadMesh(Index numberOfPoints, std::vector<Quad> quads);
} // namespace ElasticQuad

#endif
