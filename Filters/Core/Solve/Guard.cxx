#include "Solve/Guard.h"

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
  // Halve the moves of the vertices of spoilt quads a few times, then put them back where
  // they were; repeat until no quad is spoilt. This ends: every round puts at least one more
  // vertex back, and the old positions spoil no quad.
  const Index count = static_cast<Index>(movableList.size());
  Index total = 0;
  const Index numberOfQuads = static_cast<Index>(mesh.Quads.size());
  std::vector<std::uint8_t> badQuad(numberOfQuads, 0);
  // What each quad may rise to: the bound, or the worst quad around any of its vertices
  // before the move, whichever is larger (the guard of KeepsQuadsAcceptable, mesh-wide).
  std::vector<double> oldDistortion(numberOfQuads);
  parallelFor(numberOfQuads, [&](Index begin, Index end) {
    for (Index q = begin; q < end; ++q)
    {
      oldDistortion[q] = QuadDistortion(QuadCorners(positions, mesh.Quads[q]));
    }
  });
  std::vector<double> allowed(numberOfQuads);
  parallelFor(numberOfQuads, [&](Index begin, Index end) {
    for (Index q = begin; q < end; ++q)
    {
      double worst = distortionBound;
      for (const Index v : mesh.Quads[q])
      {
        for (Index i = mesh.VertexQuadOffsets[v]; i < mesh.VertexQuadOffsets[v + 1];
             ++i)
        {
          worst = std::max(worst, oldDistortion[mesh.VertexQuads[i]]);
        }
      }
      allowed[q] = worst;
    }
  });
  for (int pass = 0;; ++pass)
  {
    std::atomic<bool> anyBad{ false };
    parallelFor(numberOfQuads, [&](Index begin, Index end) {
      bool found = false;
      for (Index q = begin; q < end; ++q)
      {
        badQuad[q] = BecomesUnacceptable(positions, next, mesh.Quads[q], allowed[q]) ? 1 : 0;
        found = found || badQuad[q];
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
        for (Index i = mesh.VertexQuadOffsets[v]; i < mesh.VertexQuadOffsets[v + 1];
             ++i)
        {
          touchesBad = touchesBad || badQuad[mesh.VertexQuads[i]];
        }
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
