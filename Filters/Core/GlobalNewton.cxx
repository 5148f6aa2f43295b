#include "GlobalNewton.h"

#include "OddyDistortion.h"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>

namespace ElasticQuad
{
namespace
{
// Outer iterations before the run hands over to coloured Gauss-Seidel sweeps.
constexpr int MaximumNewtonIterations = 60;
// Halvings of the whole step before the line search gives up (and the sweeps take over).
constexpr int MaximumStepHalvings = 12;
// As in the per-vertex solve: no vertex moves more than half its size in one step.
constexpr double MaximumStepInSizes = 0.5;
// Line-search failures after which Newton hands over to the sweeps for good, and the
// coloured Gauss-Seidel sweeps run after each earlier failure.
constexpr int MaximumStalls = 10;
constexpr int SweepsPerStall = 10;
// Krylov iterations per linear solve; the forcing term below usually stops it far earlier.
constexpr int MaximumLinearIterations = 400;
// Eisenstat-Walker choice 2: eta_k = gamma (|F_k| / |F_k-1|)^2, safeguarded, in
// [MinimumForcing, MaximumForcing]; eta_0 = InitialForcing.
constexpr double ForcingGamma = 0.9;
constexpr double InitialForcing = 0.1;
constexpr double MaximumForcing = 0.5;
constexpr double MinimumForcing = 1e-6;
// Incomplete LU with threshold: entries below this times the row norm are dropped, and each
// row of L and U keeps at most this many times its original count.
constexpr double PreconditionerDropTolerance = 1e-4;
constexpr int PreconditionerFillFactor = 10;

// Block sparsity among the unknowns: unknown i couples to every movable vertex that shares a
// quad with it (its side neighbours and the far corners of its diagonals) and to itself.
struct UnknownPattern
{
  std::vector<Index> UnknownOf; ///< per vertex, -1 when it does not move
  std::vector<Index> Vertices;  ///< per unknown
  std::vector<Index> Offsets;   ///< block CSR: unknown i's columns are Columns[Offsets[i]..)
  std::vector<Index> Columns;   ///< ascending within a row
  SparseRowMatrix Matrix;       ///< the scalar pattern; values are overwritten per iteration
};

UnknownPattern BuildPattern(const QuadMesh& mesh, const std::vector<std::uint8_t>& movable)
{
  UnknownPattern pattern;
  pattern.UnknownOf.assign(mesh.NumberOfPoints, -1);
  for (Index v = 0; v < mesh.NumberOfPoints; ++v)
  {
    if (movable[v])
    {
      pattern.UnknownOf[v] = static_cast<Index>(pattern.Vertices.size());
      pattern.Vertices.push_back(v);
    }
  }
  const Index unknowns = static_cast<Index>(pattern.Vertices.size());
  pattern.Offsets.assign(1, 0);
  std::vector<Index> row;
  std::vector<Eigen::Triplet<double>> entries;
  for (Index i = 0; i < unknowns; ++i)
  {
    const Index v = pattern.Vertices[i];
    row.clear();
    for (Index n = mesh.VertexQuadOffsets[v]; n < mesh.VertexQuadOffsets[v + 1]; ++n)
    {
      for (const Index other : mesh.Quads[mesh.VertexQuads[n]])
      {
        if (pattern.UnknownOf[other] >= 0)
        {
          row.push_back(pattern.UnknownOf[other]);
        }
      }
    }
    std::sort(row.begin(), row.end());
    row.erase(std::unique(row.begin(), row.end()), row.end());
    for (const Index k : row)
    {
      pattern.Columns.push_back(k);
      for (int r = 0; r < 2; ++r)
      {
        for (int c = 0; c < 2; ++c)
        {
          entries.emplace_back(static_cast<int>(2 * i + r), static_cast<int>(2 * k + c), 0.0);
        }
      }
    }
    pattern.Offsets.push_back(static_cast<Index>(pattern.Columns.size()));
  }
  // Explicit zeros are kept, so row 2i + r holds exactly the pattern's blocks in column
  // order and the value of block p, column c sits at outer[2i + r] + 2p + c.
  pattern.Matrix.resize(2 * unknowns, 2 * unknowns);
  pattern.Matrix.setFromTriplets(entries.begin(), entries.end());
  pattern.Matrix.makeCompressed();
  return pattern;
}

// Writes (adds) 2x2 blocks into one row of unknowns; rows are disjoint between threads.
class RowWriter
{
public:
  RowWriter(const UnknownPattern& pattern, SparseRowMatrix& matrix, Index row)
    : Pattern(pattern), Row(row), Values(matrix.valuePtr()), Outer(matrix.outerIndexPtr())
  {
  }
  void Clear()
  {
    std::fill(Values + Outer[2 * Row], Values + Outer[2 * Row + 2], 0.0);
  }
  /// Adds `block` at the column of `vertex` (nothing when the vertex does not move).
  void Add(Index vertex, const Matrix2& block)
  {
    const Index column = Pattern.UnknownOf[vertex];
    if (column < 0)
    {
      return;
    }
    const Index* begin = Pattern.Columns.data() + Pattern.Offsets[Row];
    const Index* end = Pattern.Columns.data() + Pattern.Offsets[Row + 1];
    const Index position = std::lower_bound(begin, end, column) - begin;
    for (int r = 0; r < 2; ++r)
    {
      double* entry = Values + Outer[2 * Row + r] + 2 * position;
      entry[0] += block(r, 0);
      entry[1] += block(r, 1);
    }
  }

private:
  const UnknownPattern& Pattern;
  Index Row;
  double* Values;
  const int* Outer;
};

// The springs of every diagonal switched to the active-corner Jacobian: the linear model is
// the B-subdifferential element whatever the per-vertex solve uses.
SpringParameters ActiveCornerParameters(SpringParameters parameters)
{
  parameters.Jacobian = DiagonalJacobian::ActiveCorner;
  return parameters;
}

// The ideal rest lengths depend on the quad's vertices (Appendix B's root finding), by
// 40 % of the Jacobian's Frobenius norm on GradedUnstructuredMesh(4, 0.2, 701). That part is
// added by forward differences (step RestLengthStep times the size) once the largest
// per-vertex move has fallen below RestLengthDerivativeBelow, and left out (frozen rest
// lengths, inexact Newton) before. Why not from the start: the ideal diagonal is a min-max
// optimum, so it has kinks where the active corners tie: 88 of the 3,168 one-sided
// derivative pairs differ on that raw mesh (none at the smoothed one), and one-sided
// differences across kinks make a matrix that is no generalized Jacobian; with it from the
// first iteration the line search stalled on (8, 0.2, 701) and (8, 0.2, 3). Measured outer
// iterations to tolerance 1e-4 with the default guard on (4 | 8, 0.2, 701 | 3): frozen
// throughout 28, 56, 24, 49 (+16 sweeps); with the switch at 1e-3: 25, 42, 20, 49 (+16).
constexpr double RestLengthStep = 1e-7;
constexpr double RestLengthDerivativeBelow = 1e-3;

// The ideal rest length's share of the diagonal spring's derivative: f = g(w, L) E with
// dg/dL = -w / L^2 (from g = w/L - w/l), and dL/dx for each of the quad's four vertices by
// forward differences of MakeDiagonalSpring (Appendix B's candidate roots have no handy
// closed-form derivative). Adds E (-w / L^2) (dL/dx_X)^T to block (P, X).
void AddRestLengthDerivative(const std::vector<double>& size, const SpringParameters& parameters,
  const DiagonalSpringInput& diagonal, const Quad& quad, int corner, double stiffness,
  double step, RowWriter& row)
{
  double desiredSides = 0.0;
  for (int i = 0; i < 4; ++i)
  {
    desiredSides += 0.5 * (size[quad[i]] + size[quad[(i + 1) % 4]]);
  }
  auto restLength = [&](const std::array<Vector2, 4>& x) {
    const double actualSides =
      (x[0] - x[1]).norm() + (x[1] - x[2]).norm() + (x[2] - x[3]).norm() + (x[3] - x[0]).norm();
    return MakeDiagonalSpring(x[0], x[1], x[2], x[3], desiredSides, actualSides, parameters)
      .RestLength;
  };
  const std::array<Vector2, 4> x{ diagonal.P, diagonal.J, diagonal.Pi, diagonal.K };
  const double base = restLength(x);
  const Vector2 coefficient =
    -stiffness * (diagonal.P - diagonal.Pi) / (diagonal.RestLength * diagonal.RestLength);
  for (int vertex = 0; vertex < 4; ++vertex)
  {
    Matrix2 block;
    for (int c = 0; c < 2; ++c)
    {
      std::array<Vector2, 4> moved = x;
      moved[vertex][c] += step;
      block.col(c) = coefficient * ((restLength(moved) - base) / step);
    }
    row.Add(quad[(corner + vertex) % 4], block);
  }
}

// Row i of the Jacobian at the positions the springs were gathered at: the (P, P) block is
// VertexForce's (9) + (15), the others follow the header's list.
void WriteJacobianRow(const QuadMesh& mesh, const std::vector<double>& size,
  const SpringParameters& parameters, const VertexSprings& springs, const Matrix2& ownBlock,
  bool restLengthDerivative, Index v, RowWriter& row)
{
  row.Clear();
  row.Add(v, ownBlock);
  for (Index n = mesh.NeighbourOffsets[v]; n < mesh.NeighbourOffsets[v + 1]; ++n)
  {
    const std::size_t side = static_cast<std::size_t>(n - mesh.NeighbourOffsets[v]);
    const SpringForce spring = SideSpring(springs.Position - springs.SideEnds[side],
      springs.SideRestLengths[side], parameters.SideStiffnessC, parameters.SideStiffnessD);
    row.Add(mesh.Neighbours[n], -spring.Jacobian); // g depends on P - Q only
  }
  for (Index n = mesh.VertexQuadOffsets[v]; n < mesh.VertexQuadOffsets[v + 1]; ++n)
  {
    const DiagonalSpringInput& diagonal =
      springs.Diagonals[static_cast<std::size_t>(n - mesh.VertexQuadOffsets[v])];
    const Quad& quad = mesh.Quads[mesh.VertexQuads[n]];
    const int corner = mesh.VertexQuadCorners[n];
    const SpringForce g = StrainDirection(diagonal.P - diagonal.Pi, diagonal.RestLength);
    const QuadDistortionGradients distortion =
      ActiveCornerGradients(diagonal.P, diagonal.J, diagonal.Pi, diagonal.K);
    const double stiffness = parameters.DiagonalWeight * distortion.Value + 1.0; // (14)
    const Vector2 force = parameters.DiagonalWeight * g.Force;
    row.Add(quad[(corner + 1) % 4], force * distortion.Gradient[1].transpose());
    row.Add(quad[(corner + 2) % 4],
      -stiffness * g.Jacobian + force * distortion.Gradient[2].transpose());
    row.Add(quad[(corner + 3) % 4], force * distortion.Gradient[3].transpose());
    if (restLengthDerivative)
    {
      AddRestLengthDerivative(size, parameters, diagonal, quad, corner, stiffness,
        RestLengthStep * size[v], row);
    }
  }
}

// What one evaluation of the whole mesh leaves per unknown.
struct Evaluation
{
  Eigen::VectorXd Residual;          ///< F, zero at held unknowns when asked to hold
  std::vector<double> RelativeMove;  ///< the sweeps' criterion |t| / size
  std::vector<std::uint8_t> Held;    ///< resting at the guard this iteration
};

class GlobalNewtonSolver
{
public:
  GlobalNewtonSolver(const QuadMesh& mesh, const std::vector<double>& size,
    const std::vector<std::uint8_t>& movable, const SmoothingSettings& settings,
    const ParallelFor& parallelFor)
    : Mesh(mesh)
    , Size(size)
    , Settings(settings)
    , LinearModel(ActiveCornerParameters(settings.Springs))
    , For(parallelFor)
    , Pattern(BuildPattern(mesh, movable))
  {
  }

  Index Unknowns() const { return static_cast<Index>(Pattern.Vertices.size()); }
  const UnknownPattern& Unknown() const { return Pattern; }

  /// F, the criterion, the held set and the Jacobian (into Pattern.Matrix) at `positions`.
  /// With `hold` false no unknown is held (the plain system, for tests).
  void EvaluateWithJacobian(const std::vector<Vector2>& positions, bool hold,
    bool restLengthDerivative, Evaluation& out)
  {
    const Index unknowns = Unknowns();
    out.Residual.setZero(2 * unknowns);
    out.RelativeMove.assign(unknowns, 0.0);
    out.Held.assign(unknowns, 0);
    For(unknowns, [&](Index begin, Index end) {
      VertexSprings springs;
      for (Index i = begin; i < end; ++i)
      {
        const Index v = Pattern.Vertices[i];
        GatherVertexSprings(Mesh, positions, Size, Settings.Springs, v, springs);
        const double size = Size[v];
        if (hold)
        {
          const VertexSolution own = SolveVertex(springs, Settings.Springs, Settings.Newton);
          out.RelativeMove[i] = own.Displacement.norm() / size;
        }
        for (DiagonalSpringInput& diagonal : springs.Diagonals)
        {
          diagonal.Jacobian = DiagonalJacobian::ActiveCorner;
        }
        const SpringForce at = VertexForce(springs, LinearModel, Vector2::Zero());
        RowWriter row(Pattern, Pattern.Matrix, i);
        // Held: the vertex's own guarded solve stays within the tolerance although its
        // unconstrained Newton step does not, so the guard, not the springs, holds it.
        const Vector2 free = at.Jacobian.fullPivLu().solve(-at.Force);
        if (hold && out.RelativeMove[i] < Settings.Tolerance &&
          !(free.norm() / size <= Settings.Tolerance))
        {
          out.Held[i] = 1;
          row.Clear();
          row.Add(v, Matrix2::Identity());
          continue;
        }
        out.Residual.segment<2>(2 * i) = at.Force;
        WriteJacobianRow(
          Mesh, Size, LinearModel, springs, at.Jacobian, restLengthDerivative, v, row);
      }
    });
    // A held unknown does not move: its column is removed from the other rows too.
    For(unknowns, [&](Index begin, Index end) {
      double* values = Pattern.Matrix.valuePtr();
      const int* outer = Pattern.Matrix.outerIndexPtr();
      for (Index i = begin; i < end; ++i)
      {
        if (out.Held[i])
        {
          continue;
        }
        for (Index p = Pattern.Offsets[i]; p < Pattern.Offsets[i + 1]; ++p)
        {
          if (out.Held[Pattern.Columns[p]])
          {
            const Index position = p - Pattern.Offsets[i];
            for (int r = 0; r < 2; ++r)
            {
              std::fill_n(values + outer[2 * i + r] + 2 * position, 2, 0.0);
            }
          }
        }
      }
    });
  }

  /// |F| over the unknowns not held, at `positions`.
  double ResidualNorm(const std::vector<Vector2>& positions, const std::vector<std::uint8_t>& held)
  {
    const Index unknowns = Unknowns();
    std::vector<double> squares(unknowns, 0.0);
    For(unknowns, [&](Index begin, Index end) {
      VertexSprings springs;
      for (Index i = begin; i < end; ++i)
      {
        if (held[i])
        {
          continue;
        }
        GatherVertexSprings(Mesh, positions, Size, LinearModel, Pattern.Vertices[i], springs);
        squares[i] = VertexForce(springs, LinearModel, Vector2::Zero()).Force.squaredNorm();
      }
    });
    double sum = 0.0; // serial, in unknown order: the same sum for any thread count
    for (const double square : squares)
    {
      sum += square;
    }
    return std::sqrt(sum);
  }

  SparseRowMatrix& Matrix() { return Pattern.Matrix; }

private:
  const QuadMesh& Mesh;
  const std::vector<double>& Size;
  const SmoothingSettings& Settings;
  const SpringParameters LinearModel;
  const ParallelFor& For;
  UnknownPattern Pattern;
};

// Eisenstat-Walker choice 2 with its safeguard against a sudden drop of the forcing term.
double NextForcing(double previousForcing, double residual, double previousResidual)
{
  const double ratio = residual / previousResidual;
  double forcing = ForcingGamma * ratio * ratio;
  const double safeguard = ForcingGamma * previousForcing * previousForcing;
  if (safeguard > 0.1)
  {
    forcing = std::max(forcing, safeguard);
  }
  return std::clamp(forcing, MinimumForcing, MaximumForcing);
}
} // namespace

QuadDistortionGradients ActiveCornerGradients(
  const Vector2& p, const Vector2& j, const Vector2& pi, const Vector2& k)
{
  // Corner c of {P, J, Pi, K} has edges a to the next and b to the previous vertex, so its
  // value depends on vertex c through -(a + b), on c + 1 through a and on c + 3 through b.
  const std::array<Vector2, 4> x{ p, j, pi, k };
  std::array<CornerDistortionGradient, 4> corner;
  for (int c = 0; c < 4; ++c)
  {
    corner[c] = CornerDistortionWithGradient(x[(c + 1) % 4] - x[c], x[(c + 3) % 4] - x[c]);
  }
  int active = 2; // DistortionOfMovedQuad's order: Pi, then P, J, K on a strict increase
  for (const int c : { 0, 1, 3 })
  {
    if (corner[c].Value > corner[active].Value)
    {
      active = c;
    }
  }
  QuadDistortionGradients result;
  result.Value = corner[active].Value;
  result.Gradient[active] = -(corner[active].WithRespectToA + corner[active].WithRespectToB);
  result.Gradient[(active + 1) % 4] = corner[active].WithRespectToA;
  result.Gradient[(active + 3) % 4] = corner[active].WithRespectToB;
  return result;
}

GlobalSystem AssembleGlobalSystem(const QuadMesh& mesh, const std::vector<double>& size,
  const std::vector<std::uint8_t>& movable, const SpringParameters& parameters,
  const std::vector<Vector2>& positions, const ParallelFor& parallelFor, bool restLengthDerivative)
{
  SmoothingSettings settings;
  settings.Springs = parameters;
  GlobalNewtonSolver solver(mesh, size, movable, settings, parallelFor);
  Evaluation evaluation;
  solver.EvaluateWithJacobian(positions, false, restLengthDerivative, evaluation);
  GlobalSystem system;
  system.Vertices = solver.Unknown().Vertices;
  system.Residual = evaluation.Residual;
  system.Jacobian = solver.Matrix();
  return system;
}

Eigen::VectorXd ResidualWithRestLengthsOf(const QuadMesh& mesh, const std::vector<double>& size,
  const std::vector<std::uint8_t>& movable, const SpringParameters& parameters,
  const std::vector<Vector2>& restPositions, const std::vector<Vector2>& positions)
{
  const SpringParameters model = ActiveCornerParameters(parameters);
  std::vector<Index> vertices;
  for (Index v = 0; v < mesh.NumberOfPoints; ++v)
  {
    if (movable[v])
    {
      vertices.push_back(v);
    }
  }
  Eigen::VectorXd residual(2 * static_cast<Index>(vertices.size()));
  VertexSprings springs;
  for (std::size_t i = 0; i < vertices.size(); ++i)
  {
    const Index v = vertices[i];
    GatherVertexSprings(mesh, restPositions, size, model, v, springs);
    // Same springs, same rest lengths, every end where `positions` puts it.
    springs.Position = positions[v];
    for (Index n = mesh.NeighbourOffsets[v]; n < mesh.NeighbourOffsets[v + 1]; ++n)
    {
      springs.SideEnds[static_cast<std::size_t>(n - mesh.NeighbourOffsets[v])] =
        positions[mesh.Neighbours[n]];
    }
    for (Index n = mesh.VertexQuadOffsets[v]; n < mesh.VertexQuadOffsets[v + 1]; ++n)
    {
      const Quad& quad = mesh.Quads[mesh.VertexQuads[n]];
      const int corner = mesh.VertexQuadCorners[n];
      DiagonalSpringInput& diagonal =
        springs.Diagonals[static_cast<std::size_t>(n - mesh.VertexQuadOffsets[v])];
      diagonal.P = positions[v];
      diagonal.J = positions[quad[(corner + 1) % 4]];
      diagonal.Pi = positions[quad[(corner + 2) % 4]];
      diagonal.K = positions[quad[(corner + 3) % 4]];
    }
    residual.segment<2>(2 * static_cast<Index>(i)) =
      VertexForce(springs, model, Vector2::Zero()).Force;
  }
  return residual;
}

SmoothingResult SmoothMeshGlobalNewton(const QuadMesh& mesh, const std::vector<double>& size,
  const std::vector<std::uint8_t>& movable, const SmoothingSettings& settings,
  const ParallelFor& parallelFor, const SweepObserver& observer, std::vector<Vector2>& positions)
{
  SmoothingResult result;
  GlobalNewtonSolver solver(mesh, size, movable, settings, parallelFor);
  const Index unknowns = solver.Unknowns();
  if (unknowns == 0)
  {
    result.Converged = true;
    return result;
  }
  const std::vector<Index>& vertices = solver.Unknown().Vertices;
  std::vector<Vector2> trial = positions;
  Evaluation evaluation;
  Eigen::VectorXd step;
  Eigen::BiCGSTAB<SparseRowMatrix, Eigen::IncompleteLUT<double>> linear;
  linear.preconditioner().setDroptol(PreconditionerDropTolerance);
  linear.preconditioner().setFillfactor(PreconditionerFillFactor);
  double forcing = InitialForcing;
  double previousResidual = 0.0;
  // Coloured Gauss-Seidel from the current positions, at most `count` sweeps within what is
  // left of the sweep budget; true when the run is over (converged, aborted, budget spent).
  const auto runSweeps = [&](int count) {
    SmoothingSettings polish = settings;
    polish.Mode = SweepMode::ColoredGaussSeidel;
    polish.QualityPatience = 0; // the global mode runs to Tolerance (see Sweeps.h)
    polish.MaximumSweeps = std::min(count, settings.MaximumSweeps - result.Sweeps);
    if (polish.MaximumSweeps <= 0)
    {
      return true;
    }
    const int offset = result.Sweeps;
    const SweepObserver shifted = [&](int sweep, double move) {
      return !observer || observer(offset + sweep, move);
    };
    const SmoothingResult sweeps =
      SmoothMesh(mesh, size, movable, polish, parallelFor, shifted, positions);
    result.PolishSweeps += sweeps.Sweeps;
    result.Sweeps += sweeps.Sweeps;
    result.Converged = sweeps.Converged;
    result.Aborted = sweeps.Aborted;
    result.LargestRelativeMove = sweeps.LargestRelativeMove;
    result.PulledBackMoves += sweeps.PulledBackMoves;
    return result.Converged || result.Aborted || result.Sweeps >= settings.MaximumSweeps;
  };
  // Asked after the stages of an outer iteration too (the assembly, as every iteration, then
  // the factorisation, the Krylov solve and each rejected line-search trial), so an abort does
  // not wait for a whole iteration: at 10^6 vertices one iteration took minutes. The
  // positions are still those of the last accepted iterate.
  const auto keepGoing = [&]() {
    if (observer && !observer(result.Sweeps, result.LargestRelativeMove))
    {
      result.Aborted = true;
    }
    return !result.Aborted;
  };
  int stalls = 0;
  for (int iteration = 1; iteration <= MaximumNewtonIterations &&
       result.Sweeps < settings.MaximumSweeps;
       ++iteration)
  {
    solver.EvaluateWithJacobian(positions, true,
      result.Sweeps > 0 && result.LargestRelativeMove < RestLengthDerivativeBelow, evaluation);
    const int sweep = ++result.Sweeps;
    result.LargestRelativeMove =
      *std::max_element(evaluation.RelativeMove.begin(), evaluation.RelativeMove.end());
    result.Converged = result.LargestRelativeMove < settings.Tolerance;
    if (observer && !observer(sweep, result.LargestRelativeMove))
    {
      result.Aborted = true;
      return result;
    }
    if (result.Converged)
    {
      return result;
    }
    const double residual = evaluation.Residual.norm();
    if (iteration > 1)
    {
      forcing = NextForcing(forcing, residual, previousResidual);
    }
    previousResidual = residual;

    // J dx = -F to the relative residual `forcing`.
    linear.setTolerance(forcing);
    linear.setMaxIterations(MaximumLinearIterations);
    linear.compute(solver.Matrix());
    if (!keepGoing())
    {
      return result;
    }
    step = linear.solve(-evaluation.Residual);
    result.LinearIterations += linear.iterations();
    if (!keepGoing())
    {
      return result;
    }
    if (!step.allFinite())
    {
      break;
    }
    for (Index i = 0; i < unknowns; ++i)
    {
      const double cap = MaximumStepInSizes * size[vertices[i]];
      const double length = step.segment<2>(2 * i).norm();
      if (evaluation.Held[i])
      {
        step.segment<2>(2 * i).setZero();
      }
      else if (length > cap)
      {
        step.segment<2>(2 * i) *= cap / length;
      }
    }

    // Backtracking on |F| over the unknowns not held; every trial passes the mesh-wide guard.
    bool accepted = false;
    double fraction = 1.0;
    for (int halving = 0; halving <= MaximumStepHalvings && !accepted;
         ++halving, fraction *= 0.5)
    {
      for (Index i = 0; i < unknowns; ++i)
      {
        trial[vertices[i]] = positions[vertices[i]] + fraction * step.segment<2>(2 * i);
      }
      const Index pulledBack = PullBackSpoilingMoves(mesh, vertices,
        settings.Newton.DistortionBound, parallelFor, positions, trial);
      if (solver.ResidualNorm(trial, evaluation.Held) < (1.0 - 1e-4 * fraction) * residual)
      {
        accepted = true;
        result.PulledBackMoves += pulledBack;
      }
      else if (!keepGoing())
      {
        return result;
      }
    }
    if (!accepted)
    {
      // No decrease along the step (measured: where the guard holds vertices part-way, so
      // the pulled-back step is no descent direction). A few sweeps move those vertices
      // as far as the guard lets them, then Newton resumes; after MaximumStalls the sweeps
      // finish the run.
      if (++stalls > MaximumStalls || runSweeps(SweepsPerStall))
      {
        break;
      }
      continue;
    }
    for (const Index v : vertices)
    {
      positions[v] = trial[v];
    }
    ++result.NewtonIterations;
  }
  if (!result.Converged && !result.Aborted)
  {
    runSweeps(settings.MaximumSweeps);
  }
  return result;
}
} // namespace ElasticQuad
