#include "Mesh/Orientation.h"

#include <string>

namespace ElasticQuad
{
namespace
{
bool WalksForward(const Quad& quad, Index from, Index to)
{
  for (int i = 0; i < 4; ++i)
  {
    if (quad[i] == from && quad[(i + 1) % 4] == to)
    {
      return true;
    }
  }
  return false;
}

// The other quad with the side a-b of quad q (either direction), or -1 on the boundary: the
// quads around `a` are few (its valence), and BuildQuadMesh allows at most two per edge. A
// quad with a and b as opposite corners does not share the side.
Index QuadAcross(const QuadMesh& mesh, Index q, Index a, Index b)
{
  for (Index n = mesh.VertexQuadOffsets[a]; n < mesh.VertexQuadOffsets[a + 1]; ++n)
  {
    const Index other = mesh.VertexQuads[n];
    const Quad& quad = mesh.Quads[other];
    if (other != q && (WalksForward(quad, a, b) || WalksForward(quad, b, a)))
    {
      return other;
    }
  }
  return -1;
}

// Swaps corners 1 and 3 of quad q, and the corner numbers its vertices 1 and 3 are listed
// with in the vertex -> quad lists.
void Flip(QuadMesh& mesh, Index q)
{
  Quad& quad = mesh.Quads[q];
  for (const int corner : { 1, 3 })
  {
    const Index v = quad[corner];
    for (Index n = mesh.VertexQuadOffsets[v]; n < mesh.VertexQuadOffsets[v + 1]; ++n)
    {
      if (mesh.VertexQuads[n] == q)
      {
        mesh.VertexQuadCorners[n] = static_cast<std::uint8_t>(4 - corner);
      }
    }
  }
  std::swap(quad[1], quad[3]);
}
} // namespace

OrientationResult OrientQuadsCounterClockwise(QuadMesh& mesh, const std::vector<Vector2>& positions)
{
  OrientationResult result;
  const Index numberOfQuads = static_cast<Index>(mesh.Quads.size());
  std::vector<std::uint8_t> visited(numberOfQuads, 0);
  std::vector<std::uint8_t> flipped(numberOfQuads, 0);
  std::vector<Index> piece;
  for (Index seed = 0; seed < numberOfQuads; ++seed)
  {
    if (visited[seed])
    {
      continue;
    }
    // Breadth-first over one connected piece, orienting each quad like the one it came from.
    piece.assign(1, seed);
    visited[seed] = 1;
    for (std::size_t head = 0; head < piece.size(); ++head)
    {
      const Index q = piece[head];
      for (int i = 0; i < 4; ++i)
      {
        const Index a = mesh.Quads[q][i];
        const Index b = mesh.Quads[q][(i + 1) % 4];
        const Index other = QuadAcross(mesh, q, a, b);
        if (other < 0)
        {
          continue;
        }
        // q walks a -> b; a consistently oriented neighbour walks b -> a.
        const bool sameDirection = WalksForward(mesh.Quads[other], a, b);
        if (!visited[other])
        {
          if (sameDirection)
          {
            Flip(mesh, other);
            flipped[other] ^= 1;
          }
          visited[other] = 1;
          piece.push_back(other);
        }
        else if (sameDirection)
        {
          result.Error = "cells " + std::to_string(q) + " and " + std::to_string(other) +
            " cannot be oriented consistently (the mesh is not orientable)";
          return result;
        }
      }
    }
    double area = 0.0;
    for (const Index q : piece)
    {
      area += SignedDoubleArea(QuadCorners(positions, mesh.Quads[q]));
    }
    if (area < 0.0)
    {
      for (const Index q : piece)
      {
        Flip(mesh, q);
        flipped[q] ^= 1;
      }
    }
  }
  for (const std::uint8_t f : flipped)
  {
    result.FlippedQuads += f;
  }
  return result;
}
} // namespace ElasticQuad
