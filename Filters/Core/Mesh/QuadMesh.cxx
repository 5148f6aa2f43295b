#include "Mesh/QuadMesh.h"

#include <algorithm>

namespace ElasticQuad
{
namespace
{
// Calls visit(w, count) for each side neighbour w of v, ascending, with the number of v's
// cells that use the side v-w (1 on the boundary): each quad or triangle at v names its two
// sides at v.
// `around` is scratch space, kept by the caller so it is allocated once.
template <typename Visit>
void ForEachSideNeighbour(const QuadMesh& mesh, Index v, std::vector<Index>& around, Visit&& visit)
{
  around.clear();
  for (Index n = mesh.VertexQuadOffsets[v]; n < mesh.VertexQuadOffsets[v + 1]; ++n)
  {
    const Quad& quad = mesh.Quads[mesh.VertexQuads[n]];
    const int corner = mesh.VertexQuadCorners[n];
    around.push_back(quad[(corner + 1) % 4]);
    around.push_back(quad[(corner + 3) % 4]);
  }
  for (Index n = mesh.VertexTriangleOffsets[v]; n < mesh.VertexTriangleOffsets[v + 1]; ++n)
  {
    const Triangle& triangle = mesh.Triangles[mesh.VertexTriangles[n]];
    const int corner = mesh.VertexTriangleCorners[n];
    around.push_back(triangle[(corner + 1) % 3]);
    around.push_back(triangle[(corner + 2) % 3]);
  }
  std::sort(around.begin(), around.end());
  for (std::size_t n = 0; n < around.size();)
  {
    std::size_t end = n;
    while (end < around.size() && around[end] == around[n])
    {
      ++end;
    }
    visit(around[n], end - n);
    n = end;
  }
}

// The cells' ids as a cell name: quads first, then triangles (BuildQuadMesh's numbering).
template <std::size_t N>
std::string CheckCells(Index numberOfPoints, const std::vector<std::array<Index, N>>& cells,
  std::size_t firstId, const char* kind)
{
  for (std::size_t c = 0; c < cells.size(); ++c)
  {
    const std::array<Index, N>& cell = cells[c];
    const std::int64_t id = static_cast<std::int64_t>(firstId + c);
    for (std::size_t i = 0; i < N; ++i)
    {
      if (cell[i] < 0 || cell[i] >= numberOfPoints)
      {
        return MissingPointMessage(id, cell[i]);
      }
      for (std::size_t k = 0; k < i; ++k)
      {
        if (cell[k] == cell[i])
        {
          return "cell " + std::to_string(id) + " uses point " + std::to_string(cell[i]) +
            " twice (a degenerate " + kind + ")";
        }
      }
    }
  }
  return {};
}

// Vertex -> (cell, corner) by counting sort, filled straight into the CSR arrays (ordered by
// cell, then corner). Nothing here needs a work list of its own: this runs beside the whole
// input, before smoothing, and sets the filter's peak memory if it allocates much.
template <std::size_t N>
void BuildVertexCells(Index numberOfPoints, const std::vector<std::array<Index, N>>& cells,
  std::vector<Index>& offsets, std::vector<Index>& vertexCells,
  std::vector<std::uint8_t>& corners)
{
  offsets.assign(numberOfPoints + 1, 0);
  for (const std::array<Index, N>& cell : cells)
  {
    for (const Index v : cell)
    {
      ++offsets[v + 1];
    }
  }
  for (Index v = 0; v < numberOfPoints; ++v)
  {
    offsets[v + 1] += offsets[v];
  }
  vertexCells.resize(N * cells.size());
  corners.resize(N * cells.size());
  std::vector<Index> next(offsets.begin(), offsets.end() - 1);
  const Index count = static_cast<Index>(cells.size());
  for (Index c = 0; c < count; ++c)
  {
    for (std::size_t i = 0; i < N; ++i)
    {
      const Index slot = next[cells[c][i]]++;
      vertexCells[slot] = c;
      corners[slot] = static_cast<std::uint8_t>(i);
    }
  }
}
} // namespace

std::vector<std::uint8_t> TriangleVertices(const QuadMesh& mesh)
{
  std::vector<std::uint8_t> onTriangle(mesh.NumberOfPoints, 0);
  for (const Triangle& triangle : mesh.Triangles)
  {
    for (const Index v : triangle)
    {
      onTriangle[v] = 1;
    }
  }
  return onTriangle;
}

std::string MissingPointMessage(std::int64_t cell, std::int64_t point)
{
  return "cell " + std::to_string(cell) + " refers to point " + std::to_string(point) +
    ", which does not exist";
}

QuadMeshOrError BuildQuadMesh(
  Index numberOfPoints, std::vector<Quad> quads, std::vector<Triangle> triangles)
{
  QuadMeshOrError result;
  QuadMesh& mesh = result.Mesh;
  if (quads.size() + triangles.size() > static_cast<std::size_t>(MaximumQuads))
  {
    result.Error = "the mesh has " + std::to_string(quads.size() + triangles.size()) +
      " cells; at most " + std::to_string(MaximumQuads) + " are supported (32-bit indices)";
    return result;
  }
  result.Error = CheckCells(numberOfPoints, quads, 0, "quad");
  if (result.Error.empty())
  {
    result.Error = CheckCells(numberOfPoints, triangles, quads.size(), "triangle");
  }
  if (!result.Error.empty())
  {
    return result;
  }
  mesh.NumberOfPoints = numberOfPoints;
  mesh.Quads = std::move(quads);
  mesh.Triangles = std::move(triangles);
  BuildVertexCells(numberOfPoints, mesh.Quads, mesh.VertexQuadOffsets, mesh.VertexQuads,
    mesh.VertexQuadCorners);
  BuildVertexCells(numberOfPoints, mesh.Triangles, mesh.VertexTriangleOffsets,
    mesh.VertexTriangles, mesh.VertexTriangleCorners);

  // Side neighbours, found per vertex from its quads, so no global edge list is built. Two
  // passes, counting (with the checks and boundary flags) then filling, give the arrays
  // their exact size.
  mesh.OnBoundary.assign(numberOfPoints, 0);
  mesh.NeighbourOffsets.assign(numberOfPoints + 1, 0);
  std::vector<Index> around;
  for (Index v = 0; v < numberOfPoints; ++v)
  {
    Index unique = 0;
    ForEachSideNeighbour(mesh, v, around, [&](Index w, std::size_t count) {
      // Reported at its lower end, so the first edge reported is the smallest pair.
      if (count > 2 && v < w && result.Error.empty())
      {
        result.Error = "the edge between points " + std::to_string(v) + " and " +
          std::to_string(w) + " is shared by " + std::to_string(count) +
          " " +
          (mesh.Triangles.empty() ? "quads" : "cells") + " (at most 2 allowed)";
      }
      mesh.OnBoundary[v] |= count == 1 ? 1 : 0;
      ++unique;
    });
    if (!result.Error.empty())
    {
      return result;
    }
    mesh.NeighbourOffsets[v + 1] = mesh.NeighbourOffsets[v] + unique;
  }
  mesh.Neighbours.resize(mesh.NeighbourOffsets[numberOfPoints]);
  for (Index v = 0; v < numberOfPoints; ++v)
  {
    Index slot = mesh.NeighbourOffsets[v];
    ForEachSideNeighbour(
      mesh, v, around, [&](Index w, std::size_t) { mesh.Neighbours[slot++] = w; });
  }
  return result;
}
} // namespace ElasticQuad
