#include "Mesh/Orientation.h"

#include <array>
#include <string>

namespace ElasticQuad
{
namespace
{
template <std::size_t N>
bool WalksForward(const std::array<Index, N>& cell, Index from, Index to)
{
  for (std::size_t i = 0; i < N; ++i)
  {
    if (cell[i] == from && cell[(i + 1) % N] == to)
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

// Reverses cell c of N corners by swapping its corners 1 and N - 1 ({a, b, c, d} ->
// {a, d, c, b}, {a, b, c} -> {a, c, b}), and the corner numbers those two vertices are listed
// with in the vertex -> cell lists.
template <std::size_t N>
void FlipCell(std::array<Index, N>& cell, Index c, const std::vector<Index>& offsets,
  const std::vector<Index>& vertexCells, std::vector<std::uint8_t>& corners)
{
  for (const std::size_t corner : { std::size_t(1), N - 1 })
  {
    const Index v = cell[corner];
    for (Index n = offsets[v]; n < offsets[v + 1]; ++n)
    {
      if (vertexCells[n] == c)
      {
        corners[n] = static_cast<std::uint8_t>(N - corner);
      }
    }
  }
  std::swap(cell[1], cell[N - 1]);
}

void Flip(QuadMesh& mesh, Index q)
{
  FlipCell(mesh.Quads[q], q, mesh.VertexQuadOffsets, mesh.VertexQuads, mesh.VertexQuadCorners);
}

void FlipTriangle(QuadMesh& mesh, Index t)
{
  FlipCell(mesh.Triangles[t], t, mesh.VertexTriangleOffsets, mesh.VertexTriangles,
    mesh.VertexTriangleCorners);
}

// How the cell across side a-b of triangle t walks it: +1 from a to b, -1 from b to a, 0
// for no cell (the boundary) or, with onlyOriented, none whose orientation is settled. The
// cell is named in `across` (quads first, then triangles).
int WalkAcross(const QuadMesh& mesh, Index t, Index a, Index b,
  const std::vector<std::uint8_t>* onlyOriented, Index& across)
{
  for (Index n = mesh.VertexQuadOffsets[a]; n < mesh.VertexQuadOffsets[a + 1]; ++n)
  {
    const Quad& quad = mesh.Quads[mesh.VertexQuads[n]];
    if (WalksForward(quad, a, b) || WalksForward(quad, b, a))
    {
      across = mesh.VertexQuads[n];
      return WalksForward(quad, a, b) ? 1 : -1;
    }
  }
  for (Index n = mesh.VertexTriangleOffsets[a]; n < mesh.VertexTriangleOffsets[a + 1]; ++n)
  {
    const Index other = mesh.VertexTriangles[n];
    const Triangle& triangle = mesh.Triangles[other];
    if (other != t && (onlyOriented == nullptr || (*onlyOriented)[other]) &&
      (WalksForward(triangle, a, b) || WalksForward(triangle, b, a)))
    {
      across = static_cast<Index>(mesh.Quads.size()) + other;
      return WalksForward(triangle, a, b) ? 1 : -1;
    }
  }
  return 0;
}

// Orients the triangles after the quads: each like an oriented neighbour across a side
// (breadth-first from the ones beside quads), and a piece of triangles that touches no quad
// by its first triangle's own area (on a surface, `positions` null: as the input has it).
// Returns the number flipped, or sets `error`.
Index OrientTriangles(QuadMesh& mesh, const std::vector<Vector2>* positions, std::string& error)
{
  const Index numberOfTriangles = static_cast<Index>(mesh.Triangles.size());
  std::vector<std::uint8_t> oriented(numberOfTriangles, 0);
  Index flipped = 0;
  std::vector<Index> queue;
  // Orients t against the first settled cell across one of its sides; true if there was one.
  const auto orientFromNeighbours = [&](Index t) {
    for (int i = 0; i < 3; ++i)
    {
      const Index a = mesh.Triangles[t][i];
      const Index b = mesh.Triangles[t][(i + 1) % 3];
      Index across = -1;
      // t walks a -> b; a consistently oriented neighbour walks b -> a.
      if (WalkAcross(mesh, t, a, b, &oriented, across) > 0)
      {
        FlipTriangle(mesh, t);
        ++flipped;
        return true;
      }
      if (across >= 0)
      {
        return true;
      }
    }
    return false;
  };
  for (Index seed = -1;;)
  {
    for (Index t = 0; t < numberOfTriangles; ++t)
    {
      if (!oriented[t] && orientFromNeighbours(t))
      {
        oriented[t] = 1;
        queue.push_back(t);
      }
    }
    for (std::size_t head = 0; head < queue.size(); ++head)
    {
      for (const Index v : mesh.Triangles[queue[head]])
      {
        for (Index n = mesh.VertexTriangleOffsets[v]; n < mesh.VertexTriangleOffsets[v + 1]; ++n)
        {
          const Index other = mesh.VertexTriangles[n];
          if (!oriented[other] && orientFromNeighbours(other))
          {
            oriented[other] = 1;
            queue.push_back(other);
          }
        }
      }
    }
    queue.clear();
    while (++seed < numberOfTriangles && oriented[seed])
    {
    }
    if (seed >= numberOfTriangles)
    {
      break;
    }
    if (positions)
    {
      const std::array<Vector2, 3> corners = TriangleCorners(*positions, mesh.Triangles[seed]);
      if (Cross(corners[1] - corners[0], corners[2] - corners[0]) < 0.0)
      {
        FlipTriangle(mesh, seed);
        ++flipped;
      }
    }
    oriented[seed] = 1;
    queue.push_back(seed);
  }
  for (Index t = 0; t < numberOfTriangles && error.empty(); ++t)
  {
    for (int i = 0; i < 3; ++i)
    {
      Index across = -1;
      if (WalkAcross(mesh, t, mesh.Triangles[t][i], mesh.Triangles[t][(i + 1) % 3], nullptr,
            across) > 0)
      {
        error = "cells " + std::to_string(across) + " and " +
          std::to_string(static_cast<Index>(mesh.Quads.size()) + t) +
          " cannot be oriented consistently (the mesh is not orientable)";
        break;
      }
    }
  }
  return flipped;
}

// Both forms of OrientQuadsCounterClockwise: with `positions`, each piece ends with a
// positive total area; without (a surface), with the orientation most of its quads had.
OrientationResult OrientCells(QuadMesh& mesh, const std::vector<Vector2>* positions)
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
    bool turnPiece = false;
    if (positions)
    {
      double area = 0.0;
      for (const Index q : piece)
      {
        area += SignedDoubleArea(QuadCorners(*positions, mesh.Quads[q]));
      }
      turnPiece = area < 0.0;
    }
    else
    {
      std::size_t turned = 0;
      for (const Index q : piece)
      {
        turned += flipped[q];
      }
      turnPiece = 2 * turned > piece.size();
    }
    if (turnPiece)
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
  result.FlippedTriangles = OrientTriangles(mesh, positions, result.Error);
  return result;
}
} // namespace

OrientationResult OrientQuadsCounterClockwise(QuadMesh& mesh, const std::vector<Vector2>& positions)
{
  return OrientCells(mesh, &positions);
}

OrientationResult OrientSurfaceCells(QuadMesh& mesh)
{
  return OrientCells(mesh, nullptr);
}
} // namespace ElasticQuad
