// One row of the quality summary a run reports for its input and its output: the figures of
// the paper's Table 1 and the run's bookkeeping, in one order with one name table (the VTK
// filter's QualitySummary components and summary table columns, quadsmooth's reports).
#ifndef ElasticQuad_SummaryRow_h
#define ElasticQuad_SummaryRow_h

#include "Quality/QualityMeasures.h"
#include "Solve/Sweeps.h"

#include <vector>

namespace ElasticQuad
{
/// The names of a row's values, in row order: MeanOddyDistortion, P99OddyDistortion,
/// MeanSideSizeError, SidesWithin10Percent, MaxGrowthError, MeanAbsGrowthError,
/// InvertedCells, Sweeps, Converged, SmoothingSeconds, MaxGrowthErrorStructured,
/// MeanAbsGrowthErrorStructured.
inline constexpr int NumberOfSummaryFigures = 12;
extern const char* const SummaryFigureNames[NumberOfSummaryFigures];

/// The row of a mesh measured as `quality`. For the output, `run` and the smoothing's
/// wall time: Sweeps, Converged (1 when a stopping rule ended the run: the moves fell below
/// the tolerance or the quality reached its plateau, not the sweep cap) and SmoothingSeconds;
/// for the input (`run` null) these three are 0.
std::vector<double> SummaryRow(
  const QualitySummary& quality, const SmoothingResult* run, double seconds);
} // namespace ElasticQuad

#endif
