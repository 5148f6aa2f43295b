"""One timing of the filter under pvbatch on however many ranks mpiexec gave it (run by
scripts/distributed-benchmark.sh): MESH.vtp cut over the ranks by RedistributeDataSet, then
the smoother with a fixed number of sweeps. Prints one line: ranks, points, the filter's wall
time on rank 0, and the sweeps' own time (QualitySummary's SmoothingSeconds): their difference
is what reading, merging, exchanging and writing cost."""
import sys
import time

from paraview import servermanager
from paraview.simple import LoadPlugin, RedistributeDataSet, XMLPolyDataReader

plugin, mesh, sweeps = sys.argv[1], sys.argv[2], int(sys.argv[3])
LoadPlugin(plugin, ns=globals())
cut = RedistributeDataSet(Input=XMLPolyDataReader(FileName=[mesh]))
cut.UpdatePipeline()
smoother = ElasticQuadSmoother(Input=cut, MaximumNumberOfSweeps=sweeps, QualityPatience=0)  # noqa: F821
start = time.time()
smoother.UpdatePipeline()
wall = time.time() - start
# The sweeps' time: component SmoothingSeconds (9) of the output tuple, read on the client.
data = servermanager.Fetch(smoother)
seconds = data.GetFieldData().GetArray("QualitySummary").GetComponent(1, 9)
print("ranks=%d points=%d wall=%.3f sweeps_seconds=%.3f" %
      (servermanager.ActiveConnection.GetNumberOfDataPartitions(),
       smoother.GetDataInformation().GetNumberOfPoints(), wall, seconds))
