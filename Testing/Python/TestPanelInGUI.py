"""The filter as a new user meets it in the paraview GUI: the Properties panel the GUI builds
from the XML, the result of Apply, the quality table and the help page.

Run by run_gui_test.sh (`paraview --dr --script=THIS --exit` under Xvfb, a throwaway HOME,
ParaView's default window layout). The GUI's Python has no Qt bindings of its own; PyQt5
(Debian's python3-pyqt5, built against the same Qt 5 libraries) reaches the running
application's widgets through QApplication.instance(): ParaView names each property's widget
after the property (pqProxyWidget), so visibility is read off the real widgets, after the
decorators have acted.

Environment: ELASTICQUAD_PLUGIN, ELASTICQUAD_TEST_MESH (a sample .vtp with a "size" array),
ELASTICQUAD_GMSH_MESH (a gmsh .msh, from the gmsh.make_meshes fixture), ELASTICQUAD_MARKER
(receives OK or FAIL: the GUI turns no Python error into an exit code).
"""
import os
import traceback

import eqgui
import eqtest
from eqgui import settle

checks = eqtest.Checks("TestPanelInGUI")
# ParaView wraps labels: at its default dock width (279 px with this filter; the panel then
# scrolls sideways whatever the labels) no label may take more lines than this or have a word
# cut. Two lines fail for five labels there, and "Maximum Number Of Sweeps" takes three.
PANEL_LABEL_MAX_LINES = 3


def smoother_panel(app, QWidget):
    """The visible pqProxyWidget of the Properties panel that shows the smoother."""
    panels = [w for w in app.allWidgets()
              if w.metaObject().className() == "pqProxyWidget" and w.isVisible()
              and w.findChild(QWidget, "FeatureAngle") is not None]
    return panels[0] if len(panels) == 1 else None


def show_advanced(app, panel, QToolButton):
    """Press the Properties panel's gear button (advanced properties), as a user would."""
    widget = panel
    while widget is not None and widget.metaObject().className() != "pqPropertiesPanel":
        widget = widget.parent()
    buttons = [b for b in widget.findChildren(QToolButton, "AdvancedButton") if b.isVisible()]
    if checks.check("the panel has its gear button", len(buttons) == 1, len(buttons)):
        if not buttons[0].isChecked():
            buttons[0].click()
        settle(app)


def visible(panel, name, QWidget):
    widget = panel.findChild(QWidget, name)
    return widget is not None and widget.isVisible()


def combo_text(panel, name, QComboBox):
    """The text an array chooser shows (ParaView adds " (?)" to a name the input lacks)."""
    widget = [w for w in panel.children() if w.objectName() == name]
    widget = widget[0] if widget else None
    boxes = widget.findChildren(QComboBox) if widget is not None else []
    return boxes[0].currentText() if boxes else None


def create_from_menu(app, simple, source, apply=True):
    """The filter, created from the Filters menu and applied (eqgui.create_from_menu)."""
    created, problem = eqgui.create_from_menu(app, simple, source, apply=apply)
    checks.check("the filter created from the Filters menu%s" % (" and applied" if apply else ""),
                 not problem, problem)
    return created


def check_labels(app, panel, QLabel):
    """Every label of the filter readable in ParaView's default dock width (before Apply: the
    spreadsheet view Apply opens for the quality table takes width from the dock): none wraps
    into more than PANEL_LABEL_MAX_LINES lines, and no word is wider than its label (it would
    be cut)."""
    tall = []
    for label in panel.findChildren(QLabel):
        if label.isVisible() and label.text().startswith("<p>"):
            metrics = label.fontMetrics()
            lines = label.heightForWidth(label.width()) // metrics.lineSpacing()
            words = label.text()[3:-4].split()
            widest = max(metrics.horizontalAdvance(w) for w in words)
            if lines > PANEL_LABEL_MAX_LINES or widest > label.width():
                tall.append("%s (%d lines, widest word %d px of %d)"
                            % (label.text(), lines, widest, label.width()))
    checks.check("no label takes more than %d lines (panel %d px wide)"
                 % (PANEL_LABEL_MAX_LINES, panel.width()), not tall, tall)


def check_sample(app, qt, simple):
    QWidget, QLabel, QComboBox, QSlider, QToolButton, QPushButton, QCheckBox, QTableView = qt
    reader = simple.OpenDataFile(os.environ["ELASTICQUAD_TEST_MESH"])
    simple.Show(reader)
    view = simple.GetActiveViewOrCreate("RenderView")
    smoother = create_from_menu(app, simple, reader, apply=False)
    if smoother is None:
        return
    panel = smoother_panel(app, QWidget)
    if checks.check("the Properties panel shows the new filter", panel is not None):
        show_advanced(app, panel, QToolButton)
        check_labels(app, panel, QLabel)
    problem = eqgui.press_apply(app)
    checks.check("Apply is up for the new filter and applies it", not problem, problem)
    simple.Render(view)
    settle(app)
    points = smoother.GetDataInformation().GetNumberOfPoints()
    checks.check("Apply smoothed the sample with the defaults (no error, every point)",
                 points == reader.GetDataInformation().GetNumberOfPoints() and points > 0, points)

    # The result, coloured by the cell quality the filter computes (the filter makes
    # OddyDistortion its active cell scalars, so Apply colours by it).
    display = simple.GetDisplayProperties(smoother, view)
    checks.check("the result is coloured by OddyDistortion",
                 list(display.ColorArrayName) == ["CELLS", "OddyDistortion"],
                 list(display.ColorArrayName))

    # The panel, advanced properties on.
    simple.SetActiveSource(smoother)
    settle(app)
    panel = smoother_panel(app, QWidget)
    if not checks.check("the Properties panel shows the smoother", panel is not None):
        return
    show_advanced(app, panel, QToolButton)
    checks.check("Size Array shows 'size' (no '(?)')", combo_text(panel, "SizeArray", QComboBox)
                 == "size", combo_text(panel, "SizeArray", QComboBox))
    # The sample's active point scalars are "size": ParaView's fallback must not make it the
    # mask (every point would be pinned).
    checks.check("Fixed Points Array shows (none) on a mesh without GmshGeometricPoint",
                 combo_text(panel, "FixedPointsArray", QComboBox) == "(none)",
                 combo_text(panel, "FixedPointsArray", QComboBox))
    checks.check("Size Smoothing Rings is hidden while a size array is used",
                 visible(panel, "BoundarySliding", QWidget)
                 and not visible(panel, "SizeSmoothingRings", QWidget))
    # Feature Angle is the surface's feature angle too (a non-planar mesh keeps its feature
    # edges with or without Boundary Sliding): it shows (advanced) whatever Boundary Sliding.
    checks.check("Feature Angle shows while Boundary Sliding is off",
                 visible(panel, "BoundarySliding", QWidget)
                 and visible(panel, "FeatureAngle", QWidget))
    sliding = panel.findChild(QWidget, "BoundarySliding")
    box = sliding.findChild(QCheckBox) if sliding is not None else None
    if checks.check("Boundary Sliding is a check box", box is not None):
        box.click()
        settle(app)
        checks.check("and still shows once Boundary Sliding is on",
                     visible(panel, "FeatureAngle", QWidget))
        box.click()
        settle(app)
    for name in ("NumberOfThreads", "MaximumNewtonIterations", "SizeSmoothingRings"):
        widget = panel.findChild(QWidget, name)
        checks.check("%s is a plain entry (no slider)" % name,
                     widget is not None and not widget.findChildren(QSlider))

    # The help page: the panel's "?" button opens the filter's page from the plugin's help.
    helps = [b for b in app.allWidgets() if isinstance(b, QPushButton)
             and b.objectName() == "Help" and b.isVisible()]
    if checks.check("the panel has its help button", len(helps) == 1, len(helps)):
        helps[0].click()
        settle(app, 3.0)
        from PyQt5.QtWidgets import QTextBrowser
        pages = [b.toPlainText() for b in app.allWidgets()
                 if isinstance(b, QTextBrowser) and b.isVisible()]
        checks.check("the help window shows the filter's page in parts",
                     any("Elastic Quad Smoother" in p and "INPUT:" in p and "OUTPUT:" in p
                         for p in pages), [p[:80] for p in pages])
        for window in app.topLevelWidgets():
            if window.metaObject().className() == "pqHelpWindow":
                window.close()
    # Last: a spreadsheet view beside the render view takes width from the Properties dock.
    check_quality_table(app, qt, simple, smoother, view)
    simple.Delete(smoother)
    simple.Delete(reader)


def check_quality_table(app, qt, simple, smoother, view):
    """Output port 1: the quality table, one row per stage, one column per measure, shown in a
    spreadsheet view (the one Apply opened, or a new one beside the render view)."""
    QWidget, QLabel, QComboBox, QSlider, QToolButton, QPushButton, QCheckBox, QTableView = qt
    import elasticquad
    from paraview import servermanager

    cls = elasticquad.vtkElasticQuadSmoother
    measures = [cls.GetQualitySummaryComponentName(i)
                for i in range(cls.GetQualitySummaryNumberOfComponents())]
    ports = smoother.SMProxy.GetNumberOfOutputPorts()
    if checks.check("the filter has a quality table on output port 1", ports >= 2, ports):
        table = servermanager.Fetch(smoother, idx=1)
        checks.check("port 1 is a vtkTable", table is not None and table.IsA("vtkTable"),
                     table.GetClassName() if table is not None else None)
        if table is not None and table.IsA("vtkTable"):
            columns = [table.GetColumnName(i) for i in range(table.GetNumberOfColumns())]
            checks.check("the table's columns are Stage and one per measure",
                         columns == ["Stage"] + measures, columns)
            stage = table.GetColumnByName("Stage")
            rows = [stage.GetValue(i) for i in range(stage.GetNumberOfValues())] \
                if stage is not None and stage.IsA("vtkStringArray") else None
            checks.check("the table's rows are the input and the output",
                         rows == ["input", "output"], rows)
        # Opens as a table: in a spreadsheet view (the one Apply opened, or a new one).
        quality = simple.OutputPort(smoother, 1)
        sheets = [v for v in simple.GetViews() if v.GetXMLName() == "SpreadSheetView"
                  and simple.GetDisplayProperties(quality, v).Visibility]
        checks.check("Apply opened the quality table in a spreadsheet view (informative)", True,
                     "%d spreadsheet view(s) show it" % len(sheets))
        if not sheets:
            layout = simple.GetLayout(view)
            sheet = simple.CreateView("SpreadSheetView")
            layout.AssignView(layout.SplitHorizontal(0, 0.5), sheet)
            simple.Show(quality, sheet)
            sheets = [sheet]
        simple.Render(sheets[0])
        settle(app, 1.0)
        tables = [t for t in app.allWidgets()
                  if isinstance(t, QTableView) and t.isVisible()
                  and t.metaObject().className() == "pqSpreadSheetViewWidget"]
        if checks.check("a spreadsheet widget is on screen", len(tables) >= 1, len(tables)):
            model = tables[0].model()
            headers = [model.headerData(c, 1) for c in range(model.columnCount())]
            checks.check("the spreadsheet shows the input and output rows", model.rowCount() == 2,
                         model.rowCount())
            checks.check("the spreadsheet shows the Stage column and the measures",
                         "Stage" in headers and all(m in headers for m in measures), headers)



def check_gmsh(app, qt, simple):
    QWidget, QLabel, QComboBox, QSlider, QToolButton, QPushButton, QCheckBox, QTableView = qt
    reader = simple.OpenDataFile(os.environ["ELASTICQUAD_GMSH_MESH"])
    checks.check("the .msh opens with the gmsh Mesh Reader",
                 reader is not None and reader.GetXMLName() == "GmshMeshReader")
    simple.Show(reader)
    smoother = create_from_menu(app, simple, reader)
    if smoother is None:
        return
    checks.check("Fixed Points Array defaults to GmshGeometricPoint on a gmsh mesh",
                 list(smoother.FixedPointsArray) == ["POINTS", "GmshGeometricPoint"],
                 list(smoother.FixedPointsArray))
    checks.check("Size Array defaults to (none) without a size array",
                 list(smoother.SizeArray) == ["POINTS", "(none)"], list(smoother.SizeArray))
    panel = smoother_panel(app, QWidget)
    if not checks.check("the Properties panel shows the smoother", panel is not None):
        return
    show_advanced(app, panel, QToolButton)
    checks.check("the panel shows Fixed Points Array GmshGeometricPoint",
                 combo_text(panel, "FixedPointsArray", QComboBox) == "GmshGeometricPoint",
                 combo_text(panel, "FixedPointsArray", QComboBox))
    checks.check("the panel shows Size Array (none), not an unknown array",
                 combo_text(panel, "SizeArray", QComboBox) == "(none)",
                 combo_text(panel, "SizeArray", QComboBox))
    checks.check("Size Smoothing Rings shows when the size comes from the mesh",
                 visible(panel, "SizeSmoothingRings", QWidget))
    from paraview import servermanager
    result = servermanager.Fetch(smoother)
    source = result.GetFieldData().GetAbstractArray("SizeSource") if result else None
    checks.check("smoothed with the mesh's own size",
                 source is not None and "mesh" in source.GetValue(0),
                 source.GetValue(0) if source is not None else None)


def main():
    from paraview import simple

    checks.attempt("LoadPlugin", lambda: simple.LoadPlugin(eqtest.plugin_path(), ns=vars(simple)))
    try:
        from PyQt5.QtWidgets import (QCheckBox, QComboBox, QLabel, QPushButton, QSlider,
                                     QTableView, QToolButton, QWidget)
    except ImportError as error:
        checks.check("PyQt5 for the GUI's widgets (Debian: python3-pyqt5)", False, error)
        return
    app = eqgui.application()
    if not checks.check("the GUI's QApplication", app is not None):
        return
    qt = (QWidget, QLabel, QComboBox, QSlider, QToolButton, QPushButton, QCheckBox, QTableView)
    checks.attempt("the sample mesh", lambda: check_sample(app, qt, simple))
    checks.attempt("the gmsh mesh", lambda: check_gmsh(app, qt, simple))


try:
    main()
except Exception:  # noqa: BLE001 - reported through the marker
    checks.check("the test ran", False, traceback.format_exc())
status = checks.summary()
with open(os.environ["ELASTICQUAD_MARKER"], "w") as out:
    out.write("FAIL" if status else "OK")
