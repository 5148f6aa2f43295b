#include "Base/Progress.h"

#include <algorithm>

namespace ElasticQuad
{
const char* RunStageName(RunStage stage)
{
  switch (stage)
  {
    case RunStage::Merging:
      return "merging";
    case RunStage::Preparing:
      return "preparing";
    case RunStage::Untangling:
      return "untangling";
    case RunStage::Sweeps:
      return "sweeping";
    case RunStage::ShapePhase:
      return "the shape phase";
    case RunStage::Measuring:
      return "measuring";
  }
  return "an unknown stage";
}

bool ParallelForInBlocks(Index n, Index block, const ParallelFor& parallelFor,
  const std::function<void(Index begin, Index end)>& body,
  const std::function<bool(Index done)>& between)
{
  if (!between || block <= 0 || n <= block)
  {
    parallelFor(n, body);
    return true;
  }
  for (Index begin = 0; begin < n; begin += block)
  {
    const Index count = std::min(block, n - begin);
    parallelFor(count, [&](Index from, Index to) { body(begin + from, begin + to); });
    if (begin + count < n && !between(begin + count))
    {
      return false;
    }
  }
  return true;
}
} // namespace ElasticQuad
