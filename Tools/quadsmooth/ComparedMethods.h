// The smoothing methods that `quadsmooth compare` runs: every method of the core, in its order
// (the elastic method first), each one row of the table named by its command-line spelling.
#ifndef quadsmooth_ComparedMethods_h
#define quadsmooth_ComparedMethods_h

#include "Solve/SmoothingMethod.h"

#include <vector>

namespace quadsmooth
{

/** Every ElasticQuad::SmoothingMethod, in the order of ElasticQuad::SmoothingMethodNames(). */
std::vector<ElasticQuad::SmoothingMethod> ComparedMethods();

} // namespace quadsmooth

#endif
