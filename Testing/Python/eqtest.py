"""Shared bits of the Python tests: a small quad mesh and a check recorder.

Uses only vtkmodules, so it works in pvpython, pvbatch, the paraview GUI and
Debian's /usr/bin/python3 alike.
"""
import os
import sys
import tempfile

from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIdList, vtkIntArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData

# Spec of vtkElasticQuadSmoother's output (see vtkElasticQuadSmoother.h).
CELL_ARRAYS = ("OddyDistortion", "SideSizeError", "GrowthError")
FIELD_ARRAY = "QualitySummary"
SUMMARY_COMPONENTS = 12


def make_mesh(n=6):
    """n x n nodes, (n-1)^2 unit quads, one interior node pulled off its place.

    Point arrays: "fixed" (all 0) comes first on purpose, so a GUI default that
    merely picks the first array would select it instead of "size".
    """
    pts = vtkPoints()
    for j in range(n):
        for i in range(n):
            pts.InsertNextPoint(float(i), float(j), 0.0)
    k = 2 * n + 2  # node (2, 2): interior
    x, y, _ = pts.GetPoint(k)
    pts.SetPoint(k, x + 0.35, y + 0.25, 0.0)
    quads = vtkCellArray()
    for j in range(n - 1):
        for i in range(n - 1):
            a = j * n + i
            quads.InsertNextCell(4, (a, a + 1, a + n + 1, a + n))  # counter-clockwise
    mesh = vtkPolyData()
    mesh.SetPoints(pts)
    mesh.SetPolys(quads)
    fixed = vtkIntArray()
    fixed.SetName("fixed")
    size = vtkDoubleArray()
    size.SetName("size")
    for _ in range(n * n):
        fixed.InsertNextValue(0)
        size.InsertNextValue(1.0)
    mesh.GetPointData().AddArray(fixed)
    mesh.GetPointData().AddArray(size)
    return mesh, k


def boundary_points(mesh):
    """Ids of the points on edges that exactly one cell uses."""
    uses = {}
    polys = mesh.GetPolys()
    ids = vtkIdList()
    polys.InitTraversal()
    while polys.GetNextCell(ids):
        n = ids.GetNumberOfIds()
        for i in range(n):
            a, b = ids.GetId(i), ids.GetId((i + 1) % n)
            edge = (min(a, b), max(a, b))
            uses[edge] = uses.get(edge, 0) + 1
    return sorted({p for edge, count in uses.items() if count == 1 for p in edge})


def summary_value(mesh, row, component):
    """Component `component` (a name) of tuple `row` (0 input, 1 output) of QualitySummary."""
    array = mesh.GetFieldData().GetArray(FIELD_ARRAY)
    if array is None:
        return None
    for c in range(array.GetNumberOfComponents()):
        if array.GetComponentName(c) == component:
            return array.GetComponent(row, c)
    return None


def check_smoothed(checks, before, displaced, after):
    """Check that `after` is `before` (make_mesh()'s mesh, whose interior point `displaced`
    was pulled off its grid place) smoothed, not passed through: the same number of points,
    every boundary point where it was bit for bit, interior points moved, the displaced one
    back towards its place, and the mean Oddy distortion of QualitySummary lower after
    (tuple 1) than before (tuple 0)."""
    n = before.GetNumberOfPoints()
    if not checks.check("smoothed output has the input's %d points" % n,
                        after is not None and after.GetNumberOfPoints() == n,
                        after.GetNumberOfPoints() if after is not None else None):
        return
    boundary = set(boundary_points(before))
    fixed_moved = [v for v in boundary if before.GetPoint(v) != after.GetPoint(v)]
    checks.check("boundary points did not move", not fixed_moved, "moved: %s" % fixed_moved)
    interior = [v for v in range(n) if v not in boundary]
    moved = [v for v in interior if before.GetPoint(v) != after.GetPoint(v)]
    checks.check("interior points moved", moved, "none of %d moved" % len(interior))
    grid = (float(displaced % round(n ** 0.5)), float(displaced // round(n ** 0.5)))

    def off(point):
        return ((point[0] - grid[0]) ** 2 + (point[1] - grid[1]) ** 2) ** 0.5

    off_before, off_after = off(before.GetPoint(displaced)), off(after.GetPoint(displaced))
    checks.check("the displaced point moved back towards its place",
                 off_after < 0.9 * off_before,
                 "%.4g from it before, %.4g after" % (off_before, off_after))
    mean = [summary_value(after, row, "MeanOddyDistortion") for row in (0, 1)]
    checks.check("mean Oddy distortion improved (QualitySummary tuple 1 < tuple 0)",
                 None not in mean and mean[1] < mean[0], mean)


def make_slit_mesh(nx=12, ny=8, slit=(3, 9), row=4):
    """An nx x ny grid of unit quads cut by a slit along y = row from x = slit[0] to slit[1]:
    the slit's inner points (x strictly between its ends) are there twice, at the same
    coordinates, one for the quads above and one for those below, so the slit's two sides are
    boundary and stay where they are. Interior points are pulled off the grid (seeded), the
    point array "size" is 1 and the point data's global ids ("GlobalIds") number the points
    0..n-1 (the copies last): what tells the coincident points apart once the mesh is cut.
    Returns (mesh, the ids of the slit's copies)."""
    import random
    from vtkmodules.vtkCommonCore import vtkIdTypeArray

    rng = random.Random(5)
    pts = vtkPoints()
    pts.SetDataTypeToDouble()  # as the sample meshes: RedistributeDataSet makes float points double
    point_of = {}
    for j in range(ny + 1):
        for i in range(nx + 1):
            dx = dy = 0.0
            if 0 < i < nx and 0 < j < ny and j != row:
                dx, dy = rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2)
            point_of[(i, j)] = pts.InsertNextPoint(i + dx, j + dy, 0.0)
    upper = {}
    for i in range(slit[0] + 1, slit[1]):
        upper[i] = pts.InsertNextPoint(*pts.GetPoint(point_of[(i, row)]))
    quads = vtkCellArray()
    for j in range(ny):
        for i in range(nx):
            corners = [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)]
            ids = [upper[c[0]] if c[1] == row and j == row and c[0] in upper else point_of[c]
                   for c in corners]
            quads.InsertNextCell(4, ids)
    mesh = vtkPolyData()
    mesh.SetPoints(pts)
    mesh.SetPolys(quads)
    size = vtkDoubleArray()
    size.SetName("size")
    ids = vtkIdTypeArray()
    ids.SetName("GlobalIds")
    for v in range(pts.GetNumberOfPoints()):
        size.InsertNextValue(1.0)
        ids.InsertNextValue(v)
    mesh.GetPointData().AddArray(size)
    mesh.GetPointData().SetGlobalIds(ids)
    return mesh, sorted(upper.values())


def make_feature_line_mesh(nx=16, ny=10, row=5):
    """An nx x ny grid as make_slit_mesh makes it, without the slit, with a feature curve:
    line cells along y = row from one side to the other, which hold their points where they
    are (the filter pins the points of line cells). Cut over the ranks, the curve runs through
    every rank's piece."""
    from vtkmodules.vtkCommonDataModel import vtkCellArray as Cells

    mesh = make_slit_mesh(nx, ny, (0, 0), row)[0]
    lines = Cells()
    first = row * (nx + 1)
    for i in range(nx):
        lines.InsertNextCell(2, [first + i, first + i + 1])
    mesh.SetLines(lines)
    return mesh



def write_mesh(directory=None, active_scalars=None):
    """Write make_mesh() as .vtp and return its path; `active_scalars` names the point array
    to make the active scalars (as the sample meshes of Data/ have "size"), if any."""
    from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

    directory = directory or tempfile.mkdtemp(prefix="eqtest-")
    mesh = make_mesh()[0]
    if active_scalars:
        mesh.GetPointData().SetActiveScalars(active_scalars)
    path = os.path.join(directory, "grid6x6%s.vtp" % ("-" + active_scalars if active_scalars else ""))
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(path)
    writer.SetInputData(mesh)
    if writer.Write() != 1:
        raise RuntimeError("could not write " + path)
    return path


def smooth_piece(smoother, mesh, rank, ranks, alone=False):
    """Runs `smoother` (a fresh vtkElasticQuadSmoother) on this rank's `mesh`: one piece per
    rank, or (alone) a plain Update() on this rank by itself. Returns (the output data
    object, the error messages of the filter and its executive)."""
    from vtkmodules.util.misc import calldata_type
    from vtkmodules.util.vtkConstants import VTK_STRING

    errors = []

    @calldata_type(VTK_STRING)
    def on_error(_obj, _event, message):
        errors.append(message)

    smoother.AddObserver("ErrorEvent", on_error)
    smoother.GetExecutive().AddObserver("ErrorEvent", on_error)
    smoother.SetInputData(mesh)
    if alone:
        smoother.Update()
    else:
        smoother.UpdatePiece(rank, ranks, 0)
    return smoother.GetOutputDataObject(0), errors


def plugin_path():
    path = os.environ.get("ELASTICQUAD_PLUGIN", "")
    if not os.path.isfile(path):
        raise RuntimeError("ELASTICQUAD_PLUGIN does not name the plugin .so: %r" % path)
    return path


class Checks:
    """Run every check even after a failure, so one log shows all that is wrong."""

    def __init__(self, name):
        self.name = name
        self.failed = []

    def check(self, label, condition, detail=""):
        ok = bool(condition)
        print("%s: %s%s" % ("PASS" if ok else "FAIL", label, "" if ok else "  (%s)" % detail))
        sys.stdout.flush()
        if not ok:
            self.failed.append(label)
        return ok

    def attempt(self, label, func):
        """check() that `func()` runs without raising; returns its result or None."""
        try:
            result = func()
        except Exception as err:  # noqa: BLE001 - a test reports, never crashes
            self.check(label, False, "%s: %s" % (type(err).__name__, err))
            return None
        self.check(label, True)
        return result

    def summary(self):
        print("%s: %d failed: %s" % (self.name, len(self.failed), ", ".join(self.failed) or "-"))
        return 1 if self.failed else 0
