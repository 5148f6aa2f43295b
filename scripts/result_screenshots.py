"""The GUI stage of scripts/result_screenshots.sh (runs in `paraview --script`): the filter
from the Filters menu and Apply on $RESULT_MESH, then the render view and the quality table
(output port 1) in a spreadsheet view saved to $RESULT_DIR as small palette PNGs; "OK" and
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
    eqgui.settle(app, 1.0)
    table = os.path.join(os.environ["RESULT_DIR"], "plugin_quality_table.png")
    simple.SaveScreenshot(table, sheets[0], ImageResolution=[1400, 110])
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
