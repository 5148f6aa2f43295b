"""The GUI stage of scripts/figures/result_screenshots.sh (runs in `paraview --script`): the filter
from the Filters menu and Apply on $RESULT_MESH, then the render view and the quality table
(output port 1) in a spreadsheet view saved to $RESULT_DIR as small palette PNGs (the render
view with SaveScreenshot, the spreadsheet's widget grabbed through PyQt5); "OK" and
the files, or "FAIL" and why, go to $RESULT_MARKER."""
import os
import traceback


def palette_png(path):
    """Rewrite `path` as a 64-colour palette PNG (the figures are flat colours and text)."""
    from PIL import Image

    image = Image.open(path).convert("RGB")
    image.quantize(colors=64, method=Image.MEDIANCUT, dither=Image.NONE).save(path, optimize=True)


def main():
    from paraview import simple

    import eqgui

    simple.LoadPlugin(os.environ["RESULT_PLUGIN"], ns=vars(simple))
    app = eqgui.application()
    reader = simple.OpenDataFile(os.environ["RESULT_MESH"])
    view = simple.GetActiveViewOrCreate("RenderView")
    simple.Show(reader, view)
    smoother, problem = eqgui.create_from_menu(app, simple, reader)
    if problem:
        raise RuntimeError(problem)
    simple.Hide(reader, view)
    display = simple.GetDisplayProperties(smoother, view)
    display.SetRepresentationType("Surface With Edges")
    display.SetScalarBarVisibility(view, True)
    view.InteractionMode = "2D"
    view.OrientationAxesVisibility = 0
    simple.ResetCamera(view)
    eqgui.settle(app, 1.0)
    written = []
    result = os.path.join(os.environ["RESULT_DIR"], "plugin_result.png")
    simple.SaveScreenshot(result, view, ImageResolution=[760, 560])
    palette_png(result)
    written.append("%s (coloured by %s)" % (result, list(display.ColorArrayName)))

    if smoother.SMProxy.GetNumberOfOutputPorts() < 2:
        raise RuntimeError("no output port 1 (the quality table): %s only" % written)
    quality = simple.OutputPort(smoother, 1)
    sheets = [v for v in simple.GetViews() if v.GetXMLName() == "SpreadSheetView"
              and simple.GetDisplayProperties(quality, v).Visibility]
    if not sheets:
        layout = simple.GetLayout(view)
        sheet = simple.CreateView("SpreadSheetView")
        layout.AssignView(layout.SplitVertical(0, 0.7), sheet)
        simple.Show(quality, sheet)
        sheets = [sheet]
    # The table maximized in its layout, without the row numbers, the run time (which varies
    # from run to run) and the two structured-vertex growth errors, so that the columns,
    # Stage among them (ParaView orders them by name), fit the figure's width.
    sheet = sheets[0]
    sheet.HiddenColumnLabels = ["Row ID", "SmoothingSeconds", "MaxGrowthErrorStructured",
                                "MeanAbsGrowthErrorStructured"]
    main = [w for w in app.topLevelWidgets() if w.metaObject().className() == "ParaViewMainWindow"]
    if main:
        main[0].resize(1600, 900)
    layout = simple.GetLayout(sheet)
    layout.MaximizeCell(layout.GetViewLocation(sheet))
    simple.Render(sheet)
    eqgui.settle(app, 1.0)
    # SaveScreenshot writes nothing for a spreadsheet view in the 5.11 GUI: grab its widget.
    from PyQt5.QtWidgets import QTableView

    widgets = [w for w in app.allWidgets() if isinstance(w, QTableView) and w.isVisible()
               and w.metaObject().className() == "pqSpreadSheetViewWidget"]
    if not widgets:
        raise RuntimeError("no spreadsheet on screen")
    sheet_widget = max(widgets, key=lambda w: w.width())
    sheet_widget.resizeColumnsToContents()
    eqgui.settle(app, 0.5)
    header = sheet_widget.horizontalHeader()
    width = min(sheet_widget.width(), header.length() + sheet_widget.verticalHeader().width() + 4)
    height = header.height() + sum(sheet_widget.rowHeight(r)
                                   for r in range(sheet_widget.model().rowCount())) + 4
    table = os.path.join(os.environ["RESULT_DIR"], "plugin_quality_table.png")
    sheet_widget.grab().copy(0, 0, width, height).save(table)
    palette_png(table)
    written.append(table)
    return written


marker = os.environ["RESULT_MARKER"]
try:
    status = "OK\n" + "\n".join(main())
except Exception:  # noqa: BLE001 - reported to the driver through the marker
    status = "FAIL\n" + traceback.format_exc()
with open(marker, "w") as out:
    out.write(status + "\n")
