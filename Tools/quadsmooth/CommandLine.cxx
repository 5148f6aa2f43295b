#include "CommandLine.h"

#include "FileFormats.h"

#include "vtkNew.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <sstream>

namespace quadsmooth
{
namespace
{

std::string HelpHint()
{
  return " (see 'quadsmooth --help')";
}

// Whole-string integer parse: "12abc", "", "1e3" and out-of-range values are all rejected so a
// typo never silently becomes a different setting.
bool ParseInteger(const std::string& text, long long minValue, long long maxValue, int& out)
{
  if (text.empty() || std::isspace(static_cast<unsigned char>(text[0])))
  {
    return false;
  }
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(text.c_str(), &end, 10);
  if (errno != 0 || end == text.c_str() || *end != '\0' || v < minValue || v > maxValue)
  {
    return false;
  }
  out = static_cast<int>(v);
  return true;
}

// Whole-string, finite floating-point parse ("nan" and "inf" are not valid settings).
bool ParseReal(const std::string& text, double minValue, double maxValue, double& out)
{
  if (text.empty() || std::isspace(static_cast<unsigned char>(text[0])))
  {
    return false;
  }
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (errno == ERANGE || end == text.c_str() || *end != '\0' || !std::isfinite(v) ||
    v < minValue || v > maxValue)
  {
    return false;
  }
  out = v;
  return true;
}

// One entry per option: its name, whether it takes a value, and what to do with the value.
// Returning a non-empty string from Apply is an error message.
// Commands takes a bit mask of the commands that accept the option.
enum CommandMask
{
  ForSmooth = 1,
  ForCompare = 2,
  ForBoth = ForSmooth | ForCompare
};

struct OptionSpec
{
  const char* Name;
  bool TakesValue;
  std::function<std::string(Options&, const std::string&)> Apply;
  int Commands = ForBoth;
};

bool Accepts(const OptionSpec& spec, Command command)
{
  return (spec.Commands & (command == Command::Compare ? ForCompare : ForSmooth)) != 0;
}

// "a,b,c" -> {"a", "b", "c"}; an empty item (",," or a trailing comma) makes the list invalid.
bool SplitList(const std::string& text, std::vector<std::string>& items)
{
  items.clear();
  std::size_t start = 0;
  while (true)
  {
    const std::size_t comma = text.find(',', start);
    const std::string item = text.substr(start, comma == std::string::npos ? comma : comma - start);
    if (item.empty())
    {
      return false;
    }
    items.push_back(item);
    if (comma == std::string::npos)
    {
      return true;
    }
    start = comma + 1;
  }
}

// The filter's names of its Methods and SweepModes values: 0, 1, ... until the first value
// without a name. Parsing and messages both go through these, so the tool knows no name of
// its own.
using NameOf = const char* (*)(int); // GetMethodName(int) or GetSweepModeName(int)

bool ParseName(NameOf nameOf, const std::string& text, int& value)
{
  for (int v = 0; const char* name = nameOf(v); ++v)
  {
    if (text == name)
    {
      value = v;
      return true;
    }
  }
  return false;
}

// "a, b, c" (separator ", ") or "'a', 'b' or 'c'" (quoted, "or" before the last).
std::string NameList(NameOf nameOf, bool quotedWithOr)
{
  std::vector<std::string> names;
  for (int v = 0; const char* name = nameOf(v); ++v)
  {
    names.emplace_back(quotedWithOr ? "'" + std::string(name) + "'" : std::string(name));
  }
  std::string list;
  for (std::size_t i = 0; i < names.size(); ++i)
  {
    list += i == 0 ? "" : (quotedWithOr && i + 1 == names.size() ? " or " : ", ");
    list += names[i];
  }
  return list;
}

bool ParseMethod(const std::string& text, int& method)
{
  return ParseName(&vtkElasticQuadSmoother::GetMethodName, text, method);
}

std::string MethodNames()
{
  return NameList(&vtkElasticQuadSmoother::GetMethodName, false);
}

std::string BadValue(const std::string& name, const std::string& value, const char* expected)
{
  return "invalid value '" + value + "' for " + name + ": expected " + expected;
}

// An option whose value must be an integer in [minValue, maxValue], stored in `field`.
OptionSpec IntegerOption(const char* name, long long minValue, long long maxValue,
  const char* expected, std::optional<int> Options::*field)
{
  return { name, true, [=](Options& o, const std::string& v) -> std::string {
            int n = 0;
            if (!ParseInteger(v, minValue, maxValue, n))
            {
              return BadValue(name, v, expected);
            }
            o.*field = n;
            return {};
          } };
}

// A bound as the help text writes it: 1e6, not 1e+06.
std::string BoundText(double value)
{
  std::ostringstream text;
  text << value;
  std::string s = text.str();
  for (const char* padded : { "e+0", "e+", "e-0" })
  {
    const std::size_t at = s.find(padded);
    if (at != std::string::npos)
    {
      s.replace(at, std::char_traits<char>::length(padded), padded[1] == '-' ? "e-" : "e");
      break;
    }
  }
  return s;
}

// The range of a real setting of the filter: its vtkSetClampMacro bounds, so that the tool
// rejects exactly the values the filter would clamp, in the filter's own numbers. No upper
// bound is written as ">= min".
struct RealRange
{
  double Minimum;
  double Maximum;
  std::string Text() const
  {
    return Maximum >= VTK_DOUBLE_MAX ? "a finite number >= " + BoundText(Minimum)
                                     : "a number from " + BoundText(Minimum) + " to " +
        BoundText(Maximum);
  }
  double UpperBound() const { return Maximum >= VTK_DOUBLE_MAX ? HUGE_VAL : Maximum; }
};

// An option whose value must be a real number in `range`, stored in `field`.
OptionSpec RealOption(const char* name, const RealRange& range, std::optional<double> Options::*field)
{
  return { name, true, [=](Options& o, const std::string& v) -> std::string {
            double x = 0;
            if (!ParseReal(v, range.Minimum, range.UpperBound(), x))
            {
              return BadValue(name, v, range.Text().c_str());
            }
            o.*field = x;
            return {};
          } };
}

// A comma-separated list of weights in `range` (a compare sweep), or 'none' for no sweep.
OptionSpec WeightListOption(
  const char* name, const RealRange& range, std::vector<double> Options::*field)
{
  return { name, true, [=](Options& o, const std::string& v) -> std::string {
            const std::string expected = "comma-separated numbers, each " + range.Text() +
              ", or 'none'";
            std::vector<double>& weights = o.*field;
            weights.clear();
            if (v == "none")
            {
              return {};
            }
            std::vector<std::string> items;
            if (!SplitList(v, items))
            {
              return BadValue(name, v, expected.c_str());
            }
            for (const auto& item : items)
            {
              double w = 0;
              if (!ParseReal(item, range.Minimum, range.UpperBound(), w))
              {
                return BadValue(name, v, expected.c_str());
              }
              weights.push_back(w);
            }
            return {};
          } };
}

OptionSpec OnlyFor(int commands, OptionSpec spec)
{
  spec.Commands = commands;
  return spec;
}

// The ranges of the filter's real settings, read from a filter (vtkSetClampMacro's
// Get<Setting>MinValue/MaxValue are members).
struct FilterRanges
{
  RealRange Tolerance, Relaxation, DiagonalWeight, DistortionBound, FeatureAngle, ShapeWeight,
    ShapeExponent, ShapePhaseThreshold, SideStiffnessC, SideStiffnessD, ShapeEmphasis;
  int ShapePhaseSweepsMaximum;
};

FilterRanges RangesOfTheFilter()
{
  vtkNew<vtkElasticQuadSmoother> f;
  return { { f->GetConvergenceToleranceMinValue(), f->GetConvergenceToleranceMaxValue() },
    { f->GetRelaxationFactorMinValue(), f->GetRelaxationFactorMaxValue() },
    { f->GetDiagonalWeightMinValue(), f->GetDiagonalWeightMaxValue() },
    { f->GetDistortionBoundMinValue(), f->GetDistortionBoundMaxValue() },
    { f->GetFeatureAngleMinValue(), f->GetFeatureAngleMaxValue() },
    // The filter's lower ends below these mean "from Shape Emphasis", which an option left
    // out already says.
    { 0.0, f->GetDiagonalShapeWeightMaxValue() },
    { 1.0, f->GetDiagonalShapeExponentMaxValue() },
    { 0.0, f->GetShapePhaseThresholdMaxValue() },
    { f->GetSideStiffnessCMinValue(), f->GetSideStiffnessCMaxValue() },
    { f->GetSideStiffnessDMinValue(), f->GetSideStiffnessDMaxValue() },
    { f->GetShapeEmphasisMinValue(), f->GetShapeEmphasisMaxValue() },
    f->GetShapePhaseSweepsMaxValue() };
}

const std::vector<OptionSpec>& OptionTable()
{
  static const FilterRanges ranges = RangesOfTheFilter();
  static const std::vector<OptionSpec> table = {
    { "--size-array", true,
      [](Options& o, const std::string& v) -> std::string {
        if (v.empty())
        {
          return BadValue("--size-array", v, "a point array name");
        }
        o.SizeArray = v;
        o.SizeArrayGiven = true;
        return {};
      } },
    { "--fixed-array", true,
      [](Options& o, const std::string& v) -> std::string {
        if (v.empty())
        {
          return BadValue("--fixed-array", v, "a point array name");
        }
        o.FixedArray = v;
        return {};
      } },
    { "--method", true,
      [](Options& o, const std::string& v) -> std::string {
        int method = 0;
        if (!ParseMethod(v, method))
        {
          return BadValue("--method", v, ("one of " + MethodNames()).c_str());
        }
        o.Method = method;
        return {};
      },
      ForSmooth }, // compare runs every method, or those of --methods
    { "--sweep", true,
      [](Options& o, const std::string& v) -> std::string {
        int mode = 0;
        if (!ParseName(&vtkElasticQuadSmoother::GetSweepModeName, v, mode))
        {
          return BadValue(
            "--sweep", v, NameList(&vtkElasticQuadSmoother::GetSweepModeName, true).c_str());
        }
        o.Sweep = mode;
        return {};
      } },
    IntegerOption("--max-sweeps", 0, INT_MAX, "an integer >= 0", &Options::MaxSweeps),
    RealOption("--tolerance", ranges.Tolerance, &Options::Tolerance),
    IntegerOption(
      "--quality-patience", 0, INT_MAX, "an integer >= 0", &Options::QualityPatience),
    // The filter clamps to [0, 1024]; saying so beats silently using a different count.
    IntegerOption("--threads", 0, 1024, "an integer from 0 (all cores) to 1024", &Options::Threads),
    // The real options take the filter's clamp ranges, so what the metrics print is what
    // was asked for.
    RealOption("--relaxation", ranges.Relaxation, &Options::Relaxation),
    RealOption("--diagonal-weight", ranges.DiagonalWeight, &Options::DiagonalWeight),
    RealOption("--distortion-bound", ranges.DistortionBound, &Options::DistortionBound),
    RealOption("--side-stiffness-c", ranges.SideStiffnessC, &Options::SideStiffnessC),
    RealOption("--side-stiffness-d", ranges.SideStiffnessD, &Options::SideStiffnessD),
    { "--no-untangling", false,
      [](Options& o, const std::string&) -> std::string {
        o.NoUntangling = true;
        return {};
      } },
    { "--global-predictor", false,
      [](Options& o, const std::string&) -> std::string {
        o.GlobalPredictor = true;
        return {};
      } },
    { "--slide-boundary", false,
      [](Options& o, const std::string&) -> std::string {
        o.SlideBoundary = true;
        return {};
      } },
    RealOption("--feature-angle", ranges.FeatureAngle, &Options::FeatureAngle),
    RealOption("--shape-emphasis", ranges.ShapeEmphasis, &Options::ShapeEmphasis),
    RealOption("--shape-weight", ranges.ShapeWeight, &Options::ShapeWeight),
    RealOption("--shape-exponent", ranges.ShapeExponent, &Options::ShapeExponent),
    IntegerOption("--shape-phase", 0, ranges.ShapePhaseSweepsMaximum, "an integer from 0 to 1000",
      &Options::ShapePhaseSweeps),
    RealOption("--shape-phase-threshold", ranges.ShapePhaseThreshold, &Options::ShapePhaseThreshold),
    { "--preset", true,
      [](Options& o, const std::string& v) -> std::string {
        if (v != "paper")
        {
          return BadValue("--preset", v, "paper");
        }
        o.PaperPreset = true;
        return {};
      } },
    { "--no-diagonal-rescaling", false,
      [](Options& o, const std::string&) -> std::string {
        o.NoDiagonalRescaling = true;
        return {};
      } },
    { "--no-oscillation-damping", false,
      [](Options& o, const std::string&) -> std::string {
        o.NoOscillationDamping = true;
        return {};
      } },
    { "--metrics", true,
      [](Options& o, const std::string& v) -> std::string {
        if (v.empty())
        {
          return BadValue("--metrics", v, "a file name");
        }
        o.MetricsPath = v;
        return {};
      },
      ForSmooth },
    { "--quiet", false,
      [](Options& o, const std::string&) -> std::string {
        o.Quiet = true;
        return {};
      } },
    { "--out", true,
      [](Options& o, const std::string& v) -> std::string {
        if (v.empty())
        {
          return BadValue("--out", v, "a folder name");
        }
        o.CompareDir = v;
        return {};
      },
      ForCompare },
    { "--methods", true,
      [](Options& o, const std::string& v) -> std::string {
        std::vector<std::string> names;
        if (!SplitList(v, names))
        {
          return BadValue("--methods", v,
            ("comma-separated method names (" + MethodNames() + ")").c_str());
        }
        std::vector<int> methods;
        for (const auto& name : names)
        {
          int method = 0;
          if (!ParseMethod(name, method))
          {
            return "--methods: unknown method '" + name + "' (methods: " + MethodNames() + ")";
          }
          if (std::find(methods.begin(), methods.end(), method) != methods.end())
          {
            return "--methods: '" + name + "' is given twice";
          }
          methods.push_back(method);
        }
        o.CompareMethods = methods;
        return {};
      },
      ForCompare },
    OnlyFor(ForCompare,
      WeightListOption("--diagonal-weights", ranges.DiagonalWeight, &Options::TradeoffWeights)),
    OnlyFor(ForCompare,
      WeightListOption("--shape-weights", ranges.ShapeWeight, &Options::ShapeTradeoffWeights)),
    OnlyFor(ForCompare,
      IntegerOption(
        "--tradeoff-max-sweeps", 0, INT_MAX, "an integer >= 0", &Options::TradeoffMaxSweeps)),
    { "--no-figures", false,
      [](Options& o, const std::string&) -> std::string {
        o.Figures = false;
        return {};
      },
      ForCompare },
  };
  return table;
}

// "meshes/plate.vtp" -> "plate-compare" (in the current folder, not next to the input).
std::string DefaultCompareDir(const std::string& inputPath)
{
  std::string name = vtksys::SystemTools::GetFilenameName(inputPath);
  const std::string ext = FileExtension(name);
  name = name.substr(0, name.size() - ext.size());
  return (name.empty() ? std::string("quadsmooth") : name) + "-compare";
}

const OptionSpec* FindOption(const std::string& name)
{
  for (const auto& spec : OptionTable())
  {
    if (name == spec.Name)
    {
      return &spec;
    }
  }
  return nullptr;
}

std::string CheckInputExtension(const Options& o)
{
  const std::string inExt = FileExtension(o.InputPath);
  if (!CanReadFormat(FormatFromExtension(inExt)))
  {
    return "input '" + o.InputPath + "' has " +
      (inExt.empty() ? std::string("no extension") : "unsupported extension '" + inExt + "'") +
      " (readable: " + ReadableExtensions + ")";
  }
  return {};
}

// compare takes INPUT only; its outputs go into --out DIR.
std::string CheckComparePaths(const Options& o, const std::vector<std::string>& positionals)
{
  if (positionals.empty())
  {
    return "compare: missing INPUT path" + HelpHint();
  }
  if (positionals.size() > 1)
  {
    return "compare: unexpected extra argument '" + positionals[1] +
      "': expected only INPUT (the results go into --out DIR)";
  }
  return CheckInputExtension(o);
}

// Checks that need both paths; the extension test lives here (not in the reader) so an
// unsupported format is a usage error reported before anything is read or smoothed.
std::string CheckPaths(const Options& o, const std::vector<std::string>& positionals)
{
  if (o.What == Command::Compare)
  {
    return CheckComparePaths(o, positionals);
  }
  if (positionals.empty())
  {
    return "missing INPUT and OUTPUT paths" + HelpHint();
  }
  if (positionals.size() == 1)
  {
    return "missing OUTPUT path after '" + positionals[0] + "'" + HelpHint();
  }
  if (positionals.size() > 2)
  {
    return "unexpected extra argument '" + positionals[2] + "': expected only INPUT and OUTPUT";
  }
  const std::string inputProblem = CheckInputExtension(o);
  if (!inputProblem.empty())
  {
    return inputProblem;
  }
  const std::string outExt = FileExtension(o.OutputPath);
  if (!CanWriteFormat(FormatFromExtension(outExt)))
  {
    return "output '" + o.OutputPath + "' has " +
      (outExt.empty() ? std::string("no extension") : "unsupported extension '" + outExt + "'") +
      " (writable: " + WritableExtensions + ")";
  }
  if (FormatFromExtension(outExt) == MeshFormat::GmshMsh &&
    FormatFromExtension(FileExtension(o.InputPath)) != MeshFormat::GmshMsh)
  {
    return "output '" + o.OutputPath + "' is a .msh, which is written back into the input's "
      ".msh structure: the input must be a .msh too";
  }
  if (o.MetricsPath && (*o.MetricsPath == o.OutputPath || *o.MetricsPath == o.InputPath))
  {
    return "--metrics file '" + *o.MetricsPath + "' must differ from INPUT and OUTPUT";
  }
  return {};
}

} // namespace

ParseResult ParseCommandLine(const std::vector<std::string>& args)
{
  ParseResult result;
  std::vector<std::string> positionals;
  std::string firstError;
  bool help = false;
  bool version = false;
  bool onlyPositionals = false;

  auto fail = [&firstError](const std::string& message) {
    // Keep the first problem: later ones are often consequences of it.
    if (firstError.empty())
    {
      firstError = message;
    }
  };

  std::size_t first = 0;
  if (!args.empty() && args[0] == "compare")
  {
    result.Opts.What = Command::Compare;
    first = 1;
  }
  for (std::size_t i = first; i < args.size(); ++i)
  {
    const std::string& arg = args[i];
    if (onlyPositionals || arg.size() < 2 || arg[0] != '-')
    {
      // "-" alone is a path too (and later fails the extension check with a clear message).
      positionals.push_back(arg);
      continue;
    }
    if (arg == "--")
    {
      onlyPositionals = true; // lets a path start with '-'
      continue;
    }
    if (arg == "--help" || arg == "-h")
    {
      help = true;
      continue;
    }
    if (arg == "--version")
    {
      version = true;
      continue;
    }

    std::string name = arg;
    std::optional<std::string> inlineValue;
    const std::size_t eq = arg.find('=');
    if (arg.compare(0, 2, "--") == 0 && eq != std::string::npos)
    {
      name = arg.substr(0, eq);
      inlineValue = arg.substr(eq + 1);
    }
    if (name == "-q")
    {
      name = "--quiet";
    }

    const OptionSpec* spec = FindOption(name);
    if (!spec)
    {
      fail("unknown option '" + name + "'" + HelpHint());
      continue;
    }
    if (!Accepts(*spec, result.Opts.What))
    {
      fail("option '" + name + "' " +
        (result.Opts.What == Command::Compare ? "does not apply to 'quadsmooth compare'"
                                              : "belongs to 'quadsmooth compare'") +
        HelpHint());
      // Its value, if any, is consumed below like any other so it is not taken as a path.
    }
    std::string value;
    if (spec->TakesValue)
    {
      if (inlineValue)
      {
        value = *inlineValue;
      }
      else if (i + 1 < args.size() && args[i + 1].compare(0, 2, "--") != 0)
      {
        // A following "--option" is not taken as a value: "--size-array --quiet" is far
        // more likely a forgotten value than an array called "--quiet".
        value = args[++i];
      }
      else
      {
        fail("option '" + name + "' needs a value");
        continue;
      }
    }
    else if (inlineValue)
    {
      fail("option '" + name + "' takes no value");
      continue;
    }
    const std::string problem = spec->Apply(result.Opts, value);
    if (!problem.empty())
    {
      fail(problem);
    }
  }

  // --help and --version win over any other mistake so they always work as a way out.
  if (help)
  {
    result.What = ParseResult::ShowHelp;
    return result;
  }
  if (version)
  {
    result.What = ParseResult::ShowVersion;
    return result;
  }
  if (positionals.size() >= 1)
  {
    result.Opts.InputPath = positionals[0];
  }
  if (positionals.size() >= 2)
  {
    result.Opts.OutputPath = positionals[1];
  }
  if (firstError.empty())
  {
    firstError = CheckPaths(result.Opts, positionals);
  }
  if (result.Opts.What == Command::Compare && result.Opts.CompareDir.empty())
  {
    result.Opts.CompareDir = DefaultCompareDir(result.Opts.InputPath);
  }
  if (!firstError.empty())
  {
    result.What = ParseResult::Error;
    result.ErrorMessage = firstError;
    return result;
  }
  result.What = ParseResult::Run;
  return result;
}

ParseResult ParseCommandLine(int argc, const char* const* argv)
{
  std::vector<std::string> args;
  for (int i = 1; i < argc; ++i)
  {
    args.emplace_back(argv[i] ? argv[i] : "");
  }
  return ParseCommandLine(args);
}

std::string UsageText()
{
  return R"(Usage: quadsmooth [options] INPUT OUTPUT
       quadsmooth compare [options] INPUT [--out DIR]

Smooths a quadrilateral mesh, planar or on a curved surface, with elastic springs
(vtkElasticQuadSmoother) and prints
the mesh quality before and after.

  INPUT                   .vtp or legacy .vtk poly data, a .vtu/.vtk unstructured grid
                          of quads, or a gmsh .msh (vertex and line cells pass through,
                          their points stay fixed)
  OUTPUT                  .vtp or legacy .vtk poly data, or a .msh from a .msh INPUT:
                          its nodes moved, all else kept (written atomically)

Options (before or after the paths; '--name=value' also works):
  --size-array NAME       point array with the desired element sizes, required when
                          given (default: "size" if the input has it, else the mesh's
                          own local size: mean side length, averaged over 2 rings)
  --fixed-array NAME      point array marking pinned vertices (non-zero = fixed)
  --method NAME           elastic (default: Blecua & Falco's springs), or a baseline:
                          laplacian, giuliani, giuliani-sarrate-huerta, product (the
                          last three are reconstructions: docs/method.md, "Smoothing
                          methods"; their comparison on the sample meshes: docs/results.md)
  --sweep MODE            colored-gauss-seidel (default, parallel), gauss-seidel
                          (sequential) or jacobi (parallel, many more sweeps)
  --max-sweeps N          sweep cap, an integer >= 0 (filter default 5000)
  --tolerance T           stop when every move is below T times the local size, >= 0
                          (filter default 1e-4; 0 sweeps to the cap or the quality stop)
  --quality-patience N    keep the best sweep by measured quality and stop once its
                          gain over the last N sweeps is at most 1 % of its gain so far;
                          0 = sweep to the tolerance (an integer >= 0, filter default 10)
  --threads N             worker threads, 0 = all cores (default)
  --relaxation W          fraction of each Newton step taken in a Jacobi sweep, 0.01..1
                          (filter default 0.5)
  --diagonal-weight M     diagonal spring weight m_d, 0..1e6 (filter default 0.5; from
                          about 1e4 on the diagonals outweigh the sides entirely)
  --side-stiffness-c C    c of the side stiffness 1 + exp(c(|1 - L/l| - d)), 0..100
                          (filter default 1, the paper's)
  --side-stiffness-d D    d of the same, the strain from which sides stiffen, 0..10
                          (filter default 0, the paper's)
  --no-diagonal-rescaling do not rescale ideal diagonals to the desired sizes
  --no-oscillation-damping
                          every vertex takes its full step, as in the paper (default:
                          damp vertices that swing back and forth; not in the paper)
  --distortion-bound B    no move may raise a quad's Oddy distortion above both the worst
                          around the moving vertex and B, >= 0 (filter default 2; not in
                          the paper)
  --no-untangling         leave inverted input cells to the smoothing (default: untangle
                          them first; not in the paper)
  --global-predictor      start the sweeps from the global predictor, a sparse solve of
                          linearised springs over the whole interior (default: from the
                          input; elastic method, planar meshes; not in the paper)
  --slide-boundary        boundary nodes slide along the input's boundary polyline instead
                          of staying fixed; corners sharper than --feature-angle (default
                          30 degrees), fixed points, gmsh's geometric points (the ends of
                          its curves) and one node of each closed loop without a corner
                          stay (default: boundary fixed; not in the paper)
  --feature-angle DEG     0..180: with --slide-boundary, the boundary turn that makes a
                          corner; on a surface mesh, the angle between two cells above
                          which their edge is a feature edge, whose points stay
  --shape-emphasis X      0..1 (default 0.5): one knob from size first (0: the paper's
                          stiffness p = 1, with the shape phase that raises no error) to
                          shape first (1: p 2, m_s 1, a shape phase that may raise the size
                          and growth errors to lower the worst distortion); it sets the
                          four options below unless they are given (not in the paper)
  --shape-weight M        m_s, added to m_d in the diagonal stiffness
                          (m_d + m_s) D^p + 1, 0..1e6 (default 0; not in the paper)
  --shape-exponent P      p of the diagonal stiffness, 1..4 (default 2; the paper's is 1)
  --shape-phase N         N sweeps of the final shape phase (0..1000): vertices of
                          quads with Oddy distortion above --shape-phase-threshold (>= 0,
                          default 0.5) move to lower it where no size or growth error
                          rises; it ends early once no vertex moves (default 20; 0 = off;
                          not in the paper)
  --preset paper          the paper's method as printed: the distortion bound, the
                          oscillation damping, the quality stop (sweeps to the tolerance),
                          the untangling stage, the global predictor and the shape phase
                          off, the diagonal
                          stiffness the paper's m_d D + 1 (--shape-exponent 1, no m_s),
                          whatever the options above say; every other option still
                          applies
  --metrics FILE.json     also write the before/after quality, sweeps, convergence and
                          smoothing time as JSON
  -q, --quiet             no progress or warning output
  -h, --help              show this help
      --version           show the version

compare runs every smoothing method on INPUT with the same options and writes into DIR
(default: INPUT's name + '-compare', in the current folder): table.md (one row per method,
the raw mesh first), metrics.json, raw.vtp and METHOD.vtp, tradeoff.csv (the elastic method
for each m_d value and each m_s value of the shape sweep) and, rendered by pvpython (under
xvfb-run when DISPLAY is unset), contact_sheet.png, METHOD.png and tradeoff.png (both sweeps
and every method in the plane p99 Oddy distortion against mean side size error, with the
Pareto front of all of them). It prints the table. Its own options:
  --out DIR               output folder (created if missing; files in it are replaced)
  --methods A,B,...       only these methods, in this order (default: all)
  --diagonal-weights LIST m_d values of the trade-off sweep, each 0..1e6, e.g. 0,0.5,2,
                          or 'none' (default 0,0.1,0.25,0.5,1,2,4)
  --shape-weights LIST    m_s values (each 0..1e6) of the shape sweep: the elastic method
                          with m_d 0, the shape term m_s D^p and 20 shape-phase sweeps (or
                          --shape-phase N), or 'none' (default 0.25,0.5,1,2)
  --tradeoff-max-sweeps N sweep cap of the trade-off runs only, an integer >= 0 (large m_d
                          settles slowly)
  --no-figures            skip the PNG figures (no pvpython needed)
The smoothing options above apply to every method (--diagonal-weight to the elastic row;
the sweep sets its own); --method and --metrics do not apply to compare.

Exit status: 0 success, 1 bad input or processing/writing error, 2 usage error (unknown
option, bad value, wrong number of paths, unsupported file extension).
)";
}

} // namespace quadsmooth
