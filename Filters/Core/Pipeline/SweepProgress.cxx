#include "Pipeline/SweepProgress.h"

#include <algorithm>
#include <cmath>
#include <memory>

namespace ElasticQuad
{
RunProgress ReportRunProgress(const SmoothingSettings& settings, ProgressObserver progress)
{
  if (!progress)
  {
    return { [](int, double, double) { return true; }, StageProgress() };
  }
  struct State
  {
    double FirstMove = 0.0;
    double Reported = 0.0;
  };
  // Shared, so that copies of the observers (std::function copies its target) and both of
  // them see one run.
  auto state = std::make_shared<State>();
  const int maximumSweeps = std::max(1, settings.MaximumSweeps);
  const double tolerance = settings.Tolerance;
  RunProgress run;
  run.AfterSweep = [state, maximumSweeps, tolerance, progress](
                     int sweep, double move, double plateauProgress) {
    if (sweep == 1)
    {
      state->FirstMove = move;
    }
    double estimate = static_cast<double>(sweep) / maximumSweeps;
    if (state->FirstMove > tolerance && move > 0.0 && tolerance > 0.0)
    {
      estimate = std::max(estimate,
        std::log(state->FirstMove / move) / std::log(state->FirstMove / tolerance));
    }
    estimate = std::max(estimate, plateauProgress);
    state->Reported = std::max(state->Reported, std::clamp(estimate, 0.0, 0.99));
    return progress(state->Reported);
  };
  run.InStages = [state, progress](RunStage stage, double fraction) {
    if (stage == RunStage::Sweeps)
    {
      state->Reported = std::max(state->Reported, std::clamp(fraction, 0.0, 0.99));
    }
    return progress(state->Reported);
  };
  return run;
}

SweepObserver ReportSweepProgress(const SmoothingSettings& settings, ProgressObserver progress)
{
  return ReportRunProgress(settings, std::move(progress)).AfterSweep;
}
} // namespace ElasticQuad
