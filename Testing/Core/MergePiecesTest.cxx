// MergePieces (Mesh/MergePieces.h): the merged mesh depends on the geometry alone, not on the
// numbering nor on the partition, and every piece's points and quads map to the right ones.
#include "Mesh/MergePieces.h"

#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <set>

using namespace ElasticQuad;
using namespace ElasticQuadTest;

namespace
{
// The test mesh as one piece, lifted into a tilted plane, with sizes and a few pins.
MeshPiece WholePiece(const PlanarMesh& mesh)
{
  MeshPiece piece;
  for (const Vector2& p : mesh.Positions)
  {
    piece.Points.emplace_back(p.x(), p.y(), 0.25 * p.x() - 0.5 * p.y() + 3.0);
    piece.Size.push_back(0.1 + 0.01 * p.x());
    piece.Pinned.push_back(piece.Points.size() % 7 == 0 ? 1 : 0);
  }
  piece.Quads = mesh.Quads;
  return piece;
}

// The quads `keep` of `whole` as a piece of its own: only the points they use, numbered in a
// random order, and each quad rotated by a random amount (its orientation kept).
MeshPiece SubPiece(const MeshPiece& whole, const std::vector<Index>& keep, std::mt19937_64& random)
{
  std::vector<Index> used;
  for (Index q : keep)
  {
    used.insert(used.end(), whole.Quads[q].begin(), whole.Quads[q].end());
  }
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  std::shuffle(used.begin(), used.end(), random);
  std::vector<Index> local(whole.Points.size(), -1);
  MeshPiece piece;
  for (Index v : used)
  {
    local[v] = static_cast<Index>(piece.Points.size());
    piece.Points.push_back(whole.Points[v]);
    piece.Size.push_back(whole.Size[v]);
    piece.Pinned.push_back(whole.Pinned[v]);
    if (!whole.Identity.empty())
    {
      piece.Identity.push_back(whole.Identity[v]);
    }
  }
  std::vector<Index> order = keep;
  std::shuffle(order.begin(), order.end(), random);
  for (Index q : order)
  {
    const Quad& quad = whole.Quads[q];
    const int shift = static_cast<int>(random() % 4);
    Quad rotated;
    for (int i = 0; i < 4; ++i)
    {
      rotated[i] = local[quad[(i + shift) % 4]];
    }
    piece.Quads.push_back(rotated);
  }
  return piece;
}

// Each quad of `whole` goes to the piece of its centre's x; quads within `ghost` of a cut
// also go to the piece beside it (a ghost layer).
std::vector<MeshPiece> Partition(const MeshPiece& whole, int parts, double ghost, std::uint64_t seed)
{
  double low = 1e300;
  double high = -1e300;
  std::vector<double> centre;
  for (const Quad& quad : whole.Quads)
  {
    double x = 0.0;
    for (Index v : quad)
    {
      x += whole.Points[v].x() / 4.0;
    }
    centre.push_back(x);
    low = std::min(low, x);
    high = std::max(high, x);
  }
  std::vector<std::vector<Index>> keep(parts);
  const double width = (high - low) / parts;
  for (Index q = 0; q < static_cast<Index>(whole.Quads.size()); ++q)
  {
    for (int p = 0; p < parts; ++p)
    {
      const double from = low + p * width - (p > 0 ? ghost : 1.0);
      const double to = low + (p + 1) * width + (p + 1 < parts ? ghost : 1.0);
      if (centre[q] >= from && centre[q] < to)
      {
        keep[p].push_back(q);
      }
    }
  }
  std::mt19937_64 random(seed);
  std::vector<MeshPiece> pieces;
  for (const std::vector<Index>& quads : keep)
  {
    pieces.push_back(SubPiece(whole, quads, random));
  }
  pieces.insert(pieces.begin() + 1, MeshPiece()); // an empty rank
  return pieces;
}

void ExpectSameMesh(const MergedMesh& expected, const MergedMesh& actual)
{
  ASSERT_TRUE(expected.Error.empty()) << expected.Error;
  ASSERT_TRUE(actual.Error.empty()) << actual.Error;
  ASSERT_EQ(expected.Points.size(), actual.Points.size());
  for (std::size_t v = 0; v < expected.Points.size(); ++v)
  {
    ASSERT_EQ(expected.Points[v], actual.Points[v]) << "point " << v;
  }
  EXPECT_EQ(expected.Pinned, actual.Pinned);
  EXPECT_EQ(expected.Size, actual.Size);
  EXPECT_EQ(expected.Quads, actual.Quads);
}

// Every piece's points and quads land on the merged point and quad of the same geometry.
void ExpectMapsAreRight(const std::vector<MeshPiece>& pieces, const MergedMesh& merged)
{
  for (std::size_t p = 0; p < pieces.size(); ++p)
  {
    for (std::size_t q = 0; q < pieces[p].Quads.size(); ++q)
    {
      const Quad& mergedQuad = merged.Quads[merged.QuadOf[p][q]];
      const Quad& quad = pieces[p].Quads[q];
      // The same cycle, possibly rotated.
      bool found = false;
      for (int shift = 0; shift < 4; ++shift)
      {
        bool all = true;
        for (int i = 0; i < 4; ++i)
        {
          all = all && merged.PointOf[p][quad[(i + shift) % 4]] == mergedQuad[i];
        }
        found = found || all;
      }
      EXPECT_TRUE(found) << "piece " << p << " quad " << q;
      for (Index v : quad)
      {
        EXPECT_EQ(merged.Points[merged.PointOf[p][v]], pieces[p].Points[v]);
      }
    }
  }
}
} // namespace

TEST(MergePieces, RenumberingAndRotatingGivesTheSameMesh)
{
  const MeshPiece whole = WholePiece(GradedUnstructuredMesh(12, 0.2, 5));
  const MergedMesh reference = MergePieces({ whole });
  std::vector<Index> all(whole.Quads.size());
  std::iota(all.begin(), all.end(), 0);
  for (std::uint64_t seed = 1; seed <= 5; ++seed)
  {
    std::mt19937_64 random(seed);
    const std::vector<MeshPiece> shuffled = { SubPiece(whole, all, random) };
    const MergedMesh merged = MergePieces(shuffled);
    ExpectSameMesh(reference, merged);
    ExpectMapsAreRight(shuffled, merged);
  }
  // The quads keep their orientation and start at their smallest point.
  for (const Quad& quad : reference.Quads)
  {
    EXPECT_EQ(*std::min_element(quad.begin(), quad.end()), quad[0]);
  }
}

TEST(MergePieces, AnyPartitionWithGhostLayersGivesTheWholeMesh)
{
  const MeshPiece whole = WholePiece(GradedUnstructuredMesh(12, 0.2, 9));
  const MergedMesh reference = MergePieces({ whole });
  for (const int parts : { 2, 3, 4 })
  {
    for (const double ghost : { 0.0, 0.15 })
    {
      const std::vector<MeshPiece> pieces = Partition(whole, parts, ghost, 10 * parts);
      const MergedMesh merged = MergePieces(pieces);
      ExpectSameMesh(reference, merged);
      ExpectMapsAreRight(pieces, merged);
      EXPECT_TRUE(merged.QuadOf[1].empty()); // the empty piece
    }
  }
}

TEST(MergePieces, GlobalIdsJoinPointsAndKeepCoincidentOnesApart)
{
  MeshPiece whole = WholePiece(UniformGrid(4, 3, 1.0));
  for (std::size_t v = 0; v < whole.Points.size(); ++v)
  {
    whole.Identity.push_back(1000 + 3 * static_cast<std::int64_t>(v));
  }
  const MergedMesh reference = MergePieces({ whole });
  const MergedMesh merged = MergePieces(Partition(whole, 2, 0.0, 3));
  ExpectSameMesh(reference, merged);

  // A slit: two points at one place, told apart by their ids only.
  MeshPiece slit = whole;
  const Index shared = slit.Quads[0][2];
  slit.Points.push_back(slit.Points[shared]);
  slit.Size.push_back(slit.Size[shared]);
  slit.Pinned.push_back(0);
  slit.Identity.push_back(1);
  slit.Quads[0][2] = static_cast<Index>(slit.Points.size() - 1);
  EXPECT_EQ(MergePieces({ slit }).Points.size(), reference.Points.size() + 1);

  // One id at two places cannot be one point.
  MeshPiece wrong = whole;
  wrong.Identity[6] = wrong.Identity[7];
  EXPECT_NE(MergePieces({ wrong }).Error.find("global point id"), std::string::npos);
}

TEST(MergePieces, PinsJoinAndSizesTakeTheSmallestValue)
{
  const MeshPiece whole = WholePiece(UniformGrid(5, 4, 1.0));
  std::vector<MeshPiece> pieces = Partition(whole, 2, 0.0, 4);
  // A seam point pinned in one piece only is pinned; its sizes differ: the smaller one wins.
  MergedMesh merged = MergePieces(pieces);
  ASSERT_TRUE(merged.Error.empty());
  Index seamLocal = -1;
  for (std::size_t i = 0; i < pieces[2].Points.size() && seamLocal < 0; ++i)
  {
    for (std::size_t j = 0; j < pieces[0].Points.size(); ++j)
    {
      if (pieces[2].Points[i] == pieces[0].Points[j])
      {
        seamLocal = static_cast<Index>(i);
        pieces[0].Pinned[j] = 0;
        pieces[0].Size[j] = 5.0;
      }
    }
  }
  ASSERT_GE(seamLocal, 0);
  pieces[2].Pinned[seamLocal] = 1;
  pieces[2].Size[seamLocal] = 2.0;
  merged = MergePieces(pieces);
  const Index m = merged.PointOf[2][seamLocal];
  EXPECT_EQ(merged.Pinned[m], 1);
  EXPECT_EQ(merged.Size[m], 2.0);
}

TEST(MergePieces, PiecesMustAgreeOnSizesAndIds)
{
  const MeshPiece whole = WholePiece(UniformGrid(5, 4, 1.0));
  std::vector<MeshPiece> pieces = Partition(whole, 2, 0.0, 4);
  pieces[2].Size.clear();
  EXPECT_NE(MergePieces(pieces).Error.find("has no sizes where the others have them"),
    std::string::npos)
    << MergePieces(pieces).Error;
  pieces = Partition(whole, 2, 0.0, 4);
  pieces[0].Identity.assign(pieces[0].Points.size(), 7);
  EXPECT_NE(MergePieces(pieces).Error.find("global point ids"), std::string::npos);
  pieces = Partition(whole, 2, 0.0, 4);
  pieces[0].Quads[0][1] = 1000;
  EXPECT_NE(MergePieces(pieces).Error.find("naming point 1000"), std::string::npos);
}
