"""Writes an n x n quad sheet over [0, 1]^2, interior points moved by up to 0.3 of a cell
(seeded), either flat (z = 0) or bent onto z = 0.3 sin(2 pi x / 2) cos(1.5 y): the same
vertices and cells, so a planar and a surface sweep of the same size can be timed.

    pvpython scripts/benchmarks/surface_sheet.py N flat|bent OUT.vtp
"""
import math
import random
import sys

from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

n, shape, out = int(sys.argv[1]), sys.argv[2], sys.argv[3]
random.seed(7)
points = vtkPoints()
points.SetDataTypeToDouble()
for j in range(n + 1):
    for i in range(n + 1):
        x, y = i / n, j / n
        if 0 < i < n and 0 < j < n:
            x += random.uniform(-0.3, 0.3) / n
            y += random.uniform(-0.3, 0.3) / n
        z = 0.3 * math.sin(2.0 * x) * math.cos(1.5 * y) if shape == "bent" else 0.0
        points.InsertNextPoint(x, y, z)
quads = vtkCellArray()
for j in range(n):
    for i in range(n):
        a = i + (n + 1) * j
        quads.InsertNextCell(4, [a, a + 1, a + n + 2, a + n + 1])
mesh = vtkPolyData()
mesh.SetPoints(points)
mesh.SetPolys(quads)
writer = vtkXMLPolyDataWriter()
writer.SetFileName(out)
writer.SetInputData(mesh)
writer.Write()
