// Per-vertex damping of the sweeps' moves where a vertex swings back and forth (not in the
// paper).
//
// Why: on graded unstructured meshes the plain sweeps (every mode) can end in a limit cycle
// instead of at rest, although every per-vertex Newton solve converges. The cause is the
// coupling through the ideal diagonals of Prop. 3.1: a quad's ideal diagonal reacts to a move
// of its far corner many times over, so solving one vertex exactly overshoots its neighbours'
// equilibria, and the kinks of the min-max optimum keep the overshoot from dying out
// (docs/method.md, "Oscillation damping", has the measurements).
//
// The cure is the classic one for a non-contracting relaxation: under-relax where it
// oscillates, and only there. Each vertex keeps a factor in [MinimumFactor, 1] and its last
// move; when its new step points against its last move (negative dot product) its factor is
// halved, otherwise it grows back by Recovery up to 1. The vertex moves by the smallest
// factor among itself and the vertices of its quads, times its step: the vertices of a
// cycling cluster overshoot each other, so damping one of them alone is not enough (it was
// measured not to be). A vertex moving steadily one way (the slow smooth error that takes
// most sweeps) is not damped unless a neighbour oscillates.
//
// What it does not change: the convergence test still uses the full Newton step, so
// "converged" means every vertex is at its own equilibrium, as without damping; the rest
// state is the same set of equations. A vertex updates only its own factor and move; the
// factors it reads from its neighbours are those committed at the end of the previous sweep
// (EndSweep), so in every sweep mode the result is independent of the thread count.
#ifndef ElasticQuad_OscillationDamping_h
#define ElasticQuad_OscillationDamping_h

#include "Base/ParallelFor.h"
#include "Mesh/QuadMesh.h"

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
  /// Takes v's own factor from the rank that swept v (Solve/SweepPartition.h).
  void SetFactor(Index v, double factor)
  {
    if (this->Settings.Enabled)
    {
      this->OwnFactors[v] = factor;
    }
  }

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
