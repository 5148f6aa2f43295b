#include "Application.h"

#include "AtomicFile.h"
#include "ErrorCapture.h"
#include "MeshFiles.h"
#include "ProgressLine.h"
#include "QualityReport.h"
#include "Smoothing.h"

#include "vtkCellArray.h"
#include "vtkPolyData.h"
#include "vtkVersion.h"

#include <cstdio>
#include <iostream>
#include <set>
#include <vector>

#ifndef QUADSMOOTH_VERSION
#define QUADSMOOTH_VERSION "0.0.0"
#endif

namespace quadsmooth
{
namespace
{

std::string OneLine(std::string text)
{
  for (char& c : text)
  {
    if (c == '\n' || c == '\r' || c == '\t')
    {
      c = ' ';
    }
  }
  return text;
}

int Fail(ProgressLine& progress, const std::string& message, int code)
{
  progress.Clear();
  PrintError(message);
  return code;
}

} // namespace

// A badly oriented mesh can warn once per cell; show each distinct message once, and at most
// a handful, so warnings do not bury the table.
void PrintWarnings(const std::vector<std::string>& warnings)
{
  constexpr std::size_t MaxShown = 10;
  std::set<std::string> seen;
  std::size_t shown = 0;
  std::size_t hidden = 0;
  for (const auto& w : warnings)
  {
    if (!seen.insert(w).second)
    {
      continue;
    }
    if (shown < MaxShown)
    {
      std::fprintf(stderr, "quadsmooth: warning: %s\n", OneLine(w).c_str());
      ++shown;
    }
    else
    {
      ++hidden;
    }
  }
  if (hidden)
  {
    std::fprintf(stderr, "quadsmooth: warning: ... and %zu more distinct warnings\n", hidden);
  }
}

void PrintError(const std::string& message)
{
  std::fflush(stdout);
  std::fprintf(stderr, "quadsmooth: error: %s\n", OneLine(message).c_str());
  std::fflush(stderr);
}

std::string ToolVersion()
{
  return QUADSMOOTH_VERSION;
}

std::string VersionText()
{
  return std::string("quadsmooth ") + QUADSMOOTH_VERSION + " (VTK " +
    vtkVersion::GetVTKVersion() + ")";
}

int RunQuadsmooth(const Options& options)
{
  // From here on VTK prints nothing by itself; every message goes through us.
  ErrorCapture* unobserved = InstallSilentOutputWindow();
  ProgressLine progress(!options.Quiet);
  std::string error;

  vtkSmartPointer<vtkPolyData> input = ReadMesh(options.InputPath, unobserved, error);
  if (!input)
  {
    return Fail(progress, error, ExitInputError);
  }

  // Create the temporaries before smoothing so an unwritable destination fails in
  // milliseconds, not after the whole computation. Their destructors delete them on any
  // early return; only Commit() makes them visible under their final names.
  AtomicFile outputFile;
  if (!outputFile.Create(options.OutputPath, error))
  {
    return Fail(progress, error, ExitInputError);
  }
  AtomicFile metricsFile;
  if (options.MetricsPath && !metricsFile.Create(*options.MetricsPath, error))
  {
    return Fail(progress, "--metrics: " + error, ExitInputError);
  }

  SmoothingOutcome result = Smooth(input, options, progress, unobserved);
  if (!result.Mesh)
  {
    return Fail(progress, result.Error, ExitInputError);
  }
  if (!WriteMesh(result.Mesh, outputFile, error))
  {
    return Fail(progress, error, ExitInputError);
  }
  if (options.MetricsPath)
  {
    MetricsContext context;
    context.Settings = result.Settings;
    context.InputPath = options.InputPath;
    context.OutputPath = options.OutputPath;
    context.WallSeconds = result.WallSeconds;
    context.Version = ToolVersion();
    if (!WriteText(FormatMetricsJson(result.Summary, context), metricsFile, error))
    {
      return Fail(progress, "--metrics: " + error, ExitInputError);
    }
  }
  // Both files or neither, durably, also when interrupted: a failure leaves a previous
  // OUTPUT and a previous metrics file exactly as they were.
  std::vector<AtomicFile*> files = { &outputFile };
  if (options.MetricsPath)
  {
    files.push_back(&metricsFile);
  }
  std::size_t failed = 0;
  if (!CommitAll(files, error, failed))
  {
    return Fail(progress, (failed == 1 ? "--metrics: " : "") + error, ExitInputError);
  }

  progress.Finish();
  if (!options.Quiet)
  {
    PrintWarnings(result.Warnings);
  }
  std::cout << "quadsmooth: " << options.InputPath << " -> " << options.OutputPath << " ("
            << result.Mesh->GetNumberOfPoints() << " points, " << DescribePolys(result.Mesh)
            << ")\n"
            << FormatQualityTable(result.Summary) << std::flush;
  return ExitSuccess;
}

} // namespace quadsmooth
