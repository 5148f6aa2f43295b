// The whole-mesh procedures: sweeps of the per-vertex solve until the mesh settles
// (the paper's Listing 1, sequential/Gauss-Seidel, and Listing 2, parallel/Jacobi).
//
// The core knows nothing of threads: the caller passes a ParallelFor (vtkSMPTools in the VTK
// filter, a plain loop in tests). Every value a vertex computes depends only on positions
// fixed for the sweep, and the only reduction is a maximum, so the result is identical for any
// number of threads and any split of the range.
//
// A vertex that is not Movable (boundary, pinned) is read but never written. A distributed
// run gives SmoothMesh a RankLink: each rank then sweeps its share of the vertices
// (Solve/SweepPartition.h) and the result is the serial one bit for bit.
#ifndef ElasticQuad_Sweeps_h
#define ElasticQuad_Sweeps_h

#include "Base/ParallelFor.h"
#include "Base/Progress.h"
#include "Base/RankLink.h"
#include "Mesh/VertexColoring.h"
#include "Solve/SmoothingSettings.h"

#include <functional>

namespace ElasticQuad
{
struct SweepShare; // Solve/SweepShare.h

/// Told after every sweep (1-based) with the largest |t| / size of that sweep and, with
/// QualityPatience, how far the quality rule has come towards its stop
/// (BestIterateKeeper::PlateauProgress, 0 without it); returning false stops the run (abort)
/// with the positions of the last completed sweep.
using SweepObserver =
  std::function<bool(int sweep, double largestRelativeMove, double plateauProgress)>;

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
  /// Sweeps of the untangling stage run before the smoothing sweeps (0: none were needed).
  int UntanglingSweeps = 0;
  /// Vertex moves of the final shape phase (ShapePhase.h; 0 when it is off).
  Index ShapePhaseMoves = 0;
  /// The global predictor's work before the sweeps (GlobalPredictor.h; all 0 when it is off).
  PredictionResult Prediction;
};

/// How the end of a sweep decides the run's, for the planar and the surface sweeps alike: a
/// stop (asked by the observer or a progress report) before convergence (`result.Converged`,
/// set already), convergence before the quality rule's plateau. Sets Aborted or
/// StoppedOnQuality to match and returns true when the run ends after this sweep.
bool RunEndsAfterSweep(bool stop, bool qualityStalled, SmoothingResult& result);

/// Moves the movable vertices of `positions` in place: those marked 1 freely, those marked
/// SlidesAlongBoundary (Solve/BoundarySliding.h) along the boundary. The observer sees every
/// sweep; with QualityPatience the positions left are those of the best sweep, also after an
/// abort.
///
/// With `ranks` (a distributed run: every rank calls this with the same settings, rank 0
/// with the whole mesh and each other rank with the whole mesh too or with its sub-mesh and
/// `share`, below; ColoredGaussSeidel, no sliding vertices, else std::invalid_argument): the
/// untangling stage runs whole on every rank that holds the whole mesh, the sweeps are
/// shared (SweepPartition.h), the observer sees the global largest move, an abort on any rank stops all, and rank 0 alone
/// gathers the positions and runs the shape phase. Rank 0's positions and result are the
/// serial run's bit for bit; the other ranks' result is too, but for ShapePhaseMoves (0).
///
/// `progress` hears of the untangling stage, of the sweeps every VerticesPerReport vertices
/// (the share of the sweep cap done) and of the shape phase (Base/Progress.h). When it returns
/// false the run stops as an abort does (Aborted): a serial run at once, inside a sweep; the
/// ranks of a distributed run at the end of the sweep, where they agree on it, since each
/// colour class ends in an exchange every rank must make.
///
/// A rank whose own work throws during the shared sweeps goes on making its exchanges until
/// the end of that sweep, where every rank learns of it: that rank then rethrows its exception
/// and every other one throws AnotherRankFailed (Base/RankLink.h), so no rank is left waiting
/// for another.
///
/// With `share` too (a rank other than 0 of a distributed run, Solve/SweepShare.h): `mesh`,
/// `size`, `movable` and `positions` are the rank's sub-mesh as PrepareSubMeshJobs made it
/// (already untangled), and the rank sweeps the share's members and sums its objective
/// blocks there; rank 0 runs on the whole mesh without a share.
SmoothingResult SmoothMesh(const QuadMesh& mesh, const std::vector<double>& size,
  const std::vector<std::uint8_t>& movable, const SmoothingSettings& settings,
  const ParallelFor& parallelFor, const SweepObserver& observer, std::vector<Vector2>& positions,
  RankLink* ranks = nullptr, const StageProgress& progress = {},
  const SweepShare* share = nullptr);

/// Whether SmoothMesh can share these sweeps over ranks: coloured Gauss-Seidel (the other
/// modes' orders of moves are not shared) without sliding vertices (their curves run
/// through every share).
bool CanShareSweeps(const std::vector<std::uint8_t>& movable, const SmoothingSettings& settings);

/// SmoothMesh's `movable` as each phase sees it. Only the elastic sweeps have springs and a
/// guard for triangles, so every other phase leaves the vertices of triangles fixed.
struct MovableByPhase
{
  /// The sweeps': 1 where the method may move the vertex (the elastic method on triangles
  /// too), 0 for the sliding ones.
  std::vector<std::uint8_t> Sweeps;
  /// Untangling's and the shape phase's: 1 off triangles only.
  std::vector<std::uint8_t> QuadsOnly;
  /// The boundary slider's: `movable` with the vertices of triangles fixed.
  std::vector<std::uint8_t> Sliding;
};
MovableByPhase SplitMovable(const QuadMesh& mesh, const std::vector<std::uint8_t>& movable,
  SmoothingMethod method);
} // namespace ElasticQuad

#endif
