// The files of `quadsmooth compare`: the Markdown table (the paper's Table 1 columns plus
// inverted cells, sweeps, convergence and time, one row per method after the raw mesh), the
// JSON of every run, and the CSV of the trade-off sweeps (m_d, and m_s of the shape term).
//
// Works on copies of the QualitySummary (no data set, no pipeline), like QualityReport, so the
// formats are unit tested without running the smoother.
#ifndef quadsmooth_CompareReport_h
#define quadsmooth_CompareReport_h

#include "QualityReport.h"

#include <string>
#include <utility>
#include <vector>

namespace quadsmooth
{

/** Label of the unsmoothed mesh's row (its values are the input tuple of its summary). */
constexpr const char* RawMeshLabel = "raw";

/** The two sweeps of the elastic method that compare runs beside the methods. */
enum class TradeoffSeries
{
  DiagonalWeight, // m_d swept, every other setting as given
  ShapeWeight     // m_s of the shape term swept, with m_d 0 and the shape phase
};

/** The series' name in metrics.json and tradeoff.csv: "m_d" or "m_s". */
const char* TradeoffSeriesName(TradeoffSeries series);

/** One smoothing run: a method on the compared mesh, or one point of a trade-off sweep. */
struct CompareRun
{
  std::string Method;   // RawMeshLabel, or a method name ("elastic", ...)
  std::string MeshFile; // the run's mesh inside the output folder ("elastic.vtp"); may be empty
  TradeoffSeries Series = TradeoffSeries::DiagonalWeight; // of a trade-off run
  double DiagonalWeight = 0; // m_d the run used (the filter's effective setting)
  double ShapeWeight = 0;    // m_s the run used (the filter's effective setting)
  QualitySummary Summary;
  MetricsContext Context; // settings, paths and wall time, as for --metrics
};

struct CompareReport
{
  std::string InputPath;
  std::string Version;
  std::vector<CompareRun> Runs;     // Runs[0] is the raw mesh, then one per method
  std::vector<CompareRun> Tradeoff; // the elastic method: the m_d sweep, then the m_s sweep
};

/** The table's columns after "method": QualitySummary component name -> column header. */
const std::vector<std::pair<std::string, std::string>>& CompareTableColumns();

/**
 * The Markdown table: a header row, the alignment row, then one row per run. The raw row
 * shows the input tuple and leaves the bookkeeping columns (sweeps, converged, seconds) at
 * "-"; the others show their output tuple.
 */
std::string FormatCompareTable(const CompareReport& report);

/**
 * {"input": path, "version": v, "runs": [{"method", "mesh", "metrics"}...],
 *  "tradeoff": [{"series", "diagonal_weight", "shape_weight", "metrics"}...]}; each "metrics"
 * is what --metrics writes.
 */
std::string FormatCompareJson(const CompareReport& report);

/**
 * series, diagonal_weight, shape_weight, then every QualitySummary component (fractions as
 * fractions, growth in degrees, seconds), then wall_seconds: one line per trade-off run.
 */
std::string FormatTradeoffCsv(const CompareReport& report);

} // namespace quadsmooth

#endif
