"""Plot the trade-offs of `quadsmooth compare`: side size error against distortion.

    python3 scripts/figures/plot_tradeoff.py --output tradeoff.png DIR [DIR ...]

Each DIR is a folder written by `quadsmooth compare` (its metrics.json). One
panel per folder, in the plane of the 99th-percentile Oddy distortion (x, log
scale) and the mean side size error (y), lower-left better:
- the elastic method's two sweeps as lines, each point labelled with its weight
  and hollow where the run hit its sweep cap: the diagonal weight m_d, and the
  shape term's m_s (with m_d 0 and the shape phase);
- the other methods as single markers (the raw mesh's figures in the title);
- the Pareto front of every smoothed point (no other point is at least as good
  in both), a dashed grey staircase;
- the target region, shaded: p99 at most 1.1 x the best other method's and a
  side error below every other method's, which an elastic point must reach to
  win on both.
Needs matplotlib (python3-matplotlib); runs under Debian's python3 or pvpython.
"""

import argparse
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.ticker import FuncFormatter  # noqa: E402

MARKERS = ["o", "s", "^", "D", "v", "P", "X", "*"]
# The methods' colours, apart from the two sweeps' (C0, C1): the elastic default in black.
COLOURS = ["black", "C2", "C3", "C4", "C5", "C6", "C7", "C8", "C9"]


SERIES = {  # compare's TradeoffSeriesName -> weight key, colour, label
    "m_d": ("diagonal_weight", "tab:blue", "elastic, m_d sweep"),
    "m_s": ("shape_weight", "tab:orange", "elastic, m_s sweep"),
}
TARGET_P99_FACTOR = 1.1


def point(metrics, tuple_name="output"):
    values = metrics[tuple_name]
    return values["P99OddyDistortion"], 100.0 * values["MeanSideSizeError"]


def load(folder):
    with open(os.path.join(folder, "metrics.json")) as f:
        data = json.load(f)
    name = os.path.splitext(os.path.basename(data["input"]))[0]
    return name, data


def pareto_front(points):
    """The points no other point matches or beats in both coordinates, by ascending x."""
    front = []
    for x, y in sorted(points):
        if not front or y < front[-1][1]:
            front.append((x, y))
    return front


def draw_series(ax, runs, series):
    key, colour, label = SERIES[series]
    runs = sorted(runs, key=lambda r: r[key])
    xs, ys = zip(*[point(r["metrics"]) for r in runs])
    ax.plot(xs, ys, "-", color=colour, zorder=3, label=label)
    settled = [r["metrics"]["converged"] is True for r in runs]
    for filled in (True, False):
        pts = [(x, y) for x, y, c in zip(xs, ys, settled) if c == filled]
        if pts:
            ax.plot(*zip(*pts), "o", color=colour, markersize=4, zorder=3,
                    markerfacecolor=colour if filled else "white",
                    label=None if filled else "sweep cap hit")
    for run, x, y in zip(runs, xs, ys):
        ax.annotate("%g" % run[key], (x, y), textcoords="offset points", xytext=(4, 4),
                    fontsize=7, color=colour)
    return list(zip(xs, ys))


def draw(ax, name, data):
    smoothed = []
    for series in SERIES:
        runs = [r for r in data.get("tradeoff", []) if r.get("series", "m_d") == series]
        if runs:
            smoothed += draw_series(ax, runs, series)
    others = [r for r in data["runs"] if r["method"] != "raw"]
    baselines = []
    for i, run in enumerate(others):
        x, y = point(run["metrics"])
        smoothed.append((x, y))
        if run["method"] != "elastic":
            baselines.append((x, y))
        ax.plot([x], [y], MARKERS[i % len(MARKERS)], color=COLOURS[i % len(COLOURS)],
                markersize=7, markerfacecolor="none", markeredgewidth=1.5,
                label=run["method"], zorder=4)
    if smoothed:
        front = pareto_front(smoothed)
        xs = [front[0][0]]
        ys = [max(y for _, y in smoothed)]
        for x, y in front:  # the staircase: down at each front point, then right
            xs += [x, x]
            ys += [ys[-1], y]
        xs.append(max(x for x, _ in smoothed))
        ys.append(ys[-1])
        ax.plot(xs, ys, "--", color="0.45", linewidth=1, zorder=2, label="Pareto front")
    if baselines:
        best_p99 = min(x for x, _ in baselines)
        lowest_side = min(y for _, y in baselines)
        left = min(x for x, _ in smoothed) / 1.2
        bottom = min(y for _, y in smoothed) - 0.5
        ax.fill_between([left, TARGET_P99_FACTOR * best_p99], bottom, lowest_side,
                        color="tab:green", alpha=0.12, zorder=1,
                        label="target region")
    title = name
    raw = [r for r in data["runs"] if r["method"] == "raw"]
    if raw:  # far to the upper right: named in the title, so the axes keep the detail
        x, y = point(raw[0]["metrics"], "input")
        title += " (raw: p99 %.3g, side %.1f %%)" % (x, y)
    ax.set_xscale("log")
    plain = FuncFormatter(lambda v, _: "%g" % v)
    ax.xaxis.set_major_formatter(plain)
    ax.xaxis.set_minor_formatter(plain)
    ax.set_title(title, fontsize=9)
    ax.set_xlabel("p99 Oddy distortion (dimensionless, log scale)", fontsize=8)
    ax.set_ylabel("mean side size error (% of desired length)", fontsize=8)
    ax.tick_params(labelsize=7)
    ax.grid(True, which="both", alpha=0.3)


def plot(folders, output, columns=3):
    loaded = [load(f) for f in folders]
    n = len(loaded)
    ncols = min(columns, n)
    nrows = (n + ncols - 1) // ncols
    fig, axes = plt.subplots(nrows, ncols, figsize=(4.2 * ncols, 3.6 * nrows), squeeze=False)
    for ax, (name, data) in zip(axes.flat, loaded):
        draw(ax, name, data)
    for ax in list(axes.flat)[n:]:
        ax.set_visible(False)
    handles, labels = [], []
    for ax in list(axes.flat)[:n]:
        for h, l in zip(*ax.get_legend_handles_labels()):
            if l not in labels:
                handles.append(h)
                labels.append(l)
    # The legend gets a band of its own below the panels, as tall as its rows need.
    legend_columns = min(len(labels), 2 if ncols == 1 else 4)
    legend_rows = (len(labels) + legend_columns - 1) // max(legend_columns, 1)
    legend_inches = 0.17 * legend_rows + 0.15
    panels_inches = 3.6 * nrows
    fig.set_size_inches(4.2 * ncols, panels_inches + legend_inches)
    fig.legend(handles, labels, loc="lower center", ncol=legend_columns, fontsize=8,
               frameon=False)
    fig.suptitle("elastic over m_d, m_s (labels) and the other methods", fontsize=9)
    fig.tight_layout(rect=(0, legend_inches / (panels_inches + legend_inches), 1, 0.97))
    out = os.path.abspath(output)
    os.makedirs(os.path.dirname(out), exist_ok=True)
    fig.savefig(out, dpi=100)
    plt.close(fig)
    print("plot_tradeoff: wrote %s (%d bytes)" % (out, os.path.getsize(out)))


def main(argv):
    p = argparse.ArgumentParser(description="Plot the trade-offs of quadsmooth compare runs.")
    p.add_argument("folders", nargs="+", help="folders written by quadsmooth compare")
    p.add_argument("--output", required=True, help="PNG file to write")
    p.add_argument("--columns", type=int, default=3, help="panels per row (default 3)")
    args = p.parse_args(argv)
    for folder in args.folders:
        if not os.path.isfile(os.path.join(folder, "metrics.json")):
            sys.exit("plot_tradeoff: %s has no metrics.json" % folder)
    plot(args.folders, args.output, args.columns)


if __name__ == "__main__":
    main(sys.argv[1:])
