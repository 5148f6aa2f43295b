"""Load the ParaView plugin, build a pipeline with ElasticQuadSmoother, check it.

Run by pvpython, pvbatch (also under mpiexec) and the paraview GUI (--script).
Environment: ELASTICQUAD_PLUGIN = the plugin .so; PYTHONPATH holds this folder
and the build tree's `elasticquad` package.
In the GUI the exit code is not reported (a script error only reaches the
output window), so there ELASTICQUAD_MARKER names a file that receives "OK" or
"FAIL" and the driver (run_gui_test.sh) judges by it.
"""
import os
import re
import sys
import tempfile

from paraview.simple import LoadPlugin, OpenDataFile
from vtkmodules.vtkCommonDataModel import vtkDataObject
from vtkmodules.vtkCommonExecutionModel import vtkPolyDataAlgorithm

import eqtest

checks = eqtest.Checks("TestPlugin")
marker = os.environ.get("ELASTICQUAD_MARKER")

# ns must be a non-empty dict (simple.py ignores a falsy one): the constructor
# ElasticQuadSmoother() lands in this module's globals.
checks.attempt("LoadPlugin", lambda: LoadPlugin(eqtest.plugin_path(), ns=globals()))
checks.check("proxy ElasticQuadSmoother defined", "ElasticQuadSmoother" in globals(),
             "LoadPlugin did not add it")
# The wrapped class, to compare the proxy with the C++ API. Importing it also lets
# Python see vtkElasticQuadSmoother's own methods on the proxy's VTK object.
elasticquad = checks.attempt("import elasticquad", lambda: __import__("elasticquad"))

# pvbatch runs this script on rank 0 only, so under mpiexec one rank writes.
mesh_file = eqtest.write_mesh(tempfile.mkdtemp(prefix="eqtest-pv-"))
reader = OpenDataFile(mesh_file)
checks.check("reader for the mesh", reader is not None, mesh_file)
# Array domains (and so the SizeArray default) come from the input's data
# information: update the reader first, as Apply does in the GUI.
if reader is not None:
    reader.UpdatePipeline()

smoother = None
if "ElasticQuadSmoother" in globals() and reader is not None:
    smoother = checks.attempt("create filter", lambda: ElasticQuadSmoother(Input=reader))  # noqa: F821

if smoother is not None:
    checks.check("default SizeArray prefers 'size' over the first array",
                 list(smoother.SizeArray) == ["POINTS", "size"], list(smoother.SizeArray))
    checks.check("default FixedPointsArray is None",
                 list(smoother.FixedPointsArray)[-1] == "None", list(smoother.FixedPointsArray))

    # Every property once: name -> (value to set, getter, expected getter value).
    settings = {
        "SizeArray": (["POINTS", "size"], None, None),
        "FixedPointsArray": (["POINTS", "fixed"], None, None),
        "Method": ("Giuliani (Sarrate-Huerta)", "GetMethod", 3),
        "SweepMode": ("Gauss-Seidel", "GetSweepMode", 1),
        "RelaxationFactor": (0.75, "GetRelaxationFactor", 0.75),
        "MaximumNumberOfSweeps": (200, "GetMaximumNumberOfSweeps", 200),
        "ConvergenceTolerance": (1e-5, "GetConvergenceTolerance", 1e-5),
        "QualityPatience": (7, "GetQualityPatience", 7),
        "OscillationDamping": (0, "GetOscillationDamping", False),
        "Untangling": (0, "GetUntangling", False),
        "SideStiffnessC": (1.5, "GetSideStiffnessC", 1.5),
        "SideStiffnessD": (0.1, "GetSideStiffnessD", 0.1),
        "DiagonalWeight": (0.4, "GetDiagonalWeight", 0.4),
        "DiagonalRescaling": (0, "GetDiagonalRescaling", False),
        "DiagonalJacobian": ("Paper secant", "GetDiagonalJacobian", 1),
        "MaximumNewtonIterations": (25, "GetMaximumNewtonIterations", 25),
        "NewtonResidualTolerance": (1e-11, "GetNewtonResidualTolerance", 1e-11),
        "NewtonStepTolerance": (1e-9, "GetNewtonStepTolerance", 1e-9),
        "DistortionBound": (3.0, "GetDistortionBound", 3.0),
        "NumberOfThreads": (1, "GetNumberOfThreads", 1),
    }

    # The XML must follow the header: a property for every setting, same defaults.
    commands = {smoother.GetProperty(p).SMProperty.GetCommand() for p in smoother.ListProperties()}
    cls = getattr(elasticquad, "vtkElasticQuadSmoother", None)
    if cls is not None:
        setters = {m for m in dir(cls) if m.startswith("Set")
                   and not hasattr(vtkPolyDataAlgorithm, m)
                   and not re.match(r"^Set\w+To[A-Z]", m)}  # SetXToY() conveniences
        checks.check("every setter of the class has a property", setters <= commands,
                     "no property for %s" % sorted(setters - commands))
        fresh = cls()
        for name, (_, getter, _) in settings.items():
            if getter and checks.check("property %s exists" % name, smoother.GetProperty(name)):
                xml = smoother.GetProperty(name).SMProperty.GetElement(0)
                cxx = getattr(fresh, getter)()
                checks.check("XML default of %s matches C++" % name, xml == cxx,
                             "XML %r, C++ %r" % (xml, cxx))
    checks.check("the test sets every property",
                 set(smoother.ListProperties()) - {"Input"} <= set(settings),
                 "untested: %s" % sorted(set(smoother.ListProperties()) - {"Input"} - set(settings)))

    for name, (value, _, _) in settings.items():
        checks.attempt("set %s" % name, lambda n=name, v=value: setattr(smoother, n, v))
    checks.attempt("UpdatePipeline", smoother.UpdatePipeline)

    # The proxy pushed the values to the C++ object (XML command names are right).
    algo = smoother.GetClientSideObject()
    checks.check("client-side object is a vtkElasticQuadSmoother",
                 algo.IsA("vtkElasticQuadSmoother"), algo.GetClassName())
    for name, (_, getter, expected) in settings.items():
        if getter and hasattr(algo, getter):
            got = getattr(algo, getter)()
            checks.check("%s reached the filter" % name, got == expected, got)
    arrays = [algo.GetInputArrayInformation(i).Get(vtkDataObject.FIELD_NAME()) for i in (0, 1)]
    checks.check("input array 0 is size", arrays[0] == "size", arrays[0])
    checks.check("input array 1 is fixed", arrays[1] == "fixed", arrays[1])

    # The output, through the data information (gathered over all ranks).
    info = smoother.GetDataInformation()
    checks.check("output has the input's points", info.GetNumberOfPoints() == 36,
                 info.GetNumberOfPoints())
    for name in eqtest.CELL_ARRAYS:
        checks.check("cell array %s" % name, smoother.CellData.GetArray(name) is not None,
                     "missing (the placeholder filter only copies its input)")
    summary = smoother.FieldData.GetArray(eqtest.FIELD_ARRAY)
    checks.check("field array %s" % eqtest.FIELD_ARRAY, summary is not None, "missing")
    if summary is not None:
        checks.check("%s has %d components" % (eqtest.FIELD_ARRAY, eqtest.SUMMARY_COMPONENTS),
                     summary.GetNumberOfComponents() == eqtest.SUMMARY_COMPONENTS,
                     summary.GetNumberOfComponents())

status = checks.summary()
if marker:
    with open(marker, "w") as f:
        f.write("OK\n" if status == 0 else "FAIL\n")
elif status:
    # Only on failure: under mpiexec a sys.exit() skips MPI_Finalize, which
    # mpiexec reports as an error even for status 0.
    sys.exit(status)
