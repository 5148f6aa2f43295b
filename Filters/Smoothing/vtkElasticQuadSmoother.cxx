// The VTK side of the smoother: validate the input, hand the core its pieces, run it on
// vtkSMPTools (and, in a distributed run, the ranks of the controller), and write the
// output from its results. The run itself is Filters/Core/Pipeline (no VTK there); the
// output is written by PieceOutput.
#include "vtkElasticQuadSmoother.h"

#include "ControllerRankLink.h"
#include "ElasticQuadSMPFor.h"
#include "PieceExchange.h"
#include "PieceInput.h"
#include "PieceOutput.h"
#include "RankAgreement.h"
#include "SettingsCheck.h"

#include "Pipeline/PieceSmoothing.h"
#include "Pipeline/SummaryRow.h"
#include "Quality/OddyDistortion.h"
#include "Solve/ShapeEmphasis.h"
#include "Solve/Sweeps.h"

#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPointSet.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTable.h"
#include "vtkUnstructuredGrid.h"

#include <cstdlib>
#include <exception>
#include <new>
#include <optional>
#include <string>
#include <utility>

vtkStandardNewMacro(vtkElasticQuadSmoother);

namespace
{
using namespace ElasticQuad;
using namespace ElasticQuadPiece;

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
  settings.Predictor.Enabled = filter->GetEffectiveGlobalPredictor();
  settings.Springs.SideStiffnessC = filter->GetSideStiffnessC();
  settings.Springs.SideStiffnessD = filter->GetSideStiffnessD();
  settings.Springs.DiagonalWeight = filter->GetDiagonalWeight();
  settings.Springs.ShapeWeight = filter->GetEffectiveDiagonalShapeWeight();
  settings.Springs.ShapeExponent = filter->GetEffectiveDiagonalShapeExponent();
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
  settings.ShapePhase.Threshold = filter->GetEffectiveShapePhaseThreshold();
  settings.ShapePhase.ErrorAllowance = filter->GetEffectiveShapePhaseErrorAllowance();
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

// Runs `work` on the filter's SMP backend and thread count.
template <typename Work>
void OnFilterSMP(vtkElasticQuadSmoother* filter, Work&& work)
{
  vtkSMPTools::LocalScope(SMPConfiguration(filter->GetNumberOfThreads()), std::forward<Work>(work));
}

// The filter's progress bar and abort flag, for the core's sweeps.
ProgressObserver FilterProgress(vtkElasticQuadSmoother* filter)
{
  return [filter](double progress) {
    filter->UpdateProgress(progress);
    return !filter->CheckAbort();
  };
}

PieceSmoothingOptions OptionsOf(vtkElasticQuadSmoother* filter, int pointType)
{
  PieceSmoothingOptions options;
  options.Settings = SettingsOf(filter);
  options.Size = static_cast<SizeSource>(filter->GetSizeSource()); // mirrored: see the end
  options.SizeArrayName = SelectedArrayName(filter, 0);
  options.SizeSmoothingRings = filter->GetSizeSmoothingRings();
  options.ConstantSize = filter->GetConstantSize();
  options.BoundarySliding = filter->GetBoundarySliding();
  options.FeatureAngle = filter->GetFeatureAngle();
  options.ShapePhaseAsked = filter->GetShapePhaseSweeps() >= 0; // < 0: from Shape Emphasis
  // ReadInputPiece accepts float and double points only.
  options.Precision = pointType == VTK_DOUBLE ? PointPrecision::Double : PointPrecision::Float;
  return options;
}

// SmoothPieces on the filter's SMP backend, reporting to its progress bar and `stage`; a
// distributed run's rank 0 gives its hooks and the ParallelFor of the shared sweeps.
SmoothedPieces SmoothOnSMP(vtkElasticQuadSmoother* filter, std::vector<MeshPiece> pieces,
  int pointType, const char*& stage, BeforeSweepsHook beforeSweeps = nullptr,
  std::function<void(const std::string&)> afterSharedSweeps = nullptr,
  ParallelFor parallelFor = SMPFor)
{
  PieceSmoothingCallbacks callbacks;
  callbacks.For = std::move(parallelFor);
  callbacks.Progress = FilterProgress(filter);
  callbacks.BeforeSweeps = std::move(beforeSweeps);
  callbacks.AfterSharedSweeps = std::move(afterSharedSweeps);
  const bool distributed = static_cast<bool>(callbacks.BeforeSweeps);
  callbacks.Stage = [&stage, distributed](const char* now) {
    stage = now;
    if (distributed)
    {
      InjectTestFailure(0, now); // the vote's test hook: rank 0 fails at a stage
    }
  };
  const PieceSmoothingOptions options = OptionsOf(filter, pointType);
  SmoothedPieces run;
  OnFilterSMP(filter, [&]() { run = SmoothPieces(std::move(pieces), options, callbacks); });
  return run;
}

// What a rank of a distributed run reports when the run was aborted: a warning, not an error.
const char* const DistributedAbort = "the run was aborted";

// A verdict of the ranks' vote (RankAgreement.h) that ends the run: every rank reports it.
struct AgreedFailure : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

// The ParallelFor of this rank's part in shared sweeps, with the test hook of the vote.
ParallelFor SharedSweepsFor(int rank)
{
  return [rank](Index n, const std::function<void(Index, Index)>& body) {
    InjectTestFailure(rank, "sweeping");
    SMPFor(n, body);
  };
}

// How this rank's part of a stage ended: "" or the exception's message.
template <typename Stage>
std::string Attempt(Stage&& stage)
{
  try
  {
    stage();
  }
  catch (const AnotherRankFailed&)
  {
    return {}; // the rank that failed reports its own error
  }
  catch (const std::bad_alloc&)
  {
    return "out of memory";
  }
  catch (const std::exception& exception)
  {
    return exception.what();
  }
  return {};
}

// A distributed run, on every rank: every rank's piece to rank 0, the whole mesh smoothed
// there once (the sweeps shared by the ranks when they can be, each other rank on its own
// sub-mesh), each rank's share of the result back; the serial result on any number of ranks
// (Mesh/MergePieces.h). Returns this rank's piece (Pieces[0]), the run's report and, on rank
// 0, the warnings; or the error every rank reports. Each stage that ends in a collective ends
// in a vote (AgreeOnError) first, so a rank that fails cannot leave the others waiting: the
// pieces read, the sweep job received, the shared sweeps; the results and the output are
// voted on in SmoothInput.
SmoothedPieces SmoothDistributed(vtkElasticQuadSmoother* filter,
  vtkMultiProcessController* controller, InputPiece& piece, const std::string& localError,
  const char*& stage)
{
  const int me = controller->GetLocalProcessId();
  SmoothedPieces run;
  run.Error = AgreeOnError(controller, localError);
  if (!run.Error.empty())
  {
    return run; // a piece is bad: no rank sends anything
  }
  std::vector<MeshPiece> pieces;
  std::vector<std::string> errors;
  int pointType = piece.PointType;
  GatherPieces(controller, piece, "", pieces, errors, pointType);
  if (me != 0)
  {
    SweepJob job;
    bool shared = false;
    std::string error = Attempt([&]() {
      ReceiveSweepJob(controller, job, shared); // `shared` even if the job does not build
      InjectTestFailure(me, "receiving the sweep job");
    });
    if (shared)
    {
      error = AgreeOnError(controller, error);
      if (error.empty())
      {
        stage = "smoothing";
        ControllerRankLink ranks(controller);
        const RunProgress progress = ReportRunProgress(job.Settings, FilterProgress(filter));
        error = Attempt([&]() {
          OnFilterSMP(filter, [&]() {
            SmoothMesh(job.Mesh, job.Size, job.Movable, job.Settings, SharedSweepsFor(me),
              progress.AfterSweep, job.Positions, &ranks, progress.InStages, &job.Share);
          });
        });
        AgreeOnError(controller, error); // rank 0 sends the verdict with the results
      }
    }
    run.Pieces.resize(1);
    run.Error = ReceiveResult(controller, run.Pieces[0], run.Report);
    return run;
  }
  // The other ranks wait to hear, once per run, whether they share the sweeps
  // (BroadcastSweepJob), then for their results.
  bool told = false;
  std::optional<ControllerRankLink> ranks;
  const BeforeSweepsHook shareSweeps = [&](const QuadMesh& mesh,
                                         const std::vector<Vector2>& positions,
                                         const std::vector<double>& size,
                                         const std::vector<std::uint8_t>& movable,
                                         const SmoothingSettings& settings) -> RankLink* {
    const bool share = CanShareSweeps(movable, settings);
    AnnounceSweepJobs(controller, share ? &settings : nullptr);
    told = true;
    if (!share)
    {
      return nullptr;
    }
    // Each rank its own sub-mesh, made and sent one at a time (Solve/SweepShare.h). A rank
    // that hears of no job (rank 0 failed while making them) gets an empty header instead,
    // so none is left waiting; the vote then ends the run.
    int sent = 0;
    const std::string failure = Attempt([&]() {
      PrepareSubMeshJobs(mesh, positions, size, movable, settings, SMPFor,
        controller->GetNumberOfProcesses(), [&](int rank, const SubMeshJob& job) {
          InjectTestFailure(0, "preparing the sub-meshes"); // the vote's test hook
          SendSubMeshJob(controller, rank, job);
          sent = rank;
        });
    });
    for (int rank = sent + 1; rank < controller->GetNumberOfProcesses(); ++rank)
    {
      SendNoSubMeshJob(controller, rank);
    }
    const std::string verdict = AgreeOnError(
      controller, failure.empty() ? "" : "failed while preparing the sub-meshes: " + failure);
    if (!verdict.empty())
    {
      throw AgreedFailure(verdict);
    }
    ranks.emplace(controller);
    return &*ranks;
  };
  const auto afterSharedSweeps = [&](const std::string& error) {
    const std::string verdict = AgreeOnError(controller, error);
    if (!verdict.empty())
    {
      throw AgreedFailure(verdict);
    }
  };
  auto release = [&](const std::string& message) {
    if (!told)
    {
      AnnounceSweepJobs(controller, nullptr);
    }
    SendResults(controller, run.Pieces, run.Report, message);
  };
  try
  {
    run = SmoothOnSMP(filter, std::move(pieces), pointType, stage, shareSweeps,
      afterSharedSweeps, SharedSweepsFor(0));
  }
  catch (const AgreedFailure& verdict)
  {
    run = SmoothedPieces();
    run.Error = verdict.what();
  }
  catch (const std::exception& exception)
  {
    // Rank 0 failed while the others wait for their results (or, before the sweeps, for the
    // job): they hear what failed, and every rank reports it.
    run = SmoothedPieces();
    run.Error = std::string("rank 0: failed while ") + stage + ": " + exception.what();
  }
  if (run.Error.empty() && run.Aborted)
  {
    run.Error = DistributedAbort;
  }
  release(run.Error);
  if (run.Error.empty())
  {
    run.Pieces.resize(1); // rank 0's; SendResults freed the others
  }
  return run;
}

} // namespace

vtkCxxSetObjectMacro(vtkElasticQuadSmoother, Controller, vtkMultiProcessController);

vtkElasticQuadSmoother::vtkElasticQuadSmoother()
{
  this->SetNumberOfOutputPorts(2);
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "size");
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

vtkElasticQuadSmoother::~vtkElasticQuadSmoother()
{
  this->SetController(nullptr);
}

int vtkElasticQuadSmoother::GetQualitySummaryNumberOfComponents()
{
  return ElasticQuad::NumberOfSummaryFigures;
}

const char* vtkElasticQuadSmoother::GetQualitySummaryComponentName(int component)
{
  return (component >= 0 && component < ElasticQuad::NumberOfSummaryFigures)
    ? ElasticQuad::SummaryFigureNames[component]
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

int vtkElasticQuadSmoother::FillOutputPortInformation(int port, vtkInformation* info)
{
  // Port 0's concrete type is the input's (ProcessRequest).
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkPointSet" : "vtkTable");
  return 1;
}

vtkPointSet* vtkElasticQuadSmoother::GetPointSetOutput()
{
  return vtkPointSet::SafeDownCast(this->GetOutputDataObject(0));
}

vtkUnstructuredGrid* vtkElasticQuadSmoother::GetUnstructuredGridOutput()
{
  return vtkUnstructuredGrid::SafeDownCast(this->GetOutputDataObject(0));
}

vtkTable* vtkElasticQuadSmoother::GetQualitySummaryOutput()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(1));
}

vtkTypeBool vtkElasticQuadSmoother::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_INFORMATION()))
  {
    // The first information request sees the whole input; for a composite one the executive
    // then hands RequestData (and this request) one leaf at a time: remember the composite.
    vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
    if (auto* composite = vtkCompositeDataSet::SafeDownCast(
          inInfo ? inInfo->Get(vtkDataObject::DATA_OBJECT()) : nullptr))
    {
      this->CompositeInput = composite;
    }
  }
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

bool vtkElasticQuadSmoother::IsBlockOfCompositeInput(vtkDataObject* input)
{
  if (!this->CompositeInput)
  {
    return false;
  }
  vtkSmartPointer<vtkCompositeDataIterator> leaves =
    vtk::TakeSmartPointer(this->CompositeInput->NewIterator());
  for (leaves->InitTraversal(); !leaves->IsDoneWithTraversal(); leaves->GoToNextItem())
  {
    if (leaves->GetCurrentDataObject() == input)
    {
      return true;
    }
  }
  return false;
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
  if (vtkPointSet* output = vtkPointSet::GetData(outputVector, 0))
  {
    output->Initialize();
  }
  if (vtkTable* table = vtkTable::GetData(outputVector, 1))
  {
    table->Initialize();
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
  vtkPointSet* output = vtkPointSet::GetData(outputVector, 0);
  vtkTable* table = vtkTable::GetData(outputVector, 1);
  if (!input || !output || !table)
  {
    return 0;
  }
  output->Initialize();
  table->Initialize();
  if (this->Controller && this->Controller->GetNumberOfProcesses() > 1 &&
    this->IsBlockOfCompositeInput(input))
  {
    // The executive runs this once per block that a rank holds: the ranks may hold different
    // blocks (no collective can be shared) and a block's pieces on several ranks would be
    // smoothed one by one with their seams frozen. No rank takes part in any exchange here.
    vtkErrorMacro(<< "a multiblock (composite) input cannot be smoothed block by block in a "
                     "distributed run with "
                  << this->Controller->GetNumberOfProcesses()
                  << " ranks: merge the blocks first (ParaView's Merge Blocks filter, "
                     "vtkMergeBlocks) into one mesh, which the ranks then smooth together, or "
                     "smooth the multiblock on one rank");
    return 0;
  }
  if (const std::string problem = SettingOutOfRange(this); !problem.empty())
  {
    vtkErrorMacro(<< problem << "; the output is empty");
    return 0;
  }
  vtkMultiProcessController* controller = this->DistributedController(outputVector);
  if (!controller && input->GetNumberOfCells() == 0)
  {
    output->ShallowCopy(input); // nothing to smooth is not an error
    WriteSummaryTable(RunReport(), table);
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
    if (controller)
    {
      InjectTestFailure(controller->GetLocalProcessId(), "reading the input");
    }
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
  SmoothedPieces run;
  if (controller)
  {
    run = SmoothDistributed(this, controller, piece, error, stage);
  }
  else if (error.empty())
  {
    std::vector<MeshPiece> pieces(1);
    pieces[0] = std::move(piece.Mesh);
    run = SmoothOnSMP(this, std::move(pieces), piece.PointType, stage);
  }
  else
  {
    run.Error = error;
  }
  for (const std::string& warning : run.Warnings)
  {
    vtkWarningMacro(<< warning);
  }
  if (run.Aborted || run.Error == DistributedAbort)
  {
    vtkWarningMacro(<< "aborted: the output is empty");
    this->UpdateProgress(1.0);
    return 1;
  }
  if (!run.Error.empty())
  {
    vtkErrorMacro(<< run.Error);
    return 0;
  }
  stage = "writing the output";
  std::string writeError = Attempt([&]() {
    if (controller)
    {
      InjectTestFailure(controller->GetLocalProcessId(), "writing the output");
    }
    WriteSmoothedMesh(input, piece, run.Pieces[0], run.Report, output);
    WriteSummaryTable(run.Report, table);
  });
  if (controller)
  {
    // The last vote: every rank's result received and written, or every output empty.
    writeError = AgreeOnError(controller, writeError);
  }
  if (!writeError.empty())
  {
    output->Initialize();
    table->Initialize();
    vtkErrorMacro(<< (controller ? "" : "failed while writing the output: ") << writeError);
    return 0;
  }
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

// SizeSources mirrors SizeSource value for value.
static_assert(static_cast<int>(SizeSource::Automatic) ==
      vtkElasticQuadSmoother::SIZE_AUTOMATIC &&
    static_cast<int>(SizeSource::PointArray) ==
      vtkElasticQuadSmoother::SIZE_FROM_POINT_ARRAY &&
    static_cast<int>(SizeSource::Mesh) == vtkElasticQuadSmoother::SIZE_FROM_MESH &&
    static_cast<int>(SizeSource::Constant) == vtkElasticQuadSmoother::SIZE_CONSTANT,
  "vtkElasticQuadSmoother::SizeSources must match SizeSource");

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

bool vtkElasticQuadSmoother::GetEffectiveGlobalPredictor() const
{
  return this->PaperPreset ? false : this->GlobalPredictor;
}

// The expert knobs left at "from Shape Emphasis" (a negative value; p below 1) take the
// emphasis's values; Paper Preset overrides both.
double vtkElasticQuadSmoother::GetEffectiveDiagonalShapeWeight() const
{
  return this->PaperPreset ? 0.0
    : this->DiagonalShapeWeight < 0.0
    ? ElasticQuad::ShapeEmphasisSettings(this->ShapeEmphasis).ShapeWeight
    : this->DiagonalShapeWeight;
}

double vtkElasticQuadSmoother::GetEffectiveDiagonalShapeExponent() const
{
  return this->PaperPreset ? 1.0
    : this->DiagonalShapeExponent < 1.0
    ? ElasticQuad::ShapeEmphasisSettings(this->ShapeEmphasis).ShapeExponent
    : this->DiagonalShapeExponent;
}

int vtkElasticQuadSmoother::GetEffectiveShapePhaseSweeps() const
{
  return this->PaperPreset ? 0
    : this->ShapePhaseSweeps < 0
    ? ElasticQuad::ShapeEmphasisSettings(this->ShapeEmphasis).Phase.Sweeps
    : this->ShapePhaseSweeps;
}

double vtkElasticQuadSmoother::GetEffectiveShapePhaseThreshold() const
{
  return this->ShapePhaseThreshold < 0.0
    ? ElasticQuad::ShapeEmphasisSettings(this->ShapeEmphasis).Phase.Threshold
    : this->ShapePhaseThreshold;
}

double vtkElasticQuadSmoother::GetEffectiveShapePhaseErrorAllowance() const
{
  return this->PaperPreset ? 0.0
                           : ElasticQuad::ShapeEmphasisSettings(this->ShapeEmphasis).Phase.ErrorAllowance;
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
  os << indent << "GlobalPredictor: " << (this->GlobalPredictor ? "On" : "Off") << "\n";
  os << indent << "BoundarySliding: " << (this->BoundarySliding ? "On" : "Off") << "\n";
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
  os << indent << "PaperPreset: " << (this->PaperPreset ? "On" : "Off") << "\n";
  os << indent << "ShapePhaseSweeps: " << this->ShapePhaseSweeps << "\n";
  os << indent << "ShapeEmphasis: " << this->ShapeEmphasis << "\n";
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
