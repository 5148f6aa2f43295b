// The mesh's own local size (Mesh/LocalSize.h) against closed forms.
#include "Mesh/LocalSize.h"

#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace ElasticQuad;
using namespace ElasticQuadTest;

TEST(LocalSize, UniformGridHasItsSpacingEverywhere)
{
  const PlanarMesh grid = UniformGrid(6, 5, 0.25);
  const QuadMesh mesh = BuildMeshOrFail(grid);
  for (const int rings : { 0, 1, 3 })
  {
    const std::vector<double> size = MeshLocalSize(mesh, grid.Positions, rings);
    for (Index v = 0; v < mesh.NumberOfPoints; ++v)
    {
      EXPECT_NEAR(size[v], 0.25, 1e-15) << "vertex " << v << ", " << rings << " rings";
    }
  }
}

TEST(LocalSize, MeanIncidentSideLengthOfAStretchedGrid)
{
  // Spacing 1 in x and 3 in y: a corner has one side of each (mean 2), an edge vertex on the
  // bottom row two x sides and one y side (5/3), an interior vertex two of each (2).
  PlanarMesh grid = UniformGrid(4, 4, 1.0);
  for (Vector2& p : grid.Positions)
  {
    p.y() *= 3.0;
  }
  const QuadMesh mesh = BuildMeshOrFail(grid);
  const std::vector<double> length = MeanIncidentSideLength(mesh, grid.Positions);
  EXPECT_NEAR(length[GridIndex(4, 0, 0)], 2.0, 1e-15);
  EXPECT_NEAR(length[GridIndex(4, 1, 0)], 5.0 / 3.0, 1e-15);
  EXPECT_NEAR(length[GridIndex(4, 0, 1)], 7.0 / 3.0, 1e-15);
  EXPECT_NEAR(length[GridIndex(4, 2, 2)], 2.0, 1e-15);
}

TEST(LocalSize, SmoothingAveragesOverTheRingAndKeepsALinearFieldInTheInterior)
{
  const PlanarMesh grid = UniformGrid(7, 7, 1.0);
  const QuadMesh mesh = BuildMeshOrFail(grid);
  // One pass: each vertex becomes the mean of itself and its side neighbours. A field linear
  // in x is unchanged at interior vertices (the four neighbours are symmetric), and a spike
  // spreads to 1/5 at the centre and its four neighbours.
  std::vector<double> linear(mesh.NumberOfPoints);
  std::vector<double> spike(mesh.NumberOfPoints, 0.0);
  for (Index v = 0; v < mesh.NumberOfPoints; ++v)
  {
    linear[v] = 1.0 + 0.5 * grid.Positions[v].x();
  }
  const Index centre = GridIndex(7, 3, 3);
  spike[centre] = 1.0;
  const std::vector<double> smoothLinear = SmoothOverRings(mesh, linear, 1);
  const std::vector<double> smoothSpike = SmoothOverRings(mesh, spike, 1);
  for (int i = 1; i < 6; ++i)
  {
    for (int j = 1; j < 6; ++j)
    {
      const Index v = GridIndex(7, i, j);
      EXPECT_NEAR(smoothLinear[v], linear[v], 1e-14);
    }
  }
  EXPECT_NEAR(smoothSpike[centre], 0.2, 1e-15);
  EXPECT_NEAR(smoothSpike[GridIndex(7, 4, 3)], 0.2, 1e-15);
  EXPECT_NEAR(smoothSpike[GridIndex(7, 4, 4)], 0.0, 1e-15); // diagonal: not a side neighbour
  // Two passes reach the diagonal neighbour: (0 + 0.2 + 0.2 + 0 + 0) / 5 from its sides.
  EXPECT_NEAR(SmoothOverRings(mesh, spike, 2)[GridIndex(7, 4, 4)], 0.08, 1e-15);
}
