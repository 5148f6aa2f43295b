#include "Elastic/Guard.h"

#include "Quality/OddyDistortion.h"

#include <algorithm>
#include <atomic>

namespace ElasticQuad
{
namespace
{
// The quad's moving corners (Springs.h) with P at p.
MovingCorners MovingCornersAt(const DiagonalSpringInput& quad, const Vector2& p)
{
  return MovingCornersOf(p, quad.J, quad.Pi, quad.K);
}

// The corner at Pi, which does not move with P.
double FixedCornerDistortion(const DiagonalSpringInput& quad)
{
  return CornerDistortion(quad.K - quad.Pi, quad.J - quad.Pi);
}

// How many times a Jacobi sweep halves the moves around a quad that the simultaneous moves
// would spoil (see BecomesUnacceptable), before it puts those vertices back where they were.
constexpr int MaximumPullBacks = 8;

// The mesh-wide form of KeepsQuadsAcceptable: true when the quad, going from `before` to
// `after`, loses a valid corner or rises above `allowed`.
bool BecomesUnacceptable(const std::vector<Vector2>& before, const std::vector<Vector2>& after,
  const Quad& quad, double allowed)
{
  const std::array<Vector2, 4> old = QuadCorners(before, quad);
  const std::array<Vector2, 4> now = QuadCorners(after, quad);
  for (int i = 0; i < 4; ++i)
  {
    const int next = (i + 1) % 4;
    const int previous = (i + 3) % 4;
    if (IsValidCorner(old[next] - old[i], old[previous] - old[i]) &&
      !IsValidCorner(now[next] - now[i], now[previous] - now[i]))
    {
      return true;
    }
  }
  return QuadDistortion(now) > allowed;
}

// The same for a triangle.
bool BecomesUnacceptable(const std::vector<Vector2>& before, const std::vector<Vector2>& after,
  const Triangle& triangle, double allowed)
{
  const CornerAreaAndDistortion now = TriangleDistortionAndArea(TriangleCorners(after, triangle));
  return (!(now.Area > 0.0) && !IsInvertedTriangle(TriangleCorners(before, triangle))) ||
    now.Distortion > allowed;
}

// The triangle {P, B, C} with P at p.
CornerAreaAndDistortion TriangleWithVertexAt(const TriangleSpringInput& triangle, const Vector2& p)
{
  return TriangleDistortionAndArea({ p, triangle.B, triangle.C });
}
} // namespace

double QuadDistortionWithVertexAt(const DiagonalSpringInput& quad, const Vector2& p)
{
  // QuadDistortion({P, J, Pi, K}) written out (eq. 13, the corners of QuadCornerDistortions
  // with the same edges): called for every quad of every vertex solve, and the generic loop
  // over a copied array cost a tenth of a sweep.
  const MovingCorners corners = MovingCornersAt(quad, p);
  return std::max({ CornerDistortion(corners.Next[0], corners.Previous[0]),
    CornerDistortion(corners.Next[1], corners.Previous[1]), FixedCornerDistortion(quad),
    CornerDistortion(corners.Next[2], corners.Previous[2]) });
}

double WorstDistortionAround(const VertexSprings& springs, const Vector2& p)
{
  double worst = 0.0;
  for (const DiagonalSpringInput& quad : springs.Diagonals)
  {
    worst = std::max(worst, QuadDistortionWithVertexAt(quad, p));
  }
  for (const TriangleSpringInput& triangle : springs.Triangles)
  {
    worst = std::max(worst, TriangleWithVertexAt(triangle, p).Distortion);
  }
  return worst;
}

// KeepsQuadsAcceptable with the allowed distortion already known (it is the same for every
// trial of one line search). When the move is acceptable, *worstAtTo is the largest quad
// distortion with the vertex at `to`: the next Newton iteration's WorstDistortionAround,
// which it therefore need not compute again.
//
// Most trials are rejected (in the first sweep from a raw mesh, 88 % of all trials, nearly
// all for the distortion bound), so a rejection is made cheap without changing any decision:
// - a trial is rejected at the first moving corner that is lost or above `allowed`: the
//   verdict is an "or" over the corners, whichever is found first;
// - the check starts at the quad that rejected the previous trial of this solve
//   (*firstQuad, updated), as a step halved keeps mostly the same quad above the bound; the
//   verdict is an "and" over the quads and *worstAtTo a maximum, neither depends on order;
// - the corner at Pi, which P does not move, never decides: `allowed` is at least the worst
//   quad where the vertex stands, that corner's value included, so it enters only
//   *worstAtTo of an accepted move, as the largest of them (worstFixedCorner).
bool KeepsQuadsWithin(const VertexSprings& springs, double worstFixedCorner, const Vector2& from,
  const Vector2& to, double allowed, std::size_t* firstQuad, double* worstAtTo)
{
  const std::size_t count = springs.Diagonals.size();
  double worst = 0.0;
  for (std::size_t n = 0, q = *firstQuad; n < count; ++n, q = q + 1 == count ? 0 : q + 1)
  {
    const DiagonalSpringInput& quad = springs.Diagonals[q];
    // A corner valid before the move must stay valid. Each moving corner's area and
    // distortion at `to` come from one evaluation (written out for the three corners: this
    // runs for every quad of every line-search trial, and a loop over the corners measured
    // 4 % slower).
    const MovingCorners after = MovingCornersAt(quad, to);
    const auto keepsCorner = [&](int i) {
      const CornerAreaAndDistortion corner =
        CornerDistortionAndArea(after.Next[i], after.Previous[i]);
      worst = std::max(worst, corner.Distortion);
      if (corner.Area > 0.0)
      {
        return !(corner.Distortion > allowed);
      }
      const MovingCorners before = MovingCornersAt(quad, from);
      return !IsValidCorner(before.Next[i], before.Previous[i]) && !(corner.Distortion > allowed);
    };
    if (!keepsCorner(0) || !keepsCorner(1) || !keepsCorner(2))
    {
      *firstQuad = q;
      return false;
    }
  }
  // A triangle's distortion moves with P at every corner, so it has no fixed part.
  for (const TriangleSpringInput& triangle : springs.Triangles)
  {
    const CornerAreaAndDistortion after = TriangleWithVertexAt(triangle, to);
    worst = std::max(worst, after.Distortion);
    const bool lost = !(after.Area > 0.0) && TriangleWithVertexAt(triangle, from).Area > 0.0;
    if (lost || after.Distortion > allowed)
    {
      return false;
    }
  }
  if (worstAtTo != nullptr)
  {
    *worstAtTo = std::max(worst, worstFixedCorner);
  }
  return true;
}

double WorstFixedCorner(const VertexSprings& springs)
{
  double worst = 0.0;
  for (const DiagonalSpringInput& quad : springs.Diagonals)
  {
    worst = std::max(worst, FixedCornerDistortion(quad));
  }
  return worst;
}

bool KeepsQuadsAcceptable(const VertexSprings& springs, const Vector2& from, const Vector2& to,
  double distortionBound)
{
  std::size_t firstQuad = 0;
  return KeepsQuadsWithin(springs, 0.0, from, to,
    std::max(WorstDistortionAround(springs, from), distortionBound), &firstQuad, nullptr);
}

Index PullBackSpoilingMoves(const QuadMesh& mesh, const std::vector<Index>& movableList,
  double distortionBound, const ParallelFor& parallelFor, const std::vector<Vector2>& positions,
  std::vector<Vector2>& next)
{
  // Halve the moves of the vertices of spoilt cells a few times, then put them back where
  // they were; repeat until no cell is spoilt. This ends: every round puts at least one more
  // vertex back, and the old positions spoil no cell. Cells are numbered quads first, then
  // triangles.
  const Index count = static_cast<Index>(movableList.size());
  Index total = 0;
  const Index numberOfQuads = static_cast<Index>(mesh.Quads.size());
  const Index numberOfCells = numberOfQuads + static_cast<Index>(mesh.Triangles.size());
  std::vector<std::uint8_t> badCell(numberOfCells, 0);
  // Calls visit(cell) for each quad and triangle at v.
  const auto forEachCellAt = [&](Index v, auto&& visit) {
    for (Index i = mesh.VertexQuadOffsets[v]; i < mesh.VertexQuadOffsets[v + 1]; ++i)
    {
      visit(mesh.VertexQuads[i]);
    }
    for (Index i = mesh.VertexTriangleOffsets[v]; i < mesh.VertexTriangleOffsets[v + 1]; ++i)
    {
      visit(numberOfQuads + mesh.VertexTriangles[i]);
    }
  };
  // Calls visit(v) for each vertex of the cell.
  const auto forEachVertexOf = [&](Index cell, auto&& visit) {
    if (cell < numberOfQuads)
    {
      for (const Index v : mesh.Quads[cell])
      {
        visit(v);
      }
    }
    else
    {
      for (const Index v : mesh.Triangles[cell - numberOfQuads])
      {
        visit(v);
      }
    }
  };
  // What each cell may rise to: the bound, or the worst cell around any of its vertices
  // before the move, whichever is larger (the guard of KeepsQuadsAcceptable, mesh-wide).
  std::vector<double> oldDistortion(numberOfCells);
  parallelFor(numberOfCells, [&](Index begin, Index end) {
    for (Index c = begin; c < end; ++c)
    {
      oldDistortion[c] = c < numberOfQuads
        ? QuadDistortion(QuadCorners(positions, mesh.Quads[c]))
        : TriangleDistortion(TriangleCorners(positions, mesh.Triangles[c - numberOfQuads]));
    }
  });
  std::vector<double> allowed(numberOfCells);
  parallelFor(numberOfCells, [&](Index begin, Index end) {
    for (Index c = begin; c < end; ++c)
    {
      double worst = distortionBound;
      forEachVertexOf(c, [&](Index v) {
        forEachCellAt(v, [&](Index other) { worst = std::max(worst, oldDistortion[other]); });
      });
      allowed[c] = worst;
    }
  });
  for (int pass = 0;; ++pass)
  {
    std::atomic<bool> anyBad{ false };
    parallelFor(numberOfCells, [&](Index begin, Index end) {
      bool found = false;
      for (Index c = begin; c < end; ++c)
      {
        const bool bad = c < numberOfQuads
          ? BecomesUnacceptable(positions, next, mesh.Quads[c], allowed[c])
          : BecomesUnacceptable(positions, next, mesh.Triangles[c - numberOfQuads], allowed[c]);
        badCell[c] = bad ? 1 : 0;
        found = found || bad;
      }
      if (found)
      {
        anyBad = true;
      }
    });
    if (!anyBad)
    {
      break;
    }
    const bool putBack = pass >= MaximumPullBacks;
    std::atomic<Index> cutBack{ 0 };
    parallelFor(count, [&](Index begin, Index end) {
      Index local = 0;
      for (Index n = begin; n < end; ++n)
      {
        const Index v = movableList[n];
        bool touchesBad = false;
        forEachCellAt(v, [&](Index cell) { touchesBad = touchesBad || badCell[cell]; });
        if (touchesBad && next[v] != positions[v])
        {
          next[v] = putBack ? positions[v] : 0.5 * (positions[v] + next[v]);
          ++local;
        }
      }
      cutBack += local;
    });
    total += cutBack;
  }

  return total;
}

} // namespace ElasticQuad
