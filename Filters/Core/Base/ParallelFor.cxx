#include "Base/ParallelFor.h"

namespace ElasticQuad
{
void SerialFor(Index n, const std::function<void(Index begin, Index end)>& body)
{
  if (n > 0)
  {
    body(0, n);
  }
}

} // namespace ElasticQuad
