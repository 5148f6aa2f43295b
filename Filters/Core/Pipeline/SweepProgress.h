// The progress of a run as one number for a progress bar, from what SmoothMesh tells its
// observer after each sweep.
#ifndef ElasticQuad_SweepProgress_h
#define ElasticQuad_SweepProgress_h

#include "Solve/SmoothingSettings.h"
#include "Solve/Sweeps.h"

#include <functional>

namespace ElasticQuad
{
/// Told the share of the run done, in [0, 0.99] and never falling, after every sweep;
/// returning false aborts the run.
using ProgressObserver = std::function<bool(double progress)>;

/// SmoothMesh's observer for a run with `settings` that reports to `progress` (empty: none,
/// never aborts). The share is the largest of the share of the sweep cap used, how far the
/// largest move has come down on a log scale from the first sweep's towards the tolerance,
/// and how far the quality rule has come towards its plateau (the stop that ends a default
/// run); kept from falling, because the largest move itself does not fall monotonically.
SweepObserver ReportSweepProgress(const SmoothingSettings& settings, ProgressObserver progress);
} // namespace ElasticQuad

#endif
