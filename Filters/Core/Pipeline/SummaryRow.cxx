#include "Pipeline/SummaryRow.h"

namespace ElasticQuad
{
const char* const SummaryFigureNames[NumberOfSummaryFigures] = { "MeanOddyDistortion",
  "P99OddyDistortion", "MeanSideSizeError", "SidesWithin10Percent", "MaxGrowthError",
  "MeanAbsGrowthError", "InvertedCells", "Sweeps", "Converged", "SmoothingSeconds",
  "MaxGrowthErrorStructured", "MeanAbsGrowthErrorStructured" };

std::vector<double> SummaryRow(
  const QualitySummary& quality, const SmoothingResult* run, double seconds)
{
  return { quality.MeanOddyDistortion, quality.P99OddyDistortion, quality.MeanSideSizeError,
    quality.SidesWithin10Percent, quality.MaxGrowthError, quality.MeanAbsGrowthError,
    static_cast<double>(quality.InvertedCells), run ? static_cast<double>(run->Sweeps) : 0.0,
    run && (run->Converged || run->StoppedOnQuality) ? 1.0 : 0.0, run ? seconds : 0.0,
    quality.MaxGrowthErrorStructured, quality.MeanAbsGrowthErrorStructured };
}
} // namespace ElasticQuad
