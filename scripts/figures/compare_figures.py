"""Render the figures of a `quadsmooth compare` folder (run with pvpython).

    xvfb-run -a pvpython scripts/figures/compare_figures.py DIR

`quadsmooth compare` runs this itself through compare_figures.sh beside it (in
share/quadsmooth), which picks pvpython and the display (xvfb-run without
DISPLAY, with retries). DIR holds metrics.json and the meshes it names (raw.vtp, one .vtp per
method, each with the cell arrays OddyDistortion, SideSizeError and
GrowthError). Writes into DIR:

- contact_sheet.png: one column per mesh (the raw mesh first), one row per
  quantity;
- METHOD.png for each mesh (raw.png too): the same three panels, one column;
- tradeoff.png: mean side size error against p99 Oddy distortion over the m_d
  sweep (plot_tradeoff.py), when metrics.json has a sweep;
- figures.json: the size in px asked for each PNG.

Every figure uses the same colour range per quantity: from 0 to the median,
over the smoothed meshes, of each mesh's 99th percentile of that quantity,
rounded up (the raw mesh and a single poor method do not wash out the
differences between the others); values above the range get the top colour.
"""

import argparse
import json
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

import numpy  # noqa: E402
from paraview import servermanager  # noqa: E402
from paraview.vtk.util.numpy_support import vtk_to_numpy  # noqa: E402

import render_figure  # noqa: E402
import plot_tradeoff  # noqa: E402

# (cell array, colour bar title) of the rows, in the order of the paper's Table 1
QUANTITIES = [
    ("OddyDistortion", "Oddy distortion"),
    ("SideSizeError", "Side size error"),
    ("GrowthError", "Growth error (deg)"),
]
RANGE_PERCENTILE = 99.0
MIN_ROW_PX = 130


def parse_args(argv):
    p = argparse.ArgumentParser(description="Render the figures of a quadsmooth compare folder.")
    p.add_argument("folder", help="the folder written by quadsmooth compare")
    p.add_argument("--sheet-width", type=int, default=1800,
                   help="contact sheet width in px (default 1800)")
    p.add_argument("--sheet-height", type=int, default=0,
                   help="contact sheet height in px (default: from the meshes' shape)")
    p.add_argument("--method-width", type=int, default=700,
                   help="width of each METHOD.png in px (default 700)")
    p.add_argument("--no-edges", action="store_true", help="draw cells without their edges")
    p.add_argument("--sheet-only", metavar="PNG",
                   help="render only the contact sheet, into this file (for the README)")
    return p.parse_args(argv)


def load_runs(folder):
    path = os.path.join(folder, "metrics.json")
    if not os.path.isfile(path):
        sys.exit("compare_figures: %s not found (run quadsmooth compare first)" % path)
    with open(path) as f:
        metrics = json.load(f)
    runs = [(r["method"], os.path.join(folder, r["mesh"])) for r in metrics["runs"] if r["mesh"]]
    if not runs:
        sys.exit("compare_figures: %s lists no meshes" % path)
    return metrics, runs


def cell_values(path, array):
    reader = render_figure.pvs.XMLPolyDataReader(FileName=[path])
    reader.UpdatePipeline()
    data = servermanager.Fetch(reader)
    values = data.GetCellData().GetArray(array)
    if values is None:
        sys.exit("compare_figures: %s has no cell array %s" % (path, array))
    out = vtk_to_numpy(values).astype(float)
    render_figure.pvs.Delete(reader)
    return out[numpy.isfinite(out)]


def nice_ceiling(x):
    """The smallest of 1, 1.5, 2, 2.5, 3, 4, 5, 6, 8 times a power of ten that is >= x."""
    if not x > 0:
        return 1.0
    power = 10.0 ** math.floor(math.log10(x))
    for step in (1, 1.5, 2, 2.5, 3, 4, 5, 6, 8, 10):
        if step * power >= x * (1 - 1e-12):
            return step * power
    return 10 * power


def shared_ranges(runs):
    """(0, top) per quantity: top is the median over the smoothed meshes (all meshes if only
    raw) of each mesh's 99th percentile, rounded up to a round number."""
    smoothed = [path for method, path in runs if method != "raw"] or [path for _, path in runs]
    ranges = []
    for array, _ in QUANTITIES:
        tops = []
        for path in smoothed:
            values = cell_values(path, array)
            if values.size:
                tops.append(numpy.percentile(values, RANGE_PERCENTILE))
        ranges.append((0.0, nice_ceiling(numpy.median(tops)) if tops else 1.0))
    return ranges


def mesh_aspect(path):
    reader = render_figure.pvs.XMLPolyDataReader(FileName=[path])
    reader.UpdatePipeline()
    b = reader.GetDataInformation().GetBounds()
    render_figure.pvs.Delete(reader)
    return max(b[1] - b[0], 1e-12) / max(b[3] - b[2], 1e-12)


def panel_height(panel_width, aspect):
    """Height of a panel showing a mesh of this width/height ratio, with its title strip."""
    return int(round(panel_width / aspect * 0.92 + 40 * panel_width / 600.0))


def main(argv):
    args = parse_args(argv)
    folder = os.path.abspath(args.folder)
    metrics, runs = load_runs(folder)
    ranges = shared_ranges(runs)
    rows = [(array, "", title, value_range)
            for (array, title), value_range in zip(QUANTITIES, ranges)]
    edges = not args.no_edges
    aspect = mesh_aspect(runs[0][1])

    # Which PNG was asked for at which size, for whoever checks the folder.
    manifest = {}
    bar_share = 84.0 / args.sheet_width
    panel_w = args.sheet_width * (1 - bar_share) / len(runs)
    # Rows of at least MIN_ROW_PX, so that a wide mesh still leaves room for the colour bars.
    height = args.sheet_height or len(rows) * max(panel_height(panel_w, aspect), MIN_ROW_PX)
    sheet = args.sheet_only or os.path.join(folder, "contact_sheet.png")
    render_figure.render_grid(runs, rows, sheet, args.sheet_width, height, edges=edges,
                              titles_on_every_row=False, layout_name="contact sheet")
    if args.sheet_only:
        return
    manifest["contact_sheet.png"] = [args.sheet_width, height]
    for method, path in runs:
        width = args.method_width
        height = len(rows) * panel_height(width * (1 - 0.17), aspect)
        render_figure.render_grid([(method, path)], rows, os.path.join(folder, method + ".png"),
                                  width, height, edges=edges, titles_on_every_row=False,
                                  layout_name=method)
        manifest[method + ".png"] = [width, height]
    if metrics.get("tradeoff"):
        plot_tradeoff.plot([folder], os.path.join(folder, "tradeoff.png"))
        manifest["tradeoff.png"] = None  # matplotlib's size: see plot_tradeoff.py
    with open(os.path.join(folder, "figures.json"), "w") as f:
        json.dump(manifest, f, indent=2)
    print("compare_figures: colour ranges %s"
          % ", ".join("%s 0..%g" % (q[0], r[1]) for q, r in zip(QUANTITIES, ranges)))


if __name__ == "__main__":
    main(sys.argv[1:])
