#include "Pipeline/SweepProgress.h"

#include <algorithm>
#include <cmath>
#include <memory>

namespace ElasticQuad
{
SweepObserver ReportSweepProgress(const SmoothingSettings& settings, ProgressObserver progress)
{
  if (!progress)
  {
    return [](int, double, double) { return true; };
  }
  struct State
  {
    double FirstMove = 0.0;
    double Reported = 0.0;
  };
  // Shared, so that copies of the observer (std::function copies its target) see one run.
  auto state = std::make_shared<State>();
  const int maximumSweeps = std::max(1, settings.MaximumSweeps);
  const double tolerance = settings.Tolerance;
  return [state, maximumSweeps, tolerance, progress = std::move(progress)](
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
}
} // namespace ElasticQuad
