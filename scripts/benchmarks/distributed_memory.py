"""The smoother's own memory on every rank (run by scripts/benchmarks/distributed-memory.sh
under `mpiexec pvbatch --symmetric`, so every rank runs this script): MESH.vtp given global
point ids, cut over the ranks by RedistributeDataSet, then the smoother with 1 thread and
SWEEPS fixed sweeps. Around the filter's update each rank resets its resident high-water mark
(/proc/self/clear_refs) and reads it back after: one line per rank with the resident size
before the filter, the high-water mark during it and their difference (what the filter itself
needed at its peak, the input piece and ParaView excluded)."""
import sys
import time

from paraview.simple import GenerateGlobalIds, LoadPlugin, RedistributeDataSet, XMLPolyDataReader
from vtkmodules.vtkParallelCore import vtkMultiProcessController


def status_kb(field):
    for line in open("/proc/self/status"):
        if line.startswith(field + ":"):
            return int(line.split()[1])
    return -1


plugin, mesh, sweeps = sys.argv[1], sys.argv[2], int(sys.argv[3])
controller = vtkMultiProcessController.GetGlobalController()
rank, ranks = controller.GetLocalProcessId(), controller.GetNumberOfProcesses()
LoadPlugin(plugin, ns=globals())
cut = RedistributeDataSet(Input=GenerateGlobalIds(Input=XMLPolyDataReader(FileName=[mesh])))
cut.UpdatePipeline()
smoother = ElasticQuadSmoother(Input=cut, NumberOfThreads=1)  # noqa: F821
smoother.SetPropertyWithName("MaximumNumberOfSweeps", sweeps)
smoother.SetPropertyWithName("QualityPatience", 0)
# Under --symmetric no domain picks the arrays: the size array by name, no fixed-point mask.
smoother.SetPropertyWithName("SizeArray", ["POINTS", "size"])
smoother.SetPropertyWithName("FixedPointsArray", ["POINTS", "(none)"])
controller.Barrier()
before = status_kb("VmRSS")
with open("/proc/self/clear_refs", "w") as clear:
    clear.write("5")  # resets VmHWM to the current resident size
start = time.time()
smoother.UpdatePipeline()
wall = time.time() - start
peak = status_kb("VmHWM")
print("filter ranks=%d rank=%d rss_before_kb=%d hwm_kb=%d filter_peak_kb=%d wall=%.3f" %
      (ranks, rank, before, peak, peak - before, wall), flush=True)
controller.Barrier()
