"""A sample surface as a .vtp with a size array: the quads of NAME.msh (read by quadsmooth, which
passes its points through with zero sweeps) and the point array "size": half the .geo's own
MathEval field (gmsh's subdivision into quads, Mesh.SubdivisionAlgorithm = 1, halves every
side of the recombined mesh), evaluated with numpy at every point (variables x, y, z).

    pvpython msh_to_vtp.py QUADSMOOTH NAME.msh NAME.geo NAME.vtp
"""
import re
import subprocess
import sys
import tempfile

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter

quadsmooth, msh, geo, out = sys.argv[1:5]
expression = re.search(r'Field\[1\]\.F = "([^"]+)"', open(geo).read()).group(1)
with tempfile.TemporaryDirectory() as tmp:
    passed = tmp + "/passed.vtp"
    subprocess.run([quadsmooth, msh, passed, "--max-sweeps", "0", "-q"], check=True)
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(passed)
    reader.Update()
    mesh = reader.GetOutput()
points = vtk_to_numpy(mesh.GetPoints().GetData()).astype(float)
connectivity = vtk_to_numpy(mesh.GetPolys().GetConnectivityArray()).reshape(-1, 4)
used = np.unique(connectivity)
renumber = np.full(len(points), -1, dtype=np.int64)
renumber[used] = np.arange(len(used))
x, y, z = points[used, 0], points[used, 1], points[used, 2]
size = 0.5 * eval(expression.replace("Sqrt", "np.sqrt").replace("^", "**"),
            {"np": np, "x": x, "y": y, "z": z}) * np.ones(len(used))
result = vtkPolyData()
p = vtkPoints()
p.SetData(numpy_to_vtk(points[used], deep=1))
result.SetPoints(p)
cells = vtkCellArray()
for quad in renumber[connectivity]:
    cells.InsertNextCell(4, [int(v) for v in quad])
result.SetPolys(cells)
array = numpy_to_vtk(size, deep=1)
array.SetName("size")
result.GetPointData().AddArray(array)
writer = vtkXMLPolyDataWriter()
writer.SetFileName(out)
writer.SetInputData(result)
writer.SetDataModeToAppended()
writer.SetCompressorTypeToZLib()
writer.Write()
