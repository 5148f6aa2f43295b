// QuadMesh.h: topology of grids checked against the grid's own index arithmetic, and the
// errors for invalid input.
#include "Mesh/QuadMesh.h"

#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

using namespace ElasticQuad;
using namespace ElasticQuadTest;

TEST(QuadMesh, GridTopology)
{
  for (const auto& [nx, ny] : { std::pair<int, int>{ 1, 1 }, { 4, 3 }, { 7, 2 }, { 5, 5 } })
  {
    SCOPED_TRACE(std::to_string(nx) + "x" + std::to_string(ny));
    const PlanarMesh grid = UniformGrid(nx, ny, 1.0);
    const QuadMeshOrError built = BuildQuadMesh(static_cast<Index>(grid.Positions.size()), grid.Quads);
    ASSERT_EQ(built.Error, "");
    const QuadMesh& mesh = built.Mesh;
    ASSERT_EQ(mesh.NumberOfPoints, (nx + 1) * (ny + 1));
    ASSERT_EQ(mesh.Quads.size(), static_cast<std::size_t>(nx * ny));

    // Edges: nx (ny + 1) horizontal + ny (nx + 1) vertical, each once, in ascending order.
    std::vector<std::pair<Index, Index>> edges;
    ForEachEdge(mesh, [&](Index a, Index b) { edges.emplace_back(a, b); });
    EXPECT_EQ(edges.size(), static_cast<std::size_t>(nx * (ny + 1) + ny * (nx + 1)));
    EXPECT_EQ(mesh.NumberOfEdges(), edges.size());
    EXPECT_TRUE(std::is_sorted(edges.begin(), edges.end()));
    EXPECT_EQ(std::adjacent_find(edges.begin(), edges.end()), edges.end());
    for (const auto& [a, b] : edges)
    {
      EXPECT_LT(a, b);
      // (i, j) of the ends: a grid edge joins neighbours along x or y.
      const int ia = static_cast<int>(a % (nx + 1)), ja = static_cast<int>(a / (nx + 1));
      const int ib = static_cast<int>(b % (nx + 1)), jb = static_cast<int>(b / (nx + 1));
      EXPECT_EQ(std::abs(ia - ib) + std::abs(ja - jb), 1) << a << "-" << b;
    }

    for (int j = 0; j <= ny; ++j)
    {
      for (int i = 0; i <= nx; ++i)
      {
        const Index v = GridIndex(nx, i, j);
        SCOPED_TRACE("vertex (" + std::to_string(i) + "," + std::to_string(j) + ")");
        EXPECT_EQ(mesh.OnBoundary[v], OnGridRing(nx, ny, i, j) ? 1 : 0);
        // Side neighbours, ascending.
        std::vector<Index> expected;
        if (j > 0) expected.push_back(GridIndex(nx, i, j - 1));
        if (i > 0) expected.push_back(GridIndex(nx, i - 1, j));
        if (i < nx) expected.push_back(GridIndex(nx, i + 1, j));
        if (j < ny) expected.push_back(GridIndex(nx, i, j + 1));
        std::sort(expected.begin(), expected.end());
        const std::vector<Index> neighbours(mesh.Neighbours.begin() + mesh.NeighbourOffsets[v],
          mesh.Neighbours.begin() + mesh.NeighbourOffsets[v + 1]);
        EXPECT_EQ(neighbours, expected);
        EXPECT_EQ(mesh.NumberOfNeighboursOf(v), static_cast<Index>(expected.size()));
        // Incident cells and corners: cells (i-1..i, j-1..j) that exist.
        std::set<Index> expectedCells;
        for (int cj = j - 1; cj <= j; ++cj)
        {
          for (int ci = i - 1; ci <= i; ++ci)
          {
            if (ci >= 0 && cj >= 0 && ci < nx && cj < ny)
            {
              expectedCells.insert(ci + nx * cj);
            }
          }
        }
        EXPECT_EQ(mesh.NumberOfQuadsAt(v), static_cast<Index>(expectedCells.size()));
        EXPECT_TRUE(mesh.IsUsed(v));
        std::set<Index> cells;
        for (Index n = mesh.VertexQuadOffsets[v]; n < mesh.VertexQuadOffsets[v + 1]; ++n)
        {
          const Index q = mesh.VertexQuads[n];
          cells.insert(q);
          EXPECT_EQ(mesh.Quads[q][mesh.VertexQuadCorners[n]], v) << "cell " << q;
        }
        EXPECT_EQ(cells, expectedCells);
      }
    }
    EXPECT_EQ(mesh.NeighbourOffsets.back(), static_cast<Index>(mesh.Neighbours.size()));
    EXPECT_EQ(mesh.VertexQuadOffsets.back(), static_cast<Index>(4 * mesh.Quads.size()));
  }
}

TEST(QuadMesh, UnusedPointsAreNeitherUsedNorBoundary)
{
  // Two quads sharing an edge, and points 6 and 7 used by nobody.
  const QuadMeshOrError built = BuildQuadMesh(8, { { 0, 1, 4, 3 }, { 1, 2, 5, 4 } });
  ASSERT_EQ(built.Error, "");
  const QuadMesh& mesh = built.Mesh;
  EXPECT_FALSE(mesh.IsUsed(6));
  EXPECT_FALSE(mesh.IsUsed(7));
  EXPECT_EQ(mesh.OnBoundary[6], 0);
  EXPECT_EQ(mesh.NumberOfNeighboursOf(7), 0);
  EXPECT_EQ(mesh.NumberOfEdges(), 7u);
  for (Index v = 0; v < 6; ++v)
  {
    EXPECT_EQ(mesh.OnBoundary[v], 1);
  }
  // The shared edge 1-4 is listed once, at both its ends.
  int shared = 0;
  ForEachEdge(mesh, [&](Index a, Index b) { shared += (a == 1 && b == 4) ? 1 : 0; });
  EXPECT_EQ(shared, 1);
}

TEST(QuadMesh, IndexOutOfRangeIsAnError)
{
  const QuadMeshOrError high = BuildQuadMesh(4, { { 0, 1, 2, 3 }, { 0, 1, 2, 5 } });
  EXPECT_TRUE(ContainsText(high.Error, "cell 1 refers to point 5, which does not exist"));
  const QuadMeshOrError negative = BuildQuadMesh(4, { { 0, -1, 2, 3 } });
  EXPECT_TRUE(ContainsText(negative.Error, "cell 0 refers to point -1, which does not exist"));
  const QuadMeshOrError exactlyN = BuildQuadMesh(4, { { 0, 1, 2, 4 } });
  EXPECT_TRUE(ContainsText(exactlyN.Error, "refers to point 4"));
}

TEST(QuadMesh, RepeatedVertexIsAnError)
{
  const QuadMeshOrError built = BuildQuadMesh(6, { { 0, 1, 4, 3 }, { 1, 2, 2, 4 } });
  EXPECT_TRUE(ContainsText(built.Error, "cell 1 uses point 2 twice"));
  const QuadMeshOrError apart = BuildQuadMesh(6, { { 3, 1, 4, 3 } });
  EXPECT_TRUE(ContainsText(apart.Error, "cell 0 uses point 3 twice"));
}

TEST(QuadMesh, EdgeSharedByThreeQuadsIsAnError)
{
  // Three quads hanging off the edge 0-1 (a "book" of three pages).
  const QuadMeshOrError built =
    BuildQuadMesh(8, { { 0, 1, 2, 3 }, { 1, 0, 4, 5 }, { 0, 1, 6, 7 } });
  EXPECT_TRUE(ContainsText(built.Error, "the edge between points 0 and 1 is shared by 3 quads"));
  // Two is fine.
  const QuadMeshOrError two = BuildQuadMesh(6, { { 0, 1, 2, 3 }, { 1, 0, 4, 5 } });
  EXPECT_EQ(two.Error, "");
}
