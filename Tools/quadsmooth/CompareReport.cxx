#include "CompareReport.h"

#include <cmath>
#include <utility>

namespace quadsmooth
{
namespace
{

// The time a run took: the filter's own clock, or the tool's around Update() if it has none
// (the same rule as FormatMetricsJson).
double RunSeconds(const CompareRun& run)
{
  const double own = ComponentValue(run.Summary, run.Summary.Output, "SmoothingSeconds");
  return std::isfinite(own) ? own : run.Context.WallSeconds;
}

std::string TableCell(const CompareRun& run, const std::string& component, bool raw)
{
  if (raw && IsBookkeepingComponent(component))
  {
    return "-";
  }
  if (!run.Summary.Present)
  {
    return "n/a";
  }
  const double value = component == "SmoothingSeconds"
    ? RunSeconds(run)
    : ComponentValue(run.Summary, raw ? run.Summary.Input : run.Summary.Output, component);
  return FormatComponentValue(component, value);
}

std::string Row(const std::vector<std::string>& cells)
{
  std::string line = "|";
  for (const auto& cell : cells)
  {
    line += " " + cell + " |";
  }
  return line + "\n";
}

} // namespace

const std::vector<std::pair<std::string, std::string>>& CompareTableColumns()
{
  static const std::vector<std::pair<std::string, std::string>> columns = {
    { "MeanOddyDistortion", "mean Oddy distortion" },
    { "P99OddyDistortion", "p99 Oddy distortion" },
    { "MeanSideSizeError", "mean side size error" },
    { "SidesWithin10Percent", "sides within 10%" },
    { "MaxGrowthError", "max growth error" },
    { "MeanAbsGrowthError", "mean abs growth error" },
    { "MaxGrowthErrorStructured", "max growth error, structured" },
    { "MeanAbsGrowthErrorStructured", "mean abs growth error, structured" },
    { "InvertedCells", "inverted cells" },
    { "Sweeps", "sweeps" },
    { "Converged", "converged" },
    { "SmoothingSeconds", "seconds" },
  };
  return columns;
}

std::string FormatCompareTable(const CompareReport& report)
{
  std::vector<std::string> header = { "method" };
  std::vector<std::string> alignment = { ":---" };
  for (const auto& column : CompareTableColumns())
  {
    header.push_back(column.second);
    alignment.push_back("---:");
  }
  std::string table = Row(header) + Row(alignment);
  for (std::size_t r = 0; r < report.Runs.size(); ++r)
  {
    const CompareRun& run = report.Runs[r];
    const bool raw = run.Method == RawMeshLabel;
    std::vector<std::string> cells = { run.Method };
    for (const auto& column : CompareTableColumns())
    {
      cells.push_back(TableCell(run, column.first, raw));
    }
    table += Row(cells);
  }
  return table;
}

const char* TradeoffSeriesName(TradeoffSeries series)
{
  switch (series)
  {
    case TradeoffSeries::DiagonalWeight:
      return "m_d";
    case TradeoffSeries::ShapeWeight:
      return "m_s";
  }
  return "";
}

std::string FormatCompareJson(const CompareReport& report)
{
  Json runs = Json::array();
  for (const CompareRun& run : report.Runs)
  {
    runs.push_back(Json::object({ { "method", run.Method }, { "mesh", run.MeshFile },
      { "metrics", MetricsJson(run.Summary, run.Context) } }));
  }
  Json tradeoff = Json::array();
  for (const CompareRun& run : report.Tradeoff)
  {
    tradeoff.push_back(Json::object({ { "series", TradeoffSeriesName(run.Series) },
      { "diagonal_weight", JsonNumber(run.DiagonalWeight) },
      { "shape_weight", JsonNumber(run.ShapeWeight) },
      { "metrics", MetricsJson(run.Summary, run.Context) } }));
  }
  Json d = Json::object();
  d["input"] = report.InputPath;
  d["version"] = report.Version;
  d["runs"] = std::move(runs);
  d["tradeoff"] = std::move(tradeoff);
  return JsonDocumentText(d);
}

std::string FormatTradeoffCsv(const CompareReport& report)
{
  const std::vector<std::string>& names = DocumentedComponentNames();
  std::string csv = "series,diagonal_weight,shape_weight";
  for (const auto& name : names)
  {
    csv += "," + name;
  }
  csv += ",wall_seconds\n";
  for (const CompareRun& run : report.Tradeoff)
  {
    // JSON numbers are valid CSV numbers too; a missing value (null) becomes an empty field.
    auto number = [](double v) { return std::isfinite(v) ? JsonText(JsonNumber(v)) : std::string(); };
    csv += std::string(TradeoffSeriesName(run.Series)) + "," + number(run.DiagonalWeight) + "," +
      number(run.ShapeWeight);
    for (const auto& name : names)
    {
      csv += "," + number(ComponentValue(run.Summary, run.Summary.Output, name));
    }
    csv += "," + number(run.Context.WallSeconds) + "\n";
  }
  return csv;
}

} // namespace quadsmooth
