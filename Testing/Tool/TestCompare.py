"""End-to-end test of `quadsmooth compare` (run with Debian's python3: needs Pillow, numpy).

    python3 TestCompare.py QUADSMOOTH INPUT CASE_DIR METHOD[,METHOD...] [all|retry-only]

Runs `quadsmooth compare INPUT --out CASE_DIR/out` with few sweeps and a two-point m_d sweep,
then checks what it wrote: the Markdown table parses, has the Table 1 columns and one row per
method after the raw mesh; metrics.json and tradeoff.csv parse and agree with the table;
every mesh file exists; every PNG is a valid image of the expected size and not blank. Then
the two ways the figures can be impossible (no pvpython, no xvfb-run without a display) must
each fail with one clear error line after the other files are written, and --no-figures must
succeed without touching pvpython.

With `retry-only` (the sanitizer build's run) the first run passes --no-figures, and the one
real rendering is the retried one: the figures are pvpython's (no instrumented code of ours
draws them), so an instrumented build checks only how quadsmooth starts the renderer and
takes its result; every PNG is checked in the uninstrumented run.
"""

import csv
import json
import os
import shutil
import subprocess
import sys

import numpy
from PIL import Image

COLUMNS = ["method", "mean Oddy distortion", "p99 Oddy distortion", "mean side size error",
           "sides within 10%", "max growth error", "mean abs growth error",
           "max growth error, structured", "mean abs growth error, structured", "inverted cells",
           "sweeps", "converged", "seconds"]
WEIGHTS = [0.0, 2.0]
SHAPE_WEIGHTS = [0.5]
SHAPE_PHASE_SWEEPS = 20  # the shape sweep's own shape phase (CommandLine.h)
SHEET_WIDTH = 1800   # compare_figures.py defaults
METHOD_WIDTH = 700
TRADEOFF_WIDTH = 420  # plot_tradeoff.py: one panel of 4.2 x 3.6 in at 100 dpi, legend below

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL: " + message)
    return condition


def run(quadsmooth, args, env=None):
    cmd = [quadsmooth, "compare"] + args
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    print("$ %s\n-> exit %d\n--- stdout\n%s--- stderr\n%s" % (" ".join(cmd), p.returncode,
                                                              p.stdout, p.stderr))
    return p


def parse_number(cell):
    """'7.45%' -> 7.45, '49.30 deg' -> 49.3, '1.2 s' -> 1.2, 'yes' -> 1, '-' -> None."""
    if cell in ("-", "n/a"):
        return None
    if cell in ("yes", "no"):
        return 1.0 if cell == "yes" else 0.0
    for suffix in ("%", " deg", " s"):
        if cell.endswith(suffix):
            cell = cell[:-len(suffix)]
    return float(cell)


def parse_table(path):
    with open(path) as f:
        lines = [line.rstrip("\n") for line in f if line.strip()]
    rows = []
    for line in lines:
        if not check(line.startswith("|") and line.endswith("|"), "table line %r" % line):
            return []
        rows.append([c.strip() for c in line[1:-1].split("|")])
    return rows


def check_table(folder, methods):
    rows = parse_table(os.path.join(folder, "table.md"))
    if not check(len(rows) == 2 + 1 + len(methods), "table has %d lines" % len(rows)):
        return None
    check(rows[0] == COLUMNS, "table header %r" % rows[0])
    check(all(c.endswith("---") or c.endswith("---:") for c in rows[1]), "alignment row")
    names = [r[0] for r in rows[2:]]
    check(names == ["raw"] + methods, "rows %r, expected raw then %r" % (names, methods))
    values = {}
    for row in rows[2:]:
        check(len(row) == len(COLUMNS), "row %r has %d cells" % (row[0], len(row)))
        try:
            values[row[0]] = dict(zip(COLUMNS[1:], [parse_number(c) for c in row[1:]]))
        except ValueError as e:
            check(False, "row %r: %s" % (row[0], e))
            return None
    raw = values["raw"]
    check(raw["sweeps"] is None and raw["seconds"] is None, "raw row has no sweeps/time")
    for method in methods:
        v = values[method]
        check(v["sweeps"] is not None and 0 < v["sweeps"] <= 5, "%s sweeps %r" % (method, v["sweeps"]))
        check(v["inverted cells"] == 0, "%s inverted %r" % (method, v["inverted cells"]))
        check(v["seconds"] is not None and v["seconds"] >= 0, "%s seconds" % method)
    return values


def check_metrics(folder, methods, table):
    with open(os.path.join(folder, "metrics.json")) as f:
        d = json.load(f)
    check([r["method"] for r in d["runs"]] == ["raw"] + methods, "metrics.json runs")
    for r in d["runs"]:
        check(os.path.getsize(os.path.join(folder, r["mesh"])) > 1000, "mesh %s" % r["mesh"])
        tuple_name = "input" if r["method"] == "raw" else "output"
        if table:
            shown = table[r["method"]]["p99 Oddy distortion"]
            exact = r["metrics"][tuple_name]["P99OddyDistortion"]
            check(abs(shown - exact) <= 1e-3 * abs(exact) + 1e-9,
                  "%s p99 %r in the table, %r in metrics.json" % (r["method"], shown, exact))
    check([t["series"] for t in d["tradeoff"]] == ["m_d"] * len(WEIGHTS) +
          ["m_s"] * len(SHAPE_WEIGHTS), "metrics.json tradeoff series")
    m_d = [t for t in d["tradeoff"] if t["series"] == "m_d"]
    m_s = [t for t in d["tradeoff"] if t["series"] == "m_s"]
    check([t["diagonal_weight"] for t in m_d] == WEIGHTS, "metrics.json m_d sweep")
    check([t["shape_weight"] for t in m_s] == SHAPE_WEIGHTS, "metrics.json m_s sweep")
    for t in d["tradeoff"]:
        settings = t["metrics"]["settings"]
        check(settings["diagonal_weight"] == t["diagonal_weight"] and
              settings["shape_weight"] == t["shape_weight"], "sweep point ran with its weights")
        check(settings["method"] == "elastic", "sweep point ran elastic")
        check(t["metrics"]["sweeps"] == 3, "sweep point capped by --tradeoff-max-sweeps")
    for t in m_d:
        check(t["shape_weight"] == 0 and t["metrics"]["settings"]["shape_phase"] == 20 and
              t["metrics"]["settings"]["shape_exponent"] == 2,
              "the m_d sweep keeps the other defaults (p 2, the shape phase's 20 sweeps)")
    for t in m_s:
        check(t["diagonal_weight"] == 0 and
              t["metrics"]["settings"]["shape_phase"] == SHAPE_PHASE_SWEEPS,
              "the m_s sweep runs with m_d 0 and the shape phase")
    # The shape phase changes the mesh: the m_s point differs from the plain m_d 0 point.
    check(m_s[0]["metrics"]["output"] != m_d[0]["metrics"]["output"],
          "the m_s sweep point differs from the m_d 0 point")
    with open(os.path.join(folder, "tradeoff.csv")) as f:
        lines = list(csv.DictReader(f))
    check([r["series"] for r in lines] == [t["series"] for t in d["tradeoff"]],
          "tradeoff.csv series")
    check([float(r["diagonal_weight"]) for r in lines[:len(WEIGHTS)]] == WEIGHTS,
          "tradeoff.csv weights")
    for line, t in zip(lines, d["tradeoff"]):
        check(float(line["MeanSideSizeError"]) == t["metrics"]["output"]["MeanSideSizeError"] and
              float(line["shape_weight"]) == t["shape_weight"],
              "tradeoff.csv agrees with metrics.json")


def check_png(path, width=None, height=None, coloured_share=0.05):
    if not check(os.path.isfile(path), "%s exists" % path):
        return
    with Image.open(path) as im:
        im.verify()  # checks the PNG's structure and CRCs
    with Image.open(path) as im:
        size = im.size
        pixels = numpy.asarray(im.convert("RGB"), dtype=float)
    check(width is None or size[0] == width, "%s width %d, expected %s" % (path, size[0], width))
    check(height is None or size[1] == height, "%s height %d, expected %s" % (path, size[1], height))
    check(pixels.std() > 20, "%s is nearly blank (std %.1f)" % (path, pixels.std()))
    # Colour-mapped cells (or coloured curves), not only black text on white.
    saturation = pixels.max(axis=2) - pixels.min(axis=2)
    check((saturation > 60).mean() > coloured_share, "%s has too few coloured pixels" % path)


def check_figures(folder, methods):
    with open(os.path.join(folder, "figures.json")) as f:
        manifest = json.load(f)
    sheet = manifest["contact_sheet.png"]
    check(sheet[0] == SHEET_WIDTH and sheet[1] > 200, "contact sheet size %r" % sheet)
    check_png(os.path.join(folder, "contact_sheet.png"), *sheet)
    for method in ["raw"] + methods:
        size = manifest[method + ".png"]
        check(size[0] == METHOD_WIDTH and size[1] > 200, "%s.png size %r" % (method, size))
        check_png(os.path.join(folder, method + ".png"), *size)
    tradeoff = os.path.join(folder, "tradeoff.png")
    check_png(tradeoff, TRADEOFF_WIDTH, None, coloured_share=0.002)
    with Image.open(tradeoff) as im:
        check(im.size[1] > 360, "tradeoff.png has its panel and a legend band")


def main(argv):
    quadsmooth, mesh, case_dir, methods = argv[:4]
    methods = methods.split(",")
    figures = argv[4] if len(argv) > 4 else "all"
    if figures not in ("all", "retry-only"):
        print("TestCompare: figures must be all or retry-only, not %r" % figures)
        return 2
    shutil.rmtree(case_dir, ignore_errors=True)
    os.makedirs(case_dir)
    out = os.path.join(case_dir, "out")
    common = [mesh, "--max-sweeps", "5", "--diagonal-weights", ",".join("%g" % w for w in WEIGHTS),
              "--shape-weights", ",".join("%g" % w for w in SHAPE_WEIGHTS),
              "--tradeoff-max-sweeps", "3", "--quiet"]

    p = run(quadsmooth, common + ["--out", out] + (["--no-figures"] if figures != "all" else []))
    if check(p.returncode == 0, "compare exit %d" % p.returncode):
        check(p.stderr == "", "--quiet compare printed on stderr")
        table = check_table(out, methods)
        with open(os.path.join(out, "table.md")) as f:
            check(f.read() in p.stdout, "stdout holds the table")
        check_metrics(out, methods, table)
        if figures == "all":
            check_figures(out, methods)
    elif os.path.exists(os.path.join(out, "figures.log")):
        # The renderer's own log says why.
        with open(os.path.join(out, "figures.log")) as f:
            print("--- figures.log\n" + f.read())

    # Figures impossible: one error line, exit 1, the other files written all the same.
    env = dict(os.environ, QUADSMOOTH_PVPYTHON="/nonexistent/pvpython")
    for name, env, fragment in [
            ("no_pvpython", env, "QUADSMOOTH_PVPYTHON='/nonexistent/pvpython'"),
            ("no_xvfb", {"PATH": "/nonexistent", "HOME": case_dir}, "xvfb-run not found")]:
        folder = os.path.join(case_dir, name)
        p = run(quadsmooth, common + ["--out", folder, "--methods", methods[0]], env=env)
        check(p.returncode == 1, "%s: exit %d, expected 1" % (name, p.returncode))
        check(p.stderr.count("\n") == 1 and p.stderr.startswith("quadsmooth: error: compare: ")
              and fragment in p.stderr, "%s: stderr %r" % (name, p.stderr))
        check(os.path.isfile(os.path.join(folder, "table.md")), "%s: table written" % name)
        check(not os.path.exists(os.path.join(folder, "contact_sheet.png")), "%s: no sheet" % name)

    # A display lost to another xvfb-run ("bad X server connection", pvpython aborts) is tried
    # again from another display, four times at most; any other renderer failure is not. After
    # two injected losses the real renderer gets the third call (or, if a real display is lost
    # on a loaded machine, the next).
    real_xvfb = shutil.which("xvfb-run")
    if check(real_xvfb is not None, "xvfb-run on PATH"):
        for name, failures_first, message, expected_calls, expected_exit in [
                ("display_lost_twice", 2, "bad X server connection. DISPLAY=:1. Aborting.", 3, 0),
                ("display_lost_always", 9, "bad X server connection. DISPLAY=:1. Aborting.", 5, 1),
                ("other_failure", 9, "some other renderer error", 1, 1)]:
            folder = os.path.join(case_dir, name)
            fake_bin = os.path.join(folder + "-bin")
            os.makedirs(fake_bin)
            calls = os.path.join(fake_bin, "calls")
            with open(os.path.join(fake_bin, "xvfb-run"), "w") as f:
                f.write('#!/bin/bash\necho "$3" >> "%s"\n' % calls +
                        'if [ "$(wc -l < "%s")" -le %d ]; then echo "%s"; exit 134; fi\n'
                        % (calls, failures_first, message) +
                        'exec "%s" "$@"\n' % real_xvfb)
            os.chmod(os.path.join(fake_bin, "xvfb-run"), 0o755)
            env = dict(os.environ, PATH=fake_bin + os.pathsep + os.environ["PATH"])
            env.pop("DISPLAY", None)
            p = run(quadsmooth, common + ["--out", folder, "--methods", methods[0]], env=env)
            with open(calls) as f:
                starts = f.read().split()
            calls_ok = (expected_calls <= len(starts) <= 5 if name == "display_lost_twice"
                        else len(starts) == expected_calls)
            check(calls_ok, "%s: %d xvfb-run calls, expected %d" % (name, len(starts), expected_calls))
            check(len(set(starts)) == len(starts), "%s: display searches start at %r"
                  % (name, starts))
            check(p.returncode == expected_exit, "%s: exit %d, expected %d"
                  % (name, p.returncode, expected_exit))
            check(os.path.isfile(os.path.join(folder, "contact_sheet.png")) == (expected_exit == 0),
                  "%s: contact sheet written only on success" % name)

    folder = os.path.join(case_dir, "no_figures")
    p = run(quadsmooth, common + ["--out", folder, "--no-figures"], env=env)
    check(p.returncode == 0, "--no-figures exit %d" % p.returncode)
    check(sorted(os.listdir(folder)) == sorted(
        ["metrics.json", "raw.vtp", "table.md", "tradeoff.csv"] + [m + ".vtp" for m in methods]),
        "--no-figures wrote %r" % sorted(os.listdir(folder)))

    p = run(quadsmooth, [mesh, "--out", os.path.join(case_dir, "bad"), "--methods", "nosuch"])
    check(p.returncode == 2 and "unknown method 'nosuch'" in p.stderr, "unknown method")

    if failures:
        print("%d check(s) failed" % len(failures))
        return 1
    print("all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
