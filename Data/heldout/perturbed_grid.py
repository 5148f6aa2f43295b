"""Write Data/heldout/perturbed_grid.vtp (issue 26's held-out mesh): a lightly perturbed
structured grid with a graded size field, the kind of mesh on which issue 18's measured setting
came out 1 % worse than the old default in p99 Oddy distortion.

A 48 x 32 grid on [0, L] x [0, 3]: the columns grow geometrically from 0.05 to about 0.19
(ratio 1.03 per column, a boundary-layer-like gradation), the rows are uniform; the size array
is that spacing's mean, a smooth function of x (the desired side length the grid would have
unperturbed, h(x) = sqrt(h_x(x) h_y)); every interior vertex is moved by up to 15 % of its
local spacing in each direction (seed 26). Deterministic: the same bytes on every run.
Run with pvpython: pvpython Data/heldout/perturbed_grid.py [OUT.vtp]"""
import math
import random
import sys

from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

NX, NY, RATIO, FIRST, HEIGHT, AMPLITUDE, SEED = 48, 32, 1.03, 0.05, 3.0, 0.15, 26


def main(path):
    widths = [FIRST * RATIO ** i for i in range(NX)]
    xs = [0.0]
    for w in widths:
        xs.append(xs[-1] + w)
    hy = HEIGHT / NY
    ys = [j * hy for j in range(NY + 1)]
    random_source = random.Random(SEED)
    points, size = vtkPoints(), vtkDoubleArray()
    size.SetName("size")
    for j, y in enumerate(ys):
        for i, x in enumerate(xs):
            # The local column width at this vertex: the mean of the columns on either side.
            left = widths[max(i - 1, 0)]
            right = widths[min(i, NX - 1)]
            hx = 0.5 * (left + right)
            px, py = x, y
            if 0 < i < NX and 0 < j < NY:
                px += AMPLITUDE * min(left, right) * (2.0 * random_source.random() - 1.0)
                py += AMPLITUDE * hy * (2.0 * random_source.random() - 1.0)
            points.InsertNextPoint(px, py, 0.0)
            size.InsertNextValue(math.sqrt(hx * hy))
    quads = vtkCellArray()
    for j in range(NY):
        for i in range(NX):
            a = j * (NX + 1) + i
            quads.InsertNextCell(4)
            for v in (a, a + 1, a + NX + 2, a + NX + 1):  # counter-clockwise
                quads.InsertCellPoint(v)
    mesh = vtkPolyData()
    mesh.SetPoints(points)
    mesh.SetPolys(quads)
    mesh.GetPointData().AddArray(size)
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(path)
    writer.SetInputData(mesh)
    writer.SetDataModeToAppended()
    writer.SetCompressorTypeToZLib()
    if not writer.Write():
        sys.exit("perturbed_grid: cannot write " + path)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "Data/heldout/perturbed_grid.vtp")
