"""Import the wrapped module directly (no plugin, no proxies) and run it in a
plain VTK pipeline. Run by pvpython and by Debian's /usr/bin/python3 with
PYTHONPATH = <build>/lib/python3/dist-packages plus this folder.
"""
import sys

from vtkmodules.vtkCommonDataModel import vtkDataObject

import eqtest

checks = eqtest.Checks("TestPythonModule")
mod = checks.attempt("import elasticquad", lambda: __import__("elasticquad"))
cls = getattr(mod, "vtkElasticQuadSmoother", None) if mod else None
checks.check("elasticquad.vtkElasticQuadSmoother exists", cls is not None, dir(mod) if mod else "")

if cls is not None:
    mesh, moved = eqtest.make_mesh()
    f = cls()
    f.SetInputData(mesh)
    f.SetInputArrayToProcess(0, 0, 0, vtkDataObject.FIELD_ASSOCIATION_POINTS, "size")
    f.SetInputArrayToProcess(1, 0, 0, vtkDataObject.FIELD_ASSOCIATION_POINTS, "fixed")
    # Every setting once, through the wrapped setters, read back by the getters.
    f.SetSweepModeToGaussSeidel()
    f.SetSweepModeToColoredGaussSeidel()
    f.SetSweepModeToJacobi()
    f.SetRelaxationFactor(0.6)
    f.SetMaximumNumberOfSweeps(300)
    f.SetConvergenceTolerance(1e-5)
    f.SetSideStiffnessC(1.2)
    f.SetSideStiffnessD(0.05)
    f.SetDiagonalWeight(0.5)
    f.DiagonalRescalingOff()
    f.DiagonalRescalingOn()
    f.OscillationDampingOn()
    f.OscillationDampingOff()
    f.UntanglingOff()
    checks.check("UntanglingOff", not f.GetUntangling())
    f.UntanglingOn()
    f.SetDiagonalJacobianToPaperSecant()
    f.SetDiagonalJacobianToActiveCorner()
    f.SetMaximumNewtonIterations(30)
    f.SetNewtonResidualTolerance(1e-10)
    f.SetNewtonStepTolerance(1e-8)
    f.SetDistortionBound(3.0)
    f.SetNumberOfThreads(2)
    got = (f.GetSweepMode(), f.GetRelaxationFactor(), f.GetMaximumNumberOfSweeps(),
           f.GetConvergenceTolerance(), f.GetSideStiffnessC(), f.GetSideStiffnessD(),
           f.GetDiagonalWeight(), f.GetDiagonalRescaling(), f.GetDiagonalJacobian(),
           f.GetMaximumNewtonIterations(), f.GetNewtonResidualTolerance(),
           f.GetNewtonStepTolerance(), f.GetDistortionBound(), f.GetNumberOfThreads(),
           f.GetOscillationDamping())
    want = (cls.JACOBI, 0.6, 300, 1e-5, 1.2, 0.05, 0.5, True, cls.ACTIVE_CORNER,
            30, 1e-10, 1e-8, 3.0, 2, False)
    checks.check("setters/getters round-trip", got == want, "%r != %r" % (got, want))
    names = [cls.GetMethodName(m) for m in (cls.ELASTIC, cls.LAPLACIAN, cls.GIULIANI,
                                            cls.GIULIANI_SARRATE_HUERTA, cls.PRODUCT)]
    checks.check("static GetMethodName gives the quadsmooth names",
                 names == ["elastic", "laplacian", "giuliani", "giuliani-sarrate-huerta", "product"],
                 names)
    f.SetMethodToProduct()
    checks.check("SetMethodToProduct", f.GetMethod() == cls.PRODUCT, f.GetMethod())
    f.SetMethodToElastic()
    checks.check("clamped setter", (f.SetRelaxationFactor(5.0), f.GetRelaxationFactor())[1] == 1.0,
                 f.GetRelaxationFactor())
    checks.check("static GetQualitySummaryNumberOfComponents",
                 cls.GetQualitySummaryNumberOfComponents() == eqtest.SUMMARY_COMPONENTS,
                 cls.GetQualitySummaryNumberOfComponents())
    checks.check("static InvertedCornerDistortion", cls.InvertedCornerDistortion() == 1e6,
                 cls.InvertedCornerDistortion())

    checks.attempt("Update", f.Update)
    out = f.GetOutput()
    checks.check("output is vtkPolyData with the input's points",
                 out.IsA("vtkPolyData") and out.GetNumberOfPoints() == mesh.GetNumberOfPoints(),
                 out.GetNumberOfPoints())
    for name in eqtest.CELL_ARRAYS:
        checks.check("cell array %s" % name, out.GetCellData().GetArray(name) is not None,
                     "missing from the output")
    summary = out.GetFieldData().GetArray(eqtest.FIELD_ARRAY)
    checks.check("field array %s (2 tuples)" % eqtest.FIELD_ARRAY,
                 summary is not None and summary.GetNumberOfTuples() == 2, "missing")
    name0 = cls.GetQualitySummaryComponentName(0)
    checks.check("component 0 is named MeanOddyDistortion", name0 == "MeanOddyDistortion", name0)
    eqtest.check_smoothed(checks, mesh, moved, out)

sys.exit(checks.summary())
