// Google Benchmark program: the elastic smoother's core (flat arrays) and VTK filter, and the
// VTK smoothers a user would otherwise reach for, on the same graded quad meshes in one run.
//
//   Sweep/<mode>/<size>/threads:<n>      one sweep of the core from the input mesh
//   Setup/<size>                          SmoothMesh with 0 sweeps (lists, colouring)
//   Converge/<mode>/<size>/threads:<n>    sweeps until equilibrium or the time budget
//   ElasticFilter/<size>/threads:<n>      vtkElasticQuadSmoother with 1 sweep (+ quality arrays)
//   VtkSmoothPolyData/<size>/its:<k>, VtkConstrainedSmoothing/<size>/its:<k>
//
// Environment: ELASTICQUAD_BENCH_REPETITIONS (default 3) for every timing but Converge, which
// runs once; ELASTICQUAD_BENCH_BUDGET_SECONDS overrides the per-size convergence budget.
// scripts/benchmarks/benchmark.sh runs one process per size and turns the JSON into BENCHMARKS.md.
#include "BenchmarkCases.h"
#include "ConvergenceRun.h"

#include "vtkElasticQuadSmoother.h"

#include <vtkConstrainedSmoothingFilter.h>
#include <vtkDataObject.h>
#include <vtkNew.h>
#include <vtkLogger.h>
#include <vtkObject.h>
#include <vtkSMPTools.h>
#include <vtkSmoothPolyDataFilter.h>

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <string>

using namespace ElasticQuadBenchmark;
using ElasticQuad::SweepMode;

namespace
{
int Repetitions()
{
  const char* text = std::getenv("ELASTICQUAD_BENCH_REPETITIONS");
  return (text != nullptr && std::atoi(text) > 0) ? std::atoi(text) : 3;
}

// Seconds a convergence run may take before it stops and extrapolates.
double ConvergenceBudget(const SizeName& size)
{
  const char* text = std::getenv("ELASTICQUAD_BENCH_BUDGET_SECONDS");
  if (text != nullptr && std::atof(text) > 0.0)
  {
    return std::atof(text);
  }
  return size.Vertices <= 10000 ? 120.0 : size.Vertices <= 100000 ? 60.0 : 40.0;
}

template <typename Function>
void WithThreads(int threads, Function&& function)
{
  vtkSMPTools::LocalScope(vtkSMPTools::Config{ threads, "STDThread", false }, function);
}

void SetVertexCounters(benchmark::State& state, const BenchmarkCase& mesh)
{
  state.counters["vertices"] = static_cast<double>(mesh.Geometry.Positions.size());
  state.counters["quads"] = static_cast<double>(mesh.Geometry.Quads.size());
}

void Sweep(benchmark::State& state, SizeName size, SweepMode mode, int threads, int sweeps)
{
  const BenchmarkCase& mesh = GetBenchmarkCase(size);
  ElasticQuad::SmoothingSettings settings;
  settings.Mode = mode;
  settings.MaximumSweeps = sweeps;
  const ElasticQuad::ParallelFor parallelFor = SMPParallelFor();
  std::vector<ElasticQuad::Vector2> positions;
  for (auto _ : state)
  {
    state.PauseTiming();
    positions = mesh.Geometry.Positions;
    state.ResumeTiming();
    WithThreads(threads, [&]() {
      ElasticQuad::SmoothMesh(mesh.Topology, mesh.Geometry.Size, mesh.Movable, settings,
        parallelFor, nullptr, positions);
    });
    benchmark::ClobberMemory();
  }
  SetVertexCounters(state, mesh);
}

void Converge(benchmark::State& state, SizeName size, ConvergenceMode mode, int threads)
{
  const BenchmarkCase& mesh = GetBenchmarkCase(size);
  ConvergenceReport report;
  for (auto _ : state)
  {
    WithThreads(threads, [&]() { report = RunToEquilibrium(mesh, mode.Mode, ConvergenceBudget(size)); });
  }
  SetVertexCounters(state, mesh);
  state.counters["sweeps"] = report.Sweeps;
  state.counters["converged"] = report.Converged ? 1.0 : 0.0;
  state.counters["seconds"] = report.Seconds;
  state.counters["budget_seconds"] = ConvergenceBudget(size);
  state.counters["largest_move"] = report.LargestRelativeMove;
  state.counters["rate_per_sweep"] = report.RatePerSweep;
  state.counters["extrapolated_sweeps"] = report.ExtrapolatedSweeps;
  state.counters["extrapolated_seconds"] = report.ExtrapolatedSeconds;
}

void ElasticFilter(benchmark::State& state, SizeName size, int threads)
{
  const BenchmarkCase& mesh = GetBenchmarkCase(size);
  for (auto _ : state)
  {
    vtkNew<vtkElasticQuadSmoother> smoother;
    smoother->SetInputData(mesh.PolyData);
    smoother->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "size");
    smoother->SetMaximumNumberOfSweeps(1);
    smoother->SetNumberOfThreads(threads);
    smoother->Update();
    benchmark::DoNotOptimize(smoother->GetOutput()->GetPoints());
  }
  SetVertexCounters(state, mesh);
}

template <typename Filter>
void VtkSmoother(benchmark::State& state, SizeName size, int iterations)
{
  const BenchmarkCase& mesh = GetBenchmarkCase(size);
  for (auto _ : state)
  {
    vtkNew<Filter> smoother;
    smoother->SetInputData(mesh.PolyData);
    smoother->SetNumberOfIterations(iterations);
    smoother->Update();
    benchmark::DoNotOptimize(smoother->GetOutput()->GetPoints());
  }
  SetVertexCounters(state, mesh);
  state.counters["iterations"] = iterations;
}

const char* ModeName(SweepMode mode)
{
  for (const ConvergenceMode& entry : ConvergenceModes())
  {
    if (entry.Mode == mode)
    {
      return entry.Name;
    }
  }
  return "?";
}

void RegisterAll()
{
  const int repetitions = Repetitions();
  auto once = [](benchmark::internal::Benchmark* b, int reps) {
    // Wall time is what counts; the process CPU time (every thread) is reported too: on a
    // loaded machine the 1-thread figures are then still the work itself, not the waiting.
    b->Iterations(1)->Repetitions(reps)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();
  };
  for (const SizeName& size : BenchmarkSizes())
  {
    const std::string at = std::string("/") + size.Name;
    once(benchmark::RegisterBenchmark(("Setup" + at).c_str(), Sweep, size,
           SweepMode::ColoredGaussSeidel, 1, 0),
      repetitions);
    for (const SweepMode mode : { SweepMode::Jacobi, SweepMode::GaussSeidel, SweepMode::ColoredGaussSeidel })
    {
      for (const int threads : ThreadCounts())
      {
        if (mode == SweepMode::GaussSeidel && threads > 1)
        {
          continue; // plain Gauss-Seidel is sequential by definition
        }
        const std::string name = std::string("Sweep/") + ModeName(mode) + at + "/threads:" + std::to_string(threads);
        once(benchmark::RegisterBenchmark(name.c_str(), Sweep, size, mode, threads, 1), repetitions);
      }
    }
    for (const int threads : ThreadCounts())
    {
      once(benchmark::RegisterBenchmark(
             ("ElasticFilter" + at + "/threads:" + std::to_string(threads)).c_str(), ElasticFilter,
             size, threads),
        repetitions);
    }
    for (const int iterations : { 20, 100 })
    {
      const std::string suffix = at + "/its:" + std::to_string(iterations);
      once(benchmark::RegisterBenchmark(("VtkSmoothPolyData" + suffix).c_str(),
             VtkSmoother<vtkSmoothPolyDataFilter>, size, iterations),
        repetitions);
      once(benchmark::RegisterBenchmark(("VtkConstrainedSmoothing" + suffix).c_str(),
             VtkSmoother<vtkConstrainedSmoothingFilter>, size, iterations),
        repetitions);
    }
    // Time to equilibrium on every core, once per mode: the table-driven part.
    const int allCores = ThreadCounts().back();
    for (const ConvergenceMode& mode : ConvergenceModes())
    {
      const std::string name = std::string("Converge/") + mode.Name + at + "/threads:" + std::to_string(allCores);
      once(benchmark::RegisterBenchmark(name.c_str(), Converge, size, mode, allCores), 1);
    }
  }
}
} // namespace

int main(int argc, char** argv)
{
  vtkObject::GlobalWarningDisplayOff(); // the 1-sweep filter runs warn "not converged"
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_WARNING); // vtkConstrainedSmoothing logs INFO
  RegisterAll();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv))
  {
    return 1;
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
