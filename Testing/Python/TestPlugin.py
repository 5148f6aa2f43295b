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

# The Properties panel as the XML defines it (issue 13): the groups in panel order with their
# members, the properties on the default (non-advanced) panel, and where each property acts,
# from the filter's semantics (vtkElasticQuadSmoother.h); the decorators must hide a property
# exactly where it does not act.
PANEL_GROUPS = [
    ("Size", ["SizeSource", "SizeArray", "SizeSmoothingRings", "ConstantSize"]),
    ("Fixed Points", ["FixedPointsArray"]),
    ("Boundary", ["BoundarySliding", "FeatureAngle"]),
    ("Method", ["Method", "PaperPreset", "ShapeEmphasis", "SweepMode", "RelaxationFactor"]),
    ("Springs", ["DiagonalWeight", "DiagonalShapeWeight", "DiagonalShapeExponent", "SideStiffnessC", "SideStiffnessD", "DiagonalRescaling",
                 "DiagonalJacobian"]),
    ("Sweeps and Stopping", ["MaximumNumberOfSweeps", "ConvergenceTolerance", "QualityPatience",
                             "GlobalPredictor", "OscillationDamping", "ShapePhaseSweeps", "ShapePhaseThreshold"]),
    ("Safeguards", ["DistortionBound", "Untangling"]),
    ("Per-Vertex Solve", ["MaximumNewtonIterations", "NewtonResidualTolerance",
                          "NewtonStepTolerance"]),
    ("Performance", ["NumberOfThreads"]),
]
DEFAULT_PANEL = {"SizeSource", "SizeArray", "ConstantSize", "FixedPointsArray", "Method", "PaperPreset", "ShapeEmphasis", "SweepMode", "RelaxationFactor",
                 "DiagonalWeight", "MaximumNumberOfSweeps", "ConvergenceTolerance",
                 "QualityPatience"}
METHODS = {0: "Elastic", 1: "Laplacian", 2: "Giuliani", 3: "Giuliani (Sarrate-Huerta)",
           4: "Product"}
SWEEP_MODES = {2: "Colored Gauss-Seidel", 1: "Gauss-Seidel", 0: "Jacobi"}
SIZE_SOURCES = {0: "Automatic", 1: "Point Array", 2: "Mesh", 3: "Constant"}
ELASTIC, LAPLACIAN, JACOBI, GAUSS_SEIDEL = 0, 1, 0, 1
AUTOMATIC, POINT_ARRAY, MESH, CONSTANT = 0, 1, 2, 3


# What Paper Preset overrides (vtkElasticQuadSmoother::SetPaperPreset).
PAPER_PRESET_OVERRIDES = {"QualityPatience", "OscillationDamping", "DistortionBound", "Untangling",
                          "GlobalPredictor",
                          "DiagonalShapeWeight", "DiagonalShapeExponent", "ShapePhaseSweeps",
                          "ShapePhaseThreshold", "ShapeEmphasis"}


def acts(name, method, mode, source, preset=0, sliding=0, has_size=True):
    """Whether property `name` changes the result for this Method, SweepMode, SizeSource,
    PaperPreset and BoundarySliding, and whether the input has the array Size Array names
    (Automatic takes it if there, otherwise the mesh's own size)."""
    if preset and name in PAPER_PRESET_OVERRIDES:
        return False
    if name == "SizeArray":
        return source in (AUTOMATIC, POINT_ARRAY)
    if name == "SizeSmoothingRings":
        return source == MESH or (source == AUTOMATIC and not has_size)
    # FeatureAngle acts on every surface mesh (its feature edges stay), sliding or not.
    if name == "ConstantSize":
        return source == CONSTANT
    if name == "RelaxationFactor":
        return mode == JACOBI
    if name in dict(PANEL_GROUPS)["Springs"] or name == "GlobalPredictor":
        return method == ELASTIC
    if name in dict(PANEL_GROUPS)["Per-Vertex Solve"]:
        return method != LAPLACIAN  # Laplacian's target is closed-form
    # NumberOfThreads acts in every sweep mode: under Gauss-Seidel untangling, the quality
    # scoring and the damping still run on the threads.
    return True


def decorators(hints):
    """The PropertyWidgetDecorator elements of a <Hints> element (None: no hints)."""
    found = []
    for i in range(hints.GetNumberOfNestedElements() if hints else 0):
        element = hints.GetNestedElement(i)
        if element.GetName() == "PropertyWidgetDecorator":
            found.append(element)
    return found


# The properties a decorator may look at, and what this test knows of each.
CONTROLLING = ("Method", "SweepMode", "SizeSource", "PaperPreset", "BoundarySliding",
               "SizeArray")


def shown(element, values):
    """What a visibility decorator decides for the controlling values: a GenericDecorator on a
    value (or, with number_of_components on SizeArray, on whether the input has the array it
    names: 1 component if so, 0 if not), or a CompositeDecorator's and/or tree of them."""
    if element.GetName() == "Expression":
        parts = [shown(element.GetNestedElement(i), values)
                 for i in range(element.GetNumberOfNestedElements())]
        return all(parts) if element.GetAttribute("type") == "and" else any(parts)
    if element.GetAttribute("type") == "CompositeDecorator":
        return shown(element.GetNestedElement(0), values)
    components = element.GetAttribute("number_of_components")
    if components is not None:
        match = (1 if values["HasSizeArray"] else 0) == int(components)
    else:
        value = element.GetAttribute("value")
        accepted = [value] if value is not None else (element.GetAttribute("values") or "").split()
        match = str(values[element.GetAttribute("property")]) in accepted
    return not match if element.GetAttribute("inverse") == "1" else match


def decorator_leaves(element):
    """The GenericDecorators of a decorator element (itself, or those of its composite tree)."""
    if element.GetAttribute("type") == "GenericDecorator":
        return [element]
    return [leaf for i in range(element.GetNumberOfNestedElements())
            for leaf in decorator_leaves(element.GetNestedElement(i))]


def check_panel(proxy):
    from paraview.modules.vtkRemotingServerManager import vtkSMOrderedPropertyIterator

    smproxy = proxy.SMProxy
    groups = []
    group_hints = {}
    for i in range(smproxy.GetNumberOfPropertyGroups()):
        group = smproxy.GetPropertyGroup(i)
        members = [smproxy.GetPropertyName(group.GetProperty(j))
                   for j in range(group.GetNumberOfProperties())]
        groups.append((group.GetXMLLabel(), members))
        for name in members:
            group_hints[name] = group.GetHints()
    checks.check("property groups and their members", groups == PANEL_GROUPS,
                 "got %s" % groups)

    # ParaView lays the panel out in XML property order, a group's members gathered at its
    # first one; keeping the XML in group order makes both the same.
    order = []
    it = vtkSMOrderedPropertyIterator()
    it.SetProxy(smproxy)
    it.Begin()
    while not it.IsAtEnd():
        order.append(it.GetKey())
        it.Next()
    expected = ["Input"] + [name for _, members in PANEL_GROUPS for name in members]
    checks.check("XML property order is the panel order", order == expected, order)

    default = {name for name in order
               if name != "Input" and smproxy.GetProperty(name).GetPanelVisibility() == "default"}
    checks.check("properties on the default (non-advanced) panel", default == DEFAULT_PANEL,
                 "default: %s" % sorted(default))
    others = {smproxy.GetProperty(name).GetPanelVisibility() for name in order
              if name != "Input" and name not in default}
    checks.check("the other properties are advanced", others <= {"advanced"}, others)

    checks.check("SweepMode offers the three sweeps (no Global Newton)",
                 list(proxy.GetProperty("SweepMode").Available) == list(SWEEP_MODES.values()),
                 proxy.GetProperty("SweepMode").Available)
    checks.check("Method offers the five methods",
                 list(proxy.GetProperty("Method").Available) == list(METHODS.values()),
                 proxy.GetProperty("Method").Available)

    # Every decorator must be one whose effect this test can evaluate.
    rules = {}
    for name in order:
        if name == "Input":
            continue
        rules[name] = (decorators(smproxy.GetProperty(name).GetHints())
                       + decorators(group_hints.get(name)))
        for element in rules[name]:
            leaves = decorator_leaves(element)
            checks.check("decorator of %s is a visibility GenericDecorator (or a composite of "
                         "them) on %s" % (name, ", ".join(CONTROLLING)),
                         element.GetAttribute("type") in ("GenericDecorator", "CompositeDecorator")
                         and leaves and all(
                             leaf.GetAttribute("mode") == "visibility"
                             and leaf.GetAttribute("property") in CONTROLLING
                             and (leaf.GetAttribute("property") != "SizeArray"
                                  or (leaf.GetAttribute("number_of_components") is not None
                                      and leaf.GetAttribute("index") == "4"))
                             for leaf in leaves),
                         element.GetAttribute("type"))
    wrong = []
    for method in METHODS:
        for mode in SWEEP_MODES:
            for source in SIZE_SOURCES:
                for preset in (0, 1):
                    for sliding in (0, 1):
                        for has_size in (True, False):
                            values = {"Method": method, "SweepMode": mode,
                                      "SizeSource": source, "PaperPreset": preset,
                                      "BoundarySliding": sliding, "HasSizeArray": has_size}
                            for name, elements in rules.items():
                                visible = all(shown(element, values) for element in elements)
                                if visible != acts(name, method, mode, source, preset, sliding,
                                                   has_size):
                                    wrong.append("%s %s under %s/%s/%s/preset %d/sliding %d/%s" % (
                                        "shown" if visible else "hidden", name,
                                        METHODS[method], SWEEP_MODES[mode],
                                        SIZE_SOURCES[source], preset, sliding,
                                        "size array" if has_size else "no size array"))
    checks.check("each property is shown exactly where it acts", not wrong,
                 "%d wrong, e.g. %s" % (len(wrong), "; ".join(wrong[:6])))

    # The tooltips and help pages are all a GUI user gets: every property documented, and
    # no text that sends the user elsewhere or names the removed mode.
    doc = smproxy.GetDocumentation()
    for part, text in (("long help", doc.GetLongHelp()), ("short help", doc.GetShortHelp()),
                       ("description", doc.GetDescription())):
        stale = [w for w in ("README", ".md", "Global Newton", "placeholder") if w in text]
        checks.check("the filter's %s is self-contained" % part, text and not stale, stale)
    for name in order:
        doc = smproxy.GetProperty(name).GetDocumentation()
        text = doc.GetDescription() if doc else ""
        checks.check("%s is documented" % name, len(text.split()) >= 8, repr(text))
        stale = [w for w in ("README", ".md", "Global Newton", "placeholder") if w in text]
        checks.check("%s's documentation is self-contained" % name, not stale, stale)


# Setters that take any value although the panel's domain has a bound (the domain says what the
# formula is for, Plugin/ElasticQuadSmoother.xml); a clamp at the domain's bound passes too.
UNCLAMPED_SETTERS = {"SideStiffnessC", "SideStiffnessD"}


def check_ranges(smproxy, cls):
    """Each range domain is the setter's clamp (vtkSetClampMacro): the same minimum, the same
    maximum where the domain has one. An integer domain without a maximum is a plain entry
    (ParaView 5.11 makes one with both ends a slider): the setter's cap, if any, must then be
    named in the property's documentation."""
    from vtkmodules.vtkCommonCore import VTK_INT_MAX

    for i in range(smproxy.GetNumberOfPropertyGroups()):
        group = smproxy.GetPropertyGroup(i)
        for j in range(group.GetNumberOfProperties()):
            prop = group.GetProperty(j)
            name = smproxy.GetPropertyName(prop)
            domain = prop.GetDomain("range")
            if domain is None or not domain.IsA("vtkSMIntRangeDomain") \
                    and not domain.IsA("vtkSMDoubleRangeDomain"):
                continue
            setter = getattr(cls, prop.GetCommand(), None)
            getter = getattr(cls, "Get" + prop.GetCommand()[3:], None)
            if not checks.check("%s's setter and getter exist" % name, setter and getter):
                continue
            integer = domain.IsA("vtkSMIntRangeDomain")
            if domain.GetMinimumExists(0):
                low = domain.GetMinimum(0)
                probe = cls()
                getattr(probe, prop.GetCommand())(low - 1 if integer else low - 1.0)
                got = getattr(probe, "Get" + prop.GetCommand()[3:])()
                checks.check("%s: the domain's minimum is the setter's" % name,
                             got == low or (name in UNCLAMPED_SETTERS and got == low - 1),
                             "domain %r, setter gives %r for %r" % (low, got, low - 1))
            probe = cls()
            huge = VTK_INT_MAX if integer else 1e300
            getattr(probe, prop.GetCommand())(huge)
            cap = getattr(probe, "Get" + prop.GetCommand()[3:])()
            if domain.GetMaximumExists(0):
                checks.check("%s: the domain's maximum is the setter's" % name,
                             cap == domain.GetMaximum(0),
                             "domain %r, setter caps at %r" % (domain.GetMaximum(0), cap))
            elif integer and cap < huge:
                doc = prop.GetDocumentation().GetDescription() if prop.GetDocumentation() else ""
                checks.check("%s: a plain entry whose documentation names the setter's cap %d"
                             % (name, cap), str(cap) in doc, doc)


def check_summary_table(proxy, mesh):
    """Port 1 ("Quality Summary") is a vtkTable that holds, on every rank, the QualitySummary
    field array of port 0 ("Smoothed Mesh"; `mesh` is rank 0's piece): a row per stage, a
    column Stage and one per component."""
    from paraview import servermanager

    names = [proxy.SMProxy.GetOutputPortName(port) for port in (0, 1)]
    checks.check("output ports are Smoothed Mesh and Quality Summary",
                 names == ["Smoothed Mesh", "Quality Summary"], names)
    checks.check("port 1 holds a vtkTable",
                 proxy.GetDataInformation(1).GetDataClassName() == "vtkTable",
                 proxy.GetDataInformation(1).GetDataClassName())
    summary = mesh.GetFieldData().GetArray(eqtest.FIELD_ARRAY)
    if not checks.check("rank 0's output has %s" % eqtest.FIELD_ARRAY, summary is not None):
        return
    components = [summary.GetComponentName(c) for c in range(summary.GetNumberOfComponents())]
    expected = [[summary.GetComponent(row, c) for c in range(len(components))] for row in (0, 1)]
    for rank in range(servermanager.ActiveConnection.GetNumberOfDataPartitions()):
        table = servermanager.Fetch(proxy, rank, None, 1)  # this rank's port 1
        if not checks.check("rank %d: port 1 is a vtkTable" % rank,
                            table is not None and table.IsA("vtkTable"), table):
            continue
        columns = [table.GetColumnName(c) for c in range(table.GetNumberOfColumns())]
        checks.check("rank %d: the columns are Stage and the %s components" % (
            rank, eqtest.FIELD_ARRAY), columns == ["Stage"] + components, columns)
        if table.GetNumberOfRows() != 2 or columns != ["Stage"] + components:
            checks.check("rank %d: two rows" % rank, False, table.GetNumberOfRows())
            continue
        stages = [table.GetColumnByName("Stage").GetValue(row) for row in (0, 1)]
        checks.check("rank %d: the stages are input and output" % rank,
                     stages == ["input", "output"], stages)
        values = [[table.GetColumnByName(name).GetValue(row) for name in components]
                  for row in (0, 1)]
        checks.check("rank %d: the table's values are the field data's" % rank,
                     values == expected, "%s, field data %s" % (values, expected))


def check_coloring(directory):
    """Shown, the output is coloured by its cell array OddyDistortion, also when the input
    has active point scalars (the sample meshes' size), which ParaView would take first."""
    from paraview.simple import GetActiveViewOrCreate, Hide, Show

    reader = OpenDataFile(eqtest.write_mesh(directory, active_scalars="size"))
    reader.UpdatePipeline()
    smoothed = ElasticQuadSmoother(Input=reader)  # noqa: F821
    view = GetActiveViewOrCreate("RenderView")
    shown = Show(reader, view)
    checks.check("the input is coloured by its point array size",
                 list(shown.ColorArrayName) == ["POINTS", "size"], shown.ColorArrayName)
    Hide(reader, view)
    display = Show(smoothed, view)
    checks.check("the output is coloured by its cell array OddyDistortion",
                 list(display.ColorArrayName) == ["CELLS", "OddyDistortion"],
                 display.ColorArrayName)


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
    checks.check("default FixedPointsArray is (none) without GmshGeometricPoint",
                 list(smoother.FixedPointsArray)[-1] == "(none)", list(smoother.FixedPointsArray))

    # The choosers: Size Array offers floating-point arrays only ("fixed" is an int array),
    # each starts with the "no array" entry, which sorts first.
    def offered(name):
        domain = smoother.GetProperty(name).SMProperty.GetDomain("array_list")
        return [domain.GetString(i) for i in range(domain.GetNumberOfStrings())]
    checks.check("Size Array offers (none) and the floating-point arrays",
                 offered("SizeArray") == ["(none)", "size"], offered("SizeArray"))
    checks.check("Fixed Points Array offers (none) and every one-component point array",
                 offered("FixedPointsArray") == ["(none)", "fixed", "size"],
                 offered("FixedPointsArray"))

    # Every property once: name -> (value to set, getter, expected getter value).
    settings = {
        "SizeSource": ("Point Array", "GetSizeSource", 1),
        "SizeArray": (["POINTS", "size"], None, None),
        "SizeSmoothingRings": (3, "GetSizeSmoothingRings", 3),
        "ConstantSize": (0.5, "GetConstantSize", 0.5),
        "FixedPointsArray": (["POINTS", "fixed"], None, None),
        "Method": ("Giuliani (Sarrate-Huerta)", "GetMethod", 3),
        "SweepMode": ("Gauss-Seidel", "GetSweepMode", 1),
        "RelaxationFactor": (0.75, "GetRelaxationFactor", 0.75),
        "MaxSweeps": (200, "GetMaximumNumberOfSweeps", 200),
        "ConvergenceTolerance": (1e-5, "GetConvergenceTolerance", 1e-5),
        "QualityPatience": (7, "GetQualityPatience", 7),
        "OscillationDamping": (0, "GetOscillationDamping", False),
        "Untangling": (0, "GetUntangling", False),
        "GlobalPredictor": (1, "GetGlobalPredictor", True),
        # Left off: check_smoothed below wants the boundary fixed; turned on after it.
        "BoundarySliding": (0, "GetBoundarySliding", False),
        "FeatureAngle": (40.0, "GetFeatureAngle", 40.0),
        "PaperPreset": (1, "GetPaperPreset", True),
        "DiagonalShapeWeight": (0.3, "GetDiagonalShapeWeight", 0.3),
        "DiagonalShapeExponent": (3.0, "GetDiagonalShapeExponent", 3.0),
        "ShapePhaseSweeps": (4, "GetShapePhaseSweeps", 4),
        "ShapePhaseThreshold": (0.8, "GetShapePhaseThreshold", 0.8),
        "ShapeEmphasis": (0.7, "GetShapeEmphasis", 0.7),
        "SideStiffeningRate": (1.5, "GetSideStiffnessC", 1.5),
        "SideStiffeningOnset": (0.1, "GetSideStiffnessD", 0.1),
        "DiagonalWeight": (0.4, "GetDiagonalWeight", 0.4),
        "DiagonalRescaling": (0, "GetDiagonalRescaling", False),
        "DiagonalJacobian": ("Paper secant", "GetDiagonalJacobian", 1),
        "MaxNewtonIterations": (25, "GetMaximumNewtonIterations", 25),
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
                   and not re.match(r"^Set\w+To[A-Z]", m)  # SetXToY() conveniences
                   and m != "SetController"}  # the process's own, as in ParaView's filters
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

    check_panel(smoother)
    if cls is not None:
        check_ranges(smoother.SMProxy, cls)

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
                     "missing from the output")
    summary = smoother.FieldData.GetArray(eqtest.FIELD_ARRAY)
    checks.check("field array %s" % eqtest.FIELD_ARRAY, summary is not None, "missing")
    if summary is not None:
        checks.check("%s has %d components" % (eqtest.FIELD_ARRAY, eqtest.SUMMARY_COMPONENTS),
                     summary.GetNumberOfComponents() == eqtest.SUMMARY_COMPONENTS,
                     summary.GetNumberOfComponents())
    # The points moved as a smoother moves them (the file holds make_mesh()'s mesh).
    eqtest.check_smoothed(checks, *eqtest.make_mesh(), algo.GetOutput())
    check_summary_table(smoother, algo.GetOutput())
    check_coloring(os.path.dirname(mesh_file))
    checks.attempt("set BoundarySliding", lambda: setattr(smoother, "BoundarySliding", 1))
    checks.attempt("UpdatePipeline with BoundarySliding", smoother.UpdatePipeline)
    checks.check("BoundarySliding reached the filter", algo.GetBoundarySliding(),
                 algo.GetBoundarySliding())

status = checks.summary()
if marker:
    with open(marker, "w") as f:
        f.write("OK\n" if status == 0 else "FAIL\n")
elif status:
    # Only on failure: under mpiexec a sys.exit() skips MPI_Finalize, which
    # mpiexec reports as an error even for status 0.
    sys.exit(status)
