"""docs/surfaces_drilled_block.png: a sample surface before and after (quadsmooth's defaults),
side by side, the quads coloured by their Oddy distortion (the smoother's OddyDistortion cell
array, 0 to 1.5) with their edges drawn.

    pvpython scripts/figures/surface_before_after.py BUILD_DIR Data/surfaces/drilled_block.msh OUT.png
"""
import os
import subprocess
import sys
import tempfile

from vtkmodules.vtkFiltersCore import vtkExtractEdges
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderWindow,
                                         vtkRenderer, vtkWindowToImageFilter)
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkCommonColor import vtkNamedColors  # noqa: F401 - registers colours
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 - the render window's backend
from vtkmodules.vtkRenderingCore import vtkColorTransferFunction

build, msh, png = sys.argv[1:4]
quadsmooth = os.path.join(build, "bin", "quadsmooth")
window = vtkRenderWindow()
window.SetOffScreenRendering(1)
window.SetSize(1200, 520)
lut = vtkColorTransferFunction()
lut.AddRGBPoint(0.0, 0.23, 0.30, 0.75)
lut.AddRGBPoint(0.75, 0.87, 0.87, 0.87)
lut.AddRGBPoint(1.5, 0.71, 0.02, 0.15)
with tempfile.TemporaryDirectory() as tmp:
    camera = None
    for k, sweeps in enumerate((["--max-sweeps", "0"], [])):
        out = os.path.join(tmp, "%d.vtp" % k)
        subprocess.run([quadsmooth, msh, out, "-q"] + sweeps, check=True, capture_output=True)
        reader = vtkXMLPolyDataReader()
        reader.SetFileName(out)
        reader.Update()
        mesh = reader.GetOutput()
        mesh.GetCellData().SetActiveScalars("OddyDistortion")
        mapper = vtkPolyDataMapper()
        mapper.SetInputData(mesh)
        mapper.SetScalarModeToUseCellData()
        mapper.SetLookupTable(lut)
        mapper.SetColorModeToMapScalars()
        actor = vtkActor()
        actor.SetMapper(mapper)
        actor.GetProperty().EdgeVisibilityOn()
        actor.GetProperty().SetEdgeColor(0.1, 0.1, 0.1)
        actor.GetProperty().SetLineWidth(0.6)
        renderer = vtkRenderer()
        renderer.SetViewport(0.5 * k, 0.0, 0.5 * (k + 1), 1.0)
        renderer.SetBackground(1.0, 1.0, 1.0)
        renderer.AddActor(actor)
        window.AddRenderer(renderer)
        if camera is None:
            renderer.ResetCamera()
            camera = renderer.GetActiveCamera()
            camera.Azimuth(-35)
            camera.Elevation(30)
            camera.Zoom(1.25)
        else:
            renderer.SetActiveCamera(camera)
    window.Render()
    image = vtkWindowToImageFilter()
    image.SetInput(window)
    image.Update()
    writer = vtkPNGWriter()
    writer.SetFileName(png)
    writer.SetInputConnection(image.GetOutputPort())
    writer.Write()
