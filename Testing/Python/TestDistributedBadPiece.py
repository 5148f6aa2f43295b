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
  (the filter alone on the whole strip) and of the good pieces bit for bit.
"""
import sys

from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIdTypeArray, vtkPoints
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


def piece(with_pentagon, first=None, last=None):
    """Columns first..last of points (default this rank's 5) and the quads between them; the
    seam point pulled off its place."""
    first = 4 * rank if first is None else first
    last = 4 * rank + 4 if last is None else last
    width = last - first + 1
    points = vtkPoints()
    ids = vtkIdTypeArray()
    ids.SetName("GlobalIds")
    size = vtkDoubleArray()
    size.SetName("size")
    for j in range(5):
        for i in range(first, last + 1):
            x, y = float(i), float(j)
            if (i, j) == SEAM:
                x, y = x + 0.3, y + 0.2
            points.InsertNextPoint(x, y, 0.0)
            ids.InsertNextValue(j * COLUMNS + i)
            size.InsertNextValue(1.0)
    cells = vtkCellArray()
    for j in range(4):
        for i in range(width - 1):
            a = j * width + i
            cells.InsertNextCell(4, (a, a + 1, a + width + 1, a + width))
    if with_pentagon:
        cells.InsertNextCell(5, (0, 1, 2, 7, 5))
    mesh = vtkPolyData()
    mesh.SetPoints(points)
    mesh.SetPolys(cells)
    mesh.GetPointData().SetGlobalIds(ids)
    mesh.GetPointData().AddArray(size)
    return mesh


def run(mesh, alone=False):
    """The filter on this rank's piece, one piece per rank (alone: a plain Update(), this
    rank by itself); (output, error messages)."""
    errors = []

    @calldata_type(VTK_STRING)
    def on_error(_obj, _event, message):
        errors.append(message)

    smoother = elasticquad.vtkElasticQuadSmoother()
    smoother.AddObserver("ErrorEvent", on_error)
    smoother.GetExecutive().AddObserver("ErrorEvent", on_error)
    smoother.SetInputData(mesh)
    if alone:
        smoother.Update()
    else:
        smoother.UpdatePiece(rank, ranks, 0)
    return smoother.GetOutput(), errors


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

controller.Barrier()
# pvbatch --symmetric finalises MPI when the script ends; sys.exit would skip that, which
# mpiexec reports as an abnormal end, so exit only on failure (non-zero either way).
if checks.summary():
    sys.exit(1)
