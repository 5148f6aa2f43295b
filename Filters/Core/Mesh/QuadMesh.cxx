#include "Mesh/QuadMesh.h"

#include <algorithm>

namespace ElasticQuad
{
namespace
{
// Calls visit(w, count) for each side neighbour w of v, ascending, with the number of v's
// quads that use the side v-w (1 on the boundary): each quad at v names its two sides at v.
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
} // namespace

std::string MissingPointMessage(std::int64_t cell, std::int64_t point)
{
  return "cell " + std::to_string(cell) + " refers to point " + std::to_string(point) +
    ", which does not exist";
}

QuadMeshOrError BuildQuadMesh(Index numberOfPoints, std::vector<Quad> quads)
{
  QuadMeshOrError result;
  QuadMesh& mesh = result.Mesh;
  if (quads.size() > static_cast<std::size_t>(MaximumQuads))
  {
    result.Error = "the mesh has " + std::to_string(quads.size()) + " quads; at most " +
      std::to_string(MaximumQuads) + " are supported (32-bit indices)";
    return result;
  }
  const Index numberOfQuads = static_cast<Index>(quads.size());
  for (Index q = 0; q < numberOfQuads; ++q)
  {
    const Quad& quad = quads[q];
    for (int i = 0; i < 4; ++i)
    {
      if (quad[i] < 0 || quad[i] >= numberOfPoints)
      {
        result.Error = MissingPointMessage(q, quad[i]);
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

  // Vertex -> (quad, corner) by counting sort, filled straight into the CSR arrays (ordered
  // by quad, then corner). Nothing here needs a work list of its own: this runs beside the
  // whole input, before smoothing, and sets the filter's peak memory if it allocates much.
  mesh.VertexQuadOffsets.assign(numberOfPoints + 1, 0);
  for (const Quad& quad : mesh.Quads)
  {
    for (const Index v : quad)
    {
      ++mesh.VertexQuadOffsets[v + 1];
    }
  }
  for (Index v = 0; v < numberOfPoints; ++v)
  {
    mesh.VertexQuadOffsets[v + 1] += mesh.VertexQuadOffsets[v];
  }
  mesh.VertexQuads.resize(4 * mesh.Quads.size());
  mesh.VertexQuadCorners.resize(4 * mesh.Quads.size());
  {
    std::vector<Index> next(mesh.VertexQuadOffsets.begin(), mesh.VertexQuadOffsets.end() - 1);
    for (Index q = 0; q < numberOfQuads; ++q)
    {
      for (int i = 0; i < 4; ++i)
      {
        const Index slot = next[mesh.Quads[q][i]]++;
        mesh.VertexQuads[slot] = q;
        mesh.VertexQuadCorners[slot] = static_cast<std::uint8_t>(i);
      }
    }
  }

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
          " quads (at most 2 allowed)";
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
