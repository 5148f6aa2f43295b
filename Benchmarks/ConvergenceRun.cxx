#include "ConvergenceRun.h"

#include <algorithm>
#include <chrono>
#include <climits>
#include <cmath>

namespace ElasticQuadBenchmark
{
const std::vector<ConvergenceMode>& ConvergenceModes()
{
  static const std::vector<ConvergenceMode> modes = {
    { "Jacobi", ElasticQuad::SweepMode::Jacobi },
    { "GaussSeidel", ElasticQuad::SweepMode::GaussSeidel },
    { "ColoredGaussSeidel", ElasticQuad::SweepMode::ColoredGaussSeidel },
  };
  return modes;
}

void Extrapolate(const std::vector<double>& moves, double tolerance, double secondsPerSweep,
  ConvergenceReport& report)
{
  const int count = static_cast<int>(moves.size());
  if (count < 2)
  {
    report.ExtrapolatedSweeps = -1.0;
    report.ExtrapolatedSeconds = -1.0;
    return;
  }
  // The largest move is a max over vertices and jumps about; the last half of the run (at
  // most 50 sweeps) smooths that out.
  const int window = std::clamp(count / 2, 1, 50);
  const double last = moves[count - 1];
  const double first = moves[count - 1 - window];
  report.RatePerSweep = (first > 0.0 && last > 0.0) ? std::pow(last / first, 1.0 / window) : 0.0;
  if (report.RatePerSweep > 0.0 && report.RatePerSweep < 1.0)
  {
    const double remaining = std::log(tolerance / last) / std::log(report.RatePerSweep);
    report.ExtrapolatedSweeps = count + std::max(0.0, remaining);
    report.ExtrapolatedSeconds = report.ExtrapolatedSweeps * secondsPerSweep;
  }
  else
  {
    report.ExtrapolatedSweeps = -1.0;
    report.ExtrapolatedSeconds = -1.0;
  }
}

ConvergenceReport RunToEquilibrium(
  const BenchmarkCase& mesh, ElasticQuad::SweepMode mode, double budgetSeconds)
{
  ElasticQuad::SmoothingSettings settings;
  settings.Mode = mode;
  settings.MaximumSweeps = INT_MAX; // only the tolerance or the budget ends the run
  std::vector<ElasticQuad::Vector2> positions = mesh.Geometry.Positions;
  std::vector<double> moves;
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&start]() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  const ElasticQuad::SmoothingResult result = ElasticQuad::SmoothMesh(mesh.Topology,
    mesh.Geometry.Size, mesh.Movable, settings, SMPParallelFor(),
    [&](int sweep, double move, double) {
      moves.push_back(move);
      return elapsed() < budgetSeconds;
    },
    positions);
  ConvergenceReport report;
  report.Seconds = elapsed();
  report.Sweeps = result.Sweeps;
  report.Converged = result.Converged;
  report.LargestRelativeMove = result.LargestRelativeMove;
  if (!report.Converged)
  {
    Extrapolate(moves, settings.Tolerance, report.Seconds / std::max(1, report.Sweeps), report);
  }
  return report;
}
} // namespace ElasticQuadBenchmark
