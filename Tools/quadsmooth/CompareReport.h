// The files of `quadsmooth compare`: the Markdown table (the paper's Table 1 columns plus
// inverted cells, sweeps, convergence and time, one row per method after the raw mesh), the
// JSON of every run, and the CSV of the m_d trade-off sweep.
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

/** One smoothing run: a method on the compared mesh, or one m_d value of the sweep. */
struct CompareRun
{
  std::string Method;   // RawMeshLabel, or a method name ("elastic", ...)
  std::string MeshFile; // the run's mesh inside the output folder ("elastic.vtp"); may be empty
  double DiagonalWeight = 0; // m_d of a trade-off run
  QualitySummary Summary;
  MetricsContext Context; // settings, paths and wall time, as for --metrics
};

struct CompareReport
{
  std::string InputPath;
  std::string Version;
  std::vector<CompareRun> Runs;     // Runs[0] is the raw mesh, then one per method
  std::vector<CompareRun> Tradeoff; // the elastic method, one run per m_d value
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
 *  "tradeoff": [{"diagonal_weight", "metrics"}...]}; each "metrics" is what --metrics writes.
 */
std::string FormatCompareJson(const CompareReport& report);

/**
 * diagonal_weight, then every QualitySummary component (fractions as fractions, growth in
 * degrees, seconds), then wall_seconds: one line per trade-off run.
 */
std::string FormatTradeoffCsv(const CompareReport& report);

} // namespace quadsmooth

#endif
