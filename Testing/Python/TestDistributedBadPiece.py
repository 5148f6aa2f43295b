"""A distributed run where one rank's piece is bad (issue 15): `mpiexec -n 2 pvbatch --symmetric`
(every rank runs this script; plain pvbatch runs it on rank 0 only).

Each rank builds its own piece of one 8 x 4 quad strip (4 x 4 quads each, the seam column of
points shared, global point ids), as a reader of a partitioned file would hand them over, and
runs vtkElasticQuadSmoother on it with one piece per rank:
- good pieces: no error, and a perturbed point on the partition seam moves (each rank alone
  would have held it fixed as boundary), to the same place on both ranks;
- rank 1's piece with a pentagon: every rank reports the same error naming rank 1, no rank
  hangs, and every rank's output is empty (nothing half-smoothed);
- rank 0 holding the whole strip and rank 1 nothing: no error, both ranks share the sweeps
  (SweepRanks 2), rank 1's output is empty, and rank 0's points are those of the serial run
  (the filter alone on the whole strip) and of the good pieces bit for bit;
- rank 1's piece of triangles alone (its quads split), with a fixed-point array pinning one
  of its points: its sizes, pins and ids are read like any piece's, so every point is that of
  the serial run bit for bit and the pinned point stays;
- a grid cut by a slit (eqtest.make_slit_mesh) cut along the slit, the quads above on rank 0
  and those below on rank 1, so that the slit's two sides are on different ranks at the same
  coordinates: with global ids, the serial result bit for bit, the slit open; without them,
  every rank reports that the pieces have no global point ids and every output is empty.
"""
import sys

from vtkmodules.vtkCommonCore import (vtkDoubleArray, vtkIdList, vtkIdTypeArray, vtkIntArray,
                                      vtkPoints)
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkParallelCore import vtkMultiProcessController

import eqtest

controller = vtkMultiProcessController.GetGlobalController()
rank = controller.GetLocalProcessId()
ranks = controller.GetNumberOfProcesses()
checks = eqtest.Checks("TestDistributedBadPiece rank %d" % rank)
elasticquad = checks.attempt("import elasticquad", lambda: __import__("elasticquad"))
checks.check("two ranks", ranks == 2, ranks)

COLUMNS = 4 * ranks + 1  # points per row of the whole strip
SEAM = (4, 2)            # an interior point on the seam between rank 0 and rank 1


PINNED = (6, 2)           # an interior point in rank 1's half, pinned by the array "pins"


def piece(with_pentagon, first=None, last=None, triangles_from=None):
    """Columns first..last of points (default this rank's 5) and the quads between them, each
    quad from column `triangles_from` on split into two triangles; the seam point pulled off
    its place."""
    first = 4 * rank if first is None else first
    last = 4 * rank + 4 if last is None else last
    width = last - first + 1
    points = vtkPoints()
    ids = vtkIdTypeArray()
    ids.SetName("GlobalIds")
    size = vtkDoubleArray()
    size.SetName("size")
    pins = vtkIntArray()
    pins.SetName("pins")
    for j in range(5):
        for i in range(first, last + 1):
            x, y = float(i), float(j)
            if (i, j) == SEAM:
                x, y = x + 0.3, y + 0.2
            if (i, j) == PINNED:
                x, y = x - 0.25, y + 0.3
            points.InsertNextPoint(x, y, 0.0)
            ids.InsertNextValue(j * COLUMNS + i)
            size.InsertNextValue(1.0)
            pins.InsertNextValue(1 if (i, j) == PINNED else 0)
    cells = vtkCellArray()
    for j in range(4):
        for i in range(width - 1):
            a = j * width + i
            if triangles_from is not None and first + i >= triangles_from:
                cells.InsertNextCell(3, (a, a + 1, a + width + 1))
                cells.InsertNextCell(3, (a, a + width + 1, a + width))
            else:
                cells.InsertNextCell(4, (a, a + 1, a + width + 1, a + width))
    if with_pentagon:
        cells.InsertNextCell(5, (0, 1, 2, 7, 5))
    mesh = vtkPolyData()
    mesh.SetPoints(points)
    mesh.SetPolys(cells)
    mesh.GetPointData().SetGlobalIds(ids)
    mesh.GetPointData().AddArray(size)
    mesh.GetPointData().AddArray(pins)
    return mesh


def part(mesh, keep):
    """The cells of `mesh` for which keep(cell centre y) is true, with only the points they
    use (numbered anew) and those points' "size" and global ids."""
    used, cells = {}, vtkCellArray()
    points, size, ids = vtkPoints(), vtkDoubleArray(), vtkIdTypeArray()
    points.SetDataTypeToDouble()
    size.SetName("size")
    ids.SetName("GlobalIds")
    cell = vtkIdList()
    for c in range(mesh.GetNumberOfCells()):
        mesh.GetCellPoints(c, cell)
        corners = [cell.GetId(i) for i in range(cell.GetNumberOfIds())]
        if not keep(sum(mesh.GetPoint(v)[1] for v in corners) / len(corners)):
            continue
        for v in corners:
            if v not in used:
                used[v] = points.InsertNextPoint(mesh.GetPoint(v))
                size.InsertNextValue(mesh.GetPointData().GetArray("size").GetValue(v))
                ids.InsertNextValue(mesh.GetPointData().GetGlobalIds().GetValue(v))
        cells.InsertNextCell(len(corners), [used[v] for v in corners])
    result = vtkPolyData()
    result.SetPoints(points)
    result.SetPolys(cells)
    result.GetPointData().AddArray(size)
    result.GetPointData().SetGlobalIds(ids)
    return result


def same_points_by_id(label, output, serial):
    """Every point of `output` is the serial point of its global id, bit for bit."""
    ids_out = output.GetPointData().GetGlobalIds()
    ids_serial = serial.GetPointData().GetGlobalIds()
    where = {int(ids_serial.GetValue(v)): v for v in range(serial.GetNumberOfPoints())}
    different = [int(ids_out.GetValue(v)) for v in range(output.GetNumberOfPoints())
                 if output.GetPoint(v) != serial.GetPoint(where[int(ids_out.GetValue(v))])]
    checks.check("rank %d: %s: every point is the serial one bit for bit" % (rank, label),
                 output.GetNumberOfPoints() > 0 and not different,
                 "%d points, %d differ (ids %s)" % (output.GetNumberOfPoints(), len(different),
                                                   different[:5]))


def run(mesh, alone=False, fixed=None):
    """The filter on this rank's piece, one piece per rank (alone: a plain Update(), this
    rank by itself; `fixed`: the Fixed Points Array); (output, error messages)."""
    smoother = elasticquad.vtkElasticQuadSmoother()
    if fixed:
        smoother.SetInputArrayToProcess(1, 0, 0, 0, fixed)  # 0: point data
    return eqtest.smooth_piece(smoother, mesh, rank, ranks, alone)


good, errors = run(piece(with_pentagon=False))
checks.check("rank %d: good pieces give no error" % rank, not errors, errors)
seam_here = SEAM[1] * 5 + (SEAM[0] - 4 * rank)  # the seam point's index in this piece
x, y = good.GetPoint(seam_here)[:2] if good.GetNumberOfPoints() == 25 else (4.3, 2.2)
checks.check("rank %d: the seam point moved" % rank,
             abs(x - 4.3) > 1e-3 or abs(y - 2.2) > 1e-3, str((x, y)))
# Both ranks hold the seam point: they must agree on where it went.
mine = vtkDoubleArray()
mine.SetNumberOfTuples(2)
mine.SetValue(0, x)
mine.SetValue(1, y)
theirs = vtkDoubleArray()
theirs.SetNumberOfTuples(2)
if rank == 0:
    controller.Send(mine, 1, 71)
    controller.Receive(theirs, 1, 72)
else:
    controller.Receive(theirs, 0, 71)
    controller.Send(mine, 0, 72)
checks.check("rank %d: both ranks put the seam point at the same place" % rank,
             (theirs.GetValue(0), theirs.GetValue(1)) == (x, y),
             str(((x, y), (theirs.GetValue(0), theirs.GetValue(1)))))

bad, errors = run(piece(with_pentagon=(rank == 1)))
print("rank %d errors: %r" % (rank, errors))
checks.check("rank %d: the bad piece is reported" % rank, len(errors) >= 1, errors)
checks.check("rank %d: the error names rank 1 and the pentagon" % rank,
             any("rank 1: cell 16 is a polygon with 5 points" in e for e in errors), errors)
checks.check("rank %d: the output is empty" % rank,
             bad.GetNumberOfPoints() == 0 and bad.GetNumberOfCells() == 0,
             str((bad.GetNumberOfPoints(), bad.GetNumberOfCells())))

# The whole strip on rank 0, nothing on rank 1.
whole = piece(False, 0, COLUMNS - 1) if rank == 0 else vtkPolyData()
shared, errors = run(whole)
checks.check("rank %d: an empty piece gives no error" % rank, not errors, errors)
if rank == 0:
    serial, _ = run(piece(False, 0, COLUMNS - 1), alone=True)
    sweep_ranks = shared.GetFieldData().GetArray("SweepRanks")
    checks.check("rank 0: both ranks shared the sweeps",
                 sweep_ranks is not None and sweep_ranks.GetValue(0) == 2,
                 sweep_ranks.GetValue(0) if sweep_ranks is not None else None)
    checks.check("rank 0: the serial run shared nothing",
                 serial.GetFieldData().GetArray("SweepRanks").GetValue(0) == 1)
    different = [v for v in range(serial.GetNumberOfPoints())
                 if shared.GetPoint(v) != serial.GetPoint(v)]
    checks.check("rank 0: every point is the serial one bit for bit",
                 shared.GetNumberOfPoints() == serial.GetNumberOfPoints() and not different,
                 "%d points differ" % len(different))
    seam = SEAM[1] * COLUMNS + SEAM[0]
    checks.check("rank 0: the seam point is where the good pieces put it",
                 shared.GetPoint(seam)[:2] == (x, y), str((shared.GetPoint(seam)[:2], (x, y))))
else:
    checks.check("rank 1: the empty piece's output is empty", shared.GetNumberOfPoints() == 0,
                 shared.GetNumberOfPoints())

# Rank 1's piece is triangles alone; a point of it is pinned.
serial, errors = run(piece(False, 0, COLUMNS - 1, triangles_from=4), alone=True, fixed="pins")
checks.check("rank %d: the serial quad-and-triangle strip gives no error" % rank, not errors, errors)
mixed, errors = run(piece(False, triangles_from=4), fixed="pins")
checks.check("rank %d: a piece of triangles alone gives no error" % rank, not errors, errors)
same_points_by_id("triangles on rank 1", mixed, serial)
if rank == 1:
    given = piece(False, triangles_from=4)
    pinned = PINNED[1] * 5 + (PINNED[0] - 4)
    checks.check("rank 1: the pinned point of the triangles stayed",
                 mixed.GetNumberOfPoints() > pinned and
                 mixed.GetPoint(pinned) == given.GetPoint(pinned),
                 str(mixed.GetPoint(pinned)) if mixed.GetNumberOfPoints() > pinned else None)
    moved = [v for v in range(mixed.GetNumberOfPoints()) if v != pinned and
             mixed.GetPoint(v) != given.GetPoint(v)]
    checks.check("rank 1: the other points of the triangles moved", moved, moved)

# A slit cut along its length: its two sides on different ranks at the same coordinates.
slit, copies = eqtest.make_slit_mesh()
row = slit.GetPoint(copies[0])[1]
alone, errors = run(slit, alone=True)
checks.check("rank %d: the serial slit mesh gives no error" % rank, not errors, errors)
checks.check("rank %d: the serial run keeps the slit open" % rank,
             all(alone.GetPoint(c) == slit.GetPoint(c) for c in copies))
mine = part(slit, (lambda y: y > row) if rank == 0 else (lambda y: y < row))
cut, errors = run(mine)
checks.check("rank %d: the slit's pieces give no error" % rank, not errors, errors)
same_points_by_id("the slit cut along its length", cut, alone)
mine.GetPointData().SetGlobalIds(None)
cut, errors = run(mine)
checks.check("rank %d: the slit's pieces without global ids are refused, naming why" % rank,
             any("the pieces have no global point ids" in e for e in errors), errors)
checks.check("rank %d: ... and the output is empty" % rank, cut.GetNumberOfPoints() == 0,
             cut.GetNumberOfPoints())

controller.Barrier()
# pvbatch --symmetric finalises MPI when the script ends; sys.exit would skip that, which
# mpiexec reports as an abnormal end, so exit only on failure (non-zero either way).
if checks.summary():
    sys.exit(1)
