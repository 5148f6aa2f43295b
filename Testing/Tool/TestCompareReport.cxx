// Unit tests of quadsmooth compare's table, JSON and CSV (no file read, no pipeline run). The
// JSON is checked for validity end to end (Testing/Tool/TestCompare.py); here: content and
// layout.
#include "CompareReport.h"

#include <gtest/gtest.h>

#include <limits>
#include <sstream>
#include <string>
#include <vector>

using namespace quadsmooth;

namespace
{
QualitySummary Summary(std::vector<double> input, std::vector<double> output)
{
  QualitySummary s;
  s.Present = true;
  s.Names = DocumentedComponentNames();
  s.Input = std::move(input);
  s.Output = std::move(output);
  return s;
}

// MeanOddy, P99Oddy, MeanSideErr, Within10, MaxGrowth, MeanAbsGrowth, Inverted, Sweeps,
// Converged, Seconds, MaxGrowthStructured, MeanAbsGrowthStructured
const std::vector<double> RawTuple = { 0.58, 6.04, 0.0745, 0.756, 49.3, 3.22, 2, 0, 0, 0, 18.9,
  0.61 };

CompareReport SampleReport()
{
  CompareReport report;
  report.InputPath = "Data/m.vtp";
  report.Version = "9.9";
  CompareRun raw;
  raw.Method = RawMeshLabel;
  raw.MeshFile = "raw.vtp";
  raw.Summary = Summary(RawTuple, RawTuple);
  report.Runs.push_back(raw);
  CompareRun elastic;
  elastic.Method = "elastic";
  elastic.MeshFile = "elastic.vtp";
  elastic.Summary = Summary(RawTuple, { 0.163, 1.84, 0.056, 0.857, 30.6, 1.07, 0, 689, 1, 7.45, 2.65, 0.37 });
  report.Runs.push_back(elastic);
  CompareRun other;
  other.Method = "other";
  other.MeshFile = "other.vtp";
  other.Summary = Summary(RawTuple,
    { 0.3, 2.5, 0.09, 0.6, std::numeric_limits<double>::quiet_NaN(), 2.0, 1, 5000, 0, 12.5, 5.3, 0.92 });
  report.Runs.push_back(other);
  for (double w : { 0.0, 2.0 })
  {
    CompareRun t = elastic;
    t.MeshFile.clear();
    t.DiagonalWeight = w;
    t.Summary.Output[2] = 0.05 + w / 100; // side size error grows with m_d
    t.Context.WallSeconds = 3.5;
    report.Tradeoff.push_back(t);
  }
  CompareRun shape = report.Tradeoff[0];
  shape.Series = TradeoffSeries::ShapeWeight;
  shape.ShapeWeight = 0.5;
  shape.Summary.Output[1] = 1.25; // the shape term lowers p99
  report.Tradeoff.push_back(shape);
  return report;
}

std::vector<std::vector<std::string>> ParseMarkdown(const std::string& table)
{
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(table);
  std::string line;
  while (std::getline(in, line))
  {
    EXPECT_EQ(line.front(), '|') << line;
    EXPECT_EQ(line.back(), '|') << line;
    std::vector<std::string> cells;
    std::size_t start = 1;
    for (std::size_t bar = line.find('|', start); bar != std::string::npos;
         bar = line.find('|', start))
    {
      std::string cell = line.substr(start, bar - start);
      cell.erase(0, cell.find_first_not_of(' '));
      cell.erase(cell.find_last_not_of(' ') + 1);
      cells.push_back(cell);
      start = bar + 1;
    }
    rows.push_back(cells);
  }
  return rows;
}
} // namespace

TEST(CompareReport, TableHasTheColumnsAndOneRowPerRun)
{
  const auto rows = ParseMarkdown(FormatCompareTable(SampleReport()));
  ASSERT_EQ(rows.size(), 2u + 3u); // header, alignment, raw + two methods
  const std::vector<std::string> header = { "method", "mean Oddy distortion",
    "p99 Oddy distortion", "mean side size error", "sides within 10%", "max growth error",
    "mean abs growth error", "max growth error, structured",
    "mean abs growth error, structured", "inverted cells", "sweeps", "converged", "seconds" };
  EXPECT_EQ(rows[0], header);
  for (const auto& row : rows)
  {
    EXPECT_EQ(row.size(), header.size());
  }
  EXPECT_EQ(rows[1][0], ":---");
  EXPECT_EQ(rows[1][1], "---:");
  EXPECT_EQ(rows[2][0], "raw");
  EXPECT_EQ(rows[3][0], "elastic");
  EXPECT_EQ(rows[4][0], "other");
}

TEST(CompareReport, RawRowShowsTheInputAndNoBookkeeping)
{
  const auto rows = ParseMarkdown(FormatCompareTable(SampleReport()));
  const auto& raw = rows[2];
  EXPECT_EQ(raw[1], "0.58");
  EXPECT_EQ(raw[2], "6.04");
  EXPECT_EQ(raw[3], "7.45%");
  EXPECT_EQ(raw[4], "75.60%");
  EXPECT_EQ(raw[5], "49.30 deg");
  EXPECT_EQ(raw[7], "18.90 deg");
  EXPECT_EQ(raw[8], "0.61 deg");
  EXPECT_EQ(raw[9], "2");
  EXPECT_EQ(raw[10], "-");
  EXPECT_EQ(raw[11], "-");
  EXPECT_EQ(raw[12], "-");
}

TEST(CompareReport, MethodRowsShowTheOutput)
{
  const auto rows = ParseMarkdown(FormatCompareTable(SampleReport()));
  const auto& elastic = rows[3];
  EXPECT_EQ(elastic[1], "0.163");
  EXPECT_EQ(elastic[3], "5.60%");
  EXPECT_EQ(elastic[7], "2.65 deg");
  EXPECT_EQ(elastic[10], "689");
  EXPECT_EQ(elastic[11], "yes");
  EXPECT_EQ(elastic[12], "7.450 s");
  const auto& other = rows[4];
  EXPECT_EQ(other[5], "n/a"); // NaN: no interior vertex with four edges
  EXPECT_EQ(other[9], "1");
  EXPECT_EQ(other[11], "no");
}

TEST(CompareReport, SecondsFallBackToTheToolsClock)
{
  CompareReport report = SampleReport();
  report.Runs[1].Summary.Output[9] = std::numeric_limits<double>::quiet_NaN();
  report.Runs[1].Context.WallSeconds = 2.25;
  const auto rows = ParseMarkdown(FormatCompareTable(report));
  EXPECT_EQ(rows[3][12], "2.250 s");
}

TEST(CompareReport, JsonNamesEveryRunAndSweepPoint)
{
  const std::string json = FormatCompareJson(SampleReport());
  EXPECT_NE(json.find("\"input\": \"Data/m.vtp\""), std::string::npos) << json;
  for (const char* key : { "\"method\": \"raw\"", "\"mesh\": \"raw.vtp\"",
         "\"method\": \"elastic\"", "\"mesh\": \"other.vtp\"", "\"diagonal_weight\": 0,",
         "\"diagonal_weight\": 2,", "\"tradeoff\": [", "\"series\": \"m_d\"",
         "\"series\": \"m_s\"", "\"shape_weight\": 0.5," })
  {
    EXPECT_NE(json.find(key), std::string::npos) << key << "\n" << json;
  }
  // Nested metrics are re-indented, not left at the top level's indentation.
  EXPECT_EQ(json.find("\n  \"sweeps\""), std::string::npos) << json;
  EXPECT_NE(json.find("\n        \"sweeps\""), std::string::npos) << json;
}

TEST(CompareReport, JsonWithoutSweep)
{
  CompareReport report = SampleReport();
  report.Tradeoff.clear();
  EXPECT_NE(FormatCompareJson(report).find("\"tradeoff\": []\n}"), std::string::npos);
}

TEST(CompareReport, CsvHasOneLinePerWeight)
{
  const std::string csv = FormatTradeoffCsv(SampleReport());
  std::istringstream in(csv);
  std::string header, first, second, third, extra;
  std::getline(in, header);
  std::getline(in, first);
  std::getline(in, second);
  std::getline(in, third);
  EXPECT_FALSE(std::getline(in, extra));
  EXPECT_EQ(header,
    "series,diagonal_weight,shape_weight,MeanOddyDistortion,P99OddyDistortion,MeanSideSizeError,"
    "SidesWithin10Percent,MaxGrowthError,MeanAbsGrowthError,InvertedCells,Sweeps,Converged,"
    "SmoothingSeconds,MaxGrowthErrorStructured,MeanAbsGrowthErrorStructured,wall_seconds");
  EXPECT_EQ(first, "m_d,0,0,0.163,1.84,0.05,0.857,30.6,1.07,0,689,1,7.45,2.65,0.37,3.5");
  EXPECT_EQ(second.substr(0, 18), "m_d,2,0,0.163,1.84");
  EXPECT_NE(second.find(",0.07,"), std::string::npos) << second;
  EXPECT_EQ(third.substr(0, 22), "m_s,0,0.5,0.163,1.25,0");
}

TEST(CompareReport, CsvLeavesMissingValuesEmpty)
{
  CompareReport report = SampleReport();
  report.Tradeoff[0].Summary.Output[4] = std::numeric_limits<double>::quiet_NaN();
  const std::string csv = FormatTradeoffCsv(report);
  EXPECT_NE(csv.find("\nm_d,0,0,0.163,1.84,0.05,0.857,,1.07,"), std::string::npos) << csv;
}
