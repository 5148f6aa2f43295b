#include "Solve/SweepMode.h"

#include <array>

namespace ElasticQuad
{
namespace
{
// The default first: the order messages list them in.
constexpr std::array<SweepMode, 3> AllModes = { SweepMode::ColoredGaussSeidel,
  SweepMode::GaussSeidel, SweepMode::Jacobi };
} // namespace

const char* SweepModeName(SweepMode mode)
{
  switch (mode)
  {
    case SweepMode::Jacobi:
      return "jacobi";
    case SweepMode::GaussSeidel:
      return "gauss-seidel";
    case SweepMode::ColoredGaussSeidel:
      return "colored-gauss-seidel";
  }
  return "unknown";
}

bool ParseSweepMode(const std::string& name, SweepMode& mode)
{
  for (const SweepMode candidate : AllModes)
  {
    if (name == SweepModeName(candidate))
    {
      mode = candidate;
      return true;
    }
  }
  return false;
}

std::string SweepModeNames()
{
  std::string names;
  for (std::size_t i = 0; i < AllModes.size(); ++i)
  {
    names += i == 0 ? "" : (i + 1 == AllModes.size() ? " or " : ", ");
    names += std::string("'") + SweepModeName(AllModes[i]) + "'";
  }
  return names;
}
} // namespace ElasticQuad
