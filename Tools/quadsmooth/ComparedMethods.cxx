#include "ComparedMethods.h"

#include "vtkElasticQuadSmoother.h"

namespace quadsmooth
{

std::vector<int> ComparedMethods()
{
  // The filter names exactly its methods (nullptr past the last), so this list follows it
  // when a method is added.
  std::vector<int> methods;
  for (int method = 0; vtkElasticQuadSmoother::GetMethodName(method); ++method)
  {
    methods.push_back(method);
  }
  return methods;
}

} // namespace quadsmooth
