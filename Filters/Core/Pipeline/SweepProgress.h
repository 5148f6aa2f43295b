// The progress of a run as one number for a progress bar, from what SmoothMesh tells its
// observer after each sweep.
#ifndef ElasticQuad_SweepProgress_h
#define ElasticQuad_SweepProgress_h

#include "Solve/SmoothingSettings.h"
#include "Base/Progress.h"
#include "Solve/Sweeps.h"

#include <functional>

namespace ElasticQuad
{
/// Told the share of the run done, in [0, 0.99] and never falling, after every sweep;
/// returning false aborts the run.
using ProgressObserver = std::function<bool(double progress)>;

/// The two ways SmoothMesh reports, both to one `progress` that never falls: after every
/// sweep (AfterSweep, SmoothMesh's observer) and inside the stages (InStages: every
/// VerticesPerReport vertices of a sweep, every untangling sweep, the shape phase; also the
/// steps of SmoothPieces before and after the sweeps). InStages raises the share only to the
/// share of the sweep cap done; elsewhere it repeats the last share, so the bar stays where it
/// is while the caller still hears often enough to abort within a fraction of a second.
struct RunProgress
{
  SweepObserver AfterSweep;
  StageProgress InStages; ///< empty without `progress`
};
RunProgress ReportRunProgress(const SmoothingSettings& settings, ProgressObserver progress);

/// SmoothMesh's observer for a run with `settings` that reports to `progress` (empty: none,
/// never aborts). The share is the largest of the share of the sweep cap used, how far the
/// largest move has come down on a log scale from the first sweep's towards the tolerance,
/// and how far the quality rule has come towards its plateau (the stop that ends a default
/// run); kept from falling, because the largest move itself does not fall monotonically.
SweepObserver ReportSweepProgress(const SmoothingSettings& settings, ProgressObserver progress);
} // namespace ElasticQuad

#endif
