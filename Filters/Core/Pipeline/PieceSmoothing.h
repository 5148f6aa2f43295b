// A whole run, from the pieces a caller read to what each piece's output takes: merge the
// pieces (Mesh/MergePieces.h), orient, size and smooth the mesh, measure it as the caller will
// store it, and map the result back to every piece. Plain data in and out, so the VTK filter
// only adapts its data to this and back, and a test runs it without VTK.
#ifndef ElasticQuad_PieceSmoothing_h
#define ElasticQuad_PieceSmoothing_h

#include "Base/ParallelFor.h"
#include "Base/RankLink.h"
#include "Mesh/MergePieces.h"
#include "Pipeline/StoredPoints.h"
#include "Pipeline/SweepProgress.h"
#include "Solve/SmoothingSettings.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace ElasticQuad
{
/// The flags of MeshPiece::Pinned (MergePieces ORs them).
enum PointFlag : std::uint8_t
{
  PinnedPoint = 1, ///< never moves: the fixed-point mask, vertex cells, lines
  /// With boundary sliding: a point of a line cell, which may slide where it is on the
  /// quads' boundary and stays fixed elsewhere (an embedded curve).
  OnLineCell = 2,
};

/// Where the desired side length at each point comes from. The VTK filter's SizeSources
/// mirror it value for value.
enum class SizeSource
{
  /// The pieces' sizes if they give any, else the mesh's own local size.
  Automatic = 0,
  /// The pieces' sizes (a caller that found none has stopped with an error before).
  PointArray = 1,
  /// The mesh's own local size (Mesh/LocalSize.h).
  Mesh = 2,
  /// One constant.
  Constant = 3
};

struct PieceSmoothingOptions
{
  SmoothingSettings Settings;
  /// Pieces that give sizes are smoothed to them whatever the source says; without sizes,
  /// Constant takes ConstantSize and every other source the mesh's own size.
  SizeSource Size = SizeSource::Automatic;
  std::string SizeArrayName; ///< what the description calls the pieces' sizes ("" = "size")
  int SizeSmoothingRings = 2;
  double ConstantSize = 1.0;
  /// Boundary points not pinned slide along the boundary, points of line cells on it too
  /// (Solve/BoundarySliding.h); off, every boundary point stays fixed.
  bool BoundarySliding = false;
  double FeatureAngle = 30.0;
  /// Whether the caller asked for Settings.ShapePhase itself (false: it is the default that
  /// Shape Emphasis gives). A surface has no shape phase yet: an asked-for one is skipped with
  /// a warning, the default one quietly (a warning on every default run would say nothing the
  /// user could act on).
  bool ShapePhaseAsked = true;
  PointPrecision Precision = PointPrecision::Double; ///< of the points the caller writes
};

/// Told once, just before the sweeps, what SmoothMesh is about to be given; returns the ranks
/// to share the sweeps with (Solve/SweepPartition.h; only when CanShareSweeps), or nullptr to
/// sweep here alone. A distributed run's rank 0 sends the job to the other ranks here.
using BeforeSweepsHook = std::function<RankLink*(const QuadMesh& mesh,
  const std::vector<Vector2>& positions, const std::vector<double>& size,
  const std::vector<std::uint8_t>& movable, const SmoothingSettings& settings)>;

/// The caller's part in a run; every member may be empty but For.
struct PieceSmoothingCallbacks
{
  ParallelFor For = SerialFor;
  ProgressObserver Progress;
  BeforeSweepsHook BeforeSweeps;
  /// Told the step the run enters ("smoothing", then "writing the output" for measuring the
  /// result as stored), so a caller can say where an exception came from.
  std::function<void(const char* stage)> Stage;
  /// Told, when BeforeSweeps gave ranks to share the sweeps with, how the shared sweeps ended
  /// on this rank: "" or the error that stopped them ("" also for AnotherRankFailed: that
  /// rank reports its own). A distributed run's rank 0 agrees here with the other ranks on
  /// the run's outcome; it may throw to end the run.
  std::function<void(const std::string& error)> AfterSharedSweeps;
};

/// What one piece's output takes from the run, in the piece's own numbering.
struct PieceResult
{
  std::vector<std::uint8_t> Moved;   ///< per piece point: it has a new position
  std::vector<double> Points;        ///< 3 per piece point: the new position where Moved
  std::vector<double> DesiredSize;   ///< per piece point when the size was not given, else empty
  /// 3 per piece quad, then per piece triangle: Oddy distortion, side size error, growth
  /// error (Quality/QualityMeasures.h).
  std::vector<double> CellValues;
  std::vector<std::uint8_t> Flipped; ///< per piece quad, then triangle: re-oriented
};

/// What every piece's output says about the whole run.
struct RunReport
{
  /// SummaryRow of the input, then of the output (2 x NumberOfSummaryFigures); empty when
  /// no piece has a quad (nothing was smoothed).
  std::vector<double> Summary;
  std::string SizeDescription; ///< where the sizes came from, in words
  int SweepRanks = 1;          ///< how many ranks shared the sweeps
};

struct SmoothedPieces
{
  std::string Error; ///< set when the pieces do not make a valid mesh; the rest is then unset
  std::vector<PieceResult> Pieces; ///< one per piece given
  RunReport Report;
  /// What the user should hear although the run went on: cells re-oriented, an abort, a run
  /// that ended on the sweep cap.
  std::vector<std::string> Warnings;
  /// The progress observer asked to stop (the sweeps' own abort, or before or after them):
  /// the caller should give no output.
  bool Aborted = false;
};

/// Smooths the mesh the `pieces` make together (one piece in a serial run, one per rank in a
/// distributed one; moved in, so they are freed as soon as they are merged). With several
/// pieces an error says it is in the mesh merged from all ranks.
SmoothedPieces SmoothPieces(std::vector<MeshPiece> pieces, const PieceSmoothingOptions& options,
  const PieceSmoothingCallbacks& callbacks = {});
} // namespace ElasticQuad

#endif
