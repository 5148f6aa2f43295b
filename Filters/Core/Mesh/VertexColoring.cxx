#include "Mesh/VertexColoring.h"

namespace ElasticQuad
{
std::vector<std::uint8_t> MovableVertices(
  const QuadMesh& mesh, const std::vector<std::uint8_t>& pinned)
{
  std::vector<std::uint8_t> movable(mesh.NumberOfPoints, 0);
  for (Index v = 0; v < mesh.NumberOfPoints; ++v)
  {
    const bool isPinned = !pinned.empty() && pinned[v];
    movable[v] = (mesh.IsUsed(v) && !mesh.OnBoundary[v] && !isPinned) ? 1 : 0;
  }
  return movable;
}

namespace
{
// The greedy colouring both colourings share: `conflicts(v, take)` calls take(other) for every
// vertex whose colour v must not have; v gets the lowest colour not taken.
template <typename Conflicts>
std::vector<int> GreedyColoring(
  const QuadMesh& mesh, const std::vector<std::uint8_t>& movable, const Conflicts& conflicts)
{
  std::vector<int> color(mesh.NumberOfPoints, -1);
  std::vector<std::uint8_t> taken;
  for (Index v = 0; v < mesh.NumberOfPoints; ++v)
  {
    if (!movable[v])
    {
      continue;
    }
    taken.assign(taken.size(), 0);
    const auto take = [&](Index other) {
      if (other != v && color[other] >= 0)
      {
        if (static_cast<std::size_t>(color[other]) >= taken.size())
        {
          taken.resize(color[other] + 1, 0);
        }
        taken[color[other]] = 1;
      }
    };
    conflicts(v, take);
    int chosen = 0;
    while (chosen < static_cast<int>(taken.size()) && taken[chosen])
    {
      ++chosen;
    }
    color[v] = chosen;
  }
  return color;
}

// The corners of v's quads and triangles.
template <typename Take>
void TakeCellCorners(const QuadMesh& mesh, Index v, const Take& take)
{
  for (Index n = mesh.VertexQuadOffsets[v]; n < mesh.VertexQuadOffsets[v + 1]; ++n)
  {
    for (const Index other : mesh.Quads[mesh.VertexQuads[n]])
    {
      take(other);
    }
  }
  for (Index n = mesh.VertexTriangleOffsets[v]; n < mesh.VertexTriangleOffsets[v + 1]; ++n)
  {
    for (const Index other : mesh.Triangles[mesh.VertexTriangles[n]])
    {
      take(other);
    }
  }
}
} // namespace

std::vector<int> ColorMovableVertices(const QuadMesh& mesh, const std::vector<std::uint8_t>& movable)
{
  // A triangle's other vertices are side neighbours, which on a quad-only mesh the quads
  // have already named.
  return GreedyColoring(
    mesh, movable, [&](Index v, const auto& take) { TakeCellCorners(mesh, v, take); });
}

std::vector<int> ColorMovableVerticesAtDistanceTwo(
  const QuadMesh& mesh, const std::vector<std::uint8_t>& movable)
{
  return GreedyColoring(mesh, movable, [&](Index v, const auto& take) {
    TakeCellCorners(mesh, v, take);
    for (Index n = mesh.NeighbourOffsets[v]; n < mesh.NeighbourOffsets[v + 1]; ++n)
    {
      const Index u = mesh.Neighbours[n];
      take(u);
      for (Index m = mesh.NeighbourOffsets[u]; m < mesh.NeighbourOffsets[u + 1]; ++m)
      {
        take(mesh.Neighbours[m]);
      }
    }
  });
}

std::vector<std::vector<Index>> GroupByColor(const std::vector<int>& color)
{
  std::vector<std::size_t> classSizes;
  for (const int c : color)
  {
    if (c >= 0)
    {
      if (static_cast<std::size_t>(c) >= classSizes.size())
      {
        classSizes.resize(c + 1, 0);
      }
      ++classSizes[c];
    }
  }
  std::vector<std::vector<Index>> classes(classSizes.size());
  for (std::size_t c = 0; c < classSizes.size(); ++c)
  {
    classes[c].reserve(classSizes[c]);
  }
  for (Index v = 0; v < static_cast<Index>(color.size()); ++v)
  {
    if (color[v] >= 0)
    {
      classes[color[v]].push_back(v);
    }
  }
  return classes;
}
} // namespace ElasticQuad
