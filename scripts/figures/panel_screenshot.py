"""Helper of scripts/figures/panel_screenshot.sh (the screenshot of the plugin's Properties panel).

Three stages:
  /usr/bin/python3 panel_screenshot.py settings CONFIG_DIR WIDTH HEIGHT DOCK_WIDTH ADVANCED
      Turn the ParaView settings that a first, empty GUI run left in CONFIG_DIR
      (~/.config/ParaView of a throwaway HOME) into the ones the screenshot wants: no welcome
      dialog, the Properties panel on its own (Display and View properties in their own
      tabs), advanced properties shown or not, a WIDTH x HEIGHT main window whose left dock
      column (Pipeline Browser above the Properties panel) is DOCK_WIDTH pixels wide.
  paraview --script=panel_screenshot.py          (no stage argument; inside the GUI)
      Open $PANEL_MESH, apply the Elastic Quad Smoother from $PANEL_PLUGIN so its Properties
      panel shows (Method $PANEL_METHOD and Sweep Mode $PANEL_SWEEP_MODE when set), then write "OK" (or the traceback) to $PANEL_MARKER for the driver, which
      takes the screenshot.
  /usr/bin/python3 panel_screenshot.py crop SCREEN.png OUT.png DOCK_WIDTH
      Cut the left dock column out of the screenshot, from the Pipeline Browser down to the
      last row of the panel, and save it as a small palette PNG.
"""
import os
import sys


def qt_ini_bytes(text):
    """The bytes of a QSettings ini @ByteArray(...) body (Qt's escapes undone)."""
    out = bytearray()
    i = 0
    simple = {"a": 7, "b": 8, "f": 12, "n": 10, "r": 13, "t": 9, "v": 11}
    while i < len(text):
        c = text[i]
        if c != "\\":
            out.append(ord(c))
            i += 1
            continue
        n = text[i + 1]
        if n == "x":  # \x plus as many hex digits as follow (Qt escapes a hex digit after it)
            j = i + 2
            while j < len(text) and text[j] in "0123456789abcdefABCDEF":
                j += 1
            out.append(int(text[i + 2:j], 16) & 0xFF)
            i = j
        elif n in "01234567":  # octal, at most 3 digits
            j = i + 1
            while j < len(text) and j < i + 4 and text[j] in "01234567":
                j += 1
            out.append(int(text[i + 1:j], 8))
            i = j
        else:
            out.append(simple.get(n, ord(n)))
            i += 2
    return bytes(out)


def qt_ini_escape(data):
    """Every byte as \\xHH: unambiguous for Qt's reader (a backslash is no hex digit)."""
    return "".join("\\x%02x" % b for b in data)


def widen_left_dock(layout, dock_width, browser_height):
    """QMainWindow::saveState() bytes with the left dock area DOCK_WIDTH wide and the Pipeline
    Browser BROWSER_HEIGHT high (the Properties panel gets the rest of the column).

    Qt 5's layout: int 0xff marker, int version, uchar 0xfd (dock widgets), int number of dock
    areas, then per area: int area (0 = left), QSize of the area, its items. Returns None when
    the bytes do not start the way this expects (another Qt); the caller then keeps them.
    """
    import struct

    if len(layout) < 25 or layout[:9] != b"\0\0\0\xff\0\0\0\0\xfd":
        return None
    if struct.unpack(">i", layout[13:17])[0] != 0:  # the first area stored is not the left one
        return None
    data = bytearray(layout)
    data[17:21] = struct.pack(">i", dock_width)
    # Items: uchar 0xfb (widget), QString objectName (int byte length + UTF-16BE), uchar flags,
    # int pos, int size, ... The Pipeline Browser's size is its height in the column.
    name = "pipelineBrowserDock".encode("utf-16-be")
    at = data.find(struct.pack(">i", len(name)) + name)
    if at >= 0:
        size_at = at + 4 + len(name) + 1 + 4
        data[size_at:size_at + 4] = struct.pack(">i", browser_height)
    return bytes(data)


def settings_stage(config_dir, width, height, dock_width, advanced):
    import json
    import re

    ini_path = os.path.join(config_dir, "ParaView5.11.0.ini")
    with open(ini_path) as f:
        ini = f.read()
    match = re.search(r'^Layout="?@ByteArray\((.*)\)"?$', ini, re.M)
    if match:
        layout = widen_left_dock(qt_ini_bytes(match.group(1)), dock_width, 90)
        if layout is None:
            print("panel_screenshot: unexpected main window layout, dock width left as is",
                  file=sys.stderr)
        else:
            ini = (ini[:match.start()] + 'Layout="@ByteArray(%s)"' % qt_ini_escape(layout)
                   + ini[match.end():])
    else:
        print("panel_screenshot: no saved main window layout, dock width left as is",
              file=sys.stderr)
    ini = re.sub(r"^Size=@Size\(\d+ \d+\)$", "Size=@Size(%d %d)" % (width, height), ini,
                 flags=re.M)
    if "[MainWindow]" not in ini:
        ini += "\n[MainWindow]\nSize=@Size(%d %d)\n" % (width, height)
    general = ("GeneralSettings.ShowWelcomeDialog=0\nshowAdvancedProperties=%s\n"
               % ("true" if advanced else "false"))
    ini = ini.replace("[General]\n", "[General]\n" + general, 1) if "[General]\n" in ini \
        else "[General]\n" + general + ini
    with open(ini_path, "w") as f:
        f.write(ini)
    # The Properties panel alone (ALL_SEPARATE = 3): the crop ends with the filter's groups.
    json_path = os.path.join(config_dir, "ParaView-UserSettings.json")
    user = {}
    if os.path.exists(json_path):
        with open(json_path) as f:
            user = json.load(f)
    user.setdefault("settings", {}).setdefault("GeneralSettings", {}).update(
        {"PropertiesPanelMode": 3, "ShowWelcomeDialog": 0})
    with open(json_path, "w") as f:
        json.dump(user, f, indent=2)


def crop_stage(screen_path, out_path, dock_width):
    from PIL import Image

    image = Image.open(screen_path).convert("RGB")
    width, height = image.size
    right = min(dock_width, width)
    column = image.crop((0, 0, right, height))
    pixels = column.load()
    # The panel's background: the most common colour of the column.
    background = max(column.getcolors(right * height))[1]

    def row_is_blank(y):
        # leave out the column's edges and a vertical scroll bar at its right
        return all(pixels[x, y] == background for x in range(4, right - 24))

    def dark_pixels(y):
        return sum(sum(pixels[x, y]) < 3 * 130 for x in range(4, right - 24))

    # Top: the Pipeline Browser's title, right above the pipeline's white tree (the first
    # row that is mostly white). Go up from the tree until rows with text (the title) have
    # been passed and a blank row follows; the toolbars lie above that gap.
    white = (255, 255, 255)
    tree_top = next(y for y in range(height)
                    if sum(pixels[x, y] == white for x in range(4, right - 4)) > 0.8 * right)
    top = tree_top - 1
    seen_title = False
    while top > 0 and not (seen_title and row_is_blank(top)):
        seen_title = seen_title or dark_pixels(top) >= 4
        top -= 1
    top = max(0, top - 3)  # a margin of the toolbars' background above the title
    # Bottom: the last row with anything on it, above the column's empty end (the screen
    # below the main window, if any, is black: start from the window's last row).
    bottom = max(y for y in range(height) if pixels[right // 2, y] != (0, 0, 0))
    while bottom > top and row_is_blank(bottom):
        bottom -= 1
    result = column.crop((0, top, right, min(height, bottom + 8)))
    result = result.quantize(colors=64, method=Image.MEDIANCUT, dither=Image.NONE)
    result.save(out_path, optimize=True)
    print("panel_screenshot: %s, %dx%d" % (out_path, result.size[0], result.size[1]))


def gui_stage():
    import traceback

    marker = os.environ["PANEL_MARKER"]
    try:
        from paraview.simple import (GetActiveViewOrCreate, Hide, LoadPlugin, OpenDataFile,
                                     Render, ResetCamera, SetActiveSource, Show)

        LoadPlugin(os.environ["PANEL_PLUGIN"], ns=globals())
        mesh = OpenDataFile(os.environ["PANEL_MESH"])
        if mesh is None:
            raise RuntimeError("could not open " + os.environ["PANEL_MESH"])
        # As Apply does: update the reader first, so SizeArray's default finds "size".
        mesh.UpdatePipeline()
        view = GetActiveViewOrCreate("RenderView")
        smoother = globals()["ElasticQuadSmoother"](Input=mesh)
        # Another Method or Sweep Mode shows what the panel hides for it.
        if os.environ.get("PANEL_METHOD"):
            smoother.Method = os.environ["PANEL_METHOD"]
        if os.environ.get("PANEL_SIZE_SOURCE"):
            smoother.SizeSource = os.environ["PANEL_SIZE_SOURCE"]
        if os.environ.get("PANEL_SWEEP_MODE"):
            smoother.SweepMode = os.environ["PANEL_SWEEP_MODE"]
        display = Show(smoother, view)
        display.SetRepresentationType("Surface With Edges")
        Hide(mesh, view)
        view.InteractionMode = "2D"
        ResetCamera(view)
        SetActiveSource(smoother)  # the Properties panel shows the active source
        Render(view)
        status = "OK"
    except Exception:  # noqa: BLE001 - reported to the driver through the marker
        status = "FAIL\n" + traceback.format_exc()
    with open(marker, "w") as f:
        f.write(status + "\n")


if len(sys.argv) > 1 and sys.argv[1] == "settings":
    settings_stage(sys.argv[2], int(sys.argv[3]), int(sys.argv[4]), int(sys.argv[5]),
                   sys.argv[6] == "1")
elif len(sys.argv) > 1 and sys.argv[1] == "crop":
    crop_stage(sys.argv[2], sys.argv[3], int(sys.argv[4]))
else:
    gui_stage()
