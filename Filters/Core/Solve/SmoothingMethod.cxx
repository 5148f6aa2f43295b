#include "Solve/SmoothingMethod.h"

namespace ElasticQuad
{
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

} // namespace ElasticQuad
