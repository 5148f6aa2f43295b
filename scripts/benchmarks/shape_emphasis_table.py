"""The tables and the front figure of scripts/benchmarks/shape-emphasis.sh (issue 26).

    python3 scripts/benchmarks/shape_emphasis_table.py [--figure PNG --figure-meshes A B] DIR...

Each DIR holds `quadsmooth compare`'s metrics.json, old-default.json and emphasis-E.json.
"All methods" are the four baselines; "the front" is that of every run compare makes (the
methods, the m_d sweep, the m_s sweep) in the plane (p99 Oddy distortion, mean side size
error): a run is on it when no such run is strictly better on both.
"""

import argparse
import glob
import json
import os

ELASTIC = "elastic"


def summary(metrics):
    out = metrics["output"]
    return out["P99OddyDistortion"], 100.0 * out["MeanSideSizeError"], out["MeanAbsGrowthError"]


def read(folder):
    with open(os.path.join(folder, "metrics.json")) as f:
        compare = json.load(f)
    name = os.path.splitext(os.path.basename(compare["input"]))[0]
    runs = {r["method"]: summary(r["metrics"]) for r in compare["runs"] if r["method"] != "raw"}
    tradeoff = [(t["series"], t["diagonal_weight"], t["shape_weight"], summary(t["metrics"]))
                for t in compare["tradeoff"]]
    with open(os.path.join(folder, "old-default.json")) as f:
        old = summary(json.load(f))
    knob = {}
    for path in glob.glob(os.path.join(folder, "emphasis-*.json")):
        e = float(os.path.basename(path)[len("emphasis-"):-len(".json")])
        with open(path) as f:
            knob[e] = summary(json.load(f))
    return name, runs, tradeoff, old, knob


def dominated(point, others):
    return any(o[0] < point[0] and o[1] < point[1] for o in others)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("folders", nargs="+")
    p.add_argument("--figure")
    p.add_argument("--figure-meshes", default="", help="comma-separated mesh names")
    args = p.parse_args()
    data = [read(f) for f in args.folders]
    print("| mesh | run | p99 Oddy | p99 / best baseline | mean side size error | mean abs growth error "
          "| both errors strictly lowest | on the front |")
    print("| :--- | :--- | ---: | ---: | ---: | ---: | ---: | ---: |")
    for name, runs, tradeoff, old, knob in data:
        baselines = {m: v for m, v in runs.items() if m != ELASTIC}
        best_p99 = min(v[0] for v in baselines.values())
        lowest_side = min(v[1] for v in baselines.values())
        lowest_growth = min(v[2] for v in baselines.values())
        everything = list(runs.values()) + [t[3] for t in tradeoff]
        rows = [("old default (p 1, no phase)", old), ("new default", runs[ELASTIC])]
        if 1.0 in knob:
            rows.append(("shape end (emphasis 1)", knob[1.0]))
        for label, v in rows:
            lowest = v[1] < lowest_side and v[2] < lowest_growth
            front = "yes" if not dominated(v, everything) else "no"
            print("| %s | %s | %.3g | %.2f | %.2f%% | %.2f deg | %s | %s |" % (
                name, label, v[0], v[0] / best_p99, v[1], v[2], "yes" if lowest else "no", front))
        print("| %s | best baseline | %.3g | 1.00 | %.2f%% (lowest) | %.2f deg (lowest) | - | - |" % (
            name, best_p99, lowest_side, lowest_growth))
    print()
    emphases = sorted({e for d in data for e in d[4]})
    print("| mesh | " + " | ".join("emphasis %g" % e for e in emphases) + " |")
    print("| :--- |" + " ---: |" * len(emphases))
    for name, runs, tradeoff, old, knob in data:
        best_p99 = min(v[0] for m, v in runs.items() if m != ELASTIC)
        cells = ["%.2fx / %.2f%% / %.2f deg" % (knob[e][0] / best_p99, knob[e][1], knob[e][2])
                 if e in knob else "-" for e in emphases]
        print("| %s | %s |" % (name, " | ".join(cells)))
    if args.figure:
        figure(data, args.figure, [n for n in args.figure_meshes.split(",") if n])


def figure(data, output, names):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    chosen = [d for d in data if d[0] in names] or data[:2]
    fig, axes = plt.subplots(1, len(chosen), figsize=(6.5 * len(chosen), 5), squeeze=False)
    for ax, (name, runs, tradeoff, old, knob) in zip(axes[0], chosen):
        everything = list(runs.values()) + [t[3] for t in tradeoff]
        front = sorted(v[:2] for v in everything if not dominated(v, everything))
        ax.step([f[0] for f in front], [f[1] for f in front], where="post", color="grey",
                linestyle="--", label="Pareto front of compare's runs")
        md = sorted((t[1], t[3]) for t in tradeoff if t[0] == "m_d")
        ax.plot([v[0] for _, v in md], [v[1] for _, v in md], "o-", color="tab:blue", ms=4,
                label="m_d sweep (new defaults)")
        for m, v in runs.items():
            if m != ELASTIC:
                ax.plot(v[0], v[1], "s", ms=7, label=m)
        ks = sorted(knob)
        ax.plot([knob[e][0] for e in ks], [knob[e][1] for e in ks], "D-", color="tab:red",
                label="Shape Emphasis 0 .. 1")
        for e in ks:
            ax.annotate("%g" % e, knob[e][:2], textcoords="offset points", xytext=(4, 4),
                        color="tab:red", fontsize=8)
        ax.plot(old[0], old[1], "x", color="black", ms=9, mew=2, label="old default")
        ax.plot(runs[ELASTIC][0], runs[ELASTIC][1], "*", color="black", ms=13, label="new default")
        ax.set_xscale("log")
        ax.set_xlabel("p99 Oddy distortion")
        ax.set_ylabel("mean side size error (%)")
        ax.set_title(name)
        ax.grid(True, alpha=0.3)
    axes[0][0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(output, dpi=110)


if __name__ == "__main__":
    main()
