// Per-vertex damping of the sweeps' moves where a vertex swings back and forth (not in the
// paper).
//
// Why: on graded unstructured meshes the plain sweeps (every mode) can end in a limit cycle
// instead of at rest. Measured on the benchmark generator's 2,000-vertex mesh with colored
// Gauss-Seidel: after 300 sweeps a cluster of valence-3 vertices repeats the same moves with
// period 4 (1e-2 of the size per sweep, successive moves at right angles or reversed) while
// each per-vertex Newton solve converges to |f| < 1e-10; it cycles forever, with and without
// the distortion guard. The cause is the coupling through the ideal diagonals of Prop. 3.1:
// by finite differences at the cycling vertices of the 10,000-vertex mesh, the ideal length
// of a quad's diagonal changes 14-21 times as much as its far corner moves (smoothly, no
// jump), so solving one vertex exactly overshoots its neighbours' equilibria, and the kinks
// of the min-max optimum keep the overshoot from dying out. (The global Newton mode does not
// get past it either: with the guard off it stalls at a largest step of ~0.1 of the size.)
//
// The cure is the classic one for a non-contracting relaxation: under-relax where it
// oscillates, and only there. Each vertex keeps a factor in [MinimumFactor, 1] and its last
// move; when its new step points against its last move (negative dot product) its factor is
// halved, otherwise it grows back by Recovery up to 1. The vertex moves by the smallest
// factor among itself and the vertices of its quads, times its step: the vertices of a
// cycling cluster overshoot each other, so damping one of them alone is not enough.
// Measured on the benchmark generator's meshes (colored Gauss-Seidel, tolerance 1e-4, guard
// on), undamped / own factor only / smallest factor of the star (this code):
// - 2,000 vertices: cycles (largest step 8.4e-3 after 3,000 sweeps) / converged in 530
//   sweeps / converged in 1,233;
// - 10,000 vertices: cycles (1.7e-2 after 1,000 sweeps) / still 1.5e-2 after 2,300 sweeps
//   (a few valence-3 vertices keep cycling, also with a floor of 1/256) / converged in 4,086.
// A vertex moving steadily one way (the slow smooth error that takes most sweeps) is not
// damped unless a neighbour oscillates.
//
// What it does not change: the convergence test still uses the full Newton step, so
// "converged" means every vertex is at its own equilibrium, as without damping; the rest
// state is the same set of equations. A vertex updates only its own factor and move; the
// factors it reads from its neighbours are those committed at the end of the previous sweep
// (EndSweep), so in every sweep mode the result is independent of the thread count.
#ifndef ElasticQuad_OscillationDamping_h
#define ElasticQuad_OscillationDamping_h

#include "Mesh/QuadMesh.h"
#include "Solve/ParallelFor.h"

#include <vector>

namespace ElasticQuad
{
struct DampingSettings
{
  /// Off: every vertex takes its full step (the paper's iteration).
  bool Enabled = true;
  double MinimumFactor = 1.0 / 16.0;
  /// Growth of the factor per sweep without a reversal (10 %: halving costs about seven quiet
  /// sweeps to undo, so a vertex that oscillates every few sweeps stays damped).
  double Recovery = 1.1;
};

/// The factor after a step: halved (not below MinimumFactor) when `step` reverses
/// `lastMove`, else grown by Recovery (not above 1). A zero step or zero last move counts as
/// no reversal.
double UpdatedDampingFactor(
  double factor, const Vector2& step, const Vector2& lastMove, const DampingSettings& settings);

/// The per-vertex state over a run. Not thread-safe across one vertex, safe across vertices.
class OscillationDamping
{
public:
  OscillationDamping(const QuadMesh& mesh, const DampingSettings& settings);

  /// The move vertex v should take for its full `step` (updates v's own factor).
  Vector2 DampedStep(Index v, const Vector2& step);
  /// Makes this sweep's factors the ones neighbours read in the next sweep (a copy per
  /// vertex, split by `parallelFor` like the sweep itself).
  void EndSweep(const ParallelFor& parallelFor = SerialFor);
  /// What v actually moved this sweep (after any cut-back): the next reversal test uses it.
  void RecordMove(Index v, const Vector2& move)
  {
    if (this->Settings.Enabled)
    {
      this->LastMove[v] = move.cast<float>();
    }
  }
  /// v's own factor (before taking its neighbours' into account).
  double Factor(Index v) const { return this->Settings.Enabled ? this->OwnFactors[v] : 1.0; }

private:
  const QuadMesh& Mesh;
  DampingSettings Settings;
  std::vector<double> OwnFactors;       ///< updated as each vertex is solved
  std::vector<double> CommittedFactors; ///< of the previous sweep, read for neighbours
  /// Single precision: it serves only for the sign of a dot product, and the state is the
  /// largest item the sweeps keep beside the mesh (BENCHMARKS.md, memory).
  std::vector<Eigen::Vector2f> LastMove;
};
} // namespace ElasticQuad

#endif
