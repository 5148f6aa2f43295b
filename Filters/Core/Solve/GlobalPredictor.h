// A global predictor under the local sweeps (issue 28; not in the paper).
//
// The coloured Gauss-Seidel sweeps carry information one ring of vertices per sweep, so the
// smooth, mesh-wide part of the error (a region that should grow or shrink as a whole) takes
// sweeps in proportion to the mesh's diameter. The predictor solves the whole interior at once
// for a linearised model of the springs, then the sweeps finish the local work.
//
// The model: every side {a, b} is a spring of rest length L = (size_a + size_b) / 2 and every
// quad diagonal one of rest length sqrt(2) times the quad's mean corner size (the diagonal of
// a square of the desired size: the rescaled ideal diagonal of a square quad), each of
// stiffness 1 / L (the paper's eq. 7 divides the strain by L: this is its weight at rest,
// frozen). With the directions d of the springs frozen at the current positions, the energy
//     sum over springs of (1 / L) |x_a - x_b - L d|^2 + Regularisation * sum over free v of
//     k_v |x_v - x_v,current|^2     (k_v: the sum of the stiffnesses at v)
// is quadratic in the free positions: a sparse symmetric positive definite system, the same
// matrix for x and y (a size-weighted graph Laplacian with the fixed vertices as Dirichlet
// values, the small Tikhonov term keeping a component without fixed vertex well posed). It is
// solved for the move from the current positions (its right-hand side the springs' forces, so
// a translated or rotated mesh gets the same moves, translated or rotated) by conjugate
// gradients on both coordinates at once with an incomplete Cholesky preconditioner (Eigen's),
// to a residual of Tolerance times the forces; the directions are then updated and the system
// solved again (a local-global iteration, `Rounds` times).
//
// Only moves that keep the mesh acceptable are kept: after each round, every cell that one of
// its moved vertices left inverted, or whose Oddy distortion rose above both DistortionBound
// and the worst cell's at the predictor's start (the promise the sweeps' guard keeps: the
// worst output cell is never worse than max(worst input cell, bound)), has its moved vertices
// put back where they stood, until no such cell is left (each pass puts back at least one
// vertex, and the positions before the round passed, so this ends). Where that puts back more
// than 1 % of the free vertices, the round's step is halved (up to 4 times) and tried again.
// A per-cell bound (no cell above both its own distortion and the bound) was tried first: on
// the 10^4 benchmark mesh it put back 7,687 of 9,825 vertices of the whole step, each put-back
// vertex spoiling its neighbours' cells in turn.
//
// Fixed vertices (movable 0: boundary, pinned, sliding, unused) are never written. The
// computation is serial and its order fixed (Eigen is used without OpenMP), so the result does
// not depend on the caller's thread count; in a distributed run rank 0 predicts the whole mesh
// before it cuts the other ranks' sub-meshes (Solve/SweepShare.h), so neither does it depend
// on the rank count.
#ifndef ElasticQuad_GlobalPredictor_h
#define ElasticQuad_GlobalPredictor_h

#include "Base/Progress.h"
#include "Mesh/QuadMesh.h"

#include <cstdint>
#include <vector>

namespace ElasticQuad
{
struct GlobalPredictorSettings
{
  /// Off by default in the core; the filter's default comes from its GlobalPredictor property.
  bool Enabled = false;
  /// Local-global rounds: solves with the directions updated in between.
  int Rounds = 3;
  /// Conjugate gradient iterations per round. A fixed count, not a tolerance: a stop on the
  /// residual jumps by a whole iteration where the residual crosses the threshold, so a mesh
  /// moved or rotated by rounding-level differences could come out a visible step apart (the
  /// filter's tilted-plane test saw 4e-5); a fixed count keeps the result continuous in the
  /// input. The smooth error the predictor is for is what the first iterations remove.
  int Iterations = 15;
  /// ... stopping earlier only once the residual is this share of the forces (Frobenius
  /// norms over both coordinates): solved to rounding, where a step more changes nothing.
  double Tolerance = 1e-12;
};

/// The Tikhonov weight tying each free vertex to its position at the start of a round,
/// relative to the sum of the stiffnesses at the vertex.
inline constexpr double PredictorRegularisation = 1e-6;

struct PredictionResult
{
  int Rounds = 0;              ///< rounds solved
  int Iterations = 0;          ///< conjugate gradient iterations, summed over the rounds
  Index RevertedVertices = 0;  ///< moves put back by the acceptance test, summed over rounds
  bool Stopped = false;        ///< `progress` asked to stop (the positions of the rounds done)
};

/// Moves the vertices marked 1 in `movable` (and used by a cell) to the predictor's positions;
/// every other vertex is read and never written. `distortionBound` is the guard's bound
/// (SmoothingSettings::Newton.DistortionBound). `progress` hears RunStage::Sweeps at 0 before
/// each round's solve; when it returns false the predictor stops there, with the positions of
/// the rounds done.
PredictionResult PredictPositions(const QuadMesh& mesh, const std::vector<double>& size,
  const std::vector<std::uint8_t>& movable, double distortionBound,
  const GlobalPredictorSettings& settings, std::vector<Vector2>& positions,
  const StageProgress& progress = {});

/// One spring of the model at vertex v: the other end, the rest length and the stiffness.
struct PredictorSpring
{
  Index Other;
  double RestLength;
  double Stiffness;
};

/// The model's springs at v, sides first (in Neighbours order), then the diagonals of v's
/// quads (in VertexQuads order). For the tests and the assembly alike.
void PredictorSpringsAt(const QuadMesh& mesh, const std::vector<double>& size, Index v,
  std::vector<PredictorSpring>& springs);
} // namespace ElasticQuad

#endif
