// Formatting of the smoother's "QualitySummary" as a terminal table and as JSON.
//
// Works on a plain copy of the array (names + two tuples) rather than on vtkDataArray so it
// can be unit tested without running the smoother and so the tool's presentation does not
// depend on how the filter stores the numbers. The JSON is VTK's vendored nlohmann json.
#ifndef quadsmooth_QualityReport_h
#define quadsmooth_QualityReport_h

#include "vtk_nlohmannjson.h"
#include VTK_NLOHMANN_JSON(json.hpp)

#include <string>
#include <utility>
#include <vector>

namespace quadsmooth
{

/** JSON values and documents: ParaView's vendored nlohmann json, keys in insertion order. */
using Json = nlohmann::ordered_json;

/** Copy of the "QualitySummary" field array: tuple 0 = input mesh, tuple 1 = output mesh. */
struct QualitySummary
{
  bool Present = false; // false if the filter produced no (usable) array
  std::vector<std::string> Names;
  std::vector<double> Input;
  std::vector<double> Output;

  /** Index of a component by name, -1 if absent. */
  int Find(const std::string& name) const;
};

/** The component names, in order: vtkElasticQuadSmoother::GetQualitySummaryComponentName(). */
const std::vector<std::string>& DocumentedComponentNames();

/**
 * Components that describe the run rather than a mesh (Sweeps, Converged, SmoothingSeconds):
 * 0 in the input tuple, so the table shows '-' there and the JSON lifts them to top level.
 */
bool IsBookkeepingComponent(const std::string& name);

/** Extra facts for the JSON besides the summary. */
struct MetricsContext
{
  Json Settings = Json::object(); // setting name -> value, in the order they are listed
  std::string InputPath;
  std::string OutputPath;
  double WallSeconds = 0; // measured around the filter's update; used if the summary lacks it
  std::string Version;
};

/**
 * The before/after table: one row per component, columns input/output; the two fractions
 * as percentages, growth errors in degrees, counts as integers, Converged as yes/no.
 */
std::string FormatQualityTable(const QualitySummary& summary);

/**
 * One value of the named component as the table shows it: fractions as percentages, growth
 * errors in degrees, counts as integers, Converged as yes/no, NaN as "n/a".
 */
std::string FormatComponentValue(const std::string& name, double value);

/** The value of a component in tuple (Input or Output), NaN if absent. */
double ComponentValue(
  const QualitySummary& summary, const std::vector<double>& tuple, const std::string& name);

/**
 * {"input": {...}, "output": {...}, "sweeps": N, "converged": bool, "seconds": s,
 *  "wall_seconds": s, "settings": {...}, "files": {...}, "version": "..."}
 * Non-finite numbers become null so the result is always valid JSON.
 */
Json MetricsJson(const QualitySummary& summary, const MetricsContext& context);

/** MetricsJson() as the text of the --metrics file (indented by 2, ending in a newline). */
std::string FormatMetricsJson(const QualitySummary& summary, const MetricsContext& context);

/**
 * A double as a JSON value: null if not finite (JSON has no NaN/Infinity), an integer if it
 * is one (37 stays "37", -0 becomes "0"), else the double (written to round-trip exactly).
 */
Json JsonNumber(double value);

/** value on one line (JsonText) or indented by 2 with a final newline (JsonDocumentText);
 * bytes that are not UTF-8 (a path can hold any) become U+FFFD instead of throwing. */
std::string JsonText(const Json& value);
std::string JsonDocumentText(const Json& value);

} // namespace quadsmooth

#endif
