// Unit tests of quadsmooth's command-line parsing (no file read, no pipeline run).
#include "CommandLine.h"
#include "FileFormats.h"

#include "vtkNew.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

using quadsmooth::ParseCommandLine;
using quadsmooth::ParseResult;

namespace
{
ParseResult Parse(std::vector<std::string> args)
{
  return ParseCommandLine(args);
}

// Error text must be one line: the tool prints it after "quadsmooth: error: ".
void ExpectError(const ParseResult& r, const std::string& fragment)
{
  ASSERT_EQ(r.What, ParseResult::Error) << "expected an error containing '" << fragment << "'";
  EXPECT_NE(r.ErrorMessage.find(fragment), std::string::npos) << r.ErrorMessage;
  EXPECT_EQ(r.ErrorMessage.find('\n'), std::string::npos) << r.ErrorMessage;
}
} // namespace

TEST(CommandLine, DefaultsLeaveFilterSettingsUnset)
{
  const auto r = Parse({ "in.vtp", "out.vtp" });
  ASSERT_EQ(r.What, ParseResult::Run) << r.ErrorMessage;
  EXPECT_EQ(r.Opts.InputPath, "in.vtp");
  EXPECT_EQ(r.Opts.OutputPath, "out.vtp");
  EXPECT_EQ(r.Opts.SizeArray, "size");
  EXPECT_FALSE(r.Opts.FixedArray);
  EXPECT_FALSE(r.Opts.Sweep);
  EXPECT_FALSE(r.Opts.MaxSweeps);
  EXPECT_FALSE(r.Opts.Tolerance);
  EXPECT_FALSE(r.Opts.QualityPatience);
  EXPECT_FALSE(r.Opts.Threads);
  EXPECT_FALSE(r.Opts.Relaxation);
  EXPECT_FALSE(r.Opts.DiagonalWeight);
  EXPECT_FALSE(r.Opts.NoDiagonalRescaling);
  EXPECT_FALSE(r.Opts.NoOscillationDamping);
  EXPECT_FALSE(r.Opts.MetricsPath);
  EXPECT_FALSE(r.Opts.Quiet);
}

TEST(CommandLine, AllOptionsBeforePaths)
{
  const auto r = Parse({ "--size-array", "h", "--fixed-array", "pin", "--sweep", "gauss-seidel",
    "--max-sweeps", "25", "--tolerance", "1e-6", "--quality-patience", "0", "--threads", "2",
    "--relaxation", "0.75",
    "--diagonal-weight", "0.3", "--no-diagonal-rescaling", "--no-oscillation-damping",
    "--metrics", "m.json", "--quiet", "a.vtu", "b.vtk" });
  ASSERT_EQ(r.What, ParseResult::Run) << r.ErrorMessage;
  EXPECT_EQ(r.Opts.SizeArray, "h");
  EXPECT_EQ(r.Opts.FixedArray.value_or(""), "pin");
  EXPECT_EQ(r.Opts.Sweep, vtkElasticQuadSmoother::GAUSS_SEIDEL);
  EXPECT_EQ(r.Opts.MaxSweeps.value_or(-1), 25);
  EXPECT_DOUBLE_EQ(r.Opts.Tolerance.value_or(-1), 1e-6);
  EXPECT_EQ(r.Opts.QualityPatience.value_or(-1), 0);
  EXPECT_EQ(r.Opts.Threads.value_or(-1), 2);
  EXPECT_DOUBLE_EQ(r.Opts.Relaxation.value_or(-1), 0.75);
  EXPECT_DOUBLE_EQ(r.Opts.DiagonalWeight.value_or(-1), 0.3);
  EXPECT_TRUE(r.Opts.NoDiagonalRescaling);
  EXPECT_TRUE(r.Opts.NoOscillationDamping);
  EXPECT_EQ(r.Opts.MetricsPath.value_or(""), "m.json");
  EXPECT_TRUE(r.Opts.Quiet);
  EXPECT_EQ(r.Opts.InputPath, "a.vtu");
  EXPECT_EQ(r.Opts.OutputPath, "b.vtk");
}

TEST(CommandLine, OptionsAfterAndBetweenPaths)
{
  const auto after = Parse({ "in.vtk", "out.vtp", "--sweep", "jacobi", "-q" });
  ASSERT_EQ(after.What, ParseResult::Run) << after.ErrorMessage;
  EXPECT_EQ(after.Opts.Sweep, vtkElasticQuadSmoother::JACOBI);
  // A sweep mode the filter no longer has is an unknown name like any other.
  ExpectError(Parse({ "in.vtk", "out.vtp", "--sweep", "global-newton" }), "--sweep");
  EXPECT_TRUE(after.Opts.Quiet);
  EXPECT_EQ(after.Opts.InputPath, "in.vtk");

  const auto between = Parse({ "in.vtk", "--max-sweeps", "3", "out.vtp" });
  ASSERT_EQ(between.What, ParseResult::Run) << between.ErrorMessage;
  EXPECT_EQ(between.Opts.MaxSweeps.value_or(-1), 3);
  EXPECT_EQ(between.Opts.OutputPath, "out.vtp");
}

TEST(CommandLine, EqualsSyntax)
{
  const auto r = Parse({ "--threads=4", "--size-array=desired", "in.vtp", "out.vtp" });
  ASSERT_EQ(r.What, ParseResult::Run) << r.ErrorMessage;
  EXPECT_EQ(r.Opts.Threads.value_or(-1), 4);
  EXPECT_EQ(r.Opts.SizeArray, "desired");
}

TEST(CommandLine, DoubleDashEndsOptions)
{
  const auto r = Parse({ "--", "-odd.vtp", "out.vtp" });
  ASSERT_EQ(r.What, ParseResult::Run) << r.ErrorMessage;
  EXPECT_EQ(r.Opts.InputPath, "-odd.vtp");
}

TEST(CommandLine, LastRepeatedOptionWins)
{
  const auto r = Parse({ "--max-sweeps", "1", "--max-sweeps", "9", "in.vtp", "out.vtp" });
  ASSERT_EQ(r.What, ParseResult::Run);
  EXPECT_EQ(r.Opts.MaxSweeps.value_or(-1), 9);
}

TEST(CommandLine, HelpAndVersionWinOverErrors)
{
  EXPECT_EQ(Parse({ "--help" }).What, ParseResult::ShowHelp);
  EXPECT_EQ(Parse({ "-h", "--bogus" }).What, ParseResult::ShowHelp);
  EXPECT_EQ(Parse({ "--version" }).What, ParseResult::ShowVersion);
  EXPECT_EQ(Parse({ "--size-array", "--help" }).What, ParseResult::ShowHelp);
  EXPECT_NE(quadsmooth::UsageText().find("--size-array"), std::string::npos);
}

TEST(CommandLine, UnknownOption)
{
  ExpectError(Parse({ "--frobnicate", "in.vtp", "out.vtp" }), "unknown option '--frobnicate'");
  ExpectError(Parse({ "-x", "in.vtp", "out.vtp" }), "unknown option '-x'");
  ExpectError(Parse({ "--quiet=yes", "in.vtp", "out.vtp" }), "takes no value");
}

TEST(CommandLine, MethodNamesParseAndAnUnknownOneIsAUsageError)
{
  EXPECT_FALSE(Parse({ "a.vtp", "b.vtp" }).Opts.Method) << "unset: the filter's default applies";
  const std::pair<const char*, int> names[] = {
    { "elastic", vtkElasticQuadSmoother::ELASTIC },
    { "laplacian", vtkElasticQuadSmoother::LAPLACIAN },
    { "giuliani", vtkElasticQuadSmoother::GIULIANI },
    { "giuliani-sarrate-huerta", vtkElasticQuadSmoother::GIULIANI_SARRATE_HUERTA },
    { "product", vtkElasticQuadSmoother::PRODUCT } };
  for (const auto& [name, method] : names)
  {
    const auto r = Parse({ "--method", name, "a.vtp", "b.vtp" });
    ASSERT_EQ(r.What, ParseResult::Run) << name << ": " << r.ErrorMessage;
    EXPECT_EQ(r.Opts.Method, method) << name;
  }
  ExpectError(Parse({ "--method", "Laplacian", "a.vtp", "b.vtp" }),
    "invalid value 'Laplacian' for --method: expected one of elastic, laplacian, giuliani, "
    "giuliani-sarrate-huerta, product");
  ExpectError(Parse({ "a.vtp", "b.vtp", "--method" }), "'--method' needs a value");
  EXPECT_NE(quadsmooth::UsageText().find("--method NAME"), std::string::npos);
}

TEST(CommandLine, MissingValue)
{
  ExpectError(Parse({ "in.vtp", "out.vtp", "--max-sweeps" }), "'--max-sweeps' needs a value");
  ExpectError(Parse({ "--size-array", "--quiet", "in.vtp", "out.vtp" }),
    "'--size-array' needs a value");
  ExpectError(Parse({ "--metrics=", "in.vtp", "out.vtp" }), "--metrics");
}

TEST(CommandLine, BadNumbers)
{
  ExpectError(Parse({ "--max-sweeps", "ten", "a.vtp", "b.vtp" }), "invalid value 'ten'");
  ExpectError(Parse({ "--max-sweeps", "12abc", "a.vtp", "b.vtp" }), "--max-sweeps");
  ExpectError(Parse({ "--max-sweeps", "-1", "a.vtp", "b.vtp" }), "integer >= 0");
  ExpectError(Parse({ "--max-sweeps", "99999999999", "a.vtp", "b.vtp" }), "--max-sweeps");
  ExpectError(Parse({ "--tolerance", "nan", "a.vtp", "b.vtp" }), "--tolerance");
  ExpectError(Parse({ "--tolerance", "-1e-3", "a.vtp", "b.vtp" }), "--tolerance");
  ExpectError(Parse({ "--tolerance", "1e999", "a.vtp", "b.vtp" }), "--tolerance");
  ExpectError(Parse({ "--quality-patience", "-3", "a.vtp", "b.vtp" }), "--quality-patience");
  ExpectError(Parse({ "--quality-patience", "2.5", "a.vtp", "b.vtp" }), "--quality-patience");
  ExpectError(Parse({ "--threads", "2000", "a.vtp", "b.vtp" }), "--threads");
  ExpectError(Parse({ "--threads", "1.5", "a.vtp", "b.vtp" }), "--threads");
  ExpectError(Parse({ "--relaxation", "0", "a.vtp", "b.vtp" }), "--relaxation");
  ExpectError(Parse({ "--relaxation", "1.5", "a.vtp", "b.vtp" }), "--relaxation");
  ExpectError(Parse({ "--diagonal-weight", "inf", "a.vtp", "b.vtp" }), "--diagonal-weight");
  ExpectError(Parse({ "--sweep", "fast", "a.vtp", "b.vtp" }),
    "'jacobi', 'gauss-seidel' or 'colored-gauss-seidel'"); // the filter's order
}

TEST(CommandLine, FirstErrorIsReported)
{
  ExpectError(Parse({ "--bogus", "--max-sweeps", "x", "a.vtp", "b.vtp" }), "--bogus");
}

TEST(CommandLine, PathCount)
{
  ExpectError(Parse({}), "missing INPUT and OUTPUT");
  ExpectError(Parse({ "--quiet" }), "missing INPUT and OUTPUT");
  ExpectError(Parse({ "in.vtp" }), "missing OUTPUT");
  ExpectError(Parse({ "a.vtp", "b.vtp", "c.vtp" }), "unexpected extra argument 'c.vtp'");
}

TEST(CommandLine, Extensions)
{
  EXPECT_EQ(Parse({ "IN.VTP", "OUT.VTK" }).What, ParseResult::Run); // case-insensitive
  EXPECT_EQ(Parse({ "dir.v1/in.vtu", "out.vtp" }).What, ParseResult::Run);
  ExpectError(Parse({ "in.stl", "out.vtp" }), "unsupported extension '.stl'");
  ExpectError(Parse({ "in", "out.vtp" }), "no extension");
  ExpectError(Parse({ "dir.vtp/in", "out.vtp" }), "no extension");
  ExpectError(Parse({ "in.vtp", "out.vtu" }), "output 'out.vtu' has unsupported extension");
  ExpectError(Parse({ "in.vtp", "out.vtp", "--metrics", "out.vtp" }), "must differ");
}

TEST(CommandLine, FileExtension)
{
  EXPECT_EQ(quadsmooth::FileExtension("a/b/Mesh.VtP"), ".vtp");
  EXPECT_EQ(quadsmooth::FileExtension("a.b/c"), "");
  EXPECT_EQ(quadsmooth::FileExtension(".vtp"), "");
  EXPECT_EQ(quadsmooth::FileExtension("d/.vtp"), "");
  EXPECT_EQ(quadsmooth::FileExtension("x.tar.vtk"), ".vtk");
}

TEST(CommandLine, CompareTakesOneInputAndDefaultsItsFolder)
{
  const auto r = Parse({ "compare", "meshes/plate.vtp" });
  ASSERT_EQ(r.What, ParseResult::Run) << r.ErrorMessage;
  EXPECT_EQ(r.Opts.What, quadsmooth::Command::Compare);
  EXPECT_EQ(r.Opts.InputPath, "meshes/plate.vtp");
  EXPECT_EQ(r.Opts.CompareDir, "plate-compare");
  EXPECT_TRUE(r.Opts.Figures);
  EXPECT_FALSE(r.Opts.CompareMethods);
  EXPECT_EQ(r.Opts.TradeoffWeights, quadsmooth::DefaultTradeoffWeights());
  EXPECT_EQ(r.Opts.ShapeTradeoffWeights, quadsmooth::DefaultShapeTradeoffWeights());
  EXPECT_EQ(Parse({ "in.vtp", "out.vtp" }).Opts.What, quadsmooth::Command::Smooth);
}

TEST(CommandLine, CompareOptions)
{
  const auto r = Parse({ "compare", "--out", "results", "in.vtu", "--methods=elastic,laplacian",
    "--diagonal-weights", "0,0.5,2", "--no-figures", "--max-sweeps", "10", "--threads", "1",
    "--tradeoff-max-sweeps", "7", "--shape-weights=1,0.25" });
  ASSERT_EQ(r.What, ParseResult::Run) << r.ErrorMessage;
  EXPECT_EQ(r.Opts.CompareDir, "results");
  ASSERT_TRUE(r.Opts.CompareMethods);
  EXPECT_EQ(*r.Opts.CompareMethods,
    (std::vector<int>{
      vtkElasticQuadSmoother::ELASTIC, vtkElasticQuadSmoother::LAPLACIAN }));
  EXPECT_EQ(r.Opts.TradeoffWeights, (std::vector<double>{ 0, 0.5, 2 }));
  EXPECT_EQ(r.Opts.ShapeTradeoffWeights, (std::vector<double>{ 1, 0.25 }));
  EXPECT_FALSE(r.Opts.Figures);
  EXPECT_EQ(r.Opts.MaxSweeps, 10);
  EXPECT_EQ(r.Opts.TradeoffMaxSweeps, 7);
  EXPECT_EQ(r.Opts.Threads, 1);
  const auto none =
    Parse({ "compare", "in.vtp", "--diagonal-weights", "none", "--shape-weights", "none" });
  ASSERT_EQ(none.What, ParseResult::Run) << none.ErrorMessage;
  EXPECT_TRUE(none.Opts.TradeoffWeights.empty());
  EXPECT_TRUE(none.Opts.ShapeTradeoffWeights.empty());
}

TEST(CommandLine, CompareErrors)
{
  ExpectError(Parse({ "compare" }), "missing INPUT");
  ExpectError(Parse({ "compare", "a.vtp", "b.vtp" }), "unexpected extra argument 'b.vtp'");
  ExpectError(Parse({ "compare", "a.obj" }), "unsupported extension '.obj'");
  ExpectError(Parse({ "compare", "a.vtp", "--metrics", "m.json" }),
    "'--metrics' does not apply to 'quadsmooth compare'");
  ExpectError(Parse({ "a.vtp", "b.vtp", "--out", "d" }), "'--out' belongs to 'quadsmooth compare'");
  ExpectError(Parse({ "a.vtp", "b.vtp", "--no-figures" }), "belongs to 'quadsmooth compare'");
  ExpectError(Parse({ "compare", "a.vtp", "--diagonal-weights", "0,,1" }), "--diagonal-weights");
  ExpectError(Parse({ "compare", "a.vtp", "--diagonal-weights", "0,-1" }), "--diagonal-weights");
  ExpectError(Parse({ "compare", "a.vtp", "--diagonal-weights", "nan" }), "--diagonal-weights");
  ExpectError(Parse({ "compare", "a.vtp", "--shape-weights", "0.5,-1" }),
    "invalid value '0.5,-1' for --shape-weights");
  ExpectError(Parse({ "a.vtp", "b.vtp", "--shape-weights", "1" }),
    "'--shape-weights' belongs to 'quadsmooth compare'");
  ExpectError(Parse({ "compare", "a.vtp", "--methods", "elastic," }), "--methods");
  ExpectError(Parse({ "compare", "a.vtp", "--methods", "elastic,fast" }),
    "--methods: unknown method 'fast' (methods: elastic, laplacian");
  ExpectError(Parse({ "compare", "a.vtp", "--methods", "product,elastic,product" }),
    "'product' is given twice");
  ExpectError(Parse({ "compare", "a.vtp", "--method", "laplacian" }),
    "'--method' does not apply to 'quadsmooth compare'");
  ExpectError(Parse({ "compare", "a.vtp", "--out", "" }), "--out");
  // "compare" is a subcommand only as the first argument.
  ExpectError(Parse({ "a.vtp", "compare" }), "output 'compare' has no extension");
}

TEST(CommandLine, RealOptionsTakeTheFiltersRanges)
{
  // Each real option accepts exactly its setting's clamp range in the filter (so the tool
  // never runs a clamped value it was not given), rejects what lies outside with one line
  // naming the option and the range, and the help gives the range too.
  vtkNew<vtkElasticQuadSmoother> f;
  struct Row
  {
    const char* Option;
    double Minimum, Maximum;
    const char* HelpRange; // as --help writes it ("" when unbounded above)
  };
  const Row rows[] = {
    { "--tolerance", f->GetConvergenceToleranceMinValue(), f->GetConvergenceToleranceMaxValue(), "" },
    { "--relaxation", f->GetRelaxationFactorMinValue(), f->GetRelaxationFactorMaxValue(), "0.01..1" },
    { "--diagonal-weight", f->GetDiagonalWeightMinValue(), f->GetDiagonalWeightMaxValue(), "0..1e6" },
    { "--distortion-bound", f->GetDistortionBoundMinValue(), f->GetDistortionBoundMaxValue(), "" },
    { "--feature-angle", f->GetFeatureAngleMinValue(), f->GetFeatureAngleMaxValue(), "0..180" },
    // The filter's lower ends below these mean "from Shape Emphasis" (an option left out).
    { "--shape-weight", 0.0, f->GetDiagonalShapeWeightMaxValue(), "0..1e6" },
    { "--shape-exponent", 1.0, f->GetDiagonalShapeExponentMaxValue(), "1..4" },
    { "--shape-phase-threshold", 0.0, f->GetShapePhaseThresholdMaxValue(), "" },
    { "--shape-emphasis", f->GetShapeEmphasisMinValue(), f->GetShapeEmphasisMaxValue(), "0..1" },
    { "--side-stiffness-c", f->GetSideStiffnessCMinValue(), f->GetSideStiffnessCMaxValue(),
      "0..100" },
    { "--side-stiffness-d", f->GetSideStiffnessDMinValue(), f->GetSideStiffnessDMaxValue(),
      "0..10" },
  };
  const std::string help = quadsmooth::UsageText();
  auto text = [](double x) {
    std::ostringstream s;
    s << std::setprecision(17) << x;
    return s.str();
  };
  for (const Row& row : rows)
  {
    SCOPED_TRACE(row.Option);
    EXPECT_EQ(Parse({ row.Option, text(row.Minimum), "in.vtp", "out.vtp" }).What, ParseResult::Run);
    ExpectError(Parse({ row.Option, text(std::nextafter(row.Minimum, -HUGE_VAL)), "in.vtp",
                  "out.vtp" }),
      std::string("for ") + row.Option + ": expected ");
    const bool bounded = row.Maximum < VTK_DOUBLE_MAX;
    if (bounded)
    {
      EXPECT_EQ(Parse({ row.Option, text(row.Maximum), "in.vtp", "out.vtp" }).What, ParseResult::Run);
      ExpectError(Parse({ row.Option, text(std::nextafter(row.Maximum, HUGE_VAL)), "in.vtp",
                    "out.vtp" }),
        std::string("for ") + row.Option + ": expected a number from ");
      const std::size_t at = help.find(std::string("  ") + row.Option + " ");
      ASSERT_NE(at, std::string::npos);
      EXPECT_NE(help.substr(at, 200).find(row.HelpRange), std::string::npos)
        << "the help of " << row.Option << " does not give its range " << row.HelpRange;
    }
    else
    {
      EXPECT_EQ(Parse({ row.Option, "1e300", "in.vtp", "out.vtp" }).What, ParseResult::Run);
    }
    for (const char* absurd : { "nan", "inf", "-inf" })
    {
      ExpectError(Parse({ row.Option, absurd, "in.vtp", "out.vtp" }),
        std::string("invalid value '") + absurd + "' for " + row.Option);
    }
  }
  // compare's weight lists take the ranges of their settings.
  for (const char* list : { "--diagonal-weights", "--shape-weights" })
  {
    SCOPED_TRACE(list);
    EXPECT_EQ(Parse({ "compare", "a.vtp", list, "0,1e6" }).What, ParseResult::Run);
    ExpectError(Parse({ "compare", "a.vtp", list, "0,1e300" }),
      std::string("invalid value '0,1e300' for ") + list + ": expected comma-separated numbers, each a number from 0 to 1e6");
  }
  ExpectError(Parse({ "compare", "a.vtp", "--tradeoff-max-sweeps", "1e300" }),
    "--tradeoff-max-sweeps");
  ExpectError(Parse({ "compare", "a.vtp", "--tradeoff-max-sweeps", "2147483648" }),
    "--tradeoff-max-sweeps");
}
