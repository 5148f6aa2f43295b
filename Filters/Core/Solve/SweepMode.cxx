#include "Solve/SweepMode.h"

namespace ElasticQuad
{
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

} // namespace ElasticQuad
