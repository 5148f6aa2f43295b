"""The filter on distributed data (issue 15), run as `mpiexec -n N pvbatch TestDistributed.py
DATA_DIR MESH...`, or as `pvpython TestDistributed.py --server PORT DATA_DIR MESH...` against
`mpiexec -n N pvserver --server-port=PORT` (run_pvserver_test.sh): each sample mesh, cut over the N ranks by RedistributeDataSet, must give
the serial result bit for bit, point by point, matched through an "Ids" point array added
before the cut, the point data's global ids, numbering the points backwards (the distributed
merge joins points by them alone, and must not take its order from them; GenerateIds would also make it the active scalars in place of the "size" array, and
both runs would then smooth to the mesh's own size). The mesh name "slit" is a grid cut by a
slit (eqtest.make_slit_mesh: two points at each place along it, which only the global ids
tell apart), made here; "feature_line" a grid with a feature curve of line cells from side to
side (eqtest.make_feature_line_mesh), which every cut crosses. Every way the data arrives is tried: the unstructured grid RedistributeDataSet
makes, its surface as a vtkPolyData, the surface with a layer of ghost cells, and a .pvtp
written in parallel and read back. The same mesh without global ids must be refused (empty
output, and under pvbatch the error naming the missing ids). With ELASTICQUAD_TEST_BOUNDARY_SLIDING=1 every run, serial
and distributed, has Boundary Sliding on. With ELASTICQUAD_TEST_QUAD_DOMINANT=1 each mesh first
has every fifth quad split into two triangles (a quad-dominant mesh, whose triangles' points
move too). With ELASTICQUAD_TEST_GLOBAL_PREDICTOR=1 every run has the Global Predictor on (rank 0
predicts the whole mesh before cutting it into the ranks' sub-meshes).
The serial reference is the wrapped filter alone in this process, on the file itself.
"""
import os
import shutil
import sys
import tempfile

from paraview import servermanager
from paraview.simple import (Connect, ExtractSurface, GhostCellsGenerator,
                             LoadPlugin, ProcessIdScalars,
                             RedistributeDataSet, SaveData, XMLPartitionedPolydataReader,
                             XMLPolyDataReader)
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING
from vtkmodules.vtkCommonCore import vtkIdList, vtkIdTypeArray
from vtkmodules.vtkCommonDataModel import vtkCellArray
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter

import eqtest

checks = eqtest.Checks("TestDistributed")
arguments = sys.argv[1:]
server = arguments[:1] == ["--server"]
if server:
    port, arguments = int(arguments[1]), arguments[2:]
    checks.attempt("connect to pvserver on port %d" % port, lambda: Connect("localhost", port))
    # Loaded on the server, the plugin's proxies reach the client too.
    checks.attempt("LoadPlugin on the server",
                   lambda: LoadPlugin(eqtest.plugin_path(), remote=True, ns=globals()))
else:
    checks.attempt("LoadPlugin", lambda: LoadPlugin(eqtest.plugin_path(), ns=globals()))
import elasticquad  # noqa: E402 - after the plugin, as in a user's script

ranks = servermanager.ActiveConnection.GetNumberOfDataPartitions()
print("ranks: %d" % ranks)
checks.check("more than one rank", ranks > 1, ranks)
data_dir, meshes = arguments[0], arguments[1:]
sliding = os.environ.get("ELASTICQUAD_TEST_BOUNDARY_SLIDING") == "1"
print("boundary sliding: %s" % ("on" if sliding else "off"))
quad_dominant = os.environ.get("ELASTICQUAD_TEST_QUAD_DOMINANT") == "1"
print("quad-dominant: %s" % ("yes" if quad_dominant else "no"))
predictor = os.environ.get("ELASTICQUAD_TEST_GLOBAL_PREDICTOR") == "1"
print("global predictor: %s" % ("on" if predictor else "off"))


def prepare_input(path, folder, split):
    """The mesh at `path` (or the slit mesh for "slit") with an "Ids" point array added as
    its global ids, and with `split` every fifth quad split along its diagonal from its first
    point, written to `folder`; returns the new path and the split quads' point ids."""
    if os.path.basename(path) in ("slit", "feature_line"):
        made = {"slit": lambda: eqtest.make_slit_mesh()[0],
                "feature_line": eqtest.make_feature_line_mesh}
        mesh = made[os.path.basename(path)]()
        mesh.GetPointData().RemoveArray("GlobalIds")
        path += ".vtp"
    else:
        reader = vtkXMLPolyDataReader()
        reader.SetFileName(path)
        reader.Update()
        mesh = reader.GetOutput()
    ids = vtkIdTypeArray()
    ids.SetName("Ids")
    ids.SetNumberOfTuples(mesh.GetNumberOfPoints())
    for v in range(mesh.GetNumberOfPoints()):
        ids.SetValue(v, mesh.GetNumberOfPoints() - 1 - v)  # not the points' order: see compare
    mesh.GetPointData().SetGlobalIds(ids)
    corners = set()
    if split:
        polys = vtkCellArray()
        cell = vtkIdList()
        for c in range(mesh.GetNumberOfCells()):
            mesh.GetCellPoints(c, cell)
            quad = [cell.GetId(i) for i in range(cell.GetNumberOfIds())]
            if c % 5 == 0:
                for triangle in ((quad[0], quad[1], quad[2]), (quad[0], quad[2], quad[3])):
                    polys.InsertNextCell(3)
                    for v in triangle:
                        polys.InsertCellPoint(v)
                corners.update(quad)
            else:
                polys.InsertNextCell(4)
                for v in quad:
                    polys.InsertCellPoint(v)
        mesh.SetPolys(polys)
    prepared = os.path.join(folder, ("quad_dominant_" if split else "") + os.path.basename(path))
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(prepared)
    writer.SetInputData(mesh)
    writer.Write()
    # The same without global ids ("Ids" a plain array), which a distributed run must refuse.
    mesh.GetPointData().SetGlobalIds(None)
    mesh.GetPointData().AddArray(ids)
    writer.SetFileName(prepared.replace(".vtp", "_no_ids.vtp"))
    writer.Write()
    return prepared, corners


def refused_without_global_ids(label, path):
    """The mesh at `path`, without global point ids, cut over the ranks: the pieces cannot be
    joined (equal coordinates could be a seam or the two sides of a slit), so the smoother
    must refuse them, with an empty output, rather than join them by their coordinates."""
    errors = []

    @calldata_type(VTK_STRING)
    def on_error(_obj, _event, message):
        errors.append(message)

    surface = ExtractSurface(Input=RedistributeDataSet(Input=XMLPolyDataReader(FileName=[path])))
    smoother = ElasticQuadSmoother(Input=surface)  # noqa: F821 - from LoadPlugin
    # Under pvbatch the client-side object is rank 0's filter itself, which reports the error;
    # under pvserver there is none on the client.
    if not server:
        smoother.GetClientSideObject().AddObserver("ErrorEvent", on_error)
    smoother.UpdatePipeline()
    points = smoother.GetDataInformation().GetNumberOfPoints()
    checks.check("%s without global ids: refused, the output is empty" % label, points == 0,
                 "%d points" % points)
    if not server:
        checks.check("%s without global ids: the error says why" % label,
                     any("the pieces have no global point ids" in e for e in errors), errors)


def serial_result(path):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    smoother = elasticquad.vtkElasticQuadSmoother()
    smoother.SetController(None)  # this process alone
    smoother.SetBoundarySliding(sliding)
    smoother.SetGlobalPredictor(predictor)
    smoother.SetInputConnection(reader.GetOutputPort())
    smoother.Update()
    return reader.GetOutput(), smoother.GetOutput()


def summary_rows(mesh):
    """QualitySummary's two tuples, without SmoothingSeconds (a time, never equal)."""
    array = mesh.GetFieldData().GetArray(eqtest.FIELD_ARRAY)
    if array is None:
        return None
    compared = [c for c in range(array.GetNumberOfComponents())
                if array.GetComponentName(c) != "SmoothingSeconds"]
    return [[array.GetComponent(row, c) for c in compared] for row in (0, 1)]


def compare(label, original, serial, distributed):
    """Every point of `distributed` (seam points come once per rank holding them) against the
    serial point of the same id; seam points must have moved as in the serial run. A seam
    point is one that comes more than once (not one of several ProcessId values: with global
    ids GhostCellsGenerator gives a shared point its owner's point data on every rank)."""
    ids = distributed.GetPointData().GetArray("Ids")
    owner = distributed.GetPointData().GetArray("ProcessId")
    if not checks.check("%s: has Ids and ProcessId" % label, ids is not None and owner is not None):
        return
    ranks_seen = {int(owner.GetValue(i)) for i in range(owner.GetNumberOfTuples())}
    checks.check("%s: every rank smoothed a piece" % label, len(ranks_seen) == ranks,
                 sorted(ranks_seen))
    holders = {}
    different, worst = 0, 0.0
    for i in range(distributed.GetNumberOfPoints()):
        k = serial.GetNumberOfPoints() - 1 - int(ids.GetValue(i))  # the point's serial id
        holders[k] = holders.get(k, 0) + 1
        p, q = distributed.GetPoint(i), serial.GetPoint(k)
        if p != q:
            different += 1
            worst = max(worst, max(abs(a - b) for a, b in zip(p, q)))
    seen = len(holders)
    checks.check("%s: all %d points came back" % (label, serial.GetNumberOfPoints()),
                 seen == serial.GetNumberOfPoints(), seen)
    checks.check("%s: every point equals the serial one bit for bit" % label, different == 0,
                 "%d differ, by up to %g" % (different, worst))
    seam = [k for k, copies in holders.items() if copies > 1]
    moved = [k for k in seam if serial.GetPoint(k) != original.GetPoint(k)]
    print("%s: %d seam points, %d of them moved (as in the serial run)" %
          (label, len(seam), len(moved)))
    checks.check("%s: the seams are not frozen" % label, len(seam) > 0 and len(moved) > 0,
                 "%d seam points, %d moved" % (len(seam), len(moved)))
    checks.check("%s: QualitySummary is the serial one" % label,
                 summary_rows(distributed) == summary_rows(serial),
                 "%s vs %s" % (summary_rows(distributed), summary_rows(serial)))
    # Coloured Gauss-Seidel sweeps are shared by the ranks; sliding ones, and those of a mesh
    # on a curved surface (the planar frame's z-range tells), run on rank 0 alone.
    shared = distributed.GetFieldData().GetArray("SweepRanks")
    bounds = original.GetBounds()
    surface = bounds[4] != bounds[5]
    expected = 1 if sliding or surface else ranks
    checks.check("%s: the sweeps were shared by %d rank(s)" % (label, expected),
                 shared is not None and shared.GetValue(0) == expected,
                 shared.GetValue(0) if shared is not None else None)
    cells = distributed.GetCellData().GetArray("OddyDistortion")
    checks.check("%s: one OddyDistortion per cell" % label,
                 cells is not None and cells.GetNumberOfTuples() == distributed.GetNumberOfCells())


scratch = tempfile.mkdtemp(prefix="eq-distributed-")
try:
    for mesh in meshes:
        path, corners = prepare_input(os.path.join(data_dir, mesh), scratch, quad_dominant)
        mesh = os.path.basename(path)
        original, serial = serial_result(path)
        source = serial.GetFieldData().GetAbstractArray("SizeSource")
        checks.check("%s: sized by the file's size array" % mesh,
                     source is not None and source.GetValue(0) == "point array 'size'",
                     source.GetValue(0) if source is not None else None)
        if quad_dominant:
            inner = corners - set(eqtest.boundary_points(original))
            moved = [v for v in inner if original.GetPoint(v) != serial.GetPoint(v)]
            checks.check("%s: the triangles' interior points moved" % mesh,
                         len(moved) > len(inner) // 2, "%d of %d" % (len(moved), len(inner)))
        checks.check("%s: serial run smoothed it" % mesh,
                     serial.GetNumberOfPoints() == original.GetNumberOfPoints() and
                     summary_rows(serial) is not None)
        boundary = eqtest.boundary_points(original)
        slid = [v for v in boundary if original.GetPoint(v) != serial.GetPoint(v)]
        checks.check("%s: %s" % (mesh, "boundary points slid" if sliding else "boundary fixed"),
                     bool(slid) == sliding, "%d of %d boundary points moved" % (len(slid), len(boundary)))
        reader = XMLPolyDataReader(FileName=[path])
        cut = ProcessIdScalars(Input=RedistributeDataSet(Input=reader))
        surface = ExtractSurface(Input=cut)
        pvtp = os.path.join(scratch, mesh.replace(".vtp", ".pvtp"))
        SaveData(pvtp, proxy=surface)
        parallel_file = XMLPartitionedPolydataReader(FileName=[pvtp])
        # A ghost layer: each rank also holds copies of its neighbours' cells along the seams.
        ghosts = GhostCellsGenerator(Input=surface, BuildIfRequired=0, MinimumNumberOfGhosts=1)
        for label, source in (("%s as unstructured grid" % mesh, cut),
                              ("%s as polydata" % mesh, surface),
                              ("%s with a ghost layer" % mesh, ghosts),
                              ("%s from a .pvtp" % mesh, parallel_file)):
            # As Apply does in the GUI: the array defaults (Size Array "size", the serial
            # run's) come from the updated input's arrays.
            source.UpdatePipeline()
            smoother = ElasticQuadSmoother(  # noqa: F821 - from LoadPlugin
                Input=source, BoundarySliding=int(sliding), GlobalPredictor=int(predictor))
            smoother.UpdatePipeline()
            kind = smoother.GetDataInformation().GetDataClassName()
            expected = "vtkUnstructuredGrid" if source is cut else "vtkPolyData"
            checks.check("%s: the output is a %s" % (label, expected), kind == expected, kind)
            # Fetch gathers a vtkUnstructuredGrid from rank 0 only (ParaView 5.11): its
            # surface, which keeps the points, their arrays and the field data, comes whole.
            fetched = smoother if source is not cut else ExtractSurface(Input=smoother)
            result = checks.attempt("%s: smooth" % label, lambda: servermanager.Fetch(fetched))
            if result is not None:
                compare(label, original, serial, result)
        refused_without_global_ids(mesh, path.replace(".vtp", "_no_ids.vtp"))
finally:
    shutil.rmtree(scratch, ignore_errors=True)

status = checks.summary()
if status:
    # Only on failure: under mpiexec a sys.exit() skips MPI_Finalize, which mpiexec reports as
    # an error even for status 0.
    sys.exit(status)
