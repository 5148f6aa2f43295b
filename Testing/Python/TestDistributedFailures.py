"""A rank that fails at any stage of a distributed run (issue 25): `mpiexec -n 2 pvbatch
--symmetric` (every rank runs this script).

Every rank builds its piece of one 8 x 4 quad strip (global point ids, as in
TestDistributedBadPiece.py) and runs vtkElasticQuadSmoother once per injected failure: the
filter's test hook (ELASTICQUAD_TEST_FAIL="R:<stage>", RankAgreement.h) throws on rank R at
that stage. For every stage, on rank 1 and on rank 0: every rank reports one error naming the
failed rank and the stage, the same words on both ranks, every output is empty, and no rank
waits for another (each run ends within seconds; ctest's timeout catches a hang). A run
without a failure then smooths as before, both ranks sharing the sweeps.

A multiblock input (blocks spread unevenly: two on rank 0, one on rank 1, and one block split
over both ranks) is refused on every rank with the advice to merge the blocks, no rank waits,
and the outputs are empty; the same multiblock smoothed by one process (no controller) gives
each block what the filter gives that block alone.
"""
import os
import sys
import time

from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIdTypeArray, vtkPoints, vtkUnsignedCharArray
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkMultiBlockDataSet, vtkPolyData
from vtkmodules.vtkParallelCore import vtkMultiProcessController

import eqtest

controller = vtkMultiProcessController.GetGlobalController()
rank = controller.GetLocalProcessId()
ranks = controller.GetNumberOfProcesses()
checks = eqtest.Checks("TestDistributedFailures rank %d" % rank)
elasticquad = checks.attempt("import elasticquad", lambda: __import__("elasticquad"))
checks.check("two ranks", ranks == 2, ranks)

COLUMNS = 4 * ranks + 1


def piece():
    """This rank's 5 columns of points and the 4 x 4 quads between them; the interior points
    pulled off their places, so the sweeps have work."""
    first = 4 * rank
    points = vtkPoints()
    ids = vtkIdTypeArray()
    ids.SetName("GlobalIds")
    size = vtkDoubleArray()
    size.SetName("size")
    for j in range(5):
        for i in range(first, first + 5):
            x, y = float(i), float(j)
            if 0 < i < COLUMNS - 1 and 0 < j < 4:
                x, y = x + 0.2 * ((i * 7 + j * 3) % 5 - 2) / 2, y + 0.15 * ((i * 3 + j) % 3 - 1)
            points.InsertNextPoint(x, y, 0.0)
            ids.InsertNextValue(j * COLUMNS + i)
            size.InsertNextValue(1.0)
    cells = vtkCellArray()
    for j in range(4):
        for i in range(4):
            a = j * 5 + i
            cells.InsertNextCell(4, (a, a + 1, a + 6, a + 5))
    mesh = vtkPolyData()
    mesh.SetPoints(points)
    mesh.SetPolys(cells)
    mesh.GetPointData().SetGlobalIds(ids)
    mesh.GetPointData().AddArray(size)
    return mesh


def run():
    """The filter on this rank's piece, one piece per rank: (output, error messages)."""
    return eqtest.smooth_piece(elasticquad.vtkElasticQuadSmoother(), piece(), rank, ranks)


def other_ranks_text(text):
    """The other rank's `text` (two ranks): each sends its own and receives the other's."""
    mine = vtkUnsignedCharArray()
    for c in text.encode():
        mine.InsertNextValue(c)
    theirs = vtkUnsignedCharArray()
    other = 1 - rank
    if rank == 0:
        controller.Send(mine, other, 81)
        controller.Receive(theirs, other, 82)
    else:
        controller.Receive(theirs, other, 81)
        controller.Send(mine, other, 82)
    return bytes(theirs.GetValue(i) for i in range(theirs.GetNumberOfTuples())).decode()


STAGES = {
    1: ["reading the input", "receiving the sweep job", "sweeping", "writing the output"],
    0: ["reading the input", "smoothing", "preparing the sub-meshes", "sweeping",
        "writing the output"],
}
for failing, stages in sorted(STAGES.items(), reverse=True):
    for stage in stages:
        os.environ["ELASTICQUAD_TEST_FAIL"] = "%d:%s" % (failing, stage)
        start = time.monotonic()
        output, errors = run()
        seconds = time.monotonic() - start
        what = "rank %d failing while %s" % (failing, stage)
        expected = "injected failure on rank %d while %s" % (failing, stage)
        checks.check("%s: rank %d reports it" % (what, rank),
                     len(errors) >= 1 and any(expected in e for e in errors), errors)
        checks.check("%s: rank %d's error names rank %d" % (what, rank, failing),
                     any(("rank %d" % failing) in e for e in errors), errors)
        checks.check("%s: rank %d's output is empty" % (what, rank),
                     output.GetNumberOfPoints() == 0 and output.GetNumberOfCells() == 0,
                     str((output.GetNumberOfPoints(), output.GetNumberOfCells())))
        checks.check("%s: rank %d ends within 20 s" % (what, rank), seconds < 20.0, seconds)
        first = next((e for e in errors if expected in e), "")
        # The filter's message starts with the class and object; compare from the verdict on.
        verdict = first[first.find("rank "):] if "rank " in first else first
        checks.check("%s: both ranks report the same words" % what,
                     other_ranks_text(verdict) == verdict, verdict)

os.environ.pop("ELASTICQUAD_TEST_FAIL", None)


def multiblock_run(blocks, alone=False):
    """The filter on a multiblock of `blocks` (None: an empty slot), by this rank alone
    without a controller if `alone`; (output, errors)."""
    data = vtkMultiBlockDataSet()
    data.SetNumberOfBlocks(len(blocks))
    for b, block in enumerate(blocks):
        if block is not None:
            data.SetBlock(b, block)
    smoother = elasticquad.vtkElasticQuadSmoother()
    if alone:
        smoother.SetController(None)
    return eqtest.smooth_piece(smoother, data, rank, ranks, alone)


def points_of(mesh):
    return [mesh.GetPoint(v) for v in range(mesh.GetNumberOfPoints())]


# Blocks 0 and 1 on rank 0, block 2 on rank 1, block 3 split over both (this rank's piece).
mine = [piece(), piece(), None, piece()] if rank == 0 else [None, None, piece(), piece()]
start = time.monotonic()
output, errors = multiblock_run(mine)
seconds = time.monotonic() - start
checks.check("rank %d: a distributed multiblock is refused" % rank,
             any("multiblock" in e and "merge the blocks first" in e for e in errors), errors)
checks.check("rank %d: the refused multiblock ends within 20 s" % rank, seconds < 20.0, seconds)
leaves = [output.GetBlock(b) for b in range(output.GetNumberOfBlocks())] if output else []
checks.check("rank %d: every block of the refused multiblock is empty" % rank,
             all(leaf is None or leaf.GetNumberOfPoints() == 0 for leaf in leaves),
             [leaf.GetNumberOfPoints() if leaf else None for leaf in leaves])

# One process, no controller: block by block, each as if alone.
alone_output, errors = multiblock_run([piece(), None, piece()], alone=True)
checks.check("rank %d: one process smooths a multiblock without an error" % rank, not errors,
             errors)
single = elasticquad.vtkElasticQuadSmoother()
single.SetController(None)
single.SetInputData(piece())
single.Update()
for b in (0, 2):
    block = alone_output.GetBlock(b)
    checks.check("rank %d: block %d is the filter's result for that block alone" % (rank, b),
                 block is not None and points_of(block) == points_of(single.GetOutput()),
                 block.GetNumberOfPoints() if block else None)
checks.check("rank %d: the blocks moved" % rank,
             points_of(single.GetOutput()) != points_of(piece()))
output, errors = run()
checks.check("rank %d: without a failure, no error" % rank, not errors, errors)
sweep_ranks = output.GetFieldData().GetArray("SweepRanks")
checks.check("rank %d: both ranks shared the sweeps" % rank,
             sweep_ranks is not None and sweep_ranks.GetValue(0) == 2,
             sweep_ranks.GetValue(0) if sweep_ranks is not None else None)

controller.Barrier()
if checks.summary():
    sys.exit(1)
