// Command-line parsing for quadsmooth.
//
// Reads no file and runs no pipeline, so the parser can be unit tested on its own and a usage
// mistake is reported before any mesh is touched. The method and sweep names are the filter's
// (vtkElasticQuadSmoother::GetMethodName / GetSweepModeName), the options hold its values.
#ifndef quadsmooth_CommandLine_h
#define quadsmooth_CommandLine_h

#include "vtkElasticQuadSmoother.h" // Methods, SweepModes and their names

#include <optional>
#include <string>
#include <vector>

namespace quadsmooth
{

/** Process exit codes: scripts can tell "you called me wrong" from "your mesh is bad". */
enum ExitCode
{
  ExitSuccess = 0,
  ExitInputError = 1, // unreadable/invalid mesh, filter rejection, unwritable output
  ExitUsageError = 2  // bad option, value, argument count or unsupported file extension
};

/** Which job the command line asks for: smooth one mesh, or compare every method on one. */
enum class Command
{
  Smooth, // quadsmooth [options] INPUT OUTPUT
  Compare // quadsmooth compare [options] INPUT [--out DIR]
};

/** The m_d values of compare's trade-off sweep (m_d trades side size against distortion). */
inline std::vector<double> DefaultTradeoffWeights()
{
  return { 0.0, 0.1, 0.25, 0.5, 1.0, 2.0, 4.0 };
}

/** The m_s values of compare's shape sweep (the shape term with m_d 0 and the shape phase). */
inline std::vector<double> DefaultShapeTradeoffWeights()
{
  return { 0.25, 0.5, 1.0, 2.0 };
}

/** The shape phase's sweeps in compare's shape sweep, unless --shape-phase says otherwise. */
constexpr int ShapeTradeoffPhaseSweeps = 20;

/**
 * Everything the user asked for. Filter settings the user did not give stay empty so the
 * filter's own defaults apply (and the tool cannot drift out of sync with them).
 */
struct Options
{
  Command What = Command::Smooth;
  std::string InputPath;
  std::string OutputPath;
  std::string SizeArray = "size";
  /// --size-array given: that array is required. Otherwise the filter takes "size" if the
  /// input has it, else the mesh's own local size (a gmsh file has no size array).
  bool SizeArrayGiven = false;
  std::optional<std::string> FixedArray;
  std::optional<int> Method; // a vtkElasticQuadSmoother::Methods value
  std::optional<int> Sweep;  // a vtkElasticQuadSmoother::SweepModes value
  std::optional<int> MaxSweeps;
  std::optional<double> Tolerance;
  std::optional<int> QualityPatience;
  std::optional<int> Threads;
  std::optional<double> Relaxation;
  std::optional<double> DiagonalWeight;
  std::optional<double> SideStiffnessC; // c and d of eq. (8)
  std::optional<double> SideStiffnessD;
  std::optional<double> DistortionBound;
  std::optional<double> FeatureAngle;
  std::optional<double> ShapeEmphasis;
  std::optional<double> ShapeWeight;
  std::optional<double> ShapeExponent;
  std::optional<int> ShapePhaseSweeps;
  std::optional<double> ShapePhaseThreshold;
  /// --preset paper: the filter's PaperPreset (every addition not in the paper off).
  bool PaperPreset = false;
  bool NoDiagonalRescaling = false;
  bool NoOscillationDamping = false;
  bool NoUntangling = false;
  bool GlobalPredictor = false;
  bool SlideBoundary = false;
  std::optional<std::string> MetricsPath;
  bool Quiet = false;

  ///@{
  /** compare only: output folder, method subset, m_d and m_s values of the two sweeps. */
  std::string CompareDir; // default: INPUT's stem + "-compare" in the current folder
  std::optional<std::vector<int>> CompareMethods; // Methods values; default: all
  std::vector<double> TradeoffWeights = DefaultTradeoffWeights();
  std::vector<double> ShapeTradeoffWeights = DefaultShapeTradeoffWeights();
  std::optional<int> TradeoffMaxSweeps; // default: --max-sweeps / the filter's default
  bool Figures = true;
  ///@}
};

/** Outcome of parsing: run, print help/version, or fail with one message. */
struct ParseResult
{
  enum Action
  {
    Run,
    ShowHelp,
    ShowVersion,
    Error
  };
  Action What = Error;
  Options Opts;
  std::string ErrorMessage; // without the "quadsmooth: error: " prefix
};

/**
 * Parses argv[1..]. Options may come before, between or after the paths. A first argument
 * "compare" selects Command::Compare (one path, INPUT).
 */
ParseResult ParseCommandLine(const std::vector<std::string>& args);
ParseResult ParseCommandLine(int argc, const char* const* argv);

/** The --help text. */
std::string UsageText();

} // namespace quadsmooth

#endif
