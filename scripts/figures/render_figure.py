"""Render the README figure: quad mesh quality before and after smoothing.

Run with ParaView's pvpython (offscreen rendering needs an X server, e.g. Xvfb):

    xvfb-run -a pvpython scripts/figures/render_figure.py \\
        --input rc0.vtp --smoothed rc1.vtp --output docs/rectangle_circle.png

Both .vtp files must already carry the cell arrays written by quadsmooth
(OddyDistortion, SideSizeError). For the unsmoothed mesh run
``quadsmooth --max-sweeps 0 IN OUT0.vtp``; this script never runs quadsmooth.

The figure is a 2x2 grid: input (left column) and smoothed mesh (right
column), coloured by Oddy distortion (top row) and side size error (bottom
row). Both panels of a row share one colour range, values outside it are
clamped to the end colours, and a narrow column on the right holds each row's
colour bar. All four panels show the mesh at the same scale, with an
orthographic camera looking down -z (the meshes are planar, in z = 0).

render_grid() draws any such grid (meshes x cell arrays); compare_figures.py
uses it for the figures of ``quadsmooth compare``.
"""

import argparse
import math
import os
import sys

import paraview.simple as pvs

# (cell array, panel title suffix, colour bar title) of the two rows
ROWS = [
    ("OddyDistortion", "Oddy distortion", "Oddy distortion"),
    ("SideSizeError", "side size error", "Side size error"),
]
PRESET = "Viridis (matplotlib)"
DEFAULT_RANGES = [(0.0, 2.0), (0.0, 0.3)]

BLACK = [0.0, 0.0, 0.0]
WHITE = [1.0, 1.0, 1.0]
EDGE = [0.15, 0.15, 0.15]
NAN = [0.8, 0.8, 0.8]
SEPARATOR = [1.0, 1.0, 1.0]  # plain white gaps between the panels

# Discrete colour map steps: few enough that every colour-map colour gets an
# exact entry in the PNG palette (see write_palette_png), many enough that the
# colour bar looks continuous. Not 96, 100, 120 or 160: with those, ParaView
# 5.11 (VTK 9.2) gives 'Viridis (matplotlib)' one stray pinkish/blue step at
# about 55 % of the range; 64, 112, 128, 192 and 256 are clean.
LUT_STEPS = 128

# Pixel sizes below are for a 1600x900 image and scale with --height.
TITLE_PX = 44      # strip at the top of each panel kept free for the title
MARGIN_PX = 14     # free space around the mesh elsewhere
BAR_PX = 120       # width of the colour bar column on the right


def parse_args(argv):
    p = argparse.ArgumentParser(
        description="Render the before/after quad smoothing figure (run with pvpython).")
    p.add_argument("--input", required=True,
                   help="unsmoothed mesh with the quality cell arrays (.vtp)")
    p.add_argument("--smoothed", required=True,
                   help="smoothed mesh with the quality cell arrays (.vtp)")
    p.add_argument("--output", required=True, help="PNG file to write")
    p.add_argument("--width", type=int, default=1600, help="image width in px (default 1600)")
    p.add_argument("--height", type=int, default=900, help="image height in px (default 900)")
    p.add_argument("--oddy-range", type=float, nargs=2, metavar=("MIN", "MAX"),
                   default=DEFAULT_RANGES[0],
                   help="OddyDistortion colour range (default 0 2)")
    p.add_argument("--size-range", type=float, nargs=2, metavar=("MIN", "MAX"),
                   default=DEFAULT_RANGES[1],
                   help="SideSizeError colour range (default 0 0.3)")
    p.add_argument("--compression", type=int, default=9, choices=range(10),
                   metavar="0..9", help="PNG compression level (default 9)")
    p.add_argument("--full-rgb", action="store_true",
                   help="keep ParaView's RGB PNG (about 3x larger) instead of "
                        "rewriting it as a 256-colour palette PNG with Pillow")
    args = p.parse_args(argv)
    for name in ("oddy_range", "size_range"):
        lo, hi = getattr(args, name)
        if not lo < hi:
            p.error("--%s: MIN must be below MAX" % name.replace("_", "-"))
    if args.width < 400 or args.height < 200:
        p.error("image too small")
    return args


def set_if(proxy, name, value):
    """Set a proxy property only if this ParaView version has it."""
    if name in proxy.ListProperties():
        setattr(proxy, name, value)


def open_mesh(path, arrays):
    if not os.path.isfile(path):
        sys.exit("render_figure: no such file: %s" % path)
    reader = pvs.XMLPolyDataReader(FileName=[path])
    reader.UpdatePipeline()
    info = reader.GetDataInformation()
    if info.GetNumberOfCells() == 0:
        sys.exit("render_figure: %s has no cells" % path)
    for array in arrays:
        if reader.CellData.GetArray(array) is None:
            sys.exit("render_figure: %s has no cell array %r (write the file with "
                     "quadsmooth, e.g. --max-sweeps 0 for the input)" % (path, array))
    return reader


def make_lut(array, steps=LUT_STEPS):
    lut = pvs.GetColorTransferFunction(array)
    lut.ApplyPreset(PRESET, True)
    set_if(lut, "AutomaticRescaleRangeMode", "Never")
    # Values outside the range get the end colours (clamped); NaN is light grey.
    lut.UseAboveRangeColor = 0
    lut.UseBelowRangeColor = 0
    lut.NanColor = NAN
    lut.Discretize = 1
    lut.NumberOfTableValues = steps
    return lut


def lut_colors(lut, value_range):
    """The 8-bit RGB colours the discretised colour map can produce."""
    ctf = lut.GetClientSideObject()
    ctf.Build()
    lo, hi = value_range
    n = int(lut.NumberOfTableValues)
    rgb = [0.0, 0.0, 0.0]
    colors = []
    for i in range(n):
        ctf.GetColor(lo + (i + 0.5) * (hi - lo) / n, rgb)
        colors.append(tuple(int(round(255.0 * c)) for c in rgb))
    return colors


def fix_range(lut, array, value_range):
    """Pin the colour range; call after ColorBy, which may rescale to the data."""
    set_if(lut, "AutomaticRescaleRangeMode", "Never")
    lut.RescaleTransferFunction(value_range[0], value_range[1])
    pvs.GetOpacityTransferFunction(array).RescaleTransferFunction(
        value_range[0], value_range[1])


def make_view():
    view = pvs.CreateRenderView()
    set_if(view, "UseColorPaletteForBackground", 0)
    set_if(view, "BackgroundColorMode", "Single Color")
    view.Background = WHITE
    view.OrientationAxesVisibility = 0
    view.CameraParallelProjection = 1
    set_if(view, "InteractionMode", "2D")
    set_if(view, "EnableRenderOnInteraction", 0)
    set_if(view, "UseFXAA", 0)  # see disable_fxaa()
    return view


def disable_fxaa(views):
    """No FXAA: crisp one-pixel edges and flat cells keep the PNG small.

    UseFXAA is linked to the render view settings, and creating a view pushes
    the settings' value to every existing view, so set both, after the fact.
    """
    try:
        settings = pvs.GetSettingsProxy("RenderViewSettings")
        set_if(settings, "UseFXAA", 0)
    except Exception:  # older/newer ParaView without that settings proxy
        pass
    for view in views:
        set_if(view, "UseFXAA", 0)


def fit_camera(view, bounds, world_per_px, title_px):
    """Orthographic camera looking down -z at the mesh.

    world_per_px is the same in every panel, so all panels show the mesh at
    the same size; the parallel scale (half the visible world height) follows
    from the view's own height, which the layout may have made a pixel or two
    smaller than its neighbours'. The mesh is centred horizontally and drawn
    title_px/2 pixels below the panel centre (room for the title).
    """
    xmin, xmax, ymin, ymax = bounds[0], bounds[1], bounds[2], bounds[3]
    cx = 0.5 * (xmin + xmax)
    cy = 0.5 * (ymin + ymax) + 0.5 * title_px * world_per_px
    depth = 10.0 * max(xmax - xmin, ymax - ymin, 1e-12)
    view.CameraFocalPoint = [cx, cy, 0.0]
    view.CameraPosition = [cx, cy, depth]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    view.CameraParallelScale = 0.5 * view.ViewSize[1] * world_per_px
    view.CenterOfRotation = [cx, cy, 0.0]


def add_title(view, text, font_size):
    src = pvs.Text(Text=text)
    rep = pvs.Show(src, view)
    rep.WindowLocation = "Upper Center"
    rep.FontSize = font_size
    rep.Color = BLACK
    set_if(rep, "Bold", 1)
    return src


def nice_ticks(value_range):
    """Labels at a round step (1, 2 or 5 times a power of ten) giving 3 to 6 intervals.

    VTK 9.2's automatic labels depend on the bar's pixel length and can come out as many
    four-character labels (0.05, 0.15, ...), which push the rotated bar title out of its
    narrow view; fixed labels keep the column's width the same for every figure.
    """
    lo, hi = value_range
    span = hi - lo
    step = 10.0 ** math.floor(math.log10(span))
    for factor in (1.0, 0.5, 0.2, 0.1):
        if span / (step * factor) >= 3.0 - 1e-9:
            step *= factor
            break
    first = math.ceil(lo / step - 1e-9)
    ticks = []
    k = first
    while k * step <= hi + 1e-9 * span:
        ticks.append(round(k * step, 12))
        k += 1
    return ticks


def add_scalar_bar(view, lut, title, font_size, value_range=None):
    """Vertical colour bar in the narrow colour bar view of a row."""
    bar = pvs.GetScalarBar(lut, view)
    bar.Title = title
    bar.ComponentTitle = ""
    bar.Orientation = "Vertical"
    bar.WindowLocation = "Any Location"
    bar.Position = [0.52, 0.08]  # title and labels go to the left of the bar
    bar.ScalarBarLength = 0.74
    bar.ScalarBarThickness = max(8, int(round(font_size * 0.9)))
    bar.TitleColor = BLACK
    bar.LabelColor = BLACK
    bar.TitleFontSize = font_size
    bar.LabelFontSize = font_size
    bar.TitleBold = 0
    bar.LabelBold = 0
    set_if(bar, "HorizontalTitle", 0)
    set_if(bar, "TextPosition", "Ticks left/bottom, annotations right/top")
    bar.DrawTickMarks = 1
    bar.DrawTickLabels = 1
    if value_range is not None and "UseCustomLabels" in bar.ListProperties():
        bar.UseCustomLabels = 1
        bar.CustomLabels = nice_ticks(value_range)
        bar.AddRangeLabels = 0
        bar.AutomaticLabelFormat = 0
        bar.LabelFormat = "%g"
    else:
        bar.AddRangeLabels = 1
        bar.RangeLabelFormat = "%g"
        bar.AutomaticLabelFormat = 1
    set_if(bar, "DrawAnnotations", 0)
    bar.Visibility = 1
    return bar


def write_palette_png(path, fixed_colors, compression):
    """Rewrite ParaView's RGB PNG as a 256-colour palette PNG, about 3x smaller.

    The palette holds every colour-map colour exactly (so cells and colour
    bars keep their colours, without banding), a grey ramp for the text and
    the edges, and adaptive colours for the rest (mostly edge/cell blends);
    each pixel gets its nearest palette colour, without dithering.
    Returns False, leaving the file alone, if Pillow is not available.
    """
    try:
        import numpy
        from PIL import Image
    except ImportError:
        return False
    rgb = Image.open(path).convert("RGB")
    fixed = []
    greys = [tuple([int(round(255.0 * i / 31))] * 3) for i in range(32)]
    for c in list(fixed_colors) + greys:
        if c not in fixed:
            fixed.append(c)
    fixed = fixed[:224]
    free = 256 - len(fixed)
    method = getattr(Image, "Quantize", Image).FASTOCTREE
    no_dither = getattr(Image, "Dither", Image).NONE
    adaptive = rgb.quantize(colors=free, method=method, dither=no_dither).getpalette()
    palette = [v for c in fixed for v in c] + list(adaptive[:3 * free])
    palette += [0] * (768 - len(palette))
    # Exact nearest palette colour of each distinct image colour (Pillow's own
    # palette mapping is approximate and would shift exact colour-map colours).
    pixels = numpy.asarray(rgb, dtype=numpy.int32).reshape(-1, 3)
    uniq, inverse = numpy.unique(pixels, axis=0, return_inverse=True)
    pal = numpy.asarray(palette, dtype=numpy.int32).reshape(256, 3)
    nearest = numpy.empty(len(uniq), dtype=numpy.uint8)
    for i in range(0, len(uniq), 4096):
        d = ((uniq[i:i + 4096, None, :] - pal[None, :, :]) ** 2).sum(axis=2)
        nearest[i:i + 4096] = d.argmin(axis=1)
    index = nearest[inverse.reshape(-1)].reshape(rgb.size[1], rgb.size[0])
    indexed = Image.fromarray(index, mode="P")
    indexed.putpalette(palette)
    tmp = path + ".tmp.png"
    indexed.save(tmp, optimize=True, compress_level=compression)
    os.replace(tmp, path)
    return True


def split_evenly(layout, cell, sizes, vertical):
    """Split layout cell into parts of the given relative sizes; return their cells.

    Layout cells form a binary tree, the children of cell i are 2i+1 and 2i+2:
    each split takes the first part off and splits the rest again.
    """
    if len(sizes) == 1:
        return [cell]
    fraction = sizes[0] / float(sum(sizes))
    if vertical:
        layout.SplitVertical(cell, fraction)
    else:
        layout.SplitHorizontal(cell, fraction)
    return [2 * cell + 1] + split_evenly(layout, 2 * cell + 2, sizes[1:], vertical)


def lut_steps(row_count):
    """Colour-map steps per row, so that every row's colours fit in the palette."""
    return LUT_STEPS if row_count * LUT_STEPS <= 192 else 64


def render_grid(columns, rows, output, width, height, compression=9, full_rgb=False,
                edges=True, titles_on_every_row=True, layout_name="quality figure"):
    """Render a grid of meshes: one column per mesh, one row per cell array.

    columns: [(label, path)], the meshes (read with open_mesh); rows:
    [(array, title suffix, colour bar title, (lo, hi))]. A panel's title is
    "label: suffix" (just the label if the suffix is empty), on the first row
    only unless titles_on_every_row; every panel of a row shares the row's
    colour range (values outside are clamped to the end colours), shown by a
    colour bar titled as given right of the row. Every panel shows the meshes
    at the same scale.
    """
    readers = [open_mesh(path, [row[0] for row in rows]) for _, path in columns]

    # Union of the meshes' bounds: every panel uses the same world window.
    b = [float("inf"), float("-inf")] * 3
    for r in readers:
        rb = r.GetDataInformation().GetBounds()
        for i in range(3):
            b[2 * i] = min(b[2 * i], rb[2 * i])
            b[2 * i + 1] = max(b[2 * i + 1], rb[2 * i + 1])
    mesh_w = max(b[1] - b[0], 1e-12)
    mesh_h = max(b[3] - b[2], 1e-12)

    # Panel geometry in pixels: mesh columns of panel_w and a colour bar column
    # of bar_px on the right. Sizes scale with the panel height (450 px in the
    # 1600x900 two-row README figure).
    px = height / (450.0 * len(rows))
    title_px = TITLE_PX * px
    margin_px = MARGIN_PX * px
    # At least 84 px: narrower, VTK 9.2 squeezes the rotated bar title until it mirrors.
    bar_px = min(max(BAR_PX * px, 84.0), 0.3 * width)
    panel_h = height / float(len(rows))
    panel_w = (width - bar_px) / float(len(columns))
    # World units per pixel so that the mesh fits in a panel, below the title.
    world_per_px = max(mesh_w / (panel_w - 2.0 * margin_px),
                       mesh_h / (panel_h - title_px - 2.0 * margin_px))
    title_font = max(10, int(round(22 * px)))
    bar_font = max(9, int(round(17 * px)))  # 18 and 19 clip the rotated title's glyph tops (VTK 9.2)

    # Do not let the first Render() of each view reset the camera set here.
    if hasattr(pvs, "_DisableFirstRenderCameraReset"):
        pvs._DisableFirstRenderCameraReset()
    layout = pvs.CreateLayout(layout_name)
    # Lay the views out at the final size, so nothing is magnified when saving.
    layout.SetSize(width, height)
    row_cells = split_evenly(layout, 0, [1.0] * len(rows), vertical=True)
    cells = [split_evenly(layout, cell, [panel_w] * len(columns) + [bar_px], vertical=False)
             for cell in row_cells]

    steps_per_row = lut_steps(len(rows))
    views = []
    mesh_views = []  # (view, title strip height) of the mesh panels
    sources = []
    palette_colors = [tuple(int(round(255.0 * c)) for c in v) for v in (WHITE, BLACK, EDGE, NAN)]
    for ri, (array, title_suffix, bar_title, value_range) in enumerate(rows):
        lut = make_lut(array, steps_per_row)
        for ci, ((label, _), reader) in enumerate(zip(columns, readers)):
            view = make_view()
            views.append(view)
            layout.AssignView(cells[ri][ci], view)
            rep = pvs.Show(reader, view)
            rep.Representation = "Surface With Edges" if edges else "Surface"
            pvs.ColorBy(rep, ("CELLS", array))
            rep.LookupTable = lut
            rep.EdgeColor = EDGE
            rep.LineWidth = 1.0
            # Flat colours, so the cells match the colour bar exactly.
            rep.Ambient = 1.0
            rep.Diffuse = 0.0
            rep.Specular = 0.0
            rep.SetScalarBarVisibility(view, False)
            if ri == 0 or titles_on_every_row:
                title = "%s: %s" % (label, title_suffix) if title_suffix else label
                sources.append(add_title(view, title, title_font))
                mesh_views.append((view, title_px))
            else:
                mesh_views.append((view, 0.0))
        # One colour bar per row, in its own narrow view right of the row.
        bar_view = make_view()
        views.append(bar_view)
        layout.AssignView(cells[ri][-1], bar_view)
        add_scalar_bar(bar_view, lut, bar_title, bar_font, value_range)
        fix_range(lut, array, value_range)
        steps = lut_colors(lut, value_range)
        jumps = [i for i in range(1, len(steps))
                 if max(abs(u - v) for u, v in zip(steps[i], steps[i - 1])) > 40]
        if jumps:
            print("render_figure: warning: %s colour map jumps at step(s) %s of %d"
                  % (array, jumps, len(steps)))
        palette_colors += steps

    # Now that every cell has its view, have the layout size them (with the
    # separators the screenshot draws) and aim each camera for its view's size.
    separator = max(1, int(round(2 * px)))
    layout.SeparatorWidth = separator
    layout.SetSize(width, height)
    for view, strip in mesh_views:
        fit_camera(view, b, world_per_px, strip)
    disable_fxaa(views)
    for view in views:
        pvs.Render(view)

    out = os.path.abspath(output)
    os.makedirs(os.path.dirname(out), exist_ok=True)
    pvs.SaveScreenshot(out, layout,
                       ImageResolution=[width, height],
                       SeparatorWidth=separator,
                       SeparatorColor=SEPARATOR,
                       FontScaling="Do not scale fonts",
                       CompressionLevel=str(compression))
    if not os.path.isfile(out):
        sys.exit("render_figure: ParaView did not write %s" % out)
    if not full_rgb and not write_palette_png(out, palette_colors, compression):
        print("render_figure: Pillow (python3-pil) not found, PNG left as full RGB")
    print("render_figure: wrote %s (%dx%d, %d bytes)"
          % (out, width, height, os.path.getsize(out)))

    # Free this figure's proxies, so one script can render many figures.
    for view in views:
        pvs.Delete(view)
    pvs.RemoveLayout(layout)
    for src in sources + readers:
        pvs.Delete(src)


def main(argv):
    args = parse_args(argv)
    rows = [(array, suffix, "%s (clamped at %g)" % (bar_title, value_range[1]), value_range)
            for (array, suffix, bar_title), value_range
            in zip(ROWS, [tuple(args.oddy_range), tuple(args.size_range)])]
    render_grid([("input", args.input), ("smoothed", args.smoothed)], rows, args.output,
                args.width, args.height, args.compression, args.full_rgb)


if __name__ == "__main__":
    main(sys.argv[1:])
