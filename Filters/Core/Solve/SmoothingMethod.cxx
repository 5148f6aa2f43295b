#include "Solve/SmoothingMethod.h"

#include <array>

namespace ElasticQuad
{
namespace
{
constexpr std::array<SmoothingMethod, 5> AllMethods = { SmoothingMethod::Elastic,
  SmoothingMethod::Laplacian, SmoothingMethod::Giuliani, SmoothingMethod::GiulianiSarrateHuerta,
  SmoothingMethod::Product };
} // namespace

const char* SmoothingMethodName(SmoothingMethod method)
{
  switch (method)
  {
    case SmoothingMethod::Elastic:
      return "elastic";
    case SmoothingMethod::Laplacian:
      return "laplacian";
    case SmoothingMethod::Giuliani:
      return "giuliani";
    case SmoothingMethod::GiulianiSarrateHuerta:
      return "giuliani-sarrate-huerta";
    case SmoothingMethod::Product:
      return "product";
  }
  return "unknown";
}

bool ParseSmoothingMethod(const std::string& name, SmoothingMethod& method)
{
  for (const SmoothingMethod candidate : AllMethods)
  {
    if (name == SmoothingMethodName(candidate))
    {
      method = candidate;
      return true;
    }
  }
  return false;
}

std::string SmoothingMethodNames()
{
  std::string names;
  for (const SmoothingMethod candidate : AllMethods)
  {
    names += (names.empty() ? "" : ", ");
    names += SmoothingMethodName(candidate);
  }
  return names;
}
} // namespace ElasticQuad
