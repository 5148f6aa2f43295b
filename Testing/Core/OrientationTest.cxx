// Orientation.h: consistent orientation through shared edges, not per-cell flipping.
#include "Mesh/Orientation.h"

#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace ElasticQuad;
using namespace ElasticQuadTest;

namespace
{
// Twice the signed area, written out (shoelace).
double Area(const std::vector<Vector2>& p, const Quad& q)
{
  double sum = 0.0;
  for (int i = 0; i < 4; ++i)
  {
    sum += CrossReference(p[q[i]], p[q[(i + 1) % 4]]);
  }
  return sum;
}

Quad Reversed(const Quad& q)
{
  return { q[3], q[2], q[1], q[0] };
}

// Same cyclic sequence (the same oriented quad, whatever vertex it starts at).
bool SameCycle(const Quad& a, const Quad& b)
{
  for (int shift = 0; shift < 4; ++shift)
  {
    bool same = true;
    for (int i = 0; i < 4; ++i)
    {
      same = same && a[i] == b[(i + shift) % 4];
    }
    if (same)
    {
      return true;
    }
  }
  return false;
}
// Orients the quads through a mesh built from them, checks the reoriented mesh is the one
// BuildQuadMesh makes from the reoriented quads (the corner numbers kept in step), and hands
// the quads back.
OrientationResult Orient(std::vector<Quad>& quads, const std::vector<Vector2>& positions)
{
  QuadMeshOrError built = BuildQuadMesh(static_cast<Index>(positions.size()), quads);
  EXPECT_EQ(built.Error, "");
  const OrientationResult result = OrientQuadsCounterClockwise(built.Mesh, positions);
  quads = built.Mesh.Quads;
  if (result.Error.empty())
  {
    const QuadMeshOrError rebuilt = BuildQuadMesh(static_cast<Index>(positions.size()), quads);
    EXPECT_EQ(built.Mesh.VertexQuadOffsets, rebuilt.Mesh.VertexQuadOffsets);
    EXPECT_EQ(built.Mesh.VertexQuads, rebuilt.Mesh.VertexQuads);
    EXPECT_EQ(built.Mesh.VertexQuadCorners, rebuilt.Mesh.VertexQuadCorners);
    EXPECT_EQ(built.Mesh.Neighbours, rebuilt.Mesh.Neighbours);
    EXPECT_EQ(built.Mesh.OnBoundary, rebuilt.Mesh.OnBoundary);
  }
  return result;
}
} // namespace

TEST(Orientation, CounterClockwiseGridIsUntouched)
{
  PlanarMesh grid = UniformGrid(4, 3, 1.0);
  const std::vector<Quad> original = grid.Quads;
  const OrientationResult result = Orient(grid.Quads, grid.Positions);
  EXPECT_EQ(result.Error, "");
  EXPECT_EQ(result.FlippedQuads, 0);
  EXPECT_EQ(grid.Quads, original);
}

TEST(Orientation, OneClockwiseCellIsFlipped)
{
  for (const int bad : { 0, 5, 6, 11 })
  {
    SCOPED_TRACE("cell " + std::to_string(bad));
    PlanarMesh grid = UniformGrid(4, 3, 1.0);
    const std::vector<Quad> original = grid.Quads;
    grid.Quads[bad] = Reversed(grid.Quads[bad]);
    ASSERT_LT(Area(grid.Positions, grid.Quads[bad]), 0.0);
    const OrientationResult result = Orient(grid.Quads, grid.Positions);
    EXPECT_EQ(result.Error, "");
    EXPECT_EQ(result.FlippedQuads, 1);
    for (std::size_t q = 0; q < grid.Quads.size(); ++q)
    {
      EXPECT_TRUE(SameCycle(grid.Quads[q], original[q])) << "cell " << q;
      EXPECT_GT(Area(grid.Positions, grid.Quads[q]), 0.0) << "cell " << q;
    }
  }
}

TEST(Orientation, WhollyClockwiseGridIsFlippedEverywhere)
{
  PlanarMesh grid = UniformGrid(5, 4, 0.5, Vector2(-3, 2));
  const std::vector<Quad> original = grid.Quads;
  for (Quad& q : grid.Quads)
  {
    q = Reversed(q);
  }
  const OrientationResult result = Orient(grid.Quads, grid.Positions);
  EXPECT_EQ(result.Error, "");
  EXPECT_EQ(result.FlippedQuads, static_cast<Index>(grid.Quads.size()));
  for (std::size_t q = 0; q < grid.Quads.size(); ++q)
  {
    EXPECT_TRUE(SameCycle(grid.Quads[q], original[q])) << "cell " << q;
    EXPECT_GT(Area(grid.Positions, grid.Quads[q]), 0.0) << "cell " << q;
  }
}

TEST(Orientation, GenuinelyInvertedCellStaysInverted)
{
  // 3 x 3 cells; drag vertex (1,1) across its diagonal neighbour (2,2): the cell (1,1) whose
  // corner it was is turned inside out but is still listed like its neighbours.
  PlanarMesh grid = UniformGrid(3, 3, 1.0);
  grid.Positions[GridIndex(3, 1, 1)] = Vector2(2.4, 2.3);
  const std::vector<Quad> original = grid.Quads;
  ASSERT_GE(CountInvertedCells(grid.Positions, grid.Quads), 1);
  const Quad inverted = grid.Quads[1 + 3 * 1];
  ASSERT_LT(Area(grid.Positions, inverted), 0.0) << "the dragged cell must be clockwise";
  const OrientationResult result = Orient(grid.Quads, grid.Positions);
  EXPECT_EQ(result.Error, "");
  EXPECT_EQ(result.FlippedQuads, 0);
  EXPECT_EQ(grid.Quads, original);
}

TEST(Orientation, EachConnectedPieceIsOrientedOnItsOwn)
{
  // Two grids side by side, not connected; the second listed clockwise.
  PlanarMesh left = UniformGrid(2, 2, 1.0);
  const PlanarMesh right = UniformGrid(2, 2, 1.0, Vector2(10, 0));
  const Index offset = static_cast<Index>(left.Positions.size());
  std::vector<Quad> expected = left.Quads;
  for (Quad q : right.Quads)
  {
    for (Index& v : q)
    {
      v += offset;
    }
    expected.push_back(q);
    left.Quads.push_back(Reversed(q));
  }
  left.Positions.insert(left.Positions.end(), right.Positions.begin(), right.Positions.end());
  const OrientationResult result = Orient(left.Quads, left.Positions);
  EXPECT_EQ(result.Error, "");
  EXPECT_EQ(result.FlippedQuads, 4);
  for (std::size_t q = 0; q < expected.size(); ++q)
  {
    EXPECT_TRUE(SameCycle(left.Quads[q], expected[q])) << "cell " << q;
  }
}

TEST(Orientation, OppositeCornersAreNotASharedSide)
{
  // Quad 1 has points 0 and 1, a side of quad 0, as opposite corners: the two share no side,
  // so each is a piece of its own, and the clockwise quad 1 is flipped by its own area.
  std::vector<Quad> quads = { { 0, 1, 2, 3 }, { 0, 4, 1, 5 } };
  const std::vector<Vector2> positions = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 }, { 0.5, 0.3 },
    { 0.5, -0.3 } };
  ASSERT_LT(Area(positions, quads[1]), 0.0);
  const OrientationResult result = Orient(quads, positions);
  EXPECT_EQ(result.Error, "");
  EXPECT_EQ(result.FlippedQuads, 1);
  EXPECT_EQ(quads[0], Quad({ 0, 1, 2, 3 }));
  EXPECT_GT(Area(positions, quads[1]), 0.0);
}

TEST(Orientation, MoebiusStripIsNotOrientable)
{
  // Bottom b0..b3 = 0..3, top t0..t3 = 4..7; the closing quad joins column 3 to column 0 with
  // a twist (b3 to t0, t3 to b0).
  std::vector<Vector2> positions;
  for (int i = 0; i < 4; ++i)
  {
    positions.emplace_back(i, 0);
  }
  for (int i = 0; i < 4; ++i)
  {
    positions.emplace_back(i, 1);
  }
  std::vector<Quad> quads{ { 0, 1, 5, 4 }, { 1, 2, 6, 5 }, { 2, 3, 7, 6 }, { 3, 4, 0, 7 } };
  const OrientationResult result = Orient(quads, positions);
  EXPECT_TRUE(ContainsText(result.Error, "cannot be oriented consistently"));
}
