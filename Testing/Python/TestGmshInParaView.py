"""The plugin's gmsh reader and writer as a ParaView user meets them: OpenDataFile on a .msh
picks the gmsh Mesh Reader, the smoother applies to it without a size array, and SaveData
to a .msh writes the smoothed nodes back into the original file's structure.

Run by pvpython with ELASTICQUAD_PLUGIN and ELASTICQUAD_GMSH_MESH (a real gmsh MSH 4.1 file,
made by the gmsh.make_meshes fixture).
"""
import os
import sys
import tempfile

import eqtest
from paraview.simple import LoadPlugin, OpenDataFile, SaveData, servermanager

checks = eqtest.Checks("gmsh in ParaView")
checks.attempt("LoadPlugin", lambda: LoadPlugin(eqtest.plugin_path(), ns=globals()))
mesh_file = os.environ["ELASTICQUAD_GMSH_MESH"]
reader = checks.attempt("OpenDataFile(.msh)", lambda: OpenDataFile(mesh_file))
if reader is not None:
    checks.check("the .msh opens with the gmsh Mesh Reader",
                 reader.GetXMLName() == "GmshMeshReader", reader.GetXMLName())
    mesh = servermanager.Fetch(reader)
    checks.check("nodes read", mesh.GetNumberOfPoints() > 1000, str(mesh.GetNumberOfPoints()))
    checks.check("node tags read", mesh.GetPointData().GetArray("GmshNodeTag") is not None)
    smoother = checks.attempt("apply the smoother to the bare mesh",
                              lambda: ElasticQuadSmoother(Input=reader))  # noqa: F821
    if smoother is not None:
        smoothed = servermanager.Fetch(smoother)
        summary = smoothed.GetFieldData().GetArray("QualitySummary")
        checks.check("smoothed with the mesh's own size (not with a point array such as the "
                     "node tags)", summary is not None
                     and smoothed.GetPointData().GetArray("DesiredSize") is not None,
                     "SizeArray %s" % list(smoother.SizeArray))
        if summary is not None:
            checks.check("p99 Oddy improves", summary.GetComponent(1, 1) < summary.GetComponent(0, 1),
                         "%g -> %g" % (summary.GetComponent(0, 1), summary.GetComponent(1, 1)))
            checks.check("nothing inverted", summary.GetComponent(1, 6) == 0)
        out = os.path.join(tempfile.mkdtemp(prefix="eqtest-gmsh-"), "smoothed.msh")
        checks.attempt("SaveData(.msh)", lambda: SaveData(out, proxy=smoother))
        checks.check("the .msh is written", os.path.isfile(out))
        if os.path.isfile(out):
            back = OpenDataFile(out)
            again = servermanager.Fetch(back)
            checks.check("same nodes and cells when read back",
                         again.GetNumberOfPoints() == mesh.GetNumberOfPoints()
                         and again.GetNumberOfCells() == mesh.GetNumberOfCells(),
                         "%d points, %d cells" % (again.GetNumberOfPoints(), again.GetNumberOfCells()))
            moved = sum(again.GetPoint(i) != mesh.GetPoint(i) for i in range(mesh.GetNumberOfPoints()))
            checks.check("the written nodes are the smoothed ones", moved > mesh.GetNumberOfPoints() // 2,
                         str(moved))
sys.exit(checks.summary())
