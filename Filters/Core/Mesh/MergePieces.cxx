#include "Mesh/MergePieces.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <tuple>
#include <unordered_map>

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

bool HasCells(const MeshPiece& piece)
{
  return !piece.Quads.empty() || !piece.Triangles.empty();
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
    const auto namesMissingPoint = [&](const auto& cells, const char* kind) {
      for (const auto& cell : cells)
      {
        for (Index v : cell)
        {
          if (v < 0 || static_cast<std::size_t>(v) >= n)
          {
            return "piece " + std::to_string(p) + " has a " + kind + " naming point " +
              std::to_string(v) + " of " + std::to_string(n);
          }
        }
      }
      return std::string();
    };
    std::string missing = namesMissingPoint(piece.Quads, "quad");
    if (missing.empty())
    {
      missing = namesMissingPoint(piece.Triangles, "triangle");
    }
    if (!missing.empty())
    {
      return missing;
    }
    if (!HasCells(piece))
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

// A cell as its corners' positions, sorted (a triangle's fourth is +infinity): an order of
// the geometry alone, whatever the cell's numbering, rotation or piece.
using CellPlace = std::array<std::array<double, 3>, 4>;

template <std::size_t N>
CellPlace PlaceOf(const MeshPiece& piece, const std::array<Index, N>& cell)
{
  constexpr double none = std::numeric_limits<double>::infinity();
  CellPlace place;
  place.fill({ none, none, none });
  for (std::size_t i = 0; i < N; ++i)
  {
    const Vector3& x = piece.Points[cell[i]];
    place[i] = { x.x(), x.y(), x.z() };
  }
  std::sort(place.begin(), place.end());
  return place;
}

// Merged points at one position (the two sides of a slit, two corners of a cell put at one
// place) follow each other in the curve order, among themselves in the order of their keys:
// the input's numbering in a serial run, the global ids in a distributed one, which need not
// agree. They are put in an order of the geometry instead, by the smallest of the cells that
// use them (CellPlace), so the serial and the distributed numbering are the same; the keys
// decide only between points that no cell tells apart.
void OrderCoincidentPoints(const std::vector<MeshPiece>& pieces, MergedMesh& merged)
{
  const std::size_t n = merged.Points.size();
  std::vector<std::pair<std::size_t, std::size_t>> runs; // [first, last) of each
  for (std::size_t first = 0, last = 1; first < n; first = last++)
  {
    while (last < n && merged.Points[last] == merged.Points[first])
    {
      ++last;
    }
    if (last - first > 1)
    {
      runs.emplace_back(first, last);
    }
  }
  if (runs.empty())
  {
    return; // the usual case: no two points at one place
  }
  std::vector<std::uint8_t> coincident(n, 0);
  std::unordered_map<Index, CellPlace> smallest;
  for (const auto& [first, last] : runs)
  {
    for (std::size_t m = first; m < last; ++m)
    {
      coincident[m] = 1;
      CellPlace& place = smallest[static_cast<Index>(m)];
      for (auto& corner : place)
      {
        corner.fill(std::numeric_limits<double>::infinity());
      }
    }
  }
  const auto visit = [&](std::size_t p, const auto& cells) {
    for (const auto& cell : cells)
    {
      for (Index v : cell)
      {
        const Index m = merged.PointOf[p][v];
        if (coincident[m])
        {
          smallest[m] = std::min(smallest[m], PlaceOf(pieces[p], cell));
        }
      }
    }
  };
  for (std::size_t p = 0; p < pieces.size(); ++p)
  {
    visit(p, pieces[p].Quads);
    visit(p, pieces[p].Triangles);
  }
  std::unordered_map<Index, Index> moved; // old merged index -> new
  for (const auto& [first, last] : runs)
  {
    std::vector<Index> order(last - first);
    std::iota(order.begin(), order.end(), static_cast<Index>(first));
    std::stable_sort(order.begin(), order.end(),
      [&](Index a, Index b) { return smallest[a] < smallest[b]; });
    std::vector<std::uint8_t> pinned(order.size());
    std::vector<double> size(merged.Size.empty() ? 0 : order.size());
    for (std::size_t k = 0; k < order.size(); ++k)
    {
      moved[order[k]] = static_cast<Index>(first + k);
      pinned[k] = merged.Pinned[order[k]];
      if (!size.empty())
      {
        size[k] = merged.Size[order[k]];
      }
    }
    std::copy(pinned.begin(), pinned.end(), merged.Pinned.begin() + first);
    std::copy(size.begin(), size.end(), merged.Size.begin() + (size.empty() ? 0 : first));
  }
  for (std::vector<Index>& pointOf : merged.PointOf)
  {
    for (Index& m : pointOf)
    {
      if (m >= 0 && coincident[m])
      {
        m = moved[m];
      }
    }
  }
}

template <std::size_t N>
std::array<Index, N> SmallestFirst(const std::array<Index, N>& cell)
{
  const std::size_t start =
    static_cast<std::size_t>(std::min_element(cell.begin(), cell.end()) - cell.begin());
  std::array<Index, N> rotated;
  for (std::size_t i = 0; i < N; ++i)
  {
    rotated[i] = cell[(start + i) % N];
  }
  return rotated;
}

// The pieces' cells of one kind (CellsOf picks quads or triangles) in merged point numbers,
// each once: rotated so the smallest point comes first, sorted; cellOf[p][c] is where piece
// p's cell c went.
template <std::size_t N, typename CellsOf>
std::vector<std::array<Index, N>> MergeCells(const std::vector<MeshPiece>& pieces,
  const std::vector<std::vector<Index>>& pointOf, CellsOf&& cellsOf,
  std::vector<std::vector<Index>>& cellOf)
{
  struct CellEntry
  {
    std::array<Index, N> Corners;
    Index Piece;
    Index Local;
  };
  std::vector<CellEntry> cells;
  std::size_t given = 0;
  for (const MeshPiece& piece : pieces)
  {
    given += cellsOf(piece).size();
  }
  cells.reserve(given);
  cellOf.resize(pieces.size());
  for (std::size_t p = 0; p < pieces.size(); ++p)
  {
    const std::vector<std::array<Index, N>>& pieceCells = cellsOf(pieces[p]);
    cellOf[p].assign(pieceCells.size(), -1);
    for (std::size_t c = 0; c < pieceCells.size(); ++c)
    {
      std::array<Index, N> corners;
      for (std::size_t i = 0; i < N; ++i)
      {
        corners[i] = pointOf[p][pieceCells[c][i]];
      }
      cells.push_back({ SmallestFirst(corners), static_cast<Index>(p), static_cast<Index>(c) });
    }
  }
  std::sort(cells.begin(), cells.end(), [](const CellEntry& a, const CellEntry& b) {
    return std::tie(a.Corners, a.Piece, a.Local) < std::tie(b.Corners, b.Piece, b.Local);
  });
  std::vector<std::array<Index, N>> merged;
  merged.reserve(cells.size());
  for (std::size_t e = 0; e < cells.size(); ++e)
  {
    if (e == 0 || cells[e].Corners != cells[e - 1].Corners)
    {
      merged.push_back(cells[e].Corners);
    }
    cellOf[cells[e].Piece][cells[e].Local] = static_cast<Index>(merged.size() - 1);
  }
  // Shared cells were given more than once: hand back the room they took.
  merged.shrink_to_fit();
  return merged;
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
  // Points of different pieces are joined by their global ids alone: equal coordinates cannot
  // tell a point two pieces share from the two sides of a slit, which a lone piece keeps
  // apart.
  const bool lonePiece = std::count_if(pieces.begin(), pieces.end(), HasCells) <= 1;
  if (!identities && !lonePiece)
  {
    merged.Error = "the pieces have no global point ids, which is how their shared points are "
                   "found (equal coordinates could be one point the cut runs through or the two "
                   "sides of a slit): give every point of the whole mesh its own global id "
                   "before the mesh is cut into pieces";
    return merged;
  }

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
    for (const Triangle& triangle : piece.Triangles)
    {
      for (Index v : triangle)
      {
        pointOf[v] = 0;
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
      const std::int64_t key = identities ? piece.Identity[i] : static_cast<std::int64_t>(i);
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
  OrderCoincidentPoints(pieces, merged);

  // The cells, each once.
  merged.Quads = MergeCells<4>(pieces, merged.PointOf,
    [](const MeshPiece& piece) -> const std::vector<Quad>& { return piece.Quads; },
    merged.QuadOf);
  merged.Triangles = MergeCells<3>(pieces, merged.PointOf,
    [](const MeshPiece& piece) -> const std::vector<Triangle>& { return piece.Triangles; },
    merged.TriangleOf);
  // Shared points were given more than once: hand back the room they took.
  merged.Points.shrink_to_fit();
  merged.Pinned.shrink_to_fit();
  merged.Size.shrink_to_fit();
  return merged;
}
} // namespace ElasticQuad
