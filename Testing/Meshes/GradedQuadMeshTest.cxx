// Testing/Meshes/GradedQuadMesh: the graded meshes are valid quad meshes of the asked
// size with the advertised irregularity (interior valences 3, 4, 5 and 6) and grading.
#include "GradedQuadMesh.h"

#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <numeric>

using namespace ElasticQuadMeshes;
using namespace ElasticQuadTest;

namespace
{
GradedQuadMesh Make(Index vertices, std::uint64_t seed = 1)
{
  GradedQuadMeshOptions options;
  options.TargetVertices = vertices;
  options.Seed = seed;
  return MakeGradedQuadMesh(options);
}
} // namespace

TEST(GradedQuadMesh, HasAboutTheAskedNumberOfVertices)
{
  for (const Index target : { 2000, 20000, 100000 })
  {
    const GradedQuadMesh mesh = Make(target);
    const double ratio = static_cast<double>(mesh.Positions.size()) / target;
    EXPECT_GT(ratio, 0.93) << target;
    EXPECT_LT(ratio, 1.07) << target;
    EXPECT_EQ(mesh.Size.size(), mesh.Positions.size());
  }
}

TEST(GradedQuadMesh, IsAValidCounterClockwiseQuadMesh)
{
  const GradedQuadMesh mesh = Make(20000);
  EXPECT_EQ(CountInvertedCells(mesh.Positions, mesh.Quads), 0);
  const ElasticQuad::QuadMeshOrError built =
    ElasticQuad::BuildQuadMesh(static_cast<Index>(mesh.Positions.size()), mesh.Quads);
  EXPECT_EQ(built.Error, "");
  for (Index v = 0; v < built.Mesh.NumberOfPoints; ++v)
  {
    ASSERT_TRUE(built.Mesh.IsUsed(v)) << "vertex " << v << " is in no quad";
  }
}

TEST(GradedQuadMesh, InteriorValencesAreThreeToSix)
{
  const GradedQuadMesh mesh = Make(20000);
  const ElasticQuad::QuadMesh topology = BuildMeshOrFail(PlanarMesh{ mesh.Positions, mesh.Quads, mesh.Size });
  std::map<Index, Index> verticesOfValence;
  for (Index v = 0; v < topology.NumberOfPoints; ++v)
  {
    if (!topology.OnBoundary[v])
    {
      ++verticesOfValence[topology.NumberOfNeighboursOf(v)];
    }
  }
  const Index interior = std::accumulate(verticesOfValence.begin(), verticesOfValence.end(), Index(0),
    [](Index sum, const auto& entry) { return sum + entry.second; });
  for (const Index valence : { 3, 4, 5, 6 })
  {
    // Every kind is common, not a handful of accidents.
    EXPECT_GT(verticesOfValence[valence], interior / 50) << "valence " << valence;
  }
  EXPECT_EQ(verticesOfValence.begin()->first, 3);
  EXPECT_EQ(verticesOfValence.rbegin()->first, 6);
}

TEST(GradedQuadMesh, SizeGrowsFourfoldAcrossTheSectorAndMatchesTheCells)
{
  const GradedQuadMesh mesh = Make(20000);
  const auto [smallest, largest] = std::minmax_element(mesh.Size.begin(), mesh.Size.end());
  EXPECT_NEAR(*largest / *smallest, 4.0, 0.4);
  // The mean side length over the mean desired length: the size field fits the cells.
  double sides = 0.0;
  double desired = 0.0;
  for (const Quad& quad : mesh.Quads)
  {
    for (int i = 0; i < 4; ++i)
    {
      const Index a = quad[i];
      const Index b = quad[(i + 1) % 4];
      sides += (mesh.Positions[a] - mesh.Positions[b]).norm();
      desired += 0.5 * (mesh.Size[a] + mesh.Size[b]);
    }
  }
  EXPECT_NEAR(sides / desired, 1.0, 0.25);
}

TEST(GradedQuadMesh, IsReproducibleAndDependsOnTheSeed)
{
  const GradedQuadMesh a = Make(3000, 5);
  const GradedQuadMesh b = Make(3000, 5);
  const GradedQuadMesh c = Make(3000, 6);
  EXPECT_EQ(a.Positions, b.Positions);
  EXPECT_EQ(a.Quads, b.Quads);
  EXPECT_NE(a.Positions, c.Positions);
}
