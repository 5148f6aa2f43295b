// The whole-mesh procedures: sweeps of the per-vertex solve until the mesh settles
// (the paper's Listing 1, sequential/Gauss-Seidel, and Listing 2, parallel/Jacobi).
//
// The core knows nothing of threads: the caller passes a ParallelFor (vtkSMPTools in the VTK
// filter, a plain loop in tests). Every value a vertex computes depends only on positions
// fixed for the sweep, and the only reduction is a maximum, so the result is identical for any
// number of threads and any split of the range.
//
// A vertex that is not Movable (boundary, pinned, or a ghost owned by another process whose
// positions arrive between sweeps) is read but never written.
#ifndef ElasticQuad_Sweeps_h
#define ElasticQuad_Sweeps_h

#include "OscillationDamping.h"
#include "SmoothingMethod.h"
#include "VertexSolver.h"

#include <functional>

namespace ElasticQuad
{
enum class SweepMode
{
  /// Every vertex solves against the previous sweep's positions and moves by
  /// RelaxationFactor of its step at the end of the sweep (Listing 2, under-relaxed).
  Jacobi,
  /// Each vertex moves by its full step as soon as it is solved (Listing 1).
  GaussSeidel,
  /// Gauss-Seidel in colour order: vertices that share no quad get the same colour and are
  /// solved together in parallel, each against its (differently coloured, resting)
  /// neighbours. Converges like Gauss-Seidel, runs on every core like Jacobi, and is
  /// independent of the thread count because the colouring depends only on the mesh.
  ColoredGaussSeidel
};

struct SmoothingSettings
{
  /// The per-vertex rule (VertexStep.h). Springs below apply to the elastic method only;
  /// Newton (iteration cap, tolerances, DistortionBound) to the baselines' minimiser and
  /// guard too.
  SmoothingMethod Method = SmoothingMethod::Elastic;
  SweepMode Mode = SweepMode::Jacobi;
  /// Full-step Jacobi (1.0, as the paper prints it) oscillates on graded unstructured meshes;
  /// half steps settle close to the Gauss-Seidel result.
  double RelaxationFactor = 0.5;
  int MaximumSweeps = 1000;
  /// Converged when every vertex's Newton displacement |t| is below this times its size.
  double Tolerance = 1e-4;
  /// The stopping rule on the measured quality (StoppingRule.h; not in the paper): when > 0,
  /// the mesh is measured after every sweep, the best iterate is kept, and the run stops once
  /// this many sweeps have passed without improvement; the positions returned are the best
  /// iterate's. 0: sweep until Tolerance, as the paper does.
  int QualityPatience = 0;
  /// Under-relaxation of vertices that swing back and forth (OscillationDamping.h; not in the
  /// paper, on by default).
  DampingSettings Damping;
  SpringParameters Springs;
  NewtonSettings Newton;
};

/// Runs body(begin, end) over sub-ranges that together cover [0, n), possibly in parallel.
using ParallelFor =
  std::function<void(Index n, const std::function<void(Index begin, Index end)>& body)>;

/// A ParallelFor that runs the whole range on the calling thread.
void SerialFor(Index n, const std::function<void(Index begin, Index end)>& body);

/// Told after every sweep (1-based) with the largest |t| / size of that sweep; returning false
/// stops the run (abort) with the positions of the last completed sweep.
using SweepObserver = std::function<bool(int sweep, double largestRelativeMove)>;

struct SmoothingResult
{
  int Sweeps = 0;
  bool Converged = false;
  bool Aborted = false;
  double LargestRelativeMove = 0.0; ///< of the last sweep
  /// Vertex moves cut back after a Jacobi sweep because neighbours' simultaneous moves would
  /// have inverted a shared quad (summed over sweeps).
  Index PulledBackMoves = 0;
  /// The sweep whose positions were returned: the last one, or with QualityPatience the best
  /// by the quality objective (0 = the input itself).
  int BestSweep = 0;
  /// True when the quality stopping rule ended the run.
  bool StoppedOnQuality = false;
};

/// Moves the Movable vertices of `positions` in place. The observer sees every sweep; with
/// QualityPatience the positions left are those of the best sweep, also after an abort.
SmoothingResult SmoothMesh(const QuadMesh& mesh, const std::vector<double>& size,
  const std::vector<std::uint8_t>& movable, const SmoothingSettings& settings,
  const ParallelFor& parallelFor, const SweepObserver& observer, std::vector<Vector2>& positions);

/// The mesh-wide guard of a simultaneous move from `positions` to `next` (the form of
/// KeepsQuadsAcceptable for many vertices at once): every quad that would lose a valid corner
/// or rise above the bound, or above the worst quad around any of its vertices before the
/// move, has its movable vertices' moves halved a few times, then undone. Returns how many
/// moves were cut back; `next` is changed in place.
Index PullBackSpoilingMoves(const QuadMesh& mesh, const std::vector<Index>& movableList,
  double distortionBound, const ParallelFor& parallelFor, const std::vector<Vector2>& positions,
  std::vector<Vector2>& next);

/// A colour per movable vertex (-1 for the others) such that two movable vertices of one quad
/// never share a colour: greedy, in vertex order, so it depends only on the mesh.
std::vector<int> ColorMovableVertices(const QuadMesh& mesh, const std::vector<std::uint8_t>& movable);

/// The vertices a smoother may move: used, interior (not on the boundary) and not pinned.
std::vector<std::uint8_t> MovableVertices(
  const QuadMesh& mesh, const std::vector<std::uint8_t>& pinned);
} // namespace ElasticQuad

#endif
