#include "Compare.h"

#include "Application.h"
#include "AtomicFile.h"
#include "CompareReport.h"
#include "ComparedMethods.h"
#include "ErrorCapture.h"
#include "FigureRunner.h"
#include "MeshFiles.h"
#include "ProgressLine.h"
#include "Smoothing.h"

#include "vtkElasticQuadSmoother.h"
#include "vtkPolyData.h"

#include <filesystem>
#include <iostream>
#include <system_error>

namespace quadsmooth
{
namespace
{

struct PlannedRun
{
  std::string Label; // what the progress line and the table call it
  Options Settings;
  CompareRun Result;
  vtkSmartPointer<vtkPolyData> Mesh; // kept only for runs whose mesh is written
};

std::vector<PlannedRun> PlanRuns(const Options& options)
{
  std::vector<PlannedRun> plan;
  PlannedRun raw{ RawMeshLabel, options, {}, nullptr };
  raw.Settings.MaxSweeps = 0; // the filter then only measures: the raw mesh with its arrays
  raw.Result.Method = RawMeshLabel;
  raw.Result.MeshFile = std::string(RawMeshLabel) + ".vtp";
  plan.push_back(raw);
  for (const auto method : options.CompareMethods ? *options.CompareMethods : ComparedMethods())
  {
    const std::string name = vtkElasticQuadSmoother::GetMethodName(method);
    PlannedRun run{ name, options, {}, nullptr };
    run.Settings.Method = method;
    run.Result.Method = name;
    run.Result.MeshFile = name + ".vtp";
    plan.push_back(run);
  }
  const std::string elastic = vtkElasticQuadSmoother::GetMethodName(vtkElasticQuadSmoother::ELASTIC);
  for (const double weight : options.TradeoffWeights)
  {
    PlannedRun run{ elastic + " m_d=" + JsonText(JsonNumber(weight)), options, {}, nullptr };
    run.Settings.Method = vtkElasticQuadSmoother::ELASTIC;
    run.Settings.DiagonalWeight = weight;
    if (options.TradeoffMaxSweeps)
    {
      run.Settings.MaxSweeps = *options.TradeoffMaxSweeps;
    }
    run.Result.Method = elastic;
    plan.push_back(run);
  }
  // The shape sweep: the shape term instead of the diagonals' own distortion weighting, and
  // the shape phase for the worst quads (the setting that came closest to the baselines' p99
  // distortion without giving up the lowest size and growth errors, docs/results.md).
  for (const double weight : options.ShapeTradeoffWeights)
  {
    PlannedRun run{ elastic + " m_s=" + JsonText(JsonNumber(weight)), options, {}, nullptr };
    run.Settings.Method = vtkElasticQuadSmoother::ELASTIC;
    run.Settings.DiagonalWeight = 0.0;
    run.Settings.ShapeWeight = weight;
    run.Settings.ShapePhaseSweeps = options.ShapePhaseSweeps.value_or(ShapeTradeoffPhaseSweeps);
    if (options.TradeoffMaxSweeps)
    {
      run.Settings.MaxSweeps = *options.TradeoffMaxSweeps;
    }
    run.Result.Method = elastic;
    run.Result.Series = TradeoffSeries::ShapeWeight;
    plan.push_back(run);
  }
  return plan;
}

int Fail(const std::string& message, int code)
{
  PrintError("compare: " + message);
  return code;
}

} // namespace

int RunCompare(const Options& options)
{
  ErrorCapture* unobserved = InstallSilentOutputWindow();
  std::string error;

  vtkSmartPointer<vtkPolyData> input = ReadMesh(options.InputPath, unobserved, error);
  if (!input)
  {
    return Fail(error, ExitInputError);
  }

  // The folder first, so an unusable destination fails before minutes of smoothing.
  const std::string folder = options.CompareDir;
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec || !std::filesystem::is_directory(folder))
  {
    return Fail("cannot create the output folder '" + folder + "'" +
        (ec ? ": " + ec.message() : std::string(": a file of that name exists")),
      ExitInputError);
  }
  AtomicFile tableFile;
  if (!tableFile.Create(folder + "/table.md", error))
  {
    return Fail(error, ExitInputError);
  }

  std::vector<PlannedRun> plan = PlanRuns(options);
  for (std::size_t i = 0; i < plan.size(); ++i)
  {
    PlannedRun& run = plan[i];
    ProgressLine progress(!options.Quiet, stderr,
      "quadsmooth: compare " + std::to_string(i + 1) + "/" + std::to_string(plan.size()) + " " +
        run.Label);
    SmoothingOutcome outcome = Smooth(input, run.Settings, progress, unobserved);
    if (!outcome.Mesh)
    {
      progress.Clear();
      return Fail(run.Label + ": " + outcome.Error, ExitInputError);
    }
    progress.Finish();
    if (!options.Quiet)
    {
      PrintWarnings(outcome.Warnings);
    }
    run.Result.Summary = outcome.Summary;
    run.Result.Context.Settings = outcome.Settings;
    // The weights the filter applied (a preset may override what was asked for).
    run.Result.DiagonalWeight = outcome.Settings.value("diagonal_weight", 0.0);
    run.Result.ShapeWeight = outcome.Settings.value("shape_weight", 0.0);
    run.Result.Context.InputPath = options.InputPath;
    run.Result.Context.OutputPath =
      run.Result.MeshFile.empty() ? std::string() : folder + "/" + run.Result.MeshFile;
    run.Result.Context.WallSeconds = outcome.WallSeconds;
    run.Result.Context.Version = ToolVersion();
    if (!run.Result.MeshFile.empty())
    {
      run.Mesh = outcome.Mesh;
    }
  }

  CompareReport report;
  report.InputPath = options.InputPath;
  report.Version = ToolVersion();
  for (const auto& run : plan)
  {
    (run.Mesh ? report.Runs : report.Tradeoff).push_back(run.Result);
  }

  for (const auto& run : plan)
  {
    if (!run.Mesh)
    {
      continue;
    }
    AtomicFile meshFile;
    if (!meshFile.Create(run.Result.Context.OutputPath, error) ||
      !WriteMesh(run.Mesh, meshFile, error) || !meshFile.Commit(error))
    {
      return Fail(error, ExitInputError);
    }
  }
  const std::string table = FormatCompareTable(report);
  if (!WriteTextFile(folder + "/metrics.json", FormatCompareJson(report), error) ||
    !WriteTextFile(folder + "/tradeoff.csv", FormatTradeoffCsv(report), error) ||
    !WriteText(table, tableFile, error) || !tableFile.Commit(error))
  {
    return Fail(error, ExitInputError);
  }
  std::cout << "quadsmooth: compare " << options.InputPath << " -> " << folder << "/ ("
            << input->GetNumberOfPoints() << " points, " << DescribePolys(input) << ")\n"
            << table << std::flush;

  if (options.Figures)
  {
    if (!options.Quiet)
    {
      std::cerr << "quadsmooth: compare: rendering the figures with pvpython" << std::endl;
    }
    if (!RenderCompareFigures(folder, error))
    {
      return Fail(error, ExitInputError);
    }
    std::cout << "quadsmooth: figures in " << folder << "/ (contact_sheet.png, tradeoff.png, "
              << "one METHOD.png per row)\n"
              << std::flush;
  }
  return ExitSuccess;
}

} // namespace quadsmooth
