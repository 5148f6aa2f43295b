// Driving vtkElasticQuadSmoother: settings from the command line, error capture, progress,
// timing, and a plain copy of its QualitySummary.
#ifndef quadsmooth_Smoothing_h
#define quadsmooth_Smoothing_h

#include "CommandLine.h"
#include "QualityReport.h"

#include "vtkSmartPointer.h"

#include <string>
#include <utility>
#include <vector>

class vtkPolyData;

namespace quadsmooth
{

class ErrorCapture;
class ProgressLine;

struct SmoothingOutcome
{
  vtkSmartPointer<vtkPolyData> Mesh; // null on failure
  std::string Error;                 // one line, empty on success
  QualitySummary Summary;
  double WallSeconds = 0;
  /** The filter's effective settings (defaults included), for the metrics. */
  Json Settings = Json::object();
  std::vector<std::string> Warnings;
};

/**
 * Smooths input with the options' settings. unobserved is the silent output window's
 * recorder (pipeline executives report through it); may be null.
 */
SmoothingOutcome Smooth(
  vtkPolyData* input, const Options& options, ProgressLine& progress, ErrorCapture* unobserved);

} // namespace quadsmooth

#endif
