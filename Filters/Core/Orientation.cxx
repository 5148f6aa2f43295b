#include "Orientation.h"

#include <algorithm>
#include <tuple>

namespace ElasticQuad
{
OrientationResult OrientQuadsCounterClockwise(
  std::vector<Quad>& quads, const std::vector<Vector2>& positions)
{
  OrientationResult result;
  const Index numberOfQuads = static_cast<Index>(quads.size());
  // Undirected edge -> the quads using it, found by sorting (smaller, larger, quad).
  std::vector<std::tuple<Index, Index, Index>> edgeQuads;
  edgeQuads.reserve(4 * numberOfQuads);
  for (Index q = 0; q < numberOfQuads; ++q)
  {
    for (int i = 0; i < 4; ++i)
    {
      const Index a = quads[q][i];
      const Index b = quads[q][(i + 1) % 4];
      edgeQuads.emplace_back(std::min(a, b), std::max(a, b), q);
    }
  }
  std::sort(edgeQuads.begin(), edgeQuads.end());
  // Quad adjacency through shared edges.
  std::vector<std::vector<std::pair<Index, std::pair<Index, Index>>>> adjacent(numberOfQuads);
  for (std::size_t n = 0; n + 1 < edgeQuads.size(); ++n)
  {
    const auto& [a, b, q] = edgeQuads[n];
    const auto& [a2, b2, q2] = edgeQuads[n + 1];
    if (a == a2 && b == b2 && q != q2)
    {
      adjacent[q].push_back({ q2, { a, b } });
      adjacent[q2].push_back({ q, { a, b } });
    }
  }
  auto walksForward = [&](Index q, Index from, Index to) {
    for (int i = 0; i < 4; ++i)
    {
      if (quads[q][i] == from && quads[q][(i + 1) % 4] == to)
      {
        return true;
      }
    }
    return false;
  };
  auto flip = [&](Index q) { std::swap(quads[q][1], quads[q][3]); };

  std::vector<std::uint8_t> visited(numberOfQuads, 0);
  std::vector<Index> piece;
  std::vector<std::uint8_t> flipped(numberOfQuads, 0);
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
      for (const auto& [other, edge] : adjacent[q])
      {
        const bool sameDirection = walksForward(q, edge.first, edge.second) ==
          walksForward(other, edge.first, edge.second);
        if (!visited[other])
        {
          if (sameDirection)
          {
            flip(other);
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
      area += SignedDoubleArea(QuadCorners(positions, quads[q]));
    }
    if (area < 0.0)
    {
      for (const Index q : piece)
      {
        flip(q);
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
