// The smoothing methods that `quadsmooth compare` runs: every vtkElasticQuadSmoother::Methods
// value, in its order (the elastic method first), each one row of the table named by
// vtkElasticQuadSmoother::GetMethodName().
#ifndef quadsmooth_ComparedMethods_h
#define quadsmooth_ComparedMethods_h

#include <vector>

namespace quadsmooth
{

/** Every vtkElasticQuadSmoother::Methods value: 0, 1, ... while GetMethodName() names it. */
std::vector<int> ComparedMethods();

} // namespace quadsmooth

#endif
