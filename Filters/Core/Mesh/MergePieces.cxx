#include "Mesh/MergePieces.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace ElasticQuad
{
namespace
{
// A used point of some piece, with its place on the curve.
struct PointEntry
{
  std::uint64_t Morton;
  Vector3 Position;
  std::int64_t Key; ///< identity, or the local index for a lone piece without identities
  Index Piece;
  Index Local;
};

// Spreads the low 21 bits of v two bits apart (bit i goes to bit 3i).
std::uint64_t SpreadBits(std::uint64_t v)
{
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

std::uint64_t MortonCode(const Vector3& p, const Vector3& low, const Vector3& high)
{
  constexpr double cells = 2097152.0; // 2^21 per axis
  std::uint64_t code = 0;
  for (int axis = 0; axis < 3; ++axis)
  {
    const double extent = high[axis] - low[axis];
    std::uint64_t q = 0;
    if (extent > 0.0)
    {
      q = static_cast<std::uint64_t>(std::min(cells - 1.0, std::floor((p[axis] - low[axis]) / extent * cells)));
    }
    code |= SpreadBits(q) << axis;
  }
  return code;
}

bool Before(const PointEntry& a, const PointEntry& b)
{
  return std::tie(a.Morton, a.Position[0], a.Position[1], a.Position[2], a.Key, a.Piece, a.Local) <
    std::tie(b.Morton, b.Position[0], b.Position[1], b.Position[2], b.Key, b.Piece, b.Local);
}

std::string CheckPieces(const std::vector<MeshPiece>& pieces, bool& sizes, bool& identities)
{
  bool first = true;
  for (std::size_t p = 0; p < pieces.size(); ++p)
  {
    const MeshPiece& piece = pieces[p];
    const std::size_t n = piece.Points.size();
    if ((!piece.Identity.empty() && piece.Identity.size() != n) ||
      (!piece.Pinned.empty() && piece.Pinned.size() != n) ||
      (!piece.Size.empty() && piece.Size.size() != n))
    {
      return "piece " + std::to_string(p) + " has arrays of another length than its points";
    }
    for (const Quad& quad : piece.Quads)
    {
      for (Index v : quad)
      {
        if (v < 0 || static_cast<std::size_t>(v) >= n)
        {
          return "piece " + std::to_string(p) + " has a quad naming point " + std::to_string(v) +
            " of " + std::to_string(n);
        }
      }
    }
    if (piece.Quads.empty())
    {
      continue; // an empty piece (a rank with no cells) has no say
    }
    if (first)
    {
      sizes = !piece.Size.empty();
      identities = !piece.Identity.empty();
      first = false;
    }
    else if (sizes != !piece.Size.empty())
    {
      return "piece " + std::to_string(p) + (sizes ? " has no sizes" : " has sizes") +
        " where the others " + (sizes ? "have them" : "have none");
    }
    else if (identities != !piece.Identity.empty())
    {
      return "piece " + std::to_string(p) +
        (identities ? " has no global point ids" : " has global point ids") + " where the others " +
        (identities ? "have them" : "have none");
    }
  }
  return {};
}

Quad SmallestFirst(const Quad& quad)
{
  const int start = static_cast<int>(std::min_element(quad.begin(), quad.end()) - quad.begin());
  return { quad[start], quad[(start + 1) % 4], quad[(start + 2) % 4], quad[(start + 3) % 4] };
}
} // namespace

MergedMesh MergePieces(const std::vector<MeshPiece>& pieces)
{
  MergedMesh merged;
  bool sizes = false;
  bool identities = false;
  merged.Error = CheckPieces(pieces, sizes, identities);
  if (!merged.Error.empty())
  {
    return merged;
  }
  const bool lonePiece = std::count_if(pieces.begin(), pieces.end(),
                           [](const MeshPiece& piece) { return !piece.Quads.empty(); }) <= 1;

  // The used points, and the box the curve runs through.
  std::vector<PointEntry> entries;
  std::size_t given = 0;
  for (const MeshPiece& piece : pieces)
  {
    given += piece.Points.size();
  }
  entries.reserve(given);
  Vector3 low = Vector3::Constant(std::numeric_limits<double>::infinity());
  Vector3 high = -low;
  merged.PointOf.resize(pieces.size());
  for (std::size_t p = 0; p < pieces.size(); ++p)
  {
    const MeshPiece& piece = pieces[p];
    std::vector<Index>& pointOf = merged.PointOf[p];
    pointOf.assign(piece.Points.size(), -1);
    for (const Quad& quad : piece.Quads)
    {
      for (Index v : quad)
      {
        pointOf[v] = 0; // used; numbered below
      }
    }
    for (std::size_t i = 0; i < piece.Points.size(); ++i)
    {
      if (pointOf[i] < 0)
      {
        continue;
      }
      const Vector3& x = piece.Points[i];
      low = low.cwiseMin(x);
      high = high.cwiseMax(x);
      const std::int64_t key = identities ? piece.Identity[i]
        : lonePiece                        ? static_cast<std::int64_t>(i)
                                           : 0; // coordinates alone identify the point
      entries.push_back({ 0, x, key, static_cast<Index>(p), static_cast<Index>(i) });
    }
  }
  for (PointEntry& entry : entries)
  {
    entry.Morton = MortonCode(entry.Position, low, high);
  }
  std::sort(entries.begin(), entries.end(), Before);
  merged.Points.reserve(entries.size()); // exact without seams: one entry per point
  merged.Pinned.reserve(entries.size());
  if (sizes)
  {
    merged.Size.reserve(entries.size());
  }

  // Equal positions and keys in a row are one point.
  for (std::size_t e = 0; e < entries.size(); ++e)
  {
    const PointEntry& entry = entries[e];
    const MeshPiece& piece = pieces[entry.Piece];
    const bool same = e > 0 && entries[e - 1].Position == entry.Position &&
      entries[e - 1].Key == entry.Key;
    if (!same)
    {
      if (merged.Points.size() >= static_cast<std::size_t>(MaximumIndex))
      {
        merged.Error = "the pieces have more than " + std::to_string(MaximumIndex) + " points";
        return merged;
      }
      merged.Points.push_back(entry.Position);
      merged.Pinned.push_back(0);
      if (sizes)
      {
        merged.Size.push_back(std::numeric_limits<double>::infinity());
      }
    }
    const Index m = static_cast<Index>(merged.Points.size() - 1);
    merged.PointOf[entry.Piece][entry.Local] = m;
    if (!piece.Pinned.empty())
    {
      merged.Pinned[m] |= piece.Pinned[entry.Local];
    }
    if (sizes)
    {
      // The smallest of the values the pieces give: the same whatever the partition.
      merged.Size[m] = std::min(merged.Size[m], piece.Size[entry.Local]);
    }
  }
  if (identities)
  {
    std::vector<std::pair<std::int64_t, Index>> ids;
    ids.reserve(merged.Points.size());
    for (const PointEntry& entry : entries)
    {
      ids.emplace_back(entry.Key, merged.PointOf[entry.Piece][entry.Local]);
    }
    std::sort(ids.begin(), ids.end());
    for (std::size_t k = 1; k < ids.size(); ++k)
    {
      if (ids[k].first == ids[k - 1].first && ids[k].second != ids[k - 1].second)
      {
        merged.Error = "the global point id " + std::to_string(ids[k].first) +
          " is given to points at different positions";
        return merged;
      }
    }
  }
  std::vector<PointEntry>().swap(entries);

  // The quads, each once.
  struct QuadEntry
  {
    Quad Corners;
    Index Piece;
    Index Local;
  };
  std::vector<QuadEntry> quads;
  std::size_t quadsGiven = 0;
  for (const MeshPiece& piece : pieces)
  {
    quadsGiven += piece.Quads.size();
  }
  quads.reserve(quadsGiven);
  merged.QuadOf.resize(pieces.size());
  for (std::size_t p = 0; p < pieces.size(); ++p)
  {
    const std::vector<Index>& pointOf = merged.PointOf[p];
    const std::vector<Quad>& pieceQuads = pieces[p].Quads;
    merged.QuadOf[p].assign(pieceQuads.size(), -1);
    for (std::size_t q = 0; q < pieceQuads.size(); ++q)
    {
      const Quad& quad = pieceQuads[q];
      quads.push_back({ SmallestFirst({ pointOf[quad[0]], pointOf[quad[1]], pointOf[quad[2]],
                          pointOf[quad[3]] }),
        static_cast<Index>(p), static_cast<Index>(q) });
    }
  }
  std::sort(quads.begin(), quads.end(), [](const QuadEntry& a, const QuadEntry& b) {
    return std::tie(a.Corners, a.Piece, a.Local) < std::tie(b.Corners, b.Piece, b.Local);
  });
  merged.Quads.reserve(quads.size());
  for (std::size_t e = 0; e < quads.size(); ++e)
  {
    if (e == 0 || quads[e].Corners != quads[e - 1].Corners)
    {
      merged.Quads.push_back(quads[e].Corners);
    }
    merged.QuadOf[quads[e].Piece][quads[e].Local] = static_cast<Index>(merged.Quads.size() - 1);
  }
  // Shared points and quads were given more than once: hand back the room they took.
  merged.Points.shrink_to_fit();
  merged.Pinned.shrink_to_fit();
  merged.Size.shrink_to_fit();
  merged.Quads.shrink_to_fit();
  return merged;
}
} // namespace ElasticQuad
