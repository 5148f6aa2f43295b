"""One timing of the filter under pvbatch on however many ranks mpiexec gave it (run by
scripts/benchmarks/distributed-benchmark.sh): MESH.vtp given global point ids by GenerateGlobalIds (how
the distributed merge joins the pieces) and cut over the ranks by RedistributeDataSet, then
the smoother with THREADS threads per rank and either a fixed number of sweeps SWEEPS (no
quality stop) or, with SWEEPS 0, the default run. Prints one line: ranks, threads, points,
sweeps, the filter's wall time on rank 0, the sweeps' own time (QualitySummary's
SmoothingSeconds: their difference is what reading, merging, exchanging and writing cost) and
how many ranks shared the sweeps."""
import sys
import time

from paraview import servermanager
from paraview.simple import GenerateGlobalIds, LoadPlugin, RedistributeDataSet, XMLPolyDataReader

plugin, mesh, sweeps, threads = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
LoadPlugin(plugin, ns=globals())
cut = RedistributeDataSet(Input=GenerateGlobalIds(Input=XMLPolyDataReader(FileName=[mesh])))
cut.UpdatePipeline()
smoother = ElasticQuadSmoother(Input=cut, NumberOfThreads=threads)  # noqa: F821
if sweeps > 0:
    # By their XML names: the Python names come from the labels.
    smoother.SetPropertyWithName("MaximumNumberOfSweeps", sweeps)
    smoother.SetPropertyWithName("QualityPatience", 0)
start = time.time()
smoother.UpdatePipeline()
wall = time.time() - start
# Components SmoothingSeconds (9) and Sweeps (7) of the output tuple, read on the client.
data = servermanager.Fetch(smoother)
summary = data.GetFieldData().GetArray("QualitySummary")
print("ranks=%d threads=%d points=%d sweeps=%d wall=%.3f sweeps_seconds=%.3f shared_by=%d" %
      (servermanager.ActiveConnection.GetNumberOfDataPartitions(), threads,
       smoother.GetDataInformation().GetNumberOfPoints(), int(summary.GetComponent(1, 7)), wall,
       summary.GetComponent(1, 9), data.GetFieldData().GetArray("SweepRanks").GetValue(0)))
