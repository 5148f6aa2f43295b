"""The largest time between two progress events of vtkElasticQuadSmoother (what bounds how
long ParaView's abort button waits), and how long Update() takes to end once an abort is set.

  build/bin/ElasticQuadWriteMesh 1e6 /tmp/mesh1e6.vtp
  pvpython scripts/benchmarks/progress_gaps.py /tmp/mesh1e6.vtp [THREADS] [SWEEPS]

The elasticquad package is taken from $BUILD_DIR (default build). ROBUSTNESS.md section 5
has the figures."""
import os
import sys
import time

sys.path.insert(0, os.path.join(os.environ.get("BUILD_DIR", "build"), "lib/python3/dist-packages"))
import elasticquad
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
reader = vtkXMLPolyDataReader(); reader.SetFileName(sys.argv[1]); reader.Update()
mesh = reader.GetOutput()
threads = int(sys.argv[2]) if len(sys.argv) > 2 else 2
sweeps = int(sys.argv[3]) if len(sys.argv) > 3 else 3

def run(abort_after=None):
    s = elasticquad.vtkElasticQuadSmoother()
    s.SetInputData(mesh); s.SetNumberOfThreads(threads); s.SetMaximumNumberOfSweeps(sweeps)
    stamps = []
    state = {"abort_at": None}
    def on_progress(obj, _event):
        now = time.monotonic(); stamps.append(now)
        if abort_after is not None and state["abort_at"] is None and now - start > abort_after:
            state["abort_at"] = now; obj.SetAbortExecute(1)
    s.AddObserver("ProgressEvent", on_progress)
    start = time.monotonic(); s.Update(); end = time.monotonic()
    times = [start] + stamps + [end]
    gaps = [b - a for a, b in zip(times, times[1:])]
    return end - start, len(stamps), max(gaps), state["abort_at"] and end - state["abort_at"], s.GetOutput().GetNumberOfPoints()

total, events, gap, _, n = run()
print("%d points, %d threads, %d sweeps: %.1f s, %d progress events, largest gap %.2f s" % (mesh.GetNumberOfPoints(), threads, sweeps, total, events, gap))
for after in (1.0, 4.0, 8.0):
    total, events, gap, latency, n = run(after)
    print("abort asked after %.0f s: Update returned %.2f s later (output %d points)" % (after, latency or -1, n))
