// The VTK side of the smoother: validate the input, hand the core flat arrays, run it on
// vtkSMPTools, and write points and quality arrays back. All the mathematics is in
// Filters/Core (no VTK there).
#include "vtkElasticQuadSmoother.h"

#include "ElasticQuadSMPFor.h"

#include "Mesh/LocalSize.h"
#include "Mesh/Orientation.h"
#include "Mesh/PlanarFrame.h"
#include "Quality/OddyDistortion.h"
#include "Quality/QualityMeasures.h"
#include "Solve/Sweeps.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <new>
#include <sstream>

vtkStandardNewMacro(vtkElasticQuadSmoother);

namespace
{
using namespace ElasticQuad;

const char* const SummaryComponentNames[] = { "MeanOddyDistortion", "P99OddyDistortion",
  "MeanSideSizeError", "SidesWithin10Percent", "MaxGrowthError", "MeanAbsGrowthError",
  "InvertedCells", "Sweeps", "Converged", "SmoothingSeconds", "MaxGrowthErrorStructured",
  "MeanAbsGrowthErrorStructured" };
constexpr int NumberOfSummaryComponents =
  static_cast<int>(sizeof(SummaryComponentNames) / sizeof(SummaryComponentNames[0]));

// Everything the core needs, read and checked from the input once, before the output is
// touched.
struct PreparedMesh
{
  QuadMesh Mesh;
  std::vector<Vector2> Positions; ///< in the mesh's plane (Frame)
  PlanarFrame Frame;
  std::vector<double> Size;
  std::vector<std::uint8_t> Pinned;
  Index FlippedQuads = 0; ///< clockwise quads re-oriented in Mesh
  /// Where Size came from, for the output's "SizeSource" field array; SizeComputed when it
  /// is not a point array of the input (the output then gets it as "DesiredSize").
  std::string SizeDescription;
  bool SizeComputed = false;
};

std::string DescribeCellSize(vtkIdType size)
{
  switch (size)
  {
    case 3:
      return "a triangle";
    case 4:
      return "a quad";
    default:
      return "a polygon with " + std::to_string(size) + " points";
  }
}

// The polys as quads; an error names the first cell that is not one (by its cell id: vertex
// and line cells come first in a vtkPolyData).
std::string ReadQuads(vtkPolyData* input, std::vector<Quad>& quads)
{
  const vtkIdType numberOfPoints = input->GetNumberOfPoints();
  if (numberOfPoints > MaximumIndex || input->GetNumberOfPolys() > MaximumQuads)
  {
    return "the input has " + std::to_string(numberOfPoints) + " points and " +
      std::to_string(input->GetNumberOfPolys()) + " cells; at most " +
      std::to_string(MaximumIndex) + " points and " + std::to_string(MaximumQuads) +
      " cells are supported (32-bit indices)";
  }
  if (input->GetNumberOfStrips() > 0)
  {
    return "the input has " + std::to_string(input->GetNumberOfStrips()) +
      " triangle strips; only quads are accepted (with vertex and line cells, which pass through)";
  }
  quads.clear();
  quads.reserve(input->GetNumberOfPolys());
  auto iterator = vtk::TakeSmartPointer(input->GetPolys()->NewIterator());
  vtkIdType cellId = input->GetNumberOfVerts() + input->GetNumberOfLines();
  for (iterator->GoToFirstCell(); !iterator->IsDoneWithTraversal();
       iterator->GoToNextCell(), ++cellId)
  {
    vtkIdType size;
    const vtkIdType* ids;
    iterator->GetCurrentCell(size, ids);
    if (size != 4)
    {
      return "cell " + std::to_string(cellId) + " is " + DescribeCellSize(size) +
        "; only quads are accepted";
    }
    Quad quad;
    for (int i = 0; i < 4; ++i)
    {
      if (ids[i] < 0 || ids[i] >= numberOfPoints)
      {
        return MissingPointMessage(cellId, ids[i]); // before it is narrowed to an Index
      }
      quad[i] = static_cast<Index>(ids[i]);
    }
    quads.push_back(quad);
  }
  return {};
}

// Vertex and line cells pass through unchanged, and their points stay where they are: a
// gmsh line element marks a boundary or an embedded curve, a point element a geometric
// point. Sets those points in `pinned` (sized to the points when any is set).
std::string PinPointsOfVertexAndLineCells(vtkPolyData* input, std::vector<std::uint8_t>& pinned)
{
  const vtkIdType numberOfPoints = input->GetNumberOfPoints();
  vtkIdType cellId = 0;
  for (vtkCellArray* cells : { input->GetVerts(), input->GetLines() })
  {
    if (!cells)
    {
      continue;
    }
    auto iterator = vtk::TakeSmartPointer(cells->NewIterator());
    for (iterator->GoToFirstCell(); !iterator->IsDoneWithTraversal();
         iterator->GoToNextCell(), ++cellId)
    {
      vtkIdType size;
      const vtkIdType* ids;
      iterator->GetCurrentCell(size, ids);
      for (vtkIdType i = 0; i < size; ++i)
      {
        if (ids[i] < 0 || ids[i] >= numberOfPoints)
        {
          return MissingPointMessage(cellId, ids[i]);
        }
        pinned.resize(numberOfPoints, 0);
        pinned[ids[i]] = 1;
      }
    }
  }
  return {};
}

std::string ReadPoints(vtkPolyData* input, const QuadMesh& mesh, std::vector<Vector3>& points)
{
  const vtkIdType count = input->GetNumberOfPoints();
  points.resize(count);
  for (vtkIdType v = 0; v < count; ++v)
  {
    input->GetPoint(v, points[v].data());
    if (mesh.IsUsed(static_cast<Index>(v)) && !points[v].allFinite())
    {
      return "point " + std::to_string(v) + " has a non-finite coordinate (NaN or infinity)";
    }
  }
  return {};
}

std::string ReadSizes(vtkDataArray* array, const std::string& name, vtkIdType numberOfPoints,
  const QuadMesh& mesh, std::vector<double>& size)
{
  if (!array)
  {
    return "no point array named '" + name +
      "' holds the desired sizes (choose one with SetInputArrayToProcess(0, ...))";
  }
  if (array->GetNumberOfComponents() != 1)
  {
    return "the size array '" + name + "' has " + std::to_string(array->GetNumberOfComponents()) +
      " components; it needs exactly 1";
  }
  if (array->GetNumberOfTuples() != numberOfPoints)
  {
    return "the size array '" + name + "' has " + std::to_string(array->GetNumberOfTuples()) +
      " values for " + std::to_string(numberOfPoints) + " points";
  }
  size.resize(numberOfPoints);
  for (vtkIdType v = 0; v < numberOfPoints; ++v)
  {
    size[v] = array->GetComponent(v, 0);
    if (mesh.IsUsed(static_cast<Index>(v)) && !(std::isfinite(size[v]) && size[v] > 0.0))
    {
      std::ostringstream message;
      message << "the size array '" << name << "' has the value " << size[v] << " at point " << v
              << "; sizes must be finite and positive";
      return message.str();
    }
  }
  return {};
}

// The name the user chose for input array `index`, or "" if none was set (or "None", which
// is what ParaView's array chooser sends for "no array").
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
  return name == "None" ? std::string() : name;
}

// Turns the core's range loop into vtkSMPTools::For; an exception in a worker is carried
// to the calling thread (ElasticQuadSMPFor.h).
void SMPFor(Index n, const std::function<void(Index, Index)>& body)
{
  ElasticQuadSMP::For<Index>(n, body);
}

void AppendSummary(vtkDoubleArray* array, const QualitySummary& quality,
  const SmoothingResult* run, double seconds)
{
  const double values[NumberOfSummaryComponents] = { quality.MeanOddyDistortion,
    quality.P99OddyDistortion, quality.MeanSideSizeError, quality.SidesWithin10Percent,
    quality.MaxGrowthError, quality.MeanAbsGrowthError,
    static_cast<double>(quality.InvertedCells), run ? static_cast<double>(run->Sweeps) : 0.0,
    run && (run->Converged || run->StoppedOnQuality) ? 1.0 : 0.0, run ? seconds : 0.0,
    quality.MaxGrowthErrorStructured, quality.MeanAbsGrowthErrorStructured };
  array->InsertNextTuple(values);
}

vtkNew<vtkDoubleArray> NewCellArray(const char* name, vtkIdType numberOfCells)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->SetNumberOfTuples(numberOfCells);
  return array;
}

// The array the user chose with SetInputArrayToProcess(1, ...), as the algorithm's own
// lookup found it (so with the association the user set), or none.
struct FixedPointsArray
{
  std::string Name; ///< "" when no fixed points were asked for
  vtkDataArray* Array = nullptr;
  int Association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
};

const char* DescribeAssociation(int association)
{
  switch (association)
  {
    case vtkDataObject::FIELD_ASSOCIATION_CELLS:
      return "a cell array";
    case vtkDataObject::FIELD_ASSOCIATION_NONE:
      return "a field array";
    default:
      return "not a point array";
  }
}

// The fixed-point mask: a point array of one component and exactly one value per point.
std::string ReadFixedPoints(
  const FixedPointsArray& fixed, vtkIdType numberOfPoints, std::vector<std::uint8_t>& pinned)
{
  const std::string& name = fixed.Name;
  vtkDataArray* mask = fixed.Array;
  if (!mask)
  {
    return "no point array named '" + name + "' for the fixed points";
  }
  if (fixed.Association != vtkDataObject::FIELD_ASSOCIATION_POINTS)
  {
    return "the fixed-point array '" + name + "' is " +
      DescribeAssociation(fixed.Association) +
      "; the fixed points need a point array (one value per point)";
  }
  if (mask->GetNumberOfComponents() != 1)
  {
    return "the fixed-point array '" + name + "' has " +
      std::to_string(mask->GetNumberOfComponents()) + " components; it needs exactly 1";
  }
  if (mask->GetNumberOfTuples() != numberOfPoints)
  {
    return "the fixed-point array '" + name + "' has " +
      std::to_string(mask->GetNumberOfTuples()) + " values for " +
      std::to_string(numberOfPoints) + " points";
  }
  pinned.resize(numberOfPoints);
  for (vtkIdType v = 0; v < numberOfPoints; ++v)
  {
    pinned[v] = mask->GetComponent(v, 0) != 0.0 ? 1 : 0;
  }
  return {};
}

// Reads and checks the whole input into `prepared`: quads, points in their plane, sizes, the
// fixed-point mask, and the orientation. An error names what is wrong; nothing is written.
std::string PrepareMesh(vtkElasticQuadSmoother* filter, vtkPolyData* input,
  vtkDataArray* sizeArray, const FixedPointsArray& fixed, PreparedMesh& prepared)
{
  const vtkIdType numberOfPoints = input->GetNumberOfPoints();
  // Memory: the quads live only in the mesh (moved in), the 3D points only until they are
  // projected; the peak is what the sweeps keep beside the input (BENCHMARKS.md, memory).
  QuadMeshOrError built;
  {
    std::vector<Quad> quads;
    std::string error = ReadQuads(input, quads);
    if (!error.empty())
    {
      return error;
    }
    built = BuildQuadMesh(static_cast<Index>(numberOfPoints), std::move(quads));
  }
  if (!built.Error.empty())
  {
    return built.Error;
  }
  prepared.Mesh = std::move(built.Mesh);
  QuadMesh& mesh = prepared.Mesh;
  std::vector<Vector3> points;
  std::string error = ReadPoints(input, mesh, points);
  if (!error.empty())
  {
    return error;
  }
  const std::string sizeName = SelectedArrayName(filter, 0);
  const int sizeSource = filter->GetSizeSource();
  const bool sizeFromArray = sizeSource == vtkElasticQuadSmoother::SIZE_FROM_POINT_ARRAY ||
    (sizeSource == vtkElasticQuadSmoother::SIZE_AUTOMATIC && sizeArray);
  if (sizeFromArray)
  {
    error = ReadSizes(
      sizeArray, sizeName.empty() ? "size" : sizeName, numberOfPoints, mesh, prepared.Size);
    if (!error.empty())
    {
      return error;
    }
    prepared.SizeDescription = "point array '" + (sizeName.empty() ? "size" : sizeName) + "'";
  }
  if (!fixed.Name.empty() &&
    !(error = ReadFixedPoints(fixed, numberOfPoints, prepared.Pinned)).empty())
  {
    return error;
  }
  if (!(error = PinPointsOfVertexAndLineCells(input, prepared.Pinned)).empty())
  {
    return error;
  }
  const PlanarFrameOrError frame = FitPlanarFrame(points, mesh.Quads);
  if (!frame.Error.empty())
  {
    return frame.Error;
  }
  prepared.Frame = frame.Frame;
  prepared.Positions.assign(numberOfPoints, Vector2::Zero());
  for (vtkIdType v = 0; v < numberOfPoints; ++v)
  {
    if (mesh.IsUsed(static_cast<Index>(v)))
    {
      prepared.Positions[v] = frame.Frame.ToPlane(points[v]);
    }
  }
  std::vector<Vector3>().swap(points); // the output re-reads the input's points
  const OrientationResult orientation = OrientQuadsCounterClockwise(mesh, prepared.Positions);
  if (!orientation.Error.empty())
  {
    return orientation.Error;
  }
  prepared.FlippedQuads = orientation.FlippedQuads;
  if (!sizeFromArray)
  {
    if (sizeSource == vtkElasticQuadSmoother::SIZE_CONSTANT)
    {
      prepared.Size.assign(numberOfPoints, filter->GetConstantSize());
      prepared.SizeDescription = "constant " + std::to_string(filter->GetConstantSize());
    }
    else
    {
      const int rings = filter->GetSizeSmoothingRings();
      prepared.Size = MeshLocalSize(mesh, prepared.Positions, rings);
      prepared.SizeDescription = "the mesh's own local size (mean side length at each point, "
                                 "averaged over " + std::to_string(rings) + " rings)";
    }
    prepared.SizeComputed = true;
  }
  return {};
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

// The output: the input with the moved points (same precision as the input's points; the
// points that did not move are copied untouched), re-oriented quads if any were flipped, the
// quality cell arrays and the QualitySummary field array. Frees the prepared mesh on the
// way.
void WriteOutput(vtkPolyData* input, const std::vector<std::uint8_t>& movable,
  const QualitySummary& before, const SmoothingResult& run, double seconds,
  PreparedMesh& prepared, vtkPolyData* output)
{
  QuadMesh& mesh = prepared.Mesh;
  const std::vector<Vector2>& positions = prepared.Positions;
  const PlanarFrame& frame = prepared.Frame;
  const vtkIdType numberOfPoints = input->GetNumberOfPoints();
  // Measure what the user gets: each moved point as the output will store it (float points
  // round), done before the output points exist so the mesh can be freed first (the output
  // beside the whole mesh set the filter's peak memory; BENCHMARKS.md, memory).
  const int pointType = input->GetPoints()->GetDataType();
  vtkNew<vtkPoints> storage; // one point, of the output's type: what storing does to a value
  storage->SetDataType(pointType);
  storage->SetNumberOfPoints(1);
  auto smoothedPoint = [&](vtkIdType v) {
    Vector3 original;
    input->GetPoint(v, original.data());
    return frame.FromPlane(positions[v], original);
  };
  // One value per output cell: NaN for the vertex and line cells, which come first.
  const vtkIdType numberOfCells = input->GetNumberOfCells();
  const vtkIdType firstQuad = input->GetNumberOfVerts() + input->GetNumberOfLines();
  vtkNew<vtkDoubleArray> oddy = NewCellArray("OddyDistortion", numberOfCells);
  vtkNew<vtkDoubleArray> sideSize = NewCellArray("SideSizeError", numberOfCells);
  vtkNew<vtkDoubleArray> growth = NewCellArray("GrowthError", numberOfCells);
  for (vtkDoubleArray* array : { oddy.Get(), sideSize.Get(), growth.Get() })
  {
    std::fill_n(array->GetPointer(0), firstQuad, std::nan(""));
  }
  QualitySummary after;
  {
    std::vector<Vector2> measured = positions;
    for (vtkIdType v = 0; v < numberOfPoints; ++v)
    {
      if (movable[v])
      {
        storage->SetPoint(0, smoothedPoint(v).data());
        Vector3 stored;
        storage->GetPoint(0, stored.data());
        measured[v] = frame.ToPlane(stored);
      }
    }
    MeasureCellsInto(mesh, measured, prepared.Size,
      { oddy->GetPointer(firstQuad), sideSize->GetPointer(firstQuad),
        growth->GetPointer(firstQuad) });
    after = SummarizeQuality(mesh, measured, prepared.Size);
  }
  std::vector<Quad> quads;
  if (prepared.FlippedQuads > 0)
  {
    quads = std::move(mesh.Quads);
  }
  mesh = QuadMesh(); // all the output needs now is the points and any re-oriented quads
  vtkNew<vtkDoubleArray> desiredSize;
  if (prepared.SizeComputed)
  {
    desiredSize->SetName("DesiredSize");
    desiredSize->SetNumberOfTuples(numberOfPoints);
    std::copy(prepared.Size.begin(), prepared.Size.end(), desiredSize->GetPointer(0));
  }
  std::vector<double>().swap(prepared.Size);

  output->ShallowCopy(input);
  vtkNew<vtkPoints> outputPoints;
  outputPoints->SetDataType(pointType);
  outputPoints->DeepCopy(input->GetPoints());
  for (vtkIdType v = 0; v < numberOfPoints; ++v)
  {
    if (movable[v])
    {
      outputPoints->SetPoint(v, smoothedPoint(v).data());
    }
  }
  output->SetPoints(outputPoints);
  if (!quads.empty())
  {
    vtkNew<vtkCellArray> polys;
    const vtkIdType numberOfQuads = static_cast<vtkIdType>(quads.size());
    polys->AllocateExact(numberOfQuads, 4 * numberOfQuads);
    for (const Quad& quad : quads)
    {
      const vtkIdType ids[4] = { quad[0], quad[1], quad[2], quad[3] };
      polys->InsertNextCell(4, ids);
    }
    output->SetPolys(polys);
  }
  if (prepared.SizeComputed)
  {
    output->GetPointData()->AddArray(desiredSize);
  }
  vtkCellData* cellData = output->GetCellData();
  cellData->AddArray(oddy);
  cellData->AddArray(sideSize);
  cellData->AddArray(growth);

  vtkNew<vtkDoubleArray> summary;
  summary->SetName("QualitySummary");
  summary->SetNumberOfComponents(NumberOfSummaryComponents);
  for (int c = 0; c < NumberOfSummaryComponents; ++c)
  {
    summary->SetComponentName(c, SummaryComponentNames[c]);
  }
  AppendSummary(summary, before, nullptr, 0.0);
  AppendSummary(summary, after, &run, seconds);
  vtkNew<vtkFieldData> fieldData;
  fieldData->ShallowCopy(input->GetFieldData());
  fieldData->AddArray(summary);
  vtkNew<vtkStringArray> sizeSource;
  sizeSource->SetName("SizeSource");
  sizeSource->InsertNextValue(prepared.SizeDescription);
  fieldData->AddArray(sizeSource);
  output->SetFieldData(fieldData);
}

// Runs the core's sweeps on vtkSMPTools, reporting progress and polling for an abort.
SmoothingResult SmoothOnSMP(vtkElasticQuadSmoother* filter, PreparedMesh& prepared,
  const std::vector<std::uint8_t>& movable, const SmoothingSettings& settings)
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
    run = SmoothMesh(prepared.Mesh, prepared.Size, movable, settings, SMPFor, observer,
      prepared.Positions);
  });
  return run;
}

} // namespace

vtkElasticQuadSmoother::vtkElasticQuadSmoother()
{
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "size");
}

vtkElasticQuadSmoother::~vtkElasticQuadSmoother() = default;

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
  if (vtkPolyData* output = vtkPolyData::GetData(outputVector))
  {
    output->Initialize();
  }
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkErrorMacro(<< failure << " (" << (input ? input->GetNumberOfPoints() : 0) << " points, "
                << (input ? input->GetNumberOfCells() : 0) << " cells); the output is empty");
  return 0;
}

int vtkElasticQuadSmoother::SmoothInput(
  vtkInformationVector** inputVector, vtkInformationVector* outputVector, const char*& stage)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  if (!input || !output)
  {
    return 0;
  }
  output->Initialize();
  if (input->GetNumberOfCells() == 0)
  {
    output->ShallowCopy(input); // nothing to smooth is not an error
    return 1;
  }

  // Read and check everything before touching the output, so a bad input leaves it empty.
  // Both arrays through the algorithm's own lookup, which honours the association the user
  // set with SetInputArrayToProcess (PrepareMesh checks that the mask is point data).
  FixedPointsArray fixed;
  fixed.Name = SelectedArrayName(this, 1);
  if (!fixed.Name.empty())
  {
    fixed.Array = this->GetInputArrayToProcess(1, inputVector, fixed.Association);
  }
  PreparedMesh prepared;
  const std::string error =
    PrepareMesh(this, input, this->GetInputArrayToProcess(0, inputVector), fixed, prepared);
  if (!error.empty())
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  if (prepared.FlippedQuads > 0)
  {
    vtkWarningMacro(<< prepared.FlippedQuads << " of " << prepared.Mesh.Quads.size()
                    << " quads were clockwise and have been re-oriented counter-clockwise");
  }

  stage = "smoothing";
  const SmoothingSettings settings = SettingsOf(this);
  const QualitySummary before =
    SummarizeQuality(prepared.Mesh, prepared.Positions, prepared.Size);
  const std::vector<std::uint8_t> movable = MovableVertices(prepared.Mesh, prepared.Pinned);
  const auto start = std::chrono::steady_clock::now();
  const SmoothingResult run = SmoothOnSMP(this, prepared, movable, settings);
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (run.Aborted)
  {
    vtkWarningMacro(<< "smoothing aborted after " << run.Sweeps << " sweeps");
  }
  else if (!run.Converged && !run.StoppedOnQuality && !movable.empty() &&
    settings.MaximumSweeps > 0)
  {
    vtkWarningMacro(<< "not converged after " << run.Sweeps
                    << " sweeps: the largest move is " << run.LargestRelativeMove
                    << " of the local size (tolerance " << settings.Tolerance << ")");
  }

  stage = "writing the output";
  WriteOutput(input, movable, before, run, seconds, prepared, output);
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
