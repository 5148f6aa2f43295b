// The VTK side of the smoother: validate the input, hand the core flat arrays, run it on
// vtkSMPTools, and write points and quality arrays back. All the mathematics is in
// Filters/Core (no VTK there).
#include "vtkElasticQuadSmoother.h"

#include "ControllerRankLink.h"
#include "ElasticQuadSMPFor.h"

#include "PieceExchange.h"
#include "PieceInput.h"

#include "Mesh/LocalSize.h"
#include "Mesh/MergePieces.h"
#include "Mesh/Orientation.h"
#include "Mesh/PlanarFrame.h"
#include "Quality/OddyDistortion.h"
#include "Quality/QualityMeasures.h"
#include "Solve/BoundarySliding.h"
#include "Solve/Sweeps.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <new>
#include <optional>
#include <sstream>

vtkStandardNewMacro(vtkElasticQuadSmoother);

namespace
{
using namespace ElasticQuad;
using namespace ElasticQuadPiece;

const char* const SummaryComponentNames[] = { "MeanOddyDistortion", "P99OddyDistortion",
  "MeanSideSizeError", "SidesWithin10Percent", "MaxGrowthError", "MeanAbsGrowthError",
  "InvertedCells", "Sweeps", "Converged", "SmoothingSeconds", "MaxGrowthErrorStructured",
  "MeanAbsGrowthErrorStructured" };
constexpr int NumberOfSummaryComponents =
  static_cast<int>(sizeof(SummaryComponentNames) / sizeof(SummaryComponentNames[0]));

// The name the user chose for input array `index`, or "" if none was set or the name is one
// of the "no array" entries of ParaView's array choosers: "None" (ParaView's usual one) or
// "(none)" (the plugin's, Plugin/ElasticQuadSmoother.xml: it sorts before every array name,
// which keeps the chooser's fallback default on it).
std::string SelectedArrayName(vtkAlgorithm* algorithm, int index)
{
  vtkInformationVector* arrays =
    algorithm->GetInformation()->Get(vtkAlgorithm::INPUT_ARRAYS_TO_PROCESS());
  if (!arrays || arrays->GetNumberOfInformationObjects() <= index)
  {
    return {};
  }
  vtkInformation* info = arrays->GetInformationObject(index);
  if (!info || !info->Has(vtkDataObject::FIELD_NAME()))
  {
    return {};
  }
  const std::string name = info->Get(vtkDataObject::FIELD_NAME());
  return name == "None" || name == "(none)" ? std::string() : name;
}

// Turns the core's range loop into vtkSMPTools::For; an exception in a worker is carried
// to the calling thread (ElasticQuadSMPFor.h).
void SMPFor(Index n, const std::function<void(Index, Index)>& body)
{
  ElasticQuadSMP::For<Index>(n, body);
}

vtkNew<vtkDoubleArray> NewCellArray(const char* name, vtkIdType numberOfCells)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->SetNumberOfTuples(numberOfCells);
  return array;
}

SmoothingSettings SettingsOf(vtkElasticQuadSmoother* filter)
{
  SmoothingSettings settings;
  settings.Method = static_cast<SmoothingMethod>(filter->GetMethod());
  settings.Mode = static_cast<SweepMode>(filter->GetSweepMode()); // mirrored: see the end
  settings.RelaxationFactor = filter->GetRelaxationFactor();
  settings.MaximumSweeps = filter->GetMaximumNumberOfSweeps();
  settings.Tolerance = filter->GetConvergenceTolerance();
  settings.QualityPatience = filter->GetEffectiveQualityPatience();
  settings.Damping.Enabled = filter->GetEffectiveOscillationDamping();
  settings.Untangle = filter->GetEffectiveUntangling();
  settings.Springs.SideStiffnessC = filter->GetSideStiffnessC();
  settings.Springs.SideStiffnessD = filter->GetSideStiffnessD();
  settings.Springs.DiagonalWeight = filter->GetDiagonalWeight();
  settings.Springs.ShapeWeight = filter->GetEffectiveDiagonalShapeWeight();
  settings.Springs.ShapeExponent = filter->GetDiagonalShapeExponent();
  settings.Springs.DiagonalRescaling = filter->GetDiagonalRescaling();
  settings.Springs.Jacobian =
    filter->GetDiagonalJacobian() == vtkElasticQuadSmoother::PAPER_SECANT
    ? DiagonalJacobian::PaperSecant
    : DiagonalJacobian::ActiveCorner;
  settings.Newton.MaximumIterations = filter->GetMaximumNewtonIterations();
  settings.Newton.ResidualTolerance = filter->GetNewtonResidualTolerance();
  settings.Newton.StepTolerance = filter->GetNewtonStepTolerance();
  settings.Newton.DistortionBound = filter->GetEffectiveDistortionBound();
  settings.ShapePhase.Sweeps = filter->GetEffectiveShapePhaseSweeps();
  settings.ShapePhase.Threshold = filter->GetShapePhaseThreshold();
  return settings;
}

// The SMP backend and thread count of a run. ParaView's VTK starts on the Sequential
// backend, so the filter runs on STDThread unless the user chose a backend explicitly with
// VTK_SMP_BACKEND_IN_USE (then that one, Sequential included, is respected). 0 threads is
// the backend's default: every core.
vtkSMPTools::Config SMPConfiguration(int requestedThreads)
{
  const char* chosen = std::getenv("VTK_SMP_BACKEND_IN_USE");
  const std::string backend = (chosen && *chosen) ? chosen : "STDThread";
  return vtkSMPTools::Config{ requestedThreads, backend, false };
}

// One QualitySummary tuple.
std::vector<double> SummaryRow(const QualitySummary& quality, const SmoothingResult* run, double seconds)
{
  return { quality.MeanOddyDistortion, quality.P99OddyDistortion, quality.MeanSideSizeError,
    quality.SidesWithin10Percent, quality.MaxGrowthError, quality.MeanAbsGrowthError,
    static_cast<double>(quality.InvertedCells), run ? static_cast<double>(run->Sweeps) : 0.0,
    run && (run->Converged || run->StoppedOnQuality) ? 1.0 : 0.0, run ? seconds : 0.0,
    quality.MaxGrowthErrorStructured, quality.MeanAbsGrowthErrorStructured };
}

// The movable mask of the merged mesh (Solve/Sweeps.h): the interior points not pinned and,
// with boundary sliding, the boundary points that may slide (Solve/BoundarySliding.h). A
// point of a line cell (OnLineCell) stays fixed unless it is on the boundary.
std::vector<std::uint8_t> MovablePoints(vtkElasticQuadSmoother* filter, const QuadMesh& mesh,
  const std::vector<Vector2>& positions, const std::vector<std::uint8_t>& flags)
{
  if (!filter->GetBoundarySliding())
  {
    return MovableVertices(mesh, flags); // every flag is PinnedPoint
  }
  std::vector<std::uint8_t> pinned(flags.size(), 0);
  for (std::size_t v = 0; v < flags.size(); ++v)
  {
    pinned[v] = (flags[v] & PinnedPoint) || ((flags[v] & OnLineCell) && !mesh.OnBoundary[v]);
  }
  std::vector<std::uint8_t> movable = MovableVertices(mesh, pinned);
  MarkSlidingVertices(mesh, positions, pinned, filter->GetFeatureAngle(), movable);
  return movable;
}

// Runs the core's sweeps on vtkSMPTools, reporting progress and polling for an abort; with
// `ranks`, this rank's share of them (Solve/SweepPartition.h).
SmoothingResult SmoothOnSMP(vtkElasticQuadSmoother* filter, const QuadMesh& mesh,
  const std::vector<double>& size, const std::vector<std::uint8_t>& movable,
  const SmoothingSettings& settings, std::vector<Vector2>& positions, RankLink* ranks = nullptr)
{
  // Progress: the largest of the share of the sweep cap used, how far the largest move has
  // come down (on a log scale) from the first sweep towards the tolerance, and how far the
  // quality rule has come towards its plateau (the stop that ends a default run); never
  // backwards, although the largest move itself does not fall monotonically.
  double firstMove = 0.0;
  double progress = 0.0;
  const SweepObserver observer = [&](int sweep, double move, double plateauProgress) {
    if (sweep == 1)
    {
      firstMove = move;
    }
    double estimate = static_cast<double>(sweep) / std::max(1, settings.MaximumSweeps);
    if (firstMove > settings.Tolerance && move > 0.0 && settings.Tolerance > 0.0)
    {
      estimate = std::max(estimate,
        std::log(firstMove / move) / std::log(firstMove / settings.Tolerance));
    }
    estimate = std::max(estimate, plateauProgress);
    progress = std::max(progress, std::clamp(estimate, 0.0, 0.99));
    filter->UpdateProgress(progress);
    return !filter->CheckAbort();
  };
  SmoothingResult run;
  vtkSMPTools::LocalScope(SMPConfiguration(filter->GetNumberOfThreads()), [&]() {
    run = SmoothMesh(mesh, size, movable, settings, SMPFor, observer, positions, ranks);
  });
  return run;
}

// The desired sizes of the merged mesh: the pieces' point array if they gave one (moved out
// of `merged`), else the constant or the mesh's own local size (`computed`). Sets
// `description` for the "SizeSource" array.
std::vector<double> DesiredSizes(vtkElasticQuadSmoother* filter, MergedMesh& merged,
  const QuadMesh& mesh, const std::vector<Vector2>& positions, std::string& description,
  bool& computed)
{
  computed = merged.Size.empty();
  if (!computed)
  {
    const std::string name = SelectedArrayName(filter, 0);
    description = "point array '" + (name.empty() ? std::string("size") : name) + "'";
    return std::move(merged.Size);
  }
  if (filter->GetSizeSource() == vtkElasticQuadSmoother::SIZE_CONSTANT)
  {
    description = "constant " + std::to_string(filter->GetConstantSize());
    return std::vector<double>(merged.Points.size(), filter->GetConstantSize());
  }
  const int rings = filter->GetSizeSmoothingRings();
  description = "the mesh's own local size (mean side length at each point, averaged over " +
    std::to_string(rings) + " rings)";
  return MeshLocalSize(mesh, positions, rings);
}

// Puts the cell's written points back to the input's positions when it is inverted at
// `measured` (the smoothed points as the output stores them) but valid in the input; true if
// it put any back.
template <std::size_t N>
bool RevertRoundingInversion(const std::array<Index, N>& cell, const PlanarFrame& frame,
  const std::vector<Vector3>& inputPoints, std::vector<std::uint8_t>& written,
  std::vector<Vector2>& measured)
{
  std::array<Vector2, N> now;
  std::array<Vector2, N> input;
  for (std::size_t i = 0; i < N; ++i)
  {
    now[i] = measured[cell[i]];
    input[i] = frame.ToPlane(inputPoints[cell[i]]);
  }
  const auto inverted = [](const std::array<Vector2, N>& corners) {
    if constexpr (N == 4)
    {
      return IsInvertedQuad(corners);
    }
    else
    {
      return IsInvertedTriangle(corners);
    }
  };
  if (!inverted(now) || inverted(input))
  {
    return false;
  }
  bool reverted = false;
  for (std::size_t i = 0; i < N; ++i)
  {
    if (written[cell[i]])
    {
      written[cell[i]] = 0;
      measured[cell[i]] = input[i];
      reverted = true;
    }
  }
  return reverted;
}

// Rank 0's side of a distributed run's sweeps: the ranks to share them with, and whether
// they have been told if they do (each waits for that once per run, BroadcastSweepJob).
struct SweepSharing
{
  vtkMultiProcessController* Controller = nullptr;
  bool Told = false;
};

// Merges the pieces, smooths the whole mesh (with `sharing`, the sweeps shared by the ranks
// when SmoothMesh can share them) and gives each piece its share of the result (an empty
// Summary when no piece has a quad: nothing to smooth). Returns an error, or "".
std::string SmoothPieces(vtkElasticQuadSmoother* filter, std::vector<MeshPiece>& pieces,
  int pointType, std::vector<PieceResult>& results, const char*& stage,
  SweepSharing* sharing = nullptr)
{
  const bool distributed = pieces.size() > 1;
  const std::string where = distributed ? "in the mesh merged from all ranks: " : "";
  MergedMesh merged = MergePieces(pieces);
  if (!merged.Error.empty())
  {
    return where + merged.Error;
  }
  std::vector<MeshPiece>().swap(pieces); // the merged mesh has all it needs
  results.assign(merged.PointOf.size(), PieceResult());
  for (std::size_t p = 0; p < results.size(); ++p)
  {
    results[p].Moved.assign(merged.PointOf[p].size(), 0);
  }
  if (merged.Quads.empty())
  {
    return {};
  }
  const Index numberOfPoints = static_cast<Index>(merged.Points.size());
  QuadMeshOrError built = BuildQuadMesh(numberOfPoints, merged.Quads, merged.Triangles);
  if (!built.Error.empty())
  {
    return where + built.Error;
  }
  QuadMesh& mesh = built.Mesh;
  const PlanarFrameOrError frame = FitPlanarFrame(merged.Points, mesh.Quads, mesh.Triangles);
  if (!frame.Error.empty())
  {
    return where + frame.Error;
  }
  std::vector<Vector2> positions(numberOfPoints);
  for (Index v = 0; v < numberOfPoints; ++v)
  {
    positions[v] = frame.Frame.ToPlane(merged.Points[v]);
  }
  const OrientationResult orientation = OrientQuadsCounterClockwise(mesh, positions);
  if (!orientation.Error.empty())
  {
    return where + orientation.Error;
  }
  if (orientation.FlippedQuads > 0)
  {
    vtkWarningWithObjectMacro(filter, << orientation.FlippedQuads << " of " << mesh.Quads.size()
                                      << " quads were clockwise and have been re-oriented "
                                         "counter-clockwise");
  }
  if (orientation.FlippedTriangles > 0)
  {
    vtkWarningWithObjectMacro(filter, << orientation.FlippedTriangles << " of "
                                      << mesh.Triangles.size()
                                      << " triangles were clockwise and have been re-oriented "
                                         "counter-clockwise");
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
  std::string sizeDescription;
  bool sizeComputed = false;
  const std::vector<double> size =
    DesiredSizes(filter, merged, mesh, positions, sizeDescription, sizeComputed);

  stage = "smoothing";
  const SmoothingSettings settings = SettingsOf(filter);
  const QualitySummary before = SummarizeQuality(mesh, positions, size);
  const std::vector<std::uint8_t> movable = MovablePoints(filter, mesh, positions, merged.Pinned);
  const auto start = std::chrono::steady_clock::now();
  std::optional<ControllerRankLink> ranks;
  if (sharing)
  {
    const bool share = CanShareSweeps(movable, settings);
    BroadcastSweepJob(
      sharing->Controller, share ? &mesh : nullptr, positions, size, movable, settings);
    sharing->Told = true;
    if (share)
    {
      ranks.emplace(sharing->Controller);
    }
  }
  const SmoothingResult run =
    SmoothOnSMP(filter, mesh, size, movable, settings, positions, ranks ? &*ranks : nullptr);
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (run.Aborted)
  {
    vtkWarningWithObjectMacro(filter, << "smoothing aborted after " << run.Sweeps << " sweeps");
  }
  else if (!run.Converged && !run.StoppedOnQuality && settings.MaximumSweeps > 0 &&
    std::find(movable.begin(), movable.end(), 1) != movable.end())
  {
    vtkWarningWithObjectMacro(filter, << "not converged after " << run.Sweeps
                                      << " sweeps: the largest move is "
                                      << run.LargestRelativeMove << " of the local size (tolerance "
                                      << settings.Tolerance << ")");
  }

  stage = "writing the output";
  // Measure what the user gets: each moved point as the output will store it (float points
  // round).
  vtkNew<vtkPoints> storage; // one point, of the output's type: what storing does to a value
  storage->SetDataType(pointType);
  storage->SetNumberOfPoints(1);
  auto smoothed = [&](Index v) { return frame.Frame.FromPlane(positions[v], merged.Points[v]); };
  std::vector<Vector2> measured = positions;
  for (Index v = 0; v < numberOfPoints; ++v)
  {
    if (movable[v])
    {
      storage->SetPoint(0, smoothed(v).data());
      Vector3 stored;
      storage->GetPoint(0, stored.data());
      measured[v] = frame.Frame.ToPlane(stored);
    }
  }
  // Rounding to float points can turn a corner the guard left with a tiny positive area
  // non-positive. Such a cell's moved points go back to where the input had them, until no
  // cell is inverted that the input had valid: the count never rises (the input itself is the
  // end of the worst case). `written` says which points the output takes from the run.
  std::vector<std::uint8_t> written = movable;
  for (bool reverted = pointType != VTK_DOUBLE; reverted;)
  {
    reverted = false;
    for (const Quad& quad : mesh.Quads)
    {
      reverted |= RevertRoundingInversion(quad, frame.Frame, merged.Points, written, measured);
    }
    for (const Triangle& triangle : mesh.Triangles)
    {
      reverted |= RevertRoundingInversion(triangle, frame.Frame, merged.Points, written, measured);
    }
  }
  std::vector<double> oddy(numberOfCells), sideSize(numberOfCells), growth(numberOfCells);
  MeasureCellsInto(mesh, measured, size, { oddy.data(), sideSize.data(), growth.data() });
  const QualitySummary after = SummarizeQuality(mesh, measured, size);
  std::vector<double> summary = SummaryRow(before, nullptr, 0.0);
  const std::vector<double> afterRow = SummaryRow(after, &run, seconds);
  summary.insert(summary.end(), afterRow.begin(), afterRow.end());
  // What the pieces' results take is all that is needed now (BENCHMARKS.md, memory).
  mesh = QuadMesh();
  std::vector<Vector2>().swap(measured);

  for (std::size_t p = 0; p < results.size(); ++p)
  {
    PieceResult& result = results[p];
    const std::vector<Index>& pointOf = merged.PointOf[p];
    const std::vector<Index>& quadOf = merged.QuadOf[p];
    result.Points.assign(3 * pointOf.size(), 0.0);
    if (sizeComputed)
    {
      result.DesiredSize.assign(pointOf.size(), std::nan(""));
    }
    for (std::size_t i = 0; i < pointOf.size(); ++i)
    {
      const Index m = pointOf[i];
      if (m < 0)
      {
        continue;
      }
      result.Moved[i] = written[m] ? 1 : 0; // free or sliding, and kept
      if (written[m])
      {
        std::copy_n(smoothed(m).data(), 3, &result.Points[3 * i]);
      }
      if (!result.DesiredSize.empty())
      {
        result.DesiredSize[i] = size[m];
      }
    }
    if (!result.DesiredSize.empty() &&
      filter->GetSizeSource() == vtkElasticQuadSmoother::SIZE_CONSTANT)
    {
      std::fill(result.DesiredSize.begin(), result.DesiredSize.end(), filter->GetConstantSize());
    }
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
    result.Summary = summary;
    result.SizeDescription = sizeDescription;
    result.SweepRanks = ranks ? ranks->NumberOfRanks() : 1;
  }
  return {};
}

// The output: the input with the moved points (same precision as the input's points; the
// points that did not move are copied untouched), re-oriented quads if any were flipped, the
// quality cell arrays (NaN on the cells that are not quads), DesiredSize when the size was
// computed, and the QualitySummary and SizeSource field arrays.
void WriteOutput(vtkPointSet* input, const InputPiece& piece, PieceResult& result,
  vtkPointSet* output)
{
  // Each part of the result is freed once written: beside the output's arrays it would set
  // the filter's peak memory (BENCHMARKS.md, memory).
  output->ShallowCopy(input);
  if (result.Summary.empty())
  {
    return; // nothing was smoothed
  }
  const vtkIdType numberOfPoints = input->GetNumberOfPoints();
  if (std::find(result.Moved.begin(), result.Moved.end(), 1) != result.Moved.end())
  {
    vtkNew<vtkPoints> points;
    points->SetDataType(input->GetPoints()->GetDataType());
    points->DeepCopy(input->GetPoints());
    for (vtkIdType v = 0; v < numberOfPoints; ++v)
    {
      if (result.Moved[v])
      {
        points->SetPoint(v, &result.Points[3 * v]);
      }
    }
    output->SetPoints(points);
  }
  std::vector<double>().swap(result.Points);

  if (std::find(result.Flipped.begin(), result.Flipped.end(), 1) != result.Flipped.end())
  {
    auto* polyData = vtkPolyData::SafeDownCast(output);
    auto* grid = vtkUnstructuredGrid::SafeDownCast(output);
    vtkNew<vtkCellArray> cells;
    cells->DeepCopy(polyData ? polyData->GetPolys() : grid->GetCells());
    // Poly cell ids come after the vertex and line cells.
    const vtkIdType offset = polyData ? polyData->GetNumberOfVerts() + polyData->GetNumberOfLines() : 0;
    for (std::size_t c = 0; c < result.Flipped.size(); ++c)
    {
      if (result.Flipped[c])
      {
        const std::size_t quads = piece.QuadCells.size();
        const vtkIdType id =
          (c < quads ? piece.QuadCells[c] : piece.TriangleCells[c - quads]) - offset;
        vtkIdType size;
        const vtkIdType* corners;
        cells->GetCellAtId(id, size, corners);
        // {a, b, c, d} -> {a, d, c, b}; {a, b, c} -> {a, c, b}.
        vtkIdType reversed[4] = { corners[0], corners[size - 1], corners[size - 2], 0 };
        if (size == 4)
        {
          reversed[3] = corners[1];
        }
        cells->ReplaceCellAtId(id, size, reversed);
      }
    }
    if (polyData)
    {
      polyData->SetPolys(cells);
    }
    else
    {
      grid->SetCells(vtkUnstructuredGrid::SafeDownCast(input)->GetCellTypesArray(), cells);
    }
  }
  if (!result.DesiredSize.empty())
  {
    vtkNew<vtkDoubleArray> desiredSize;
    desiredSize->SetName("DesiredSize");
    desiredSize->SetNumberOfTuples(numberOfPoints);
    std::copy(result.DesiredSize.begin(), result.DesiredSize.end(), desiredSize->GetPointer(0));
    output->GetPointData()->AddArray(desiredSize);
    std::vector<double>().swap(result.DesiredSize);
  }
  const vtkIdType numberOfCells = input->GetNumberOfCells();
  const char* const names[3] = { "OddyDistortion", "SideSizeError", "GrowthError" };
  for (int measure = 0; measure < 3; ++measure)
  {
    vtkNew<vtkDoubleArray> array = NewCellArray(names[measure], numberOfCells);
    std::fill_n(array->GetPointer(0), numberOfCells, std::nan(""));
    for (std::size_t q = 0; q < piece.QuadCells.size(); ++q)
    {
      array->SetValue(piece.QuadCells[q], result.CellValues[3 * q + measure]);
    }
    for (std::size_t t = 0; t < piece.TriangleCells.size(); ++t)
    {
      const std::size_t c = piece.QuadCells.size() + t;
      array->SetValue(piece.TriangleCells[t], result.CellValues[3 * c + measure]);
    }
    output->GetCellData()->AddArray(array);
  }

  vtkNew<vtkDoubleArray> summary;
  summary->SetName("QualitySummary");
  summary->SetNumberOfComponents(NumberOfSummaryComponents);
  for (int c = 0; c < NumberOfSummaryComponents; ++c)
  {
    summary->SetComponentName(c, SummaryComponentNames[c]);
  }
  summary->SetNumberOfTuples(2);
  std::copy(result.Summary.begin(), result.Summary.end(), summary->GetPointer(0));
  vtkNew<vtkFieldData> fieldData;
  fieldData->ShallowCopy(input->GetFieldData());
  fieldData->AddArray(summary);
  vtkNew<vtkStringArray> sizeSource;
  sizeSource->SetName("SizeSource");
  sizeSource->InsertNextValue(result.SizeDescription);
  fieldData->AddArray(sizeSource);
  vtkNew<vtkIntArray> sweepRanks;
  sweepRanks->SetName("SweepRanks");
  sweepRanks->InsertNextValue(result.SweepRanks);
  fieldData->AddArray(sweepRanks);
  output->SetFieldData(fieldData);
}

// A distributed run, on every rank: every rank's piece (or the error that stopped reading
// it) to rank 0, the whole mesh smoothed there once, each rank's share of the result back;
// the serial result on any number of ranks (Mesh/MergePieces.h). Returns the error every rank
// reports, or "".
std::string SmoothDistributed(vtkElasticQuadSmoother* filter, vtkMultiProcessController* controller,
  InputPiece& piece, const std::string& localError, PieceResult& result, const char*& stage)
{
  std::vector<MeshPiece> pieces;
  std::vector<std::string> errors;
  int pointType = piece.PointType;
  GatherPieces(controller, piece, localError, pieces, errors, pointType);
  if (controller->GetLocalProcessId() != 0)
  {
    SweepJob job;
    if (ReceiveSweepJob(controller, job))
    {
      stage = "smoothing";
      ControllerRankLink ranks(controller);
      SmoothOnSMP(filter, job.Mesh, job.Size, job.Movable, job.Settings, job.Positions, &ranks);
    }
    return ReceiveResult(controller, result);
  }
  std::string error;
  for (std::size_t rank = 0; rank < errors.size() && error.empty(); ++rank)
  {
    if (!errors[rank].empty())
    {
      error = "rank " + std::to_string(rank) + ": " + errors[rank];
    }
  }
  std::vector<PieceResult> results;
  SweepSharing sharing{ controller };
  // The other ranks wait to hear whether they share the sweeps, then for their results.
  auto release = [&](const std::string& message) {
    if (!sharing.Told)
    {
      BroadcastSweepJob(controller, nullptr, {}, {}, {}, SmoothingSettings());
    }
    SendResults(controller, results, message);
  };
  try
  {
    if (error.empty())
    {
      error = SmoothPieces(filter, pieces, pointType, results, stage, &sharing);
    }
  }
  catch (...)
  {
    // Release the ranks waiting before RequestData reports the failure (a failure during the
    // shared sweeps themselves leaves them waiting in the sweeps: MPI cannot cancel those).
    release(std::string("rank 0 failed while ") + stage);
    throw;
  }
  release(error);
  if (error.empty())
  {
    result = std::move(results[0]);
  }
  return error;
}

} // namespace

vtkCxxSetObjectMacro(vtkElasticQuadSmoother, Controller, vtkMultiProcessController);

vtkElasticQuadSmoother::vtkElasticQuadSmoother()
{
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "size");
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

vtkElasticQuadSmoother::~vtkElasticQuadSmoother()
{
  this->SetController(nullptr);
}

int vtkElasticQuadSmoother::GetQualitySummaryNumberOfComponents()
{
  return NumberOfSummaryComponents;
}

const char* vtkElasticQuadSmoother::GetQualitySummaryComponentName(int component)
{
  return (component >= 0 && component < NumberOfSummaryComponents)
    ? SummaryComponentNames[component]
    : nullptr;
}

double vtkElasticQuadSmoother::InvertedCornerDistortion()
{
  return ElasticQuad::InvertedCornerDistortion;
}

int vtkElasticQuadSmoother::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
  return 1;
}

int vtkElasticQuadSmoother::FillOutputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkPointSet");
  return 1;
}

vtkTypeBool vtkElasticQuadSmoother::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA_OBJECT()))
  {
    // The output is of the input's type: a vtkUnstructuredGrid stays one.
    vtkPointSet* input = vtkPointSet::GetData(inputVector[0]);
    vtkInformation* outInfo = outputVector->GetInformationObject(0);
    vtkDataObject* output = outInfo->Get(vtkDataObject::DATA_OBJECT());
    if (!input)
    {
      return 0;
    }
    if (!output || !output->IsA(input->GetClassName()))
    {
      vtkSmartPointer<vtkDataObject> created = vtk::TakeSmartPointer(input->NewInstance());
      outInfo->Set(vtkDataObject::DATA_OBJECT(), created);
    }
    return 1;
  }
  return this->Superclass::ProcessRequest(request, inputVector, outputVector);
}

vtkMultiProcessController* vtkElasticQuadSmoother::DistributedController(
  vtkInformationVector* outputVector)
{
  vtkMultiProcessController* controller = this->Controller;
  if (!controller || controller->GetNumberOfProcesses() < 2)
  {
    return nullptr;
  }
  // Only when every rank runs this request: the pipeline asked for one piece per rank (a
  // plain Update() on one rank asks for 1 piece and runs alone).
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int pieces = outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES())
    ? outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES())
    : 1;
  return pieces == controller->GetNumberOfProcesses() ? controller : nullptr;
}

int vtkElasticQuadSmoother::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // Nothing may be thrown into the executive: it has no handler, so an exception would end
  // the caller (ParaView, pvserver, a script) or, from a worker thread, the process. Every
  // error is one message and an empty output, as for a bad input.
  const char* stage = "reading the input";
  std::string failure;
  try
  {
    return this->SmoothInput(inputVector, outputVector, stage);
  }
  catch (const std::bad_alloc&)
  {
    failure = std::string("out of memory while ") + stage;
  }
  catch (const std::exception& exception)
  {
    failure = std::string("failed while ") + stage + ": " + exception.what();
  }
  catch (...)
  {
    failure = std::string("failed while ") + stage + ": an unknown exception";
  }
  if (vtkPointSet* output = vtkPointSet::GetData(outputVector))
  {
    output->Initialize();
  }
  vtkPointSet* input = vtkPointSet::GetData(inputVector[0]);
  vtkErrorMacro(<< failure << " (" << (input ? input->GetNumberOfPoints() : 0) << " points, "
                << (input ? input->GetNumberOfCells() : 0) << " cells); the output is empty");
  return 0;
}

int vtkElasticQuadSmoother::SmoothInput(
  vtkInformationVector** inputVector, vtkInformationVector* outputVector, const char*& stage)
{
  vtkPointSet* input = vtkPointSet::GetData(inputVector[0]);
  vtkPointSet* output = vtkPointSet::GetData(outputVector);
  if (!input || !output)
  {
    return 0;
  }
  output->Initialize();
  vtkMultiProcessController* controller = this->DistributedController(outputVector);
  if (!controller && input->GetNumberOfCells() == 0)
  {
    output->ShallowCopy(input); // nothing to smooth is not an error
    return 1;
  }

  // Read and check this piece before touching the output, so a bad input leaves it empty.
  PieceOptions options;
  options.Size.Name = SelectedArrayName(this, 0);
  options.Size.Array = this->GetInputArrayToProcess(0, inputVector, options.Size.Association);
  options.SizeFromArray = this->SizeSource == SIZE_FROM_POINT_ARRAY ||
    (this->SizeSource == SIZE_AUTOMATIC && options.Size.Array);
  // Both arrays through the algorithm's own lookup, which honours the association the user
  // set with SetInputArrayToProcess (ReadInputPiece checks that the mask is point data).
  options.Fixed.Name = SelectedArrayName(this, 1);
  if (!options.Fixed.Name.empty())
  {
    options.Fixed.Array = this->GetInputArrayToProcess(1, inputVector, options.Fixed.Association);
  }
  options.GlobalIds = controller != nullptr;
  options.BoundarySliding = this->BoundarySliding;
  InputPiece piece;
  std::string error;
  try
  {
    error = ReadInputPiece(input, options, piece);
  }
  catch (const std::exception& exception)
  {
    if (!controller)
    {
      throw; // RequestData says what failed
    }
    // The other ranks wait for this one: it must take part in the exchange, with its error.
    error = std::string("failed while reading the input: ") + exception.what();
  }
  if (error.empty() && !piece.Mesh.Triangles.empty() && this->Method != ELASTIC)
  {
    vtkWarningMacro(<< "the points of the " << piece.Mesh.Triangles.size()
                    << " triangles stay fixed: only the elastic method has springs for "
                       "triangles, the "
                    << this->GetMethodName() << " method moves the other points");
  }
  PieceResult result;
  if (error.empty() && !controller)
  {
    std::vector<MeshPiece> pieces(1);
    pieces[0] = std::move(piece.Mesh);
    std::vector<PieceResult> results;
    error = SmoothPieces(this, pieces, piece.PointType, results, stage);
    if (error.empty())
    {
      result = std::move(results[0]);
    }
  }
  else if (controller)
  {
    error = SmoothDistributed(this, controller, piece, error, result, stage);
  }
  if (!error.empty())
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  stage = "writing the output";
  WriteOutput(input, piece, result, output);
  this->UpdateProgress(1.0);
  return 1;
}

// Methods mirrors ElasticQuad::SmoothingMethod value for value.
static_assert(static_cast<int>(SmoothingMethod::Elastic) == vtkElasticQuadSmoother::ELASTIC &&
    static_cast<int>(SmoothingMethod::Laplacian) == vtkElasticQuadSmoother::LAPLACIAN &&
    static_cast<int>(SmoothingMethod::Giuliani) == vtkElasticQuadSmoother::GIULIANI &&
    static_cast<int>(SmoothingMethod::GiulianiSarrateHuerta) ==
      vtkElasticQuadSmoother::GIULIANI_SARRATE_HUERTA &&
    static_cast<int>(SmoothingMethod::Product) == vtkElasticQuadSmoother::PRODUCT,
  "vtkElasticQuadSmoother::Methods must match ElasticQuad::SmoothingMethod");

// SweepModes mirrors ElasticQuad::SweepMode value for value.
static_assert(static_cast<int>(SweepMode::Jacobi) == vtkElasticQuadSmoother::JACOBI &&
    static_cast<int>(SweepMode::GaussSeidel) == vtkElasticQuadSmoother::GAUSS_SEIDEL &&
    static_cast<int>(SweepMode::ColoredGaussSeidel) == vtkElasticQuadSmoother::COLORED_GAUSS_SEIDEL,
  "vtkElasticQuadSmoother::SweepModes must match ElasticQuad::SweepMode");

const char* vtkElasticQuadSmoother::GetSweepModeName(int mode)
{
  if (mode < JACOBI || mode > COLORED_GAUSS_SEIDEL)
  {
    return nullptr;
  }
  return SweepModeName(static_cast<ElasticQuad::SweepMode>(mode));
}

const char* vtkElasticQuadSmoother::GetMethodName(int method)
{
  if (method < ELASTIC || method > PRODUCT)
  {
    return nullptr;
  }
  return SmoothingMethodName(static_cast<SmoothingMethod>(method));
}

double vtkElasticQuadSmoother::GetEffectiveDistortionBound() const
{
  return this->PaperPreset ? VTK_DOUBLE_MAX : this->DistortionBound;
}

bool vtkElasticQuadSmoother::GetEffectiveOscillationDamping() const
{
  return this->PaperPreset ? false : this->OscillationDamping;
}

int vtkElasticQuadSmoother::GetEffectiveQualityPatience() const
{
  return this->PaperPreset ? 0 : this->QualityPatience;
}

bool vtkElasticQuadSmoother::GetEffectiveUntangling() const
{
  return this->PaperPreset ? false : this->Untangling;
}

double vtkElasticQuadSmoother::GetEffectiveDiagonalShapeWeight() const
{
  return this->PaperPreset ? 0.0 : this->DiagonalShapeWeight;
}

int vtkElasticQuadSmoother::GetEffectiveShapePhaseSweeps() const
{
  return this->PaperPreset ? 0 : this->ShapePhaseSweeps;
}

void vtkElasticQuadSmoother::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Method: " << GetMethodName(this->Method) << "\n";
  os << indent << "SweepMode: " << GetSweepModeName(this->SweepMode) << "\n";
  os << indent << "RelaxationFactor: " << this->RelaxationFactor << "\n";
  os << indent << "MaximumNumberOfSweeps: " << this->MaximumNumberOfSweeps << "\n";
  os << indent << "ConvergenceTolerance: " << this->ConvergenceTolerance << "\n";
  os << indent << "QualityPatience: " << this->QualityPatience << "\n";
  os << indent << "OscillationDamping: " << (this->OscillationDamping ? "On" : "Off") << "\n";
  os << indent << "Untangling: " << (this->Untangling ? "On" : "Off") << "\n";
  os << indent << "BoundarySliding: " << (this->BoundarySliding ? "On" : "Off") << "\n";
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
  os << indent << "PaperPreset: " << (this->PaperPreset ? "On" : "Off") << "\n";
  os << indent << "ShapePhaseSweeps: " << this->ShapePhaseSweeps << "\n";
  os << indent << "ShapePhaseThreshold: " << this->ShapePhaseThreshold << "\n";
  os << indent << "SideStiffnessC: " << this->SideStiffnessC << "\n";
  os << indent << "SideStiffnessD: " << this->SideStiffnessD << "\n";
  os << indent << "DiagonalWeight: " << this->DiagonalWeight << "\n";
  os << indent << "DiagonalShapeWeight: " << this->DiagonalShapeWeight << "\n";
  os << indent << "DiagonalShapeExponent: " << this->DiagonalShapeExponent << "\n";
  os << indent << "DiagonalRescaling: " << (this->DiagonalRescaling ? "On" : "Off") << "\n";
  os << indent << "DiagonalJacobian: "
     << (this->DiagonalJacobian == PAPER_SECANT ? "PaperSecant" : "ActiveCorner") << "\n";
  os << indent << "MaximumNewtonIterations: " << this->MaximumNewtonIterations << "\n";
  os << indent << "NewtonResidualTolerance: " << this->NewtonResidualTolerance << "\n";
  os << indent << "NewtonStepTolerance: " << this->NewtonStepTolerance << "\n";
  os << indent << "DistortionBound: " << this->DistortionBound << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  const char* const sizeSources[] = { "Automatic", "PointArray", "Mesh", "Constant" };
  os << indent << "SizeSource: " << sizeSources[this->SizeSource] << "\n";
  os << indent << "SizeSmoothingRings: " << this->SizeSmoothingRings << "\n";
  os << indent << "ConstantSize: " << this->ConstantSize << "\n";
}
