#include "Pipeline/SurfaceSmoothing.h"

#include "Mesh/LocalSize.h"
#include "Mesh/Orientation.h"
#include "Mesh/ReferenceSurface.h"
#include "Mesh/SurfaceFeatures.h"
#include "Mesh/VertexColoring.h"
#include "Pipeline/RunSteps.h"
#include "Pipeline/StoredPoints.h"
#include "Pipeline/SummaryRow.h"
#include "Quality/QualityMeasures.h"
#include "Solve/SurfaceSweeps.h"

#include <chrono>

namespace ElasticQuad
{
namespace
{
// The movable mask: interior points, not pinned, on no feature curve. Every flag pins, as in
// the plane without boundary sliding (which surfaces do not support yet): the points of
// vertex and line cells (gmsh's geometric points and curves) stay.
std::vector<std::uint8_t> SurfaceMovable(const QuadMesh& mesh, const std::vector<Vector3>& points,
  const std::vector<std::uint8_t>& flags, double featureAngle)
{
  std::vector<std::uint8_t> movable = MovableVertices(mesh, flags);
  const SurfaceFeatures features = FindSurfaceFeatures(points, mesh, featureAngle);
  for (Index v = 0; v < mesh.NumberOfPoints; ++v)
  {
    if (features.Kind[v] != FeatureKind::None)
    {
      movable[v] = 0;
    }
  }
  return movable;
}

// The smoothed points as the caller stores them (rounded for float points). Where rounding
// turns a cell the input had valid over, that cell's moved vertices go back to the input's
// points, until no such cell is left. Returns per vertex 1 where the smoothed point is kept.
std::vector<std::uint8_t> StoreSurfacePoints(const SurfaceMesh& surface,
  const SurfacePositions& input, PointPrecision precision, SurfacePositions& positions)
{
  const QuadMesh& mesh = surface.Mesh;
  std::vector<std::uint8_t> written(surface.Movable.begin(), surface.Movable.end());
  if (precision == PointPrecision::Double)
  {
    return written;
  }
  for (Index v = 0; v < mesh.NumberOfPoints; ++v)
  {
    if (written[v])
    {
      for (int d = 0; d < 3; ++d)
      {
        positions.Points[v][d] = StoredCoordinate(positions.Points[v][d], precision);
      }
    }
  }
  const std::size_t cells = mesh.Quads.size() + mesh.Triangles.size();
  for (bool changed = true; changed;)
  {
    changed = false;
    for (std::size_t c = 0; c < cells; ++c)
    {
      if (!IsInvertedSurfaceCell(surface, positions, c) ||
        IsInvertedSurfaceCell(surface, input, c))
      {
        continue;
      }
      const auto revert = [&](const auto& cell) {
        for (const Index v : cell)
        {
          if (written[v])
          {
            written[v] = 0;
            positions.Points[v] = input.Points[v];
            positions.Triangles[v] = input.Triangles[v];
            positions.Normals[v] = input.Normals[v];
            changed = true;
          }
        }
      };
      if (c < mesh.Quads.size())
      {
        revert(mesh.Quads[c]);
      }
      else
      {
        revert(mesh.Triangles[c - mesh.Quads.size()]);
      }
    }
  }
  return written;
}
} // namespace

std::string UnsupportedOnSurfaces(
  const PieceSmoothingOptions& options, std::vector<std::string>& warnings)
{
  const SmoothingSettings& settings = options.Settings;
  if (settings.Method != SmoothingMethod::Elastic)
  {
    return std::string("the mesh is not planar, and the ") + SmoothingMethodName(settings.Method) +
      " method is not supported on surfaces yet: only the elastic method smooths a surface mesh";
  }
  if (options.BoundarySliding)
  {
    return "the mesh is not planar, and boundary sliding is not supported on surfaces yet: turn "
           "Boundary Sliding off to smooth it with its boundary fixed";
  }
  if (settings.Mode == SweepMode::Jacobi)
  {
    warnings.push_back("Jacobi sweeps are not supported on surfaces yet: the surface was "
                       "smoothed with coloured Gauss-Seidel sweeps");
  }
  if (settings.ShapePhase.Sweeps > 0 && options.ShapePhaseAsked)
  {
    warnings.push_back("the shape phase is not supported on surfaces yet and was skipped");
  }
  return {};
}

void SmoothSurfacePieces(MergedMesh& merged, QuadMesh& mesh, const PieceSmoothingOptions& options,
  const PieceSmoothingCallbacks& callbacks, const std::string& where, SmoothedPieces& smoothed)
{
  const std::string unsupported = UnsupportedOnSurfaces(options, smoothed.Warnings);
  if (!unsupported.empty())
  {
    smoothed.Error = where + unsupported;
    return;
  }
  const RunProgress progress = ReportRunProgress(options.Settings, callbacks.Progress);
  const auto goOn = [&](RunStage stage, double fraction) {
    smoothed.Aborted = progress.InStages && !progress.InStages(stage, fraction);
    return !smoothed.Aborted;
  };
  const OrientationResult orientation = OrientSurfaceCells(mesh);
  if (!orientation.Error.empty())
  {
    smoothed.Error = where + orientation.Error;
    return;
  }
  const std::string degenerate = DegenerateCellError(merged.Points, mesh);
  if (!degenerate.empty())
  {
    smoothed.Error = where + degenerate;
    return;
  }
  const std::vector<std::uint8_t> flipped =
    NoteReorientation(orientation, mesh, merged, smoothed.Warnings, true);
  RunReport& report = smoothed.Report;
  bool sizeGiven = false;
  const std::vector<double> size = DesiredSizes(options, merged,
    [&](int rings) { return MeshLocalSize(mesh, merged.Points, rings); }, report.SizeDescription,
    sizeGiven);
  const std::vector<std::uint8_t> movable =
    SurfaceMovable(mesh, merged.Points, merged.Pinned, options.FeatureAngle);
  const ReferenceSurface reference(merged.Points, mesh, options.FeatureAngle);
  const SurfaceMesh surface{ mesh, reference, merged.Points, movable };
  const SurfacePositions input = StartOnSurface(surface);
  if (!goOn(RunStage::Preparing, 1.0))
  {
    return;
  }
  if (callbacks.Stage)
  {
    callbacks.Stage("smoothing");
  }
  const SmoothingSettings& settings = options.Settings;
  const Index invertedBefore = CountInvertedSurfaceCells(surface, input);
  if (invertedBefore > 0 && settings.Untangle)
  {
    smoothed.Warnings.push_back(std::to_string(invertedBefore) +
      " cells are inverted against the surface, and untangling is not supported on surfaces "
      "yet: they were left to the sweeps, which never invert a valid corner");
  }
  const QualitySummary before = SummarizeSurfaceQuality(mesh, input.Points, size, invertedBefore);
  const auto start = std::chrono::steady_clock::now();
  SurfacePositions positions = input;
  const SmoothingResult run = SmoothSurface(
    surface, size, settings, callbacks.For, progress.AfterSweep, positions, progress.InStages);
  const std::string warning = RunWarning(run, settings, movable);
  if (run.Aborted)
  {
    smoothed.Aborted = true;
    smoothed.Warnings.push_back(warning);
    return;
  }
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!warning.empty())
  {
    smoothed.Warnings.push_back(warning);
  }
  if (callbacks.Stage)
  {
    callbacks.Stage("writing the output");
  }
  if (!goOn(RunStage::Measuring, 0.0))
  {
    return;
  }
  const std::vector<std::uint8_t> written =
    StoreSurfacePoints(surface, input, options.Precision, positions);
  const std::size_t numberOfQuads = mesh.Quads.size();
  const std::size_t numberOfCells = numberOfQuads + mesh.Triangles.size();
  std::vector<double> oddy(numberOfCells), sideSize(numberOfCells), growth(numberOfCells);
  MeasureSurfaceCellsInto(
    mesh, positions.Points, size, { oddy.data(), sideSize.data(), growth.data() });
  const QualitySummary after = SummarizeSurfaceQuality(
    mesh, positions.Points, size, CountInvertedSurfaceCells(surface, positions));
  report.Summary = SummaryRow(before, nullptr, 0.0);
  const std::vector<double> afterRow = SummaryRow(after, &run, seconds);
  report.Summary.insert(report.Summary.end(), afterRow.begin(), afterRow.end());
  FillPieceResults(merged, options,
    { size, sizeGiven, written, [&](Index v) { return positions.Points[v]; }, oddy, sideSize,
      growth, flipped, numberOfQuads },
    smoothed.Pieces);
}
} // namespace ElasticQuad
