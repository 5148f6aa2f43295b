"""Write the comparison of the sample meshes from `quadsmooth compare` folders, and print it.

    python3 scripts/figures/compare_readme.py [--readme README.md] [--results docs/results.md]
                                      [--figures docs/compare] DIR [DIR ...]

Two blocks are rewritten, each between its own pair of comment lines:

- in the results file (docs/results.md), between <!-- BLOCK:begin --> and
  <!-- BLOCK:end --> (BLOCK: --block, default compare-samples): for each DIR, its mesh's
  name, its table.md and its figure FIGURES/<mesh>.png, then the trade-off figure
  FIGURES/tradeoff.png (links relative to the results file), then the shape-goal table:
  per mesh, the elastic default and each point of the m_s sweep against the other methods
  (p99 Oddy distortion as a multiple of the best other method's; mean side size error and
  mean |growth error| with whether they are strictly the lowest);
- in the README, between <!-- results-summary:begin --> and <!-- results-summary:end -->:
  one table with three rows per mesh, taken from the same table.md files: the raw mesh, the
  elastic method, and the best baseline (every other method; the best value of each column,
  with the method that has it, or "all"). Of the elastic and best-baseline values the
  strictly better one is bold.

Both files are checked for their markers before either is written; --readme '' skips the
README (the held-out set has no summary there).
scripts/figures/compare-samples.sh makes the figures first.
"""

import argparse
import json
import os
import sys

SUMMARY_MARKERS = ("<!-- results-summary:begin -->", "<!-- results-summary:end -->")

RAW = "raw"          # the unsmoothed mesh's row (RawMeshLabel in CompareReport.h)
ELASTIC = "elastic"  # the paper's method; every other row is a baseline
# Columns of table.md that are not quality (they describe the run) and stay out of the summary.
BOOKKEEPING = {"sweeps", "converged", "seconds"}
# Quality columns where more is better; in all others less is better.
HIGHER_IS_BETTER = {"sides within 10%"}
SHORT_NAMES = {
    "laplacian": "L",
    "giuliani": "G",
    "giuliani-sarrate-huerta": "SH",
    "product": "P",
}


def read_folder(folder):
    """(mesh name, table.md text) of one `quadsmooth compare` folder."""
    with open(os.path.join(folder, "metrics.json")) as f:
        metrics = json.load(f)
    name = os.path.splitext(os.path.basename(metrics["input"]))[0]
    with open(os.path.join(folder, "table.md")) as f:
        table = f.read().strip()
    return name, table


def parse_table(table):
    """Header cells and a list of row cells of a Markdown table (the alignment row dropped)."""
    lines = [line.strip() for line in table.splitlines() if line.strip().startswith("|")]
    cells = [[c.strip() for c in line.strip("|").split("|")] for line in lines]
    return cells[0], cells[2:]


def value(cell):
    """The number in a table.md cell ("12.14%", "36.96 deg", "0.801 s", "1454"), or None."""
    text = cell.replace("%", "").replace("deg", "").replace(" s", "").strip()
    try:
        return float(text)
    except ValueError:  # "-", "n/a", "yes", "no"
        return None


def better(a, b, higher):
    return a > b if higher else a < b


def best_of(rows, i, higher):
    """(value, cell, methods holding it) of the best number in column i of rows, or None."""
    best = None
    for row in rows:
        v = value(row[i])
        if v is None:
            continue
        if best is None or better(v, best[0], higher):
            best = (v, row[i], [row[0]])
        elif v == best[0]:
            best[2].append(row[0])
    return best


def bold(cell, condition):
    return "**%s**" % cell if condition else cell


def summary_rows(name, table):
    """The quality headers, and the raw, elastic and best-baseline rows of one mesh."""
    header, rows = parse_table(table)
    columns = [i for i, h in enumerate(header) if i > 0 and h not in BOOKKEEPING]
    by_method = {row[0]: row for row in rows}
    baselines = [row for row in rows if row[0] not in (RAW, ELASTIC)]
    elastic = by_method.get(ELASTIC)
    elastic_cells, best_cells = [], []
    for i in columns:
        higher = header[i] in HIGHER_IS_BETTER
        best = best_of(baselines, i, higher)
        own = value(elastic[i]) if elastic else None
        both = own is not None and best is not None
        if elastic:
            elastic_cells.append(bold(elastic[i], both and better(own, best[0], higher)))
        if best is None:
            best_cells.append("-")
        else:
            holders = best[2]
            who = ("all" if len(holders) == len(baselines) > 1
                   else ", ".join(SHORT_NAMES.get(h, h) for h in holders))
            best_cells.append("%s (%s)" % (bold(best[1], both and better(best[0], own, higher)), who))
    out = []
    if RAW in by_method:
        out.append([RAW] + [by_method[RAW][i] for i in columns])
    if elastic:
        out.append([ELASTIC] + elastic_cells)
    if baselines:
        out.append(["best baseline"] + best_cells)
    out = [[name if k == 0 else ""] + row for k, row in enumerate(out)]
    return [header[i] for i in columns], out, [row[0] for row in baselines]


def markdown_row(cells):
    return "| " + " | ".join(cells) + " |\n"


def summary_block(meshes):
    """The README's table: three rows per mesh, then the legend of the baselines' names."""
    header, rows = None, []
    used = set()
    for name, table in meshes:
        header, mesh_rows, baselines = summary_rows(name, table)
        rows += mesh_rows
        used.update(baselines)
    if header is None:
        return ""
    text = markdown_row(["mesh", "run"] + header)
    text += markdown_row([":---", ":---"] + ["---:"] * len(header))
    text += "".join(markdown_row(row) for row in rows)
    legend = ", ".join("%s = `%s`" % (SHORT_NAMES[m], m) for m in SHORT_NAMES if m in used)
    if legend:
        text += "\nBest baseline: the best value of each column among the other methods (%s).\n" % legend
    return text


def results_block(meshes, figures, results, folders):
    """The full block of docs/results.md: each mesh's table and figure, then the trade-off."""
    here = os.path.dirname(results) or "."

    def link(png):
        return os.path.relpath(os.path.join(figures, png), here).replace(os.sep, "/")

    parts = []
    for name, table in meshes:
        parts.append("#### %s\n\n%s\n\n![%s: every method, coloured by Oddy distortion, side "
                     "size error and growth error](%s)\n"
                     % (name, table, name, link(name + ".png")))
    return ("\n".join(parts)
            + "\n![the trade-offs: p99 Oddy distortion against mean side size error, the m_d "
              "and m_s sweeps, the other methods, the Pareto front and the target region](%s)\n"
            % link("tradeoff.png")
            + "\n" + goal_block(folders))


def output_of(metrics):
    values = metrics["output"]
    return (values["P99OddyDistortion"], values["MeanSideSizeError"],
            values["MeanAbsGrowthError"])


def goal_block(folders):
    """Per mesh: the elastic default and the m_s sweep's points against the other methods."""
    text = markdown_row(["mesh", "run", "p99 Oddy", "p99 / best other", "mean side size error",
                         "lowest", "mean abs growth error", "lowest"])
    text += markdown_row([":---", ":---"] + ["---:"] * 6)
    for folder in folders:
        with open(os.path.join(folder, "metrics.json")) as f:
            data = json.load(f)
        name = os.path.splitext(os.path.basename(data["input"]))[0]
        others = [output_of(r["metrics"]) for r in data["runs"] if r["method"] not in (RAW, ELASTIC)]
        if not others:
            continue
        best_p99 = min(o[0] for o in others)
        best_side = min(o[1] for o in others)
        best_growth = min(o[2] for o in others)
        candidates = [("elastic (default)", r["metrics"]) for r in data["runs"]
                      if r["method"] == ELASTIC]
        candidates += [("m_s = %g" % t["shape_weight"], t["metrics"])
                       for t in data.get("tradeoff", []) if t.get("series") == "m_s"]
        for label, metrics in candidates:
            p99, side, growth = output_of(metrics)
            text += markdown_row([name, label, "%.3g" % p99, "%.2f" % (p99 / best_p99),
                                  "%.2f%%" % (100 * side), "yes" if side < best_side else "no",
                                  "%.2f deg" % growth, "yes" if growth < best_growth else "no"])
        text += markdown_row([name, "best other p99", "%.3g" % best_p99, "1.00",
                              "%.2f%% (lowest other)" % (100 * best_side), "-",
                              "%.2f deg (lowest other)" % best_growth, "-"])
    return ("The shape goal (issue 18): p99 at most 1.10 x the best other method's, with the "
            "side size error and the growth error strictly the lowest of all methods.\n\n"
            + text)


def split(path, markers):
    """(text before and including the begin marker, text from the end marker on)."""
    with open(path) as f:
        old = f.read()
    begin, end = markers
    if begin not in old or end not in old or old.index(begin) > old.index(end):
        sys.exit("compare_readme: %s has no %s ... %s block" % (path, begin, end))
    head, rest = old.split(begin, 1)
    _, tail = rest.split(end, 1)
    return head + begin + "\n", end + tail


def main(argv):
    parser = argparse.ArgumentParser(
        description="Write the sample-mesh comparison into docs/results.md and its summary "
                    "into README.md.")
    parser.add_argument("--readme", default="README.md", help="'' for none")
    parser.add_argument("--block", default="compare-samples",
                        help="the results file's block: <!-- BLOCK:begin --> ... <!-- BLOCK:end -->")
    parser.add_argument("--results", default=os.path.join("docs", "results.md"))
    parser.add_argument("--figures", default=os.path.join("docs", "compare"),
                        help="folder of <mesh>.png and tradeoff.png")
    parser.add_argument("folders", nargs="+", metavar="DIR")
    args = parser.parse_args(argv)

    meshes = [read_folder(folder) for folder in args.folders]
    full = results_block(meshes, args.figures, args.results, args.folders)
    markers = ("<!-- %s:begin -->" % args.block, "<!-- %s:end -->" % args.block)
    # Both files must have their markers before either is written.
    writes = [(args.results, split(args.results, markers), full)]
    print(full)
    if args.readme:
        summary = summary_block(meshes)
        writes.append((args.readme, split(args.readme, SUMMARY_MARKERS), summary))
        print(summary)
    for path, (head, tail), text in writes:
        with open(path, "w") as f:
            f.write(head + text + tail)


if __name__ == "__main__":
    main(sys.argv[1:])
