#include "QualityReport.h"

#include "vtkElasticQuadSmoother.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace quadsmooth
{
namespace
{

enum class Unit
{
  Plain,    // a number
  Percent,  // a fraction shown as a percentage
  Degrees,  // already in degrees
  Count,    // an integer
  YesNo,    // 0/1 flag
  Seconds
};

// Units come from the documented meaning of each component; anything unknown (a component
// added to the filter later) is shown as a plain number rather than refused.
Unit UnitOf(const std::string& name)
{
  if (name == "MeanSideSizeError" || name == "SidesWithin10Percent")
  {
    return Unit::Percent;
  }
  if (name.find("GrowthError") != std::string::npos) // also the ...Structured ones
  {
    return Unit::Degrees;
  }
  if (name == "InvertedCells" || name == "Sweeps")
  {
    return Unit::Count;
  }
  if (name == "Converged")
  {
    return Unit::YesNo;
  }
  if (name == "SmoothingSeconds")
  {
    return Unit::Seconds;
  }
  return Unit::Plain;
}

std::string Printf(const char* format, double value)
{
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), format, value);
  return buffer;
}

std::string FormatValue(double v, Unit unit)
{
  if (!std::isfinite(v))
  {
    // NaN means "not defined for this mesh" (e.g. no interior vertex with four edges).
    return std::isnan(v) ? "n/a" : (v > 0 ? "inf" : "-inf");
  }
  switch (unit)
  {
    case Unit::Percent:
      return Printf("%.2f%%", 100.0 * v);
    case Unit::Degrees:
      return Printf("%.2f deg", v);
    case Unit::Count:
      return std::fabs(v) < 1e15 && v == std::floor(v) ? Printf("%.0f", v) : Printf("%.4g", v);
    case Unit::YesNo:
      return v != 0 ? "yes" : "no";
    case Unit::Seconds:
      return Printf("%.3f s", v);
    case Unit::Plain:
    default:
      return Printf("%.4g", v);
  }
}

std::string PadLeft(const std::string& s, std::size_t width)
{
  return s.size() >= width ? s : std::string(width - s.size(), ' ') + s;
}

std::string PadRight(const std::string& s, std::size_t width)
{
  return s.size() >= width ? s : s + std::string(width - s.size(), ' ');
}

double At(const std::vector<double>& values, std::size_t i)
{
  return i < values.size() ? values[i] : std::nan("");
}

Json QualityObject(const QualitySummary& summary, const std::vector<double>& tuple)
{
  Json object = Json::object();
  for (std::size_t i = 0; i < summary.Names.size(); ++i)
  {
    if (!IsBookkeepingComponent(summary.Names[i]))
    {
      object[summary.Names[i]] = JsonNumber(At(tuple, i));
    }
  }
  return object;
}

} // namespace

int QualitySummary::Find(const std::string& name) const
{
  const auto it = std::find(this->Names.begin(), this->Names.end(), name);
  return it == this->Names.end() ? -1 : static_cast<int>(it - this->Names.begin());
}

const std::vector<std::string>& DocumentedComponentNames()
{
  // The filter's one name table, read once.
  static const std::vector<std::string> names = []() {
    std::vector<std::string> all;
    for (int c = 0; c < vtkElasticQuadSmoother::GetQualitySummaryNumberOfComponents(); ++c)
    {
      all.emplace_back(vtkElasticQuadSmoother::GetQualitySummaryComponentName(c));
    }
    return all;
  }();
  return names;
}

bool IsBookkeepingComponent(const std::string& name)
{
  return name == "Sweeps" || name == "Converged" || name == "SmoothingSeconds";
}

std::string FormatComponentValue(const std::string& name, double value)
{
  return FormatValue(value, UnitOf(name));
}

double ComponentValue(
  const QualitySummary& summary, const std::vector<double>& tuple, const std::string& name)
{
  const int i = summary.Present ? summary.Find(name) : -1;
  return i < 0 ? std::nan("") : At(tuple, static_cast<std::size_t>(i));
}

std::string FormatQualityTable(const QualitySummary& summary)
{
  const std::string header = "Quality";
  std::size_t nameWidth = header.size();
  for (const auto& name : summary.Names)
  {
    nameWidth = std::max(nameWidth, name.size());
  }
  std::vector<std::pair<std::string, std::string>> cells;
  std::size_t valueWidth = 12;
  for (std::size_t i = 0; i < summary.Names.size(); ++i)
  {
    const Unit unit = UnitOf(summary.Names[i]);
    cells.emplace_back(IsBookkeepingComponent(summary.Names[i])
        ? std::string("-")
        : FormatValue(At(summary.Input, i), unit),
      FormatValue(At(summary.Output, i), unit));
    valueWidth = std::max({ valueWidth, cells.back().first.size() + 2, cells.back().second.size() + 2 });
  }

  std::ostringstream out;
  out << PadRight(header, nameWidth) << PadLeft("input", valueWidth) << PadLeft("output", valueWidth)
      << "\n";
  if (!summary.Present)
  {
    out << "(no QualitySummary in the smoother's output: nothing to compare)\n";
    return out.str();
  }
  for (std::size_t i = 0; i < summary.Names.size(); ++i)
  {
    out << PadRight(summary.Names[i], nameWidth) << PadLeft(cells[i].first, valueWidth)
        << PadLeft(cells[i].second, valueWidth) << "\n";
  }
  return out.str();
}

Json MetricsJson(const QualitySummary& summary, const MetricsContext& context)
{
  auto output = [&](const std::string& name) { return ComponentValue(summary, summary.Output, name); };
  const double sweeps = output("Sweeps");
  const double converged = output("Converged");
  double seconds = output("SmoothingSeconds");
  if (!std::isfinite(seconds))
  {
    seconds = context.WallSeconds; // placeholder filters may not time themselves
  }

  Json d = Json::object();
  d["input"] = summary.Present ? QualityObject(summary, summary.Input) : Json();
  d["output"] = summary.Present ? QualityObject(summary, summary.Output) : Json();
  d["sweeps"] = JsonNumber(sweeps);
  d["converged"] = std::isfinite(converged) ? Json(converged != 0) : Json();
  d["seconds"] = JsonNumber(seconds);
  d["wall_seconds"] = JsonNumber(context.WallSeconds);
  d["settings"] = context.Settings.is_object() ? context.Settings : Json::object();
  d["files"] = Json::object({ { "input", context.InputPath }, { "output", context.OutputPath } });
  d["version"] = context.Version;
  return d;
}

std::string FormatMetricsJson(const QualitySummary& summary, const MetricsContext& context)
{
  return JsonDocumentText(MetricsJson(summary, context));
}

Json JsonNumber(double value)
{
  if (!std::isfinite(value))
  {
    return Json(); // null
  }
  // Integers below 2^53 are exact as doubles; writing them without ".0" keeps counts counts.
  if (value == std::trunc(value) && std::fabs(value) < 9007199254740992.0)
  {
    return Json(static_cast<std::int64_t>(value));
  }
  return Json(value);
}

std::string JsonText(const Json& value)
{
  return value.dump(-1, ' ', false, Json::error_handler_t::replace);
}

std::string JsonDocumentText(const Json& value)
{
  return value.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

} // namespace quadsmooth
