// Unit tests of quadsmooth's table and JSON formatting (no file read, no pipeline run).
#include "QualityReport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>

using namespace quadsmooth;

namespace
{
QualitySummary SampleSummary()
{
  QualitySummary s;
  s.Present = true;
  s.Names = DocumentedComponentNames();
  // MeanOddy, P99Oddy, MeanSideErr, Within10, MaxGrowth, MeanAbsGrowth, Inverted, Sweeps,
  // Converged, Seconds, MaxGrowthStructured, MeanAbsGrowthStructured
  s.Input = { 0.5, 2.25, 0.2, 0.4, 12.5, 3.0, 1, 0, 0, 0, 4.25, 1.5 };
  s.Output = { 0.05, 0.1, 0.031, 0.975, std::numeric_limits<double>::quiet_NaN(), 0.5, 0, 37, 1,
    0.0123, 2.0, 0.25 };
  return s;
}

std::string LineWith(const std::string& text, const std::string& key)
{
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
  {
    if (line.compare(0, key.size(), key) == 0)
    {
      return line;
    }
  }
  return {};
}
} // namespace

TEST(QualityReport, TableHasOneRowPerComponent)
{
  const std::string table = FormatQualityTable(SampleSummary());
  const std::string header = LineWith(table, "Quality");
  ASSERT_FALSE(header.empty()) << table;
  EXPECT_LT(header.find("input"), header.find("output"));
  for (const auto& name : DocumentedComponentNames())
  {
    EXPECT_FALSE(LineWith(table, name).empty()) << name << "\n" << table;
  }
}

TEST(QualityReport, TableUnits)
{
  const std::string table = FormatQualityTable(SampleSummary());
  EXPECT_NE(LineWith(table, "MeanSideSizeError").find("20.00%"), std::string::npos) << table;
  EXPECT_NE(LineWith(table, "MeanSideSizeError").find("3.10%"), std::string::npos) << table;
  EXPECT_NE(LineWith(table, "SidesWithin10Percent").find("97.50%"), std::string::npos);
  EXPECT_NE(LineWith(table, "MaxGrowthError").find("12.50 deg"), std::string::npos);
  EXPECT_NE(LineWith(table, "MaxGrowthError").find("n/a"), std::string::npos); // NaN output
  EXPECT_NE(LineWith(table, "MeanAbsGrowthError").find("0.50 deg"), std::string::npos);
  EXPECT_NE(LineWith(table, "MaxGrowthErrorStructured").find("4.25 deg"), std::string::npos);
  EXPECT_NE(LineWith(table, "MeanAbsGrowthErrorStructured").find("0.25 deg"), std::string::npos);
  EXPECT_NE(LineWith(table, "MeanOddyDistortion").find("0.05"), std::string::npos);
  EXPECT_NE(LineWith(table, "Converged").find("yes"), std::string::npos);
  EXPECT_NE(LineWith(table, "SmoothingSeconds").find("0.012 s"), std::string::npos);
  // Run bookkeeping has no "input" value.
  const std::string sweeps = LineWith(table, "Sweeps");
  EXPECT_NE(sweeps.find(" - "), std::string::npos) << sweeps;
  EXPECT_NE(sweeps.find("37"), std::string::npos) << sweeps;
}

TEST(QualityReport, TableColumnsAlign)
{
  const std::string table = FormatQualityTable(SampleSummary());
  std::istringstream in(table);
  std::string line;
  std::size_t width = 0;
  while (std::getline(in, line))
  {
    if (width == 0)
    {
      width = line.size();
    }
    EXPECT_EQ(line.size(), width) << "'" << line << "'";
  }
}

TEST(QualityReport, TableWithoutSummary)
{
  QualitySummary none;
  const std::string table = FormatQualityTable(none);
  EXPECT_FALSE(LineWith(table, "Quality").empty());
  EXPECT_NE(table.find("no QualitySummary"), std::string::npos);
}

TEST(QualityReport, UnknownComponentsArePlainNumbers)
{
  QualitySummary s;
  s.Present = true;
  s.Names = { "SomethingNew" };
  s.Input = { 1.5 };
  s.Output = { 2.5 };
  const std::string table = FormatQualityTable(s);
  EXPECT_NE(LineWith(table, "SomethingNew").find("2.5"), std::string::npos) << table;
}

TEST(QualityReport, JsonNumbers)
{
  EXPECT_EQ(JsonText(JsonNumber(0.1)), "0.1");
  EXPECT_EQ(JsonText(JsonNumber(37)), "37");
  EXPECT_EQ(JsonText(JsonNumber(-0.0)), "0");
  EXPECT_EQ(JsonText(JsonNumber(1e-300)), "1e-300");
  EXPECT_EQ(JsonText(JsonNumber(std::numeric_limits<double>::quiet_NaN())), "null");
  EXPECT_EQ(JsonText(JsonNumber(std::numeric_limits<double>::infinity())), "null");
  // Round trip: enough digits to get the same double back.
  const double third = 1.0 / 3.0;
  EXPECT_EQ(std::stod(JsonText(JsonNumber(third))), third);
  const double awkward = 0.1 + 0.2;
  EXPECT_EQ(std::stod(JsonText(JsonNumber(awkward))), awkward);
}

TEST(QualityReport, JsonStrings)
{
  EXPECT_EQ(JsonText("plain"), "\"plain\"");
  EXPECT_EQ(JsonText("a\"b\\c"), "\"a\\\"b\\\\c\"");
  EXPECT_EQ(JsonText("line\nnext\ttab"), "\"line\\nnext\\ttab\"");
  EXPECT_EQ(JsonText(std::string("\x01", 1)), "\"\\u0001\"");
  EXPECT_EQ(JsonText("caf\xc3\xa9"), "\"caf\xc3\xa9\"");
  // Not UTF-8 (a path may hold any bytes): replaced, so the document stays valid JSON.
  EXPECT_EQ(JsonText(std::string("a\xff")), "\"a\xef\xbf\xbd\"");
  EXPECT_EQ(JsonText(true), "true");
  EXPECT_EQ(JsonText(false), "false");
}

TEST(QualityReport, JsonDocument)
{
  MetricsContext context;
  context.Settings = Json::object({ { "sweep", "jacobi" }, { "max_sweeps", JsonNumber(1000) } });
  context.InputPath = "in \"quoted\".vtp";
  context.OutputPath = "out.vtp";
  context.WallSeconds = 0.5;
  context.Version = "1.2.3";
  const std::string json = FormatMetricsJson(SampleSummary(), context);
  EXPECT_NE(json.find("\"input\": {"), std::string::npos) << json;
  EXPECT_NE(json.find("\"output\": {"), std::string::npos) << json;
  EXPECT_NE(json.find("\"MeanOddyDistortion\": 0.5,"), std::string::npos) << json;
  EXPECT_NE(json.find("\"MaxGrowthError\": null"), std::string::npos) << json; // NaN
  EXPECT_NE(json.find("\"sweeps\": 37,"), std::string::npos) << json;
  EXPECT_NE(json.find("\"converged\": true,"), std::string::npos) << json;
  EXPECT_NE(json.find("\"seconds\": 0.0123,"), std::string::npos) << json;
  EXPECT_NE(json.find("\"wall_seconds\": 0.5,"), std::string::npos) << json;
  EXPECT_NE(json.find("\"sweep\": \"jacobi\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"in \\\"quoted\\\".vtp\""), std::string::npos) << json;
  // Bookkeeping components are lifted to the top level, not repeated per mesh.
  EXPECT_EQ(json.find("\"Sweeps\""), std::string::npos) << json;
  EXPECT_EQ(json.find("nan"), std::string::npos) << json;
  EXPECT_EQ(json.find("inf"), std::string::npos) << json;
}

TEST(QualityReport, JsonWithoutSummaryUsesNullsAndWallTime)
{
  MetricsContext context;
  context.WallSeconds = 0.25;
  const std::string json = FormatMetricsJson(QualitySummary(), context);
  EXPECT_NE(json.find("\"input\": null,"), std::string::npos) << json;
  EXPECT_NE(json.find("\"output\": null,"), std::string::npos) << json;
  EXPECT_NE(json.find("\"sweeps\": null,"), std::string::npos) << json;
  EXPECT_NE(json.find("\"converged\": null,"), std::string::npos) << json;
  EXPECT_NE(json.find("\"seconds\": 0.25,"), std::string::npos) << json;
  EXPECT_NE(json.find("\"settings\": {},"), std::string::npos) << json;
}

TEST(QualityReport, NotConverged)
{
  auto s = SampleSummary();
  s.Output[8] = 0;
  const std::string json = FormatMetricsJson(s, MetricsContext());
  EXPECT_NE(json.find("\"converged\": false,"), std::string::npos) << json;
  EXPECT_NE(LineWith(FormatQualityTable(s), "Converged").find("no"), std::string::npos);
}
