#include "Pipeline/PieceSmoothing.h"

#include "Mesh/LocalSize.h"
#include "Mesh/Orientation.h"
#include "Mesh/PlanarFrame.h"
#include "Mesh/VertexColoring.h"
#include "Pipeline/SummaryRow.h"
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

// The desired sizes of the merged mesh: the pieces' own if they gave any (moved out of
// `merged`), else the constant or the mesh's own local size. Sets `description` for the
// run's report; `given` says whether the pieces gave them.
std::vector<double> DesiredSizes(const PieceSmoothingOptions& options, MergedMesh& merged,
  const QuadMesh& mesh, const std::vector<Vector2>& positions, std::string& description,
  bool& given)
{
  given = !merged.Size.empty();
  if (given)
  {
    const std::string& name = options.SizeArrayName;
    description = "point array '" + (name.empty() ? std::string("size") : name) + "'";
    return std::move(merged.Size);
  }
  if (options.Size == SizeSource::Constant)
  {
    description = "constant " + std::to_string(options.ConstantSize);
    return std::vector<double>(merged.Points.size(), options.ConstantSize);
  }
  const int rings = options.SizeSmoothingRings;
  description = "the mesh's own local size (mean side length at each point, averaged over " +
    std::to_string(rings) + " rings)";
  return MeshLocalSize(mesh, positions, rings);
}

std::string FlippedWarning(Index flipped, std::size_t cells, const char* kind)
{
  std::ostringstream text;
  text << flipped << " of " << cells << " " << kind
       << " were clockwise and have been re-oriented counter-clockwise";
  return text.str();
}

// The warning a finished run deserves, or "".
std::string RunWarning(const SmoothingResult& run, const SmoothingSettings& settings,
  const std::vector<std::uint8_t>& movable)
{
  std::ostringstream text;
  if (run.Aborted)
  {
    text << "smoothing aborted after " << run.Sweeps << " sweeps";
  }
  else if (!run.Converged && !run.StoppedOnQuality && settings.MaximumSweeps > 0 &&
    std::find(movable.begin(), movable.end(), 1) != movable.end())
  {
    text << "not converged after " << run.Sweeps << " sweeps: the largest move is "
         << run.LargestRelativeMove << " of the local size (tolerance " << settings.Tolerance
         << ")";
  }
  return text.str();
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
  const std::string where = pieces.size() > 1 ? "in the mesh merged from all ranks: " : "";
  MergedMesh merged = MergePieces(pieces);
  if (!merged.Error.empty())
  {
    smoothed.Error = where + merged.Error;
    return smoothed;
  }
  std::vector<MeshPiece>().swap(pieces); // the merged mesh has all it needs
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
  if (orientation.FlippedQuads > 0)
  {
    smoothed.Warnings.push_back(
      FlippedWarning(orientation.FlippedQuads, mesh.Quads.size(), "quads"));
  }
  if (orientation.FlippedTriangles > 0)
  {
    smoothed.Warnings.push_back(
      FlippedWarning(orientation.FlippedTriangles, mesh.Triangles.size(), "triangles"));
  }
  // OrientQuadsCounterClockwise turns {a, b, c, d} into {a, d, c, b} and {a, b, c} into
  // {a, c, b}; the merged cells are not needed beyond this. Cells: quads, then triangles.
  const std::size_t numberOfQuads = mesh.Quads.size();
  const std::size_t numberOfCells = numberOfQuads + mesh.Triangles.size();
  std::vector<std::uint8_t> flipped(numberOfCells);
  for (std::size_t k = 0; k < numberOfQuads; ++k)
  {
    flipped[k] = mesh.Quads[k][1] != merged.Quads[k][1] ? 1 : 0;
  }
  for (std::size_t k = 0; k < mesh.Triangles.size(); ++k)
  {
    flipped[numberOfQuads + k] = mesh.Triangles[k][1] != merged.Triangles[k][1] ? 1 : 0;
  }
  std::vector<Quad>().swap(merged.Quads);
  std::vector<Triangle>().swap(merged.Triangles);
  RunReport& report = smoothed.Report;
  bool sizeGiven = false;
  const std::vector<double> size =
    DesiredSizes(options, merged, mesh, positions, report.SizeDescription, sizeGiven);

  enter("smoothing");
  const SmoothingSettings& settings = options.Settings;
  const QualitySummary before = SummarizeQuality(mesh, positions, size);
  const std::vector<std::uint8_t> movable = MovablePoints(options, mesh, positions, merged.Pinned);
  const auto start = std::chrono::steady_clock::now();
  RankLink* ranks = callbacks.BeforeSweeps
    ? callbacks.BeforeSweeps(mesh, positions, size, movable, settings)
    : nullptr;
  const SmoothingResult run = SmoothMesh(mesh, size, movable, settings, callbacks.For,
    ReportSweepProgress(settings, callbacks.Progress), positions, ranks);
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::string warning = RunWarning(run, settings, movable);
  if (!warning.empty())
  {
    smoothed.Warnings.push_back(warning);
  }

  enter("writing the output");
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

  const auto smoothedPoint = [&](Index v) {
    return frame.Frame.FromPlane(positions[v], merged.Points[v]);
  };
  for (std::size_t p = 0; p < results.size(); ++p)
  {
    PieceResult& result = results[p];
    const std::vector<Index>& pointOf = merged.PointOf[p];
    result.Points.assign(3 * pointOf.size(), 0.0);
    if (!sizeGiven)
    {
      // The points no cell uses have no size: NaN, but the constant where it is one.
      result.DesiredSize.assign(pointOf.size(),
        options.Size == SizeSource::Constant ? options.ConstantSize : std::nan(""));
    }
    for (std::size_t i = 0; i < pointOf.size(); ++i)
    {
      const Index m = pointOf[i];
      if (m < 0)
      {
        continue;
      }
      result.Moved[i] = stored.Written[m] ? 1 : 0; // free or sliding, and kept
      if (stored.Written[m])
      {
        std::copy_n(smoothedPoint(m).data(), 3, &result.Points[3 * i]);
      }
      if (!result.DesiredSize.empty())
      {
        result.DesiredSize[i] = size[m];
      }
    }
    const std::vector<Index>& quadOf = merged.QuadOf[p];
    const std::vector<Index>& triangleOf = merged.TriangleOf[p];
    const std::size_t pieceCells = quadOf.size() + triangleOf.size();
    result.CellValues.resize(3 * pieceCells);
    result.Flipped.resize(pieceCells);
    for (std::size_t c = 0; c < pieceCells; ++c)
    {
      // The piece's quads, then its triangles, as the merged cells they became.
      const std::size_t k = c < quadOf.size()
        ? static_cast<std::size_t>(quadOf[c])
        : numberOfQuads + static_cast<std::size_t>(triangleOf[c - quadOf.size()]);
      result.CellValues[3 * c] = oddy[k];
      result.CellValues[3 * c + 1] = sideSize[k];
      result.CellValues[3 * c + 2] = growth[k];
      result.Flipped[c] = flipped[k];
    }
  }
  return smoothed;
}
} // namespace ElasticQuad
