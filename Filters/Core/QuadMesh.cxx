#include "QuadMesh.h"

#include <algorithm>

namespace ElasticQuad
{
namespace
{
// Counting sort of (key, value) pairs into CSR offsets and values: O(n), deterministic.
template <typename Value>
void BuildCompressedRows(Index numberOfKeys, const std::vector<std::pair<Index, Value>>& pairs,
  std::vector<Index>& offsets, std::vector<Value>& values)
{
  offsets.assign(numberOfKeys + 1, 0);
  for (const auto& pair : pairs)
  {
    ++offsets[pair.first + 1];
  }
  for (Index key = 0; key < numberOfKeys; ++key)
  {
    offsets[key + 1] += offsets[key];
  }
  values.resize(pairs.size());
  std::vector<Index> next(offsets.begin(), offsets.end() - 1);
  for (const auto& pair : pairs)
  {
    values[next[pair.first]++] = pair.second;
  }
}
} // namespace

QuadMeshOrError BuildQuadMesh(Index numberOfPoints, std::vector<Quad> quads)
{
  QuadMeshOrError result;
  QuadMesh& mesh = result.Mesh;
  const Index numberOfQuads = static_cast<Index>(quads.size());
  for (Index q = 0; q < numberOfQuads; ++q)
  {
    const Quad& quad = quads[q];
    for (int i = 0; i < 4; ++i)
    {
      if (quad[i] < 0 || quad[i] >= numberOfPoints)
      {
        result.Error = "cell " + std::to_string(q) + " refers to point " +
          std::to_string(quad[i]) + ", which does not exist";
        return result;
      }
      for (int k = 0; k < i; ++k)
      {
        if (quad[k] == quad[i])
        {
          result.Error = "cell " + std::to_string(q) + " uses point " + std::to_string(quad[i]) +
            " twice (a degenerate quad)";
          return result;
        }
      }
    }
  }
  mesh.NumberOfPoints = numberOfPoints;
  mesh.Quads = std::move(quads);

  // Vertex -> (quad, corner).
  std::vector<std::pair<Index, Index>> vertexQuad;
  vertexQuad.reserve(4 * numberOfQuads);
  for (Index q = 0; q < numberOfQuads; ++q)
  {
    for (int i = 0; i < 4; ++i)
    {
      vertexQuad.emplace_back(mesh.Quads[q][i], 4 * q + i);
    }
  }
  std::vector<Index> quadCorners;
  BuildCompressedRows(numberOfPoints, vertexQuad, mesh.VertexQuadOffsets, quadCorners);
  mesh.VertexQuads.resize(quadCorners.size());
  mesh.VertexQuadCorners.resize(quadCorners.size());
  for (std::size_t n = 0; n < quadCorners.size(); ++n)
  {
    mesh.VertexQuads[n] = quadCorners[n] / 4;
    mesh.VertexQuadCorners[n] = static_cast<std::uint8_t>(quadCorners[n] % 4);
  }

  // Edges, each as (smaller, larger), with the number of quads using it.
  std::vector<std::pair<Index, Index>> halfEdges;
  halfEdges.reserve(4 * numberOfQuads);
  for (const Quad& quad : mesh.Quads)
  {
    for (int i = 0; i < 4; ++i)
    {
      const Index a = quad[i];
      const Index b = quad[(i + 1) % 4];
      halfEdges.emplace_back(std::min(a, b), std::max(a, b));
    }
  }
  std::sort(halfEdges.begin(), halfEdges.end());
  for (std::size_t n = 0; n < halfEdges.size();)
  {
    std::size_t end = n;
    while (end < halfEdges.size() && halfEdges[end] == halfEdges[n])
    {
      ++end;
    }
    const std::size_t count = end - n;
    if (count > 2)
    {
      result.Error = "the edge between points " + std::to_string(halfEdges[n].first) + " and " +
        std::to_string(halfEdges[n].second) + " is shared by " + std::to_string(count) +
        " quads (at most 2 allowed)";
      return result;
    }
    mesh.Edges.push_back(halfEdges[n]);
    mesh.EdgeQuadCounts.push_back(static_cast<std::uint8_t>(count));
    n = end;
  }

  // Vertex -> side neighbours (ascending, since the edges are sorted) and boundary flags.
  std::vector<std::pair<Index, Index>> vertexNeighbour;
  vertexNeighbour.reserve(2 * mesh.Edges.size());
  mesh.OnBoundary.assign(numberOfPoints, 0);
  for (std::size_t e = 0; e < mesh.Edges.size(); ++e)
  {
    const auto& edge = mesh.Edges[e];
    vertexNeighbour.emplace_back(edge.first, edge.second);
    vertexNeighbour.emplace_back(edge.second, edge.first);
    if (mesh.EdgeQuadCounts[e] == 1)
    {
      mesh.OnBoundary[edge.first] = 1;
      mesh.OnBoundary[edge.second] = 1;
    }
  }
  BuildCompressedRows(numberOfPoints, vertexNeighbour, mesh.NeighbourOffsets, mesh.Neighbours);
  for (Index v = 0; v < numberOfPoints; ++v)
  {
    std::sort(mesh.Neighbours.begin() + mesh.NeighbourOffsets[v],
      mesh.Neighbours.begin() + mesh.NeighbourOffsets[v + 1]);
  }
  return result;
}
} // namespace ElasticQuad
