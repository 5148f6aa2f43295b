#include "FilterErrors.h"

namespace quadsmooth
{
namespace
{
bool StartsWith(const std::string& text, const std::string& start)
{
  return text.rfind(start, 0) == 0;
}

// The filter's "; the output is empty" says what its pipeline gets; the tool writes nothing.
std::string WithoutEmptyOutput(std::string text)
{
  const std::string tail = "; the output is empty";
  if (text.size() >= tail.size() && text.compare(text.size() - tail.size(), tail.size(), tail) == 0)
  {
    text.erase(text.size() - tail.size());
  }
  return text;
}
} // namespace

std::string DescribeFilterError(const std::string& filterError)
{
  if (StartsWith(filterError, "out of memory while "))
  {
    return "not enough memory: the smoother ran " + WithoutEmptyOutput(filterError) +
      "; it needs about 3 times the input mesh's memory beside the mesh (BENCHMARKS.md, "
      "\"Peak memory\"): free memory or run it on a machine with more";
  }
  if (StartsWith(filterError, "failed while "))
  {
    // Not the mesh's fault: a system resource ran short (threads: "Resource temporarily
    // unavailable") or the smoother has a bug.
    return "the smoother " + WithoutEmptyOutput(filterError) +
      " (not a fault of the mesh; unless memory or threads ran short, please report it with "
      "the input)";
  }
  return "the smoother rejected the mesh: " + filterError;
}

} // namespace quadsmooth
