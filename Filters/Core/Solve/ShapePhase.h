// A final shape phase (not in the paper; on by default in the filter since issue 26): after
// the sweeps, the worst quads are improved by small moves that may not raise any vertex's
// size or growth error.
//
// In each of Sweeps sweeps, coloured Gauss-Seidel over the classes of a colouring in which two
// vertices of one class are never within two sides of each other (so a class moves in
// parallel and the result is the same bits on any number of threads), every movable vertex v of a quad with Oddy distortion above Threshold tries
// moves of 10, 5, 2 and 1 % of its mean edge length in 16 directions, and takes the one that
// lowers the worst distortion of its quads most, among the moves that raise neither
//   - the sum of the side size errors of v's edges, nor
//   - the sum of the |growth errors| of the opposite pairs at v and at its side neighbours
// (the only edges and pairs a move of v changes). The first step length with an accepted
// move is taken. So the mean side size error and the mean |growth error| of the mesh never
// rise, and since an inverted corner scores 10^6, no valid quad is inverted. (With an
// ErrorAllowance > 0 a move may raise them by that fraction; no valid quad is inverted still.)
#ifndef ElasticQuad_ShapePhase_h
#define ElasticQuad_ShapePhase_h

#include "Base/Progress.h"
#include "Mesh/QuadMesh.h"

#include <cstdint>
#include <vector>

namespace ElasticQuad
{
/// The most sweeps a shape phase runs (a larger Sweeps is taken as this). The phase ends
/// before when a sweep moves nothing, which on the meshes measured (docs/results.md) takes
/// well under 100 sweeps.
inline constexpr int MaximumShapePhaseSweeps = 1000;

struct ShapePhaseSettings
{
  int Sweeps = 0; ///< 0: no shape phase; at most MaximumShapePhaseSweeps
  double Threshold = 0.5; ///< Oddy distortion above which a quad's vertices try to move
  /// How far one move may raise the two error sums it is judged on, as a fraction of their
  /// values before it: 0 (the default) keeps the guarantee above; > 0 trades size and growth
  /// for shape (ShapeEmphasis.h's shape end); infinity: the worst distortion alone decides.
  double ErrorAllowance = 0.0;
};

/// Moves the Movable vertices of `positions` in place; returns the number of moves taken.
/// `progress` hears of RunStage::ShapePhase every VerticesPerReport vertices, on the calling
/// thread between the parallel blocks; when it returns false the phase ends there (every move
/// taken so far was admissible, and none raised an error the others lowered).
Index RunShapePhase(const QuadMesh& mesh, const std::vector<double>& size,
  const std::vector<std::uint8_t>& movable, const ShapePhaseSettings& settings,
  std::vector<Vector2>& positions, const StageProgress& progress = {},
  const ParallelFor& parallelFor = SerialFor);
} // namespace ElasticQuad

#endif
