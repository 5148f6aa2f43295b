#include "Pipeline/PieceSmoothing.h"

#include "Mesh/LocalSize.h"
#include "Mesh/Orientation.h"
#include "Mesh/PlanarFrame.h"
#include "Mesh/VertexColoring.h"
#include "Pipeline/RunSteps.h"
#include "Pipeline/SummaryRow.h"
#include "Pipeline/SurfaceSmoothing.h"
#include "Quality/QualityMeasures.h"
#include "Solve/BoundarySliding.h"
#include "Solve/Sweeps.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

namespace ElasticQuad
{
namespace
{
// The movable mask of the merged mesh (Solve/Sweeps.h): the interior points not pinned and,
// with boundary sliding, the boundary points that may slide (Solve/BoundarySliding.h). A
// point of a line cell (OnLineCell) stays fixed unless it is on the boundary.
std::vector<std::uint8_t> MovablePoints(const PieceSmoothingOptions& options,
  const QuadMesh& mesh, const std::vector<Vector2>& positions,
  const std::vector<std::uint8_t>& flags)
{
  if (!options.BoundarySliding)
  {
    return MovableVertices(mesh, flags); // every flag is PinnedPoint
  }
  std::vector<std::uint8_t> pinned(flags.size(), 0);
  for (std::size_t v = 0; v < flags.size(); ++v)
  {
    pinned[v] = (flags[v] & PinnedPoint) || ((flags[v] & OnLineCell) && !mesh.OnBoundary[v]);
  }
  std::vector<std::uint8_t> movable = MovableVertices(mesh, pinned);
  MarkSlidingVertices(mesh, positions, pinned, options.FeatureAngle, movable);
  return movable;
}

} // namespace

SmoothedPieces SmoothPieces(std::vector<MeshPiece> pieces, const PieceSmoothingOptions& options,
  const PieceSmoothingCallbacks& callbacks)
{
  const auto enter = [&](const char* stage) {
    if (callbacks.Stage)
    {
      callbacks.Stage(stage);
    }
  };
  SmoothedPieces smoothed;
  const RunProgress progress = ReportRunProgress(options.Settings, callbacks.Progress);
  // Between the steps around the sweeps: false once the caller asked to stop.
  const auto goOn = [&](RunStage stage, double fraction) {
    smoothed.Aborted = progress.InStages && !progress.InStages(stage, fraction);
    return !smoothed.Aborted;
  };
  const std::string where = pieces.size() > 1 ? "in the mesh merged from all ranks: " : "";
  MergedMesh merged = MergePieces(pieces);
  if (!merged.Error.empty())
  {
    smoothed.Error = where + merged.Error;
    return smoothed;
  }
  std::vector<MeshPiece>().swap(pieces); // the merged mesh has all it needs
  if (!goOn(RunStage::Merging, 1.0))
  {
    return smoothed;
  }
  std::vector<PieceResult>& results = smoothed.Pieces;
  results.assign(merged.PointOf.size(), PieceResult());
  for (std::size_t p = 0; p < results.size(); ++p)
  {
    results[p].Moved.assign(merged.PointOf[p].size(), 0);
  }
  if (merged.Quads.empty())
  {
    return smoothed; // nothing to smooth: an empty Summary says so
  }
  const Index numberOfPoints = static_cast<Index>(merged.Points.size());
  QuadMeshOrError built = BuildQuadMesh(numberOfPoints, merged.Quads, merged.Triangles);
  if (!built.Error.empty())
  {
    smoothed.Error = where + built.Error;
    return smoothed;
  }
  QuadMesh& mesh = built.Mesh;
  const PlanarFrameOrError frame = FitPlanarFrame(merged.Points, mesh.Quads, mesh.Triangles);
  if (frame.NotPlanar)
  {
    // A mesh on a curved surface: smoothed on it (everything after this point is planar).
    SmoothSurfacePieces(merged, mesh, options, callbacks, where, smoothed);
    return smoothed;
  }
  if (!frame.Error.empty())
  {
    smoothed.Error = where + frame.Error;
    return smoothed;
  }
  std::vector<Vector2> positions(numberOfPoints);
  for (Index v = 0; v < numberOfPoints; ++v)
  {
    positions[v] = frame.Frame.ToPlane(merged.Points[v]);
  }
  const OrientationResult orientation = OrientQuadsCounterClockwise(mesh, positions);
  if (!orientation.Error.empty())
  {
    smoothed.Error = where + orientation.Error;
    return smoothed;
  }
  const std::vector<std::uint8_t> flipped =
    NoteReorientation(orientation, mesh, merged, smoothed.Warnings);
  const std::size_t numberOfQuads = mesh.Quads.size();
  const std::size_t numberOfCells = numberOfQuads + mesh.Triangles.size();
  RunReport& report = smoothed.Report;
  bool sizeGiven = false;
  const std::vector<double> size = DesiredSizes(options, merged,
    [&](int rings) { return MeshLocalSize(mesh, positions, rings); }, report.SizeDescription,
    sizeGiven);
  if (!goOn(RunStage::Preparing, 1.0))
  {
    return smoothed;
  }

  enter("smoothing");
  const SmoothingSettings& settings = options.Settings;
  const QualitySummary before = SummarizeQuality(mesh, positions, size);
  const std::vector<std::uint8_t> movable = MovablePoints(options, mesh, positions, merged.Pinned);
  const auto start = std::chrono::steady_clock::now();
  RankLink* ranks = callbacks.BeforeSweeps
    ? callbacks.BeforeSweeps(mesh, positions, size, movable, settings)
    : nullptr;
  SmoothingResult run;
  std::string sweepError; // what stopped the shared sweeps on this rank
  try
  {
    run = SmoothMesh(mesh, size, movable, settings, callbacks.For, progress.AfterSweep,
      positions, ranks, progress.InStages);
  }
  catch (const AnotherRankFailed&)
  {
    if (!ranks || !callbacks.AfterSharedSweeps)
    {
      throw;
    }
  }
  catch (const std::exception& error)
  {
    if (!ranks || !callbacks.AfterSharedSweeps)
    {
      throw;
    }
    sweepError = error.what();
  }
  if (ranks && callbacks.AfterSharedSweeps)
  {
    callbacks.AfterSharedSweeps(sweepError);
  }
  if (run.Aborted)
  {
    smoothed.Aborted = true;
    smoothed.Warnings.push_back(RunWarning(run, settings, movable));
    return smoothed;
  }
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::string warning = RunWarning(run, settings, movable);
  if (!warning.empty())
  {
    smoothed.Warnings.push_back(warning);
  }

  enter("writing the output");
  if (!goOn(RunStage::Measuring, 0.0))
  {
    return smoothed;
  }
  StoredPositions stored =
    StorePositions(mesh, frame.Frame, merged.Points, positions, movable, options.Precision);
  std::vector<double> oddy(numberOfCells), sideSize(numberOfCells), growth(numberOfCells);
  MeasureCellsInto(mesh, stored.Positions, size, { oddy.data(), sideSize.data(), growth.data() });
  const QualitySummary after = SummarizeQuality(mesh, stored.Positions, size);
  report.Summary = SummaryRow(before, nullptr, 0.0);
  const std::vector<double> afterRow = SummaryRow(after, &run, seconds);
  report.Summary.insert(report.Summary.end(), afterRow.begin(), afterRow.end());
  report.SweepRanks = ranks ? ranks->NumberOfRanks() : 1;
  // What the pieces' results take is all that is needed now (BENCHMARKS.md, memory).
  mesh = QuadMesh();
  std::vector<Vector2>().swap(stored.Positions);

  FillPieceResults(merged, options,
    { size, sizeGiven, stored.Written,
      [&](Index v) { return frame.Frame.FromPlane(positions[v], merged.Points[v]); }, oddy,
      sideSize, growth, flipped, numberOfQuads },
    results);
  return smoothed;
}
} // namespace ElasticQuad
