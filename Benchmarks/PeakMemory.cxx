// Peak memory of vtkElasticQuadSmoother on one benchmark mesh, against the input mesh's own
// bytes (points + connectivity + offsets + size array). Usage: ElasticQuadPeakMemory SIZE
// (1e4, 1e5, 1e6 or 4e6). Prints one JSON object.
//
// The peak is the process's resident high-water mark (VmHWM) while the filter runs; it is
// reset (/proc/self/clear_refs, "5") once the input exists, so the generator's temporary
// arrays do not count. Before that reset the free heap is handed back to the system
// (malloc_trim): glibc otherwise keeps the pages the generator freed resident (14 MiB at 10^6
// vertices), which would count as memory the filter needs whether or not it used them. The
// filter runs 1 sweep on every core (default Colored Gauss-Seidel): what a run allocates is
// allocated before or during the first sweep and reused after it.
//
// Two baselines: the resident size with the libraries loaded ("cold"), and after the filter
// has run once on a 2,000-vertex mesh ("warm": its code pages, the thread pool's stacks and
// the worker threads' malloc arenas, about 2 MiB that a process pays once, not per mesh).
// The ratio against the warm one is the filter's memory per mesh; the cold one is what the
// first run in a fresh process costs.
#include "BenchmarkCases.h"

#include "vtkElasticQuadSmoother.h"

#include <vtkDataObject.h>
#include <vtkNew.h>
#include <vtkObject.h>

#include <malloc.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>

using namespace ElasticQuadBenchmark;

namespace
{
// A "VmRSS:" / "VmHWM:" line of /proc/self/status, in KiB.
long StatusKiB(const char* field)
{
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
  {
    if (line.rfind(field, 0) == 0)
    {
      return std::stol(line.substr(std::strlen(field)));
    }
  }
  return -1;
}

bool ResetPeak()
{
  std::ofstream clear("/proc/self/clear_refs");
  clear << "5";
  return static_cast<bool>(clear);
}

// A benchmark mesh as vtkPolyData; the generator's own arrays are gone on return.
vtkSmartPointer<vtkPolyData> MakeInput(ElasticQuad::Index vertices)
{
  GradedQuadMeshOptions options;
  options.TargetVertices = vertices;
  return ToPolyData(MakeGradedQuadMesh(options));
}

// Runs the filter with 1 sweep on `input` and returns VmHWM read while its output is alive.
long SmoothOnce(vtkPolyData* input)
{
  vtkNew<vtkElasticQuadSmoother> smoother;
  smoother->SetInputData(input);
  smoother->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "size");
  smoother->SetMaximumNumberOfSweeps(1);
  smoother->Update();
  return StatusKiB("VmHWM:");
}
} // namespace

int main(int argc, char** argv)
{
  if (argc != 2)
  {
    std::cerr << "usage: ElasticQuadPeakMemory 1e4|1e5|1e6|4e6\n";
    return 2;
  }
  const SizeName* chosen = nullptr;
  for (const SizeName& size : BenchmarkSizes())
  {
    chosen = (std::string(size.Name) == argv[1]) ? &size : chosen;
  }
  if (chosen == nullptr)
  {
    std::cerr << "ElasticQuadPeakMemory: error: unknown size " << argv[1] << "\n";
    return 2;
  }
  vtkObject::GlobalWarningDisplayOff();
  const long cold = StatusKiB("VmRSS:");
  SmoothOnce(MakeInput(2000)); // the warm-up run
  malloc_trim(0);
  const long baseline = StatusKiB("VmRSS:");
  const vtkSmartPointer<vtkPolyData> input = MakeInput(chosen->Vertices);
  malloc_trim(0);
  const long withInput = StatusKiB("VmRSS:");
  const bool reset = ResetPeak();
  const long peak = SmoothOnce(input);
  std::printf("{\"size\": \"%s\", \"vertices\": %lld, \"quads\": %lld, \"input_bytes\": %zu, "
              "\"rss_cold_kib\": %ld, \"rss_baseline_kib\": %ld, \"rss_with_input_kib\": %ld, "
              "\"peak_kib\": %ld, \"peak_reset\": %s}\n",
    chosen->Name, static_cast<long long>(input->GetNumberOfPoints()),
    static_cast<long long>(input->GetNumberOfCells()), InputMeshBytes(input), cold, baseline,
    withInput, peak, reset ? "true" : "false");
  return 0;
}
