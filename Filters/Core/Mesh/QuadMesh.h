// Quad mesh topology in flat arrays (CSR adjacency), built once and read by every sweep. A
// quad-dominant mesh also has triangles; their sides count as sides, so neighbours, edges and
// the boundary are those of all the cells.
#ifndef ElasticQuad_QuadMesh_h
#define ElasticQuad_QuadMesh_h

#include "Base/Geometry.h"

#include <string>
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

  std::vector<Triangle> Triangles;
  /// Vertex v's incident triangles in the same CSR form, with v's corner (0-2).
  std::vector<Index> VertexTriangleOffsets;
  std::vector<Index> VertexTriangles;
  std::vector<std::uint8_t> VertexTriangleCorners;

  /// Vertex v's side neighbours (unique, ascending) in the same CSR form. Each edge is listed
  /// at both its ends; there is no separate edge list (ForEachEdge walks this one).
  std::vector<Index> NeighbourOffsets;
  std::vector<Index> Neighbours;

  /// 1 for a vertex on an edge used by exactly one cell (quad or triangle).
  std::vector<std::uint8_t> OnBoundary;

  Index NumberOfQuadsAt(Index v) const { return VertexQuadOffsets[v + 1] - VertexQuadOffsets[v]; }
  Index NumberOfNeighboursOf(Index v) const { return NeighbourOffsets[v + 1] - NeighbourOffsets[v]; }
  Index NumberOfTrianglesAt(Index v) const
  {
    return VertexTriangleOffsets[v + 1] - VertexTriangleOffsets[v];
  }
  /// True when some quad or triangle uses the vertex.
  bool IsUsed(Index v) const { return NumberOfQuadsAt(v) > 0 || NumberOfTrianglesAt(v) > 0; }
  std::size_t NumberOfEdges() const { return this->Neighbours.size() / 2; }
};

/// Calls edge(a, b) once for each unique edge, a < b, in ascending (a, b) order.
template <typename EdgeFunction>
void ForEachEdge(const QuadMesh& mesh, EdgeFunction&& edge)
{
  for (Index a = 0; a < mesh.NumberOfPoints; ++a)
  {
    for (Index n = mesh.NeighbourOffsets[a]; n < mesh.NeighbourOffsets[a + 1]; ++n)
    {
      if (mesh.Neighbours[n] > a)
      {
        edge(a, mesh.Neighbours[n]);
      }
    }
  }
}

/// The mesh, or a message saying why the cells do not form a valid mesh (an index out of
/// range, a cell naming a vertex twice, an edge shared by more than two cells). Cell numbers
/// in messages count the quads first, then the triangles.
struct QuadMeshOrError
{
  QuadMesh Mesh;
  std::string Error;
};
QuadMeshOrError BuildQuadMesh(
  Index numberOfPoints, std::vector<Quad> quads, std::vector<Triangle> triangles = {});

/// The most cells BuildQuadMesh accepts: each adds up to 8 entries to Neighbours (4 sides,
/// each listed at both ends), which must stay within an Index.
inline constexpr Index MaximumQuads = MaximumIndex / 8;

/// 1 for each vertex that some triangle uses: the methods and phases that know only quads
/// (the baselines, untangling, the shape phase, boundary sliding) leave these vertices where
/// they are.
std::vector<std::uint8_t> TriangleVertices(const QuadMesh& mesh);

/// BuildQuadMesh's message for a cell naming a point that does not exist; 64-bit so a caller
/// can report an id that an Index cannot hold.
std::string MissingPointMessage(std::int64_t cell, std::int64_t point);
} // namespace ElasticQuad

#endif
