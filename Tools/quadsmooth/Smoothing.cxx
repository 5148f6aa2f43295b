#include "Smoothing.h"

#include "ErrorCapture.h"
#include "FilterErrors.h"
#include "ProgressLine.h"

#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkElasticQuadSmoother.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <chrono>
#include <cmath>

namespace quadsmooth
{
namespace
{

std::string PointArrayList(vtkPolyData* mesh)
{
  vtkPointData* pd = mesh->GetPointData();
  std::string list;
  for (int i = 0; i < pd->GetNumberOfArrays(); ++i)
  {
    const char* name = pd->GetArrayName(i);
    if (name && *name)
    {
      list += (list.empty() ? "'" : ", '") + std::string(name) + "'";
    }
  }
  return list.empty() ? std::string("none") : list;
}

// The array names come from the command line, so a typo deserves a message that names the
// option and the arrays that do exist, rather than the filter's generic complaint.
std::string CheckArrays(vtkPolyData* mesh, const Options& options)
{
  vtkPointData* pd = mesh->GetPointData();
  if (options.SizeArrayGiven && !pd->GetAbstractArray(options.SizeArray.c_str()))
  {
    return "the input has no point array '" + options.SizeArray +
      "' with the desired sizes (choose one with --size-array; point arrays: " +
      PointArrayList(mesh) + ")";
  }
  if (options.FixedArray && !pd->GetAbstractArray(options.FixedArray->c_str()))
  {
    return "the input has no point array '" + *options.FixedArray +
      "' given by --fixed-array (point arrays: " + PointArrayList(mesh) + ")";
  }
  return {};
}

// The Fixed Points mask: --fixed-array, or for a boundary-sliding run on a gmsh mesh the
// reader's GmshGeometricPoint, so the nodes where gmsh's curves end stay where gmsh put
// them; "" for none.
std::string FixedArrayName(const Options& options, vtkPolyData* mesh)
{
  if (options.FixedArray)
  {
    return *options.FixedArray;
  }
  const char* const geometricPoints = "GmshGeometricPoint";
  return options.SlideBoundary && mesh->GetPointData()->GetAbstractArray(geometricPoints)
    ? geometricPoints
    : "";
}

void Configure(vtkElasticQuadSmoother* smoother, const Options& options, vtkPolyData* mesh)
{
  smoother->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, options.SizeArray.c_str());
  if (options.SizeArrayGiven)
  {
    smoother->SetSizeSourceToPointArray();
  }
  if (const std::string fixed = FixedArrayName(options, mesh); !fixed.empty())
  {
    smoother->SetInputArrayToProcess(
      1, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, fixed.c_str());
  }
  if (options.Method)
  {
    smoother->SetMethod(*options.Method); // a vtkElasticQuadSmoother::Methods value
  }
  if (options.Sweep)
  {
    smoother->SetSweepMode(*options.Sweep); // a vtkElasticQuadSmoother::SweepModes value
  }
  if (options.MaxSweeps)
  {
    smoother->SetMaximumNumberOfSweeps(*options.MaxSweeps);
  }
  if (options.Tolerance)
  {
    smoother->SetConvergenceTolerance(*options.Tolerance);
  }
  if (options.QualityPatience)
  {
    smoother->SetQualityPatience(*options.QualityPatience);
  }
  if (options.Threads)
  {
    smoother->SetNumberOfThreads(*options.Threads);
  }
  if (options.Relaxation)
  {
    smoother->SetRelaxationFactor(*options.Relaxation);
  }
  if (options.DiagonalWeight)
  {
    smoother->SetDiagonalWeight(*options.DiagonalWeight);
  }
  if (options.SideStiffnessC)
  {
    smoother->SetSideStiffnessC(*options.SideStiffnessC);
  }
  if (options.SideStiffnessD)
  {
    smoother->SetSideStiffnessD(*options.SideStiffnessD);
  }
  if (options.DistortionBound)
  {
    smoother->SetDistortionBound(*options.DistortionBound);
  }
  if (options.NoDiagonalRescaling)
  {
    smoother->DiagonalRescalingOff();
  }
  if (options.NoOscillationDamping)
  {
    smoother->OscillationDampingOff();
  }
  if (options.NoUntangling)
  {
    smoother->UntanglingOff();
  }
  if (options.GlobalPredictor)
  {
    smoother->GlobalPredictorOn();
  }
  smoother->SetBoundarySliding(options.SlideBoundary);
  if (options.FeatureAngle)
  {
    smoother->SetFeatureAngle(*options.FeatureAngle);
  }
  if (options.ShapeEmphasis)
  {
    smoother->SetShapeEmphasis(*options.ShapeEmphasis);
  }
  if (options.ShapeWeight)
  {
    smoother->SetDiagonalShapeWeight(*options.ShapeWeight);
  }
  if (options.ShapeExponent)
  {
    smoother->SetDiagonalShapeExponent(*options.ShapeExponent);
  }
  if (options.ShapePhaseSweeps)
  {
    smoother->SetShapePhaseSweeps(*options.ShapePhaseSweeps);
  }
  if (options.ShapePhaseThreshold)
  {
    smoother->SetShapePhaseThreshold(*options.ShapePhaseThreshold);
  }
  smoother->SetPaperPreset(options.PaperPreset);
}

// Read back from the filter, not from the options, so the metrics record what actually ran
// (including defaults the user did not set).
Json EffectiveSettings(vtkElasticQuadSmoother* s, const Options& options, const std::string& fixed)
{
  return Json::object({
    { "size_array", options.SizeArray },
    { "fixed_array", fixed.empty() ? Json() : Json(fixed) },
    { "method", vtkElasticQuadSmoother::GetMethodName(s->GetMethod()) },
    { "sweep", vtkElasticQuadSmoother::GetSweepModeName(s->GetSweepMode()) },
    { "max_sweeps", s->GetMaximumNumberOfSweeps() },
    { "tolerance", JsonNumber(s->GetConvergenceTolerance()) },
    { "preset", s->GetPaperPreset() ? Json(std::string("paper")) : Json() },
    { "quality_patience", s->GetEffectiveQualityPatience() },
    { "oscillation_damping", s->GetEffectiveOscillationDamping() },
    { "untangling", s->GetEffectiveUntangling() },
    { "global_predictor", s->GetEffectiveGlobalPredictor() },
    { "boundary_sliding", s->GetBoundarySliding() },
    { "feature_angle", JsonNumber(s->GetFeatureAngle()) },
    { "threads", s->GetNumberOfThreads() },
    { "relaxation", JsonNumber(s->GetRelaxationFactor()) },
    { "diagonal_weight", JsonNumber(s->GetDiagonalWeight()) },
    { "diagonal_rescaling", s->GetDiagonalRescaling() != 0 },
    { "distortion_bound", JsonNumber(s->GetEffectiveDistortionBound()) },
    { "shape_weight", JsonNumber(s->GetEffectiveDiagonalShapeWeight()) },
    { "shape_exponent", JsonNumber(s->GetEffectiveDiagonalShapeExponent()) },
    { "shape_phase", s->GetEffectiveShapePhaseSweeps() },
    { "shape_phase_threshold", JsonNumber(s->GetEffectiveShapePhaseThreshold()) },
    { "shape_emphasis", JsonNumber(s->GetShapeEmphasis()) },
    { "shape_phase_error_allowance", JsonNumber(s->GetEffectiveShapePhaseErrorAllowance()) },
    { "diagonal_jacobian",
      s->GetDiagonalJacobian() == vtkElasticQuadSmoother::PAPER_SECANT ? "paper-secant"
                                                                       : "active-corner" },
    { "side_stiffness_c", JsonNumber(s->GetSideStiffnessC()) },
    { "side_stiffness_d", JsonNumber(s->GetSideStiffnessD()) },
    { "max_newton_iterations", s->GetMaximumNewtonIterations() },
    { "newton_residual_tolerance", JsonNumber(s->GetNewtonResidualTolerance()) },
    { "newton_step_tolerance", JsonNumber(s->GetNewtonStepTolerance()) },
  });
}

QualitySummary ExtractSummary(vtkPolyData* output)
{
  QualitySummary summary;
  vtkDataArray* array = output->GetFieldData()->GetArray("QualitySummary");
  if (!array || array->GetNumberOfTuples() < 2 || array->GetNumberOfComponents() < 1)
  {
    return summary;
  }
  const int n = array->GetNumberOfComponents();
  const auto& documented = DocumentedComponentNames();
  for (int c = 0; c < n; ++c)
  {
    // The array's own component names are authoritative; the filter's static names and the
    // documented list are fallbacks for arrays written without names.
    std::string name;
    if (const char* own = array->GetComponentName(c))
    {
      name = own;
    }
    if (name.empty())
    {
      if (const char* fromFilter = vtkElasticQuadSmoother::GetQualitySummaryComponentName(c))
      {
        name = fromFilter;
      }
    }
    if (name.empty() && n == static_cast<int>(documented.size()))
    {
      name = documented[c];
    }
    if (name.empty())
    {
      name = "Component" + std::to_string(c);
    }
    summary.Names.push_back(name);
    summary.Input.push_back(array->GetComponent(0, c));
    summary.Output.push_back(array->GetComponent(1, c));
  }
  summary.Present = true;
  return summary;
}

} // namespace

SmoothingOutcome Smooth(
  vtkPolyData* input, const Options& options, ProgressLine& progress, ErrorCapture* unobserved)
{
  SmoothingOutcome outcome;
  outcome.Error = CheckArrays(input, options);
  if (!outcome.Error.empty())
  {
    return outcome;
  }

  vtkNew<vtkElasticQuadSmoother> smoother;
  Configure(smoother, options, input);
  outcome.Settings = EffectiveSettings(smoother, options, FixedArrayName(options, input));
  vtkNew<ErrorCapture> capture;
  capture->Observe(smoother);
  progress.Watch(smoother);
  smoother->SetInputData(input);
  if (unobserved)
  {
    unobserved->Clear();
  }

  const auto start = std::chrono::steady_clock::now();
  smoother->Update();
  outcome.WallSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  vtkPolyData* output = smoother->GetOutput();
  if (capture->HasError())
  {
    outcome.Error = DescribeFilterError(capture->FirstError());
    return outcome;
  }
  // Pipeline failures (e.g. RequestData returning 0) are reported by the executive, which
  // nobody observes, so they arrive through the silent output window.
  if (unobserved && unobserved->HasError())
  {
    outcome.Error = "smoothing failed: " + unobserved->FirstError();
    return outcome;
  }
  if (!output || output->GetNumberOfPoints() == 0)
  {
    outcome.Error = "the smoother produced an empty mesh without saying why";
    return outcome;
  }

  outcome.Warnings = capture->Warnings();
  if (unobserved)
  {
    for (const auto& w : unobserved->Warnings())
    {
      outcome.Warnings.push_back(w);
    }
  }
  outcome.Summary = ExtractSummary(output);
  if (!outcome.Summary.Present)
  {
    outcome.Warnings.emplace_back(
      "the smoother's output has no QualitySummary array; no quality figures to report");
  }
  // Own a copy so the result outlives the filter.
  outcome.Mesh = vtkSmartPointer<vtkPolyData>::New();
  outcome.Mesh->ShallowCopy(output);
  return outcome;
}

} // namespace quadsmooth
