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
// The test mesh as one piece, lifted into a tilted plane, with sizes, a few pins and global
// point ids (in another order than the points: nothing may depend on how they are numbered).
MeshPiece WholePiece(const PlanarMesh& mesh)
{
  MeshPiece piece;
  for (const Vector2& p : mesh.Positions)
  {
    piece.Identity.push_back(5000 - 3 * static_cast<std::int64_t>(piece.Points.size()));
    piece.Points.emplace_back(p.x(), p.y(), 0.25 * p.x() - 0.5 * p.y() + 3.0);
    piece.Size.push_back(0.1 + 0.01 * p.x());
    piece.Pinned.push_back(piece.Points.size() % 7 == 0 ? 1 : 0);
  }
  piece.Quads = mesh.Quads;
  return piece;
}

MeshPiece SubPiece(const MeshPiece& whole, const std::vector<Index>& keep, std::mt19937_64& random);

// An nx x ny grid (WholePiece) cut by a slit along row j = `row` from i = 1 to nx - 1: the
// slit's inner points are there twice, at one place, the copies (added last, with ids of their
// own and sizes and pins that differ from the originals') used by the quads above.
MeshPiece SlitPiece(int nx, int ny, int row)
{
  MeshPiece piece = WholePiece(UniformGrid(nx, ny, 1.0));
  for (int i = 2; i < nx - 1; ++i)
  {
    const Index original = row * (nx + 1) + i;
    const Index copy = static_cast<Index>(piece.Points.size());
    piece.Points.push_back(piece.Points[original]);
    piece.Size.push_back(2.0 * piece.Size[original]);
    piece.Pinned.push_back(piece.Pinned[original] ? 0 : 1);
    piece.Identity.push_back(-1 - copy);
    for (Quad& quad : piece.Quads)
    {
      const bool above = piece.Points[quad[0]].y() >= row && piece.Points[quad[2]].y() > row;
      for (Index& v : quad)
      {
        v = above && v == original ? copy : v;
      }
    }
  }
  return piece;
}

// The quads of `whole` whose centre is above (or below) y = `row`, as a piece of its own.
MeshPiece HalfOf(const MeshPiece& whole, double row, bool above, std::mt19937_64& random)
{
  std::vector<Index> keep;
  for (Index q = 0; q < static_cast<Index>(whole.Quads.size()); ++q)
  {
    double y = 0.0;
    for (Index v : whole.Quads[q])
    {
      y += whole.Points[v].y() / 4.0;
    }
    if ((y > row) == above)
    {
      keep.push_back(q);
    }
  }
  return SubPiece(whole, keep, random);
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
  pieces[0].Identity.clear();
  EXPECT_NE(MergePieces(pieces).Error.find("global point ids"), std::string::npos);
  pieces = Partition(whole, 2, 0.0, 4);
  pieces[0].Quads[0][1] = 1000;
  EXPECT_NE(MergePieces(pieces).Error.find("naming point 1000"), std::string::npos);
}

TEST(MergePieces, PiecesWithoutGlobalIdsAreNotJoinedByCoordinates)
{
  MeshPiece whole = WholePiece(UniformGrid(5, 4, 1.0));
  whole.Identity.clear();
  // A lone piece needs no ids (the others are empty): a serial run, or one rank holding all.
  std::vector<MeshPiece> alone = { MeshPiece(), whole, MeshPiece() };
  EXPECT_TRUE(MergePieces(alone).Error.empty()) << MergePieces(alone).Error;
  std::vector<MeshPiece> pieces = Partition(whole, 2, 0.0, 4);
  const MergedMesh merged = MergePieces(pieces);
  EXPECT_NE(merged.Error.find("the pieces have no global point ids, which is how their shared "
                              "points are found"),
    std::string::npos)
    << merged.Error;
  EXPECT_NE(merged.Error.find("give every point of the whole mesh its own global id before the "
                              "mesh is cut into pieces"),
    std::string::npos)
    << merged.Error;
}

TEST(MergePieces, ASlitCutAlongItsLengthStaysOpenAndIsNumberedAsInOnePiece)
{
  // The serial reference: the slit mesh as one piece without ids (the filter reads no ids in a
  // serial run), its coincident points kept apart.
  MeshPiece slit = SlitPiece(6, 4, 2);
  MeshPiece withoutIds = slit;
  withoutIds.Identity.clear();
  const MergedMesh reference = MergePieces({ withoutIds });
  ASSERT_TRUE(reference.Error.empty()) << reference.Error;
  EXPECT_EQ(reference.Points.size(), slit.Points.size()) << "the slit was closed";
  // The same mesh cut along the slit (the quads above on one piece, those below on the other:
  // each side's points are alone on their piece, the slit's ends on both), and cut across it:
  // the serial mesh bit for bit, in the same numbering, whatever the ids' order.
  for (std::uint64_t seed = 1; seed <= 3; ++seed)
  {
    std::mt19937_64 random(seed);
    const std::vector<MeshPiece> along = { HalfOf(slit, 2.0, true, random), MeshPiece(),
      HalfOf(slit, 2.0, false, random) };
    const MergedMesh merged = MergePieces(along);
    ExpectSameMesh(reference, merged);
    ExpectMapsAreRight(along, merged);
    ExpectSameMesh(reference, MergePieces(Partition(slit, 3, 0.0, seed)));
  }
  // Numbered differently, one piece gives the same mesh too.
  std::mt19937_64 random(9);
  std::vector<Index> all(slit.Quads.size());
  std::iota(all.begin(), all.end(), 0);
  MeshPiece renumbered = SubPiece(withoutIds, all, random);
  ExpectSameMesh(reference, MergePieces({ renumbered }));
}
