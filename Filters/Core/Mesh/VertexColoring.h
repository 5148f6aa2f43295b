// Which vertices a sweep may move and in which groups they can move at once: the mask of
// interior, unpinned vertices and the greedy colouring whose classes the coloured sweeps,
// the untangling stage and the ranks of a distributed run all walk. Topology only.
#ifndef ElasticQuad_VertexColoring_h
#define ElasticQuad_VertexColoring_h

#include "Mesh/QuadMesh.h"

#include <cstdint>
#include <vector>

namespace ElasticQuad
{
/// The vertices a smoother may move: used, interior (not on the boundary) and not pinned.
std::vector<std::uint8_t> MovableVertices(
  const QuadMesh& mesh, const std::vector<std::uint8_t>& pinned);

/// A colour per movable vertex (-1 for the others) such that two movable vertices of one quad
/// or triangle never share a colour: greedy, in vertex order, so it depends only on the mesh.
std::vector<int> ColorMovableVertices(const QuadMesh& mesh, const std::vector<std::uint8_t>& movable);

/// A colour per movable vertex (-1 for the others) such that two movable vertices of one colour
/// are never within two sides of each other (nor corners of one quad or triangle): neither
/// reads the other's position nor a neighbour's that the other's move changes, so the final
/// shape phase (Solve/ShapePhase.h), whose attempts read that far, can move a whole class at
/// once. Greedy, in vertex order, so it depends only on the mesh.
std::vector<int> ColorMovableVerticesAtDistanceTwo(
  const QuadMesh& mesh, const std::vector<std::uint8_t>& movable);

/// The vertices of each colour of `color` (ColorMovableVertices' result), ascending, each
/// class allocated to its exact size (the classes live all run).
std::vector<std::vector<Index>> GroupByColor(const std::vector<int>& color);
} // namespace ElasticQuad

#endif
