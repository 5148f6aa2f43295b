// The core knows nothing of threads: the caller passes a ParallelFor (vtkSMPTools in the VTK
// filter, a plain loop in tests).
#ifndef ElasticQuad_ParallelFor_h
#define ElasticQuad_ParallelFor_h

#include "Base/Geometry.h"

#include <functional>

namespace ElasticQuad
{
/// Runs body(begin, end) over sub-ranges that together cover [0, n), possibly in parallel.
using ParallelFor =
  std::function<void(Index n, const std::function<void(Index begin, Index end)>& body)>;

/// A ParallelFor that runs the whole range on the calling thread.
void SerialFor(Index n, const std::function<void(Index begin, Index end)>& body);

} // namespace ElasticQuad

#endif
