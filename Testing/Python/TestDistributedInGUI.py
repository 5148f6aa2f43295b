"""The paraview GUI connected to `mpiexec -np 2 pvserver` (issue 15; run_pvserver_test.sh with
run_gui_test.sh as the client, `paraview --server-url=cs://localhost:PORT --script=THIS`):
the plugin loaded on the server, ELASTICQUAD_TEST_MESH read, given global point ids by
GenerateGlobalIds (how the distributed merge joins the pieces; the mesh has no slit, whose
coincident points GenerateGlobalIds would join) and cut over the ranks by
RedistributeDataSet, the smoother applied and shown in a render view as a GUI user would.
Both ranks must have shared the sweeps (SweepRanks 2), every point must come back, and the
QualitySummary (but its time) must be that of the serial run, the wrapped filter alone on the
file in the GUI's own Python. The GUI turns no Python error into an exit code, so the verdict
goes to the file ELASTICQUAD_MARKER ("OK" or "FAIL").
"""
import os

from paraview import servermanager
from paraview.simple import (ExtractSurface, GenerateGlobalIds, GetActiveViewOrCreate,
                             LoadPlugin, RedistributeDataSet, Render, Show, XMLPolyDataReader)
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

import eqtest

checks = eqtest.Checks("TestDistributedInGUI")
mesh_path = os.environ.get("ELASTICQUAD_TEST_MESH", "")


def summary_rows(mesh):
    """QualitySummary's two tuples without SmoothingSeconds (a time, never equal)."""
    array = mesh.GetFieldData().GetArray(eqtest.FIELD_ARRAY) if mesh is not None else None
    if array is None:
        return None
    kept = [c for c in range(array.GetNumberOfComponents())
            if array.GetComponentName(c) != "SmoothingSeconds"]
    return [[array.GetComponent(row, c) for c in kept] for row in (0, 1)]


def serial_run():
    import elasticquad
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(mesh_path)
    smoother = elasticquad.vtkElasticQuadSmoother()
    smoother.SetInputConnection(reader.GetOutputPort())
    smoother.Update()
    return reader.GetOutput(), smoother.GetOutput()


def distributed_run():
    LoadPlugin(eqtest.plugin_path(), remote=True, ns=globals())
    cut = RedistributeDataSet(
        Input=GenerateGlobalIds(Input=XMLPolyDataReader(FileName=[mesh_path])))
    # As Apply does in the GUI: the panel's array defaults (Size Array "size") come from the
    # updated input's arrays.
    cut.UpdatePipeline()
    smoother = ElasticQuadSmoother(Input=cut)  # noqa: F821 - from LoadPlugin
    view = GetActiveViewOrCreate("RenderView")
    Show(smoother, view)
    Render(view)
    return servermanager.Fetch(ExtractSurface(Input=smoother))


ranks = servermanager.ActiveConnection.GetNumberOfDataPartitions()
checks.check("connected to a server of 2 ranks", ranks == 2, ranks)
serial = checks.attempt("serial run", serial_run)
result = checks.attempt("apply the filter on the server", distributed_run)
if serial is not None and result is not None:
    original, smoothed = serial
    shared = result.GetFieldData().GetArray("SweepRanks")
    checks.check("the sweeps were shared by 2 ranks", shared is not None and shared.GetValue(0) == 2,
                 shared.GetValue(0) if shared is not None else None)
    # Seam points come once per rank holding them.
    checks.check("every point came back", result.GetNumberOfPoints() >= original.GetNumberOfPoints(),
                 "%d of %d" % (result.GetNumberOfPoints(), original.GetNumberOfPoints()))
    checks.check("the serial run smoothed the mesh",
                 summary_rows(smoothed) is not None and summary_rows(smoothed)[0] != summary_rows(smoothed)[1])
    checks.check("QualitySummary is the serial one", summary_rows(result) == summary_rows(smoothed),
                 "%s vs %s" % (summary_rows(result), summary_rows(smoothed)))

status = checks.summary()
marker = os.environ.get("ELASTICQUAD_MARKER")
if marker:
    with open(marker, "w") as out:
        out.write("FAIL" if status else "OK")
