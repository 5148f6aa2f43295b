#include "Solve/GlobalPredictor.h"

#include "Quality/OddyDistortion.h"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/Sparse>

#include <algorithm>
#include <cmath>

namespace ElasticQuad
{
namespace
{
using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;
using Preconditioner = Eigen::IncompleteCholesky<double, Eigen::Lower, Eigen::AMDOrdering<int>>;

constexpr double SquareDiagonal = 1.4142135623730951; // sqrt(2)
// A round's step is halved at most this many times ...
constexpr int MaximumHalvings = 4;
// ... while the acceptance test puts back more than this share of the free vertices.
constexpr double AcceptedPutBackShare = 0.01;

// The free vertices' unknown numbers (ascending in the vertex number), -1 elsewhere.
std::vector<int> NumberUnknowns(
  const QuadMesh& mesh, const std::vector<std::uint8_t>& movable, int& count)
{
  std::vector<int> unknown(mesh.NumberOfPoints, -1);
  count = 0;
  for (Index v = 0; v < mesh.NumberOfPoints; ++v)
  {
    if (movable[v] == 1 && mesh.IsUsed(v))
    {
      unknown[v] = count++;
    }
  }
  return unknown;
}

// The system's matrix: column i (= row i, it is symmetric) of free vertex v holds the sum of
// the stiffnesses at v (times 1 + the regularisation) on the diagonal and minus the stiffness
// of each spring to a free vertex (springs between the same two vertices summed).
SparseMatrix AssembleMatrix(const QuadMesh& mesh, const std::vector<double>& size,
  const std::vector<int>& unknown, int count)
{
  std::vector<PredictorSpring> springs;
  std::vector<std::pair<int, double>> column;
  // Two passes: count each column's entries (to reserve them), then fill.
  SparseMatrix matrix(count, count);
  std::vector<int> columnSizes(count, 0);
  for (int pass = 0; pass < 2; ++pass)
  {
    for (Index v = 0; v < mesh.NumberOfPoints; ++v)
    {
      const int i = unknown[v];
      if (i < 0)
      {
        continue;
      }
      PredictorSpringsAt(mesh, size, v, springs);
      column.clear();
      double diagonal = 0.0;
      for (const PredictorSpring& spring : springs)
      {
        diagonal += spring.Stiffness;
        const int j = unknown[spring.Other];
        if (j >= 0)
        {
          column.emplace_back(j, -spring.Stiffness);
        }
      }
      column.emplace_back(i, diagonal * (1.0 + PredictorRegularisation));
      std::sort(column.begin(), column.end(),
        [](const auto& a, const auto& b) { return a.first < b.first; });
      // Merge the entries of the same row (a diagonal that is also a side of another quad).
      std::size_t kept = 0;
      for (std::size_t e = 0; e < column.size(); ++e)
      {
        if (kept > 0 && column[kept - 1].first == column[e].first)
        {
          column[kept - 1].second += column[e].second;
        }
        else
        {
          column[kept++] = column[e];
        }
      }
      column.resize(kept);
      if (pass == 0)
      {
        columnSizes[i] = static_cast<int>(kept);
      }
      else
      {
        for (const auto& [row, value] : column)
        {
          matrix.insert(row, i) = value;
        }
      }
    }
    if (pass == 0)
    {
      matrix.reserve(columnSizes);
    }
  }
  matrix.makeCompressed();
  return matrix;
}

// The right-hand side of one round, one column per coordinate, for the move u from `current`:
// for free vertex v, the sum over its springs of k (L d - (x_v - x_other)), d the unit direction
// from the other end to v (the frozen energy's negative half-gradient at `current`; the
// regularisation's pull is 0 there). It depends on differences of positions only, so a moved
// or rotated mesh gets the same (moved or rotated) forces.
Eigen::MatrixX2d SpringForces(const QuadMesh& mesh, const std::vector<double>& size,
  const std::vector<int>& unknown, int count, const std::vector<Vector2>& current)
{
  Eigen::MatrixX2d forces(count, 2);
  std::vector<PredictorSpring> springs;
  for (Index v = 0; v < mesh.NumberOfPoints; ++v)
  {
    const int i = unknown[v];
    if (i < 0)
    {
      continue;
    }
    PredictorSpringsAt(mesh, size, v, springs);
    Vector2 f = Vector2::Zero();
    for (const PredictorSpring& spring : springs)
    {
      const Vector2 w = current[v] - current[spring.Other];
      const double length = w.norm();
      if (length > 0.0)
      {
        f += (spring.Stiffness * (spring.RestLength - length) / length) * w;
      }
    }
    forces.row(i) = f.transpose();
  }
  return forces;
}

// Preconditioned conjugate gradients for A U = F with both columns at once and scalar steps
// from the Frobenius inner product: CG on the system I_2 (x) A, so a rotation of the plane
// (F -> F R^T) rotates the iterates alike and the stop (|R| <= tolerance |F|) is the same.
// Solving x and y apart would stop each at its own iteration and break that. Returns the
// iterations made.
int BlockConjugateGradients(const SparseMatrix& matrix, const Preconditioner& preconditioner,
  const Eigen::MatrixX2d& forces, double tolerance, int maximumIterations, Eigen::MatrixX2d& u)
{
  u.setZero(forces.rows(), 2);
  const double target = tolerance * forces.norm();
  Eigen::MatrixX2d residual = forces;
  if (residual.norm() <= target || forces.norm() == 0.0)
  {
    return 0;
  }
  Eigen::MatrixX2d z = preconditioner.solve(residual);
  Eigen::MatrixX2d direction = z;
  Eigen::MatrixX2d product(forces.rows(), 2);
  double rz = (residual.array() * z.array()).sum();
  int iteration = 0;
  while (iteration < maximumIterations)
  {
    ++iteration;
    product.noalias() = matrix * direction;
    const double curvature = (direction.array() * product.array()).sum();
    if (!(curvature > 0.0))
    {
      break; // no descent left (rounding at the solution)
    }
    const double alpha = rz / curvature;
    u += alpha * direction;
    residual -= alpha * product;
    if (residual.norm() <= target)
    {
      break;
    }
    z = preconditioner.solve(residual);
    const double rzNext = (residual.array() * z.array()).sum();
    direction = z + (rzNext / rz) * direction;
    rz = rzNext;
  }
  return iteration;
}

std::array<Vector2, 4> QuadCorners(const Quad& quad, const std::vector<Vector2>& positions)
{
  return { positions[quad[0]], positions[quad[1]], positions[quad[2]], positions[quad[3]] };
}

std::array<Vector2, 3> TriangleCorners(
  const Triangle& triangle, const std::vector<Vector2>& positions)
{
  return { positions[triangle[0]], positions[triangle[1]], positions[triangle[2]] };
}

// The Oddy distortion of cell c (quads first, then triangles) at `positions`.
double CellDistortion(const QuadMesh& mesh, std::size_t c, const std::vector<Vector2>& positions)
{
  if (c < mesh.Quads.size())
  {
    return QuadDistortion(QuadCorners(mesh.Quads[c], positions));
  }
  return TriangleDistortion(TriangleCorners(mesh.Triangles[c - mesh.Quads.size()], positions));
}

// Whether cell c at `trial` is acceptable: not inverted, and its distortion at most `allowed`.
bool AcceptableCell(
  const QuadMesh& mesh, std::size_t c, const std::vector<Vector2>& trial, double allowed)
{
  if (c < mesh.Quads.size())
  {
    const std::array<Vector2, 4> corners = QuadCorners(mesh.Quads[c], trial);
    return !IsInvertedQuad(corners) && QuadDistortion(corners) <= allowed;
  }
  const std::array<Vector2, 3> corners =
    TriangleCorners(mesh.Triangles[c - mesh.Quads.size()], trial);
  return !IsInvertedTriangle(corners) && TriangleDistortion(corners) <= allowed;
}

// Puts back the moved vertices of every unacceptable cell until none is left; returns how many
// vertices were put back. The cells to look at after the first pass are those around a vertex
// just put back (no other cell changed).
Index PutBackUnacceptableMoves(const QuadMesh& mesh, const std::vector<Vector2>& before,
  double allowed, std::vector<Vector2>& trial)
{
  const std::size_t cells = mesh.Quads.size() + mesh.Triangles.size();
  const auto cellVertices = [&](std::size_t c, auto&& visit) {
    if (c < mesh.Quads.size())
    {
      for (Index v : mesh.Quads[c])
      {
        visit(v);
      }
    }
    else
    {
      for (Index v : mesh.Triangles[c - mesh.Quads.size()])
      {
        visit(v);
      }
    }
  };
  std::vector<std::size_t> toCheck(cells);
  for (std::size_t c = 0; c < cells; ++c)
  {
    toCheck[c] = c;
  }
  std::vector<std::uint8_t> queued(cells, 0);
  std::vector<Index> putBack;
  Index reverted = 0;
  while (!toCheck.empty())
  {
    putBack.clear();
    for (std::size_t c : toCheck)
    {
      bool moved = false;
      cellVertices(c, [&](Index v) { moved = moved || trial[v] != before[v]; });
      if (moved && !AcceptableCell(mesh, c, trial, allowed))
      {
        cellVertices(c, [&](Index v) {
          if (trial[v] != before[v])
          {
            putBack.push_back(v);
          }
        });
      }
    }
    std::vector<std::size_t> next;
    for (Index v : putBack)
    {
      if (trial[v] == before[v])
      {
        continue; // listed by two cells
      }
      trial[v] = before[v];
      ++reverted;
      for (Index q = mesh.VertexQuadOffsets[v]; q < mesh.VertexQuadOffsets[v + 1]; ++q)
      {
        const std::size_t c = static_cast<std::size_t>(mesh.VertexQuads[q]);
        if (!queued[c])
        {
          queued[c] = 1;
          next.push_back(c);
        }
      }
      for (Index t = mesh.VertexTriangleOffsets[v]; t < mesh.VertexTriangleOffsets[v + 1]; ++t)
      {
        const std::size_t c = mesh.Quads.size() + static_cast<std::size_t>(mesh.VertexTriangles[t]);
        if (!queued[c])
        {
          queued[c] = 1;
          next.push_back(c);
        }
      }
    }
    for (std::size_t c : next)
    {
      queued[c] = 0;
    }
    std::sort(next.begin(), next.end());
    toCheck.swap(next);
  }
  return reverted;
}
} // namespace

void PredictorSpringsAt(const QuadMesh& mesh, const std::vector<double>& size, Index v,
  std::vector<PredictorSpring>& springs)
{
  springs.clear();
  for (Index n = mesh.NeighbourOffsets[v]; n < mesh.NeighbourOffsets[v + 1]; ++n)
  {
    const Index u = mesh.Neighbours[n];
    const double rest = 0.5 * (size[v] + size[u]);
    springs.push_back({ u, rest, 1.0 / rest });
  }
  for (Index q = mesh.VertexQuadOffsets[v]; q < mesh.VertexQuadOffsets[v + 1]; ++q)
  {
    const Quad& quad = mesh.Quads[mesh.VertexQuads[q]];
    const int corner = mesh.VertexQuadCorners[q];
    const double meanSize = 0.25 * (size[quad[0]] + size[quad[1]] + size[quad[2]] + size[quad[3]]);
    const double rest = SquareDiagonal * meanSize;
    springs.push_back({ quad[(corner + 2) % 4], rest, 1.0 / rest });
  }
}

PredictionResult PredictPositions(const QuadMesh& mesh, const std::vector<double>& size,
  const std::vector<std::uint8_t>& movable, double distortionBound,
  const GlobalPredictorSettings& settings, std::vector<Vector2>& positions,
  const StageProgress& progress)
{
  PredictionResult result;
  int count = 0;
  const std::vector<int> unknown = NumberUnknowns(mesh, movable, count);
  if (count == 0 || settings.Rounds <= 0)
  {
    return result;
  }
  // The preconditioner keeps a reference to the matrix: it must outlive the solves.
  const SparseMatrix matrix = AssembleMatrix(mesh, size, unknown, count);
  Preconditioner preconditioner(matrix);
  if (preconditioner.info() != Eigen::Success)
  {
    return result; // the factorisation failed: no prediction, the sweeps start as they would
  }
  std::vector<Vector2> before;
  std::vector<Vector2> target = positions;
  Eigen::MatrixX2d move;
  // The worst cell may not get worse than max(the bound, the worst cell of the input): the
  // promise the sweeps' guard keeps too.
  double allowed = distortionBound;
  const std::size_t cells = mesh.Quads.size() + mesh.Triangles.size();
  for (std::size_t c = 0; c < cells; ++c)
  {
    allowed = std::max(allowed, CellDistortion(mesh, c, positions));
  }
  for (int round = 0; round < settings.Rounds; ++round)
  {
    if (progress && !progress(RunStage::Sweeps, 0.0))
    {
      result.Stopped = true;
      return result;
    }
    before = positions;
    result.Iterations += BlockConjugateGradients(matrix, preconditioner,
      SpringForces(mesh, size, unknown, count, before), settings.Tolerance,
      std::max(1, settings.Iterations), move);
    for (Index v = 0; v < mesh.NumberOfPoints; ++v)
    {
      const int i = unknown[v];
      const Vector2 step(i >= 0 ? move(i, 0) : 0.0, i >= 0 ? move(i, 1) : 0.0);
      target[v] = i >= 0 && step.allFinite() ? Vector2(before[v] + step) : before[v];
    }
    // The whole step, then shorter ones while the acceptance test puts back more than a
    // small share of the moves (a step too long for the mesh spoils cells everywhere, and
    // putting back their vertices spreads: a shorter step keeps more of the prediction).
    Index reverted = 0;
    for (int halving = 0; halving <= MaximumHalvings; ++halving)
    {
      const double fraction = std::ldexp(1.0, -halving);
      for (Index v = 0; v < mesh.NumberOfPoints; ++v)
      {
        positions[v] = halving == 0 ? target[v] : before[v] + fraction * (target[v] - before[v]);
      }
      reverted = PutBackUnacceptableMoves(mesh, before, allowed, positions);
      if (reverted <= static_cast<Index>(AcceptedPutBackShare * count))
      {
        break;
      }
    }
    result.RevertedVertices += reverted;
    ++result.Rounds;
  }
  return result;
}
} // namespace ElasticQuad
