// Progress and abort inside the long stages of a run. A stage that walks many vertices
// reports between blocks of them, on the thread that called it, so a caller can show progress
// and stop the run within a fraction of a second (the VTK filter's UpdateProgress and
// CheckAbort), not only between whole sweeps.
#ifndef ElasticQuad_Progress_h
#define ElasticQuad_Progress_h

#include "Base/ParallelFor.h"

#include <functional>

namespace ElasticQuad
{
/// The stages of a smoothing run, in the order they run.
enum class RunStage
{
  Merging,    ///< the pieces joined into one canonically numbered mesh
  Preparing,  ///< topology, plane, orientation, sizes, colouring
  Untangling, ///< the untangling stage (a tangled input only)
  Sweeps,     ///< the smoothing sweeps
  ShapePhase, ///< the final shape phase (when on)
  Measuring   ///< the quality of the result
};

/// "merging", "preparing", ...: the stage as a message names it.
const char* RunStageName(RunStage stage);

/// Told how far `stage` has come (0 to 1, a rough share where the stage's length is not known
/// ahead), always on the thread that called the stage and never from inside a ParallelFor.
/// Returning false asks the stage to stop as soon as it can; a stage that was stopped says so
/// in its result. An empty StageProgress is never called.
using StageProgress = std::function<bool(RunStage stage, double fraction)>;

/// How many vertices a stage handles between two reports.
inline constexpr Index VerticesPerReport = 1 << 15;

/// parallelFor over [0, n) in blocks of `block` items, `between(done)` after each block but
/// the last with the number of items done so far; stops after the block for which it returned
/// false and then returns false. Without `between`, one call over the whole range. The
/// blocks change only how the range is split, so for a body whose items are independent the
/// result is the same as one call's.
bool ParallelForInBlocks(Index n, Index block, const ParallelFor& parallelFor,
  const std::function<void(Index begin, Index end)>& body,
  const std::function<bool(Index done)>& between);
} // namespace ElasticQuad

#endif
