#!/usr/bin/python3
"""The tables of scripts/benchmarks/predictor.sh: per mesh, the default run with the global
predictor and without it against 100 vtkSmoothPolyDataFilter iterations of the same repeat
(median of the per-repeat ratios), sweeps, peak memory, and each run's quality against the
500-sweep reference (ratio run / reference; issue 28's "equal quality" is each <= 1.05).
Usage: predictor_table.py OUT_DIR."""
import glob
import json
import os
import statistics
import sys

from default_run_table import load

FIGURES = [("P99OddyDistortion", "p99 Oddy"), ("MeanSideSizeError", "side"),
           ("MeanAbsGrowthError", "growth")]


def runs(out, name, kind):
    found = []
    for path in sorted(glob.glob(os.path.join(out, "%s.%s.*.json" % (name, kind)))):
        with open(path) as f:
            run = json.load(f)
        rss = path + ".rss"
        if os.path.exists(rss):
            with open(rss) as f:
                run["peak_kib"] = int(f.read().split()[-1])
        found.append(run)
    return found


def main(out):
    names = sorted({os.path.basename(p).split(".")[0] for p in glob.glob(os.path.join(out, "*.json"))},
                   key=lambda n: (n.startswith("bench_"), n))
    print("| mesh | run | sweeps | seconds (median) | / 100 Laplacian iterations (median of repeats) "
          "| peak memory | p99 Oddy | side | growth | ratios to the reference (p99, side, growth) |")
    print("|---|---|---:|---:|---:|---:|---:|---:|---:|---|")
    for name in names:
        laplacian = runs(out, name, "laplacian")
        if laplacian:
            print("| %s | 100 Laplacian iterations | | %.2f (%d) | 1 | | | | | |" % (
                name, statistics.median(r["seconds"] for r in laplacian), len(laplacian)))
        for kind, reference_kind in (("predictor", "reference"), ("no-predictor", "reference-no-predictor")):
            done = runs(out, name, kind)
            if not done:
                continue
            reference = load(os.path.join(out, "%s.%s.json" % (name, reference_kind)))
            ratios = [r["seconds"] / l["seconds"] for r, l in zip(done, laplacian)]
            o = done[0]["output"]
            against = "–"
            if reference:
                against = ", ".join("%.3f" % (o[key] / reference["output"][key]) for key, _ in FIGURES)
            print("| %s | %s | %d | %.2f (%d) | %s | %s | %.3f | %.2f %% | %.2f° | %s |" % (
                name, kind, done[0]["sweeps"], statistics.median(r["seconds"] for r in done), len(done),
                "%.2f (%s)" % (statistics.median(ratios), ", ".join("%.2f" % x for x in ratios))
                if ratios else "–",
                "%.0f MiB" % (max(r.get("peak_kib", 0) for r in done) / 1024),
                o["P99OddyDistortion"], 100 * o["MeanSideSizeError"], o["MeanAbsGrowthError"], against))
        for kind in ("reference", "reference-no-predictor"):
            reference = load(os.path.join(out, "%s.%s.json" % (name, kind)))
            if reference:
                o = reference["output"]
                print("| %s | %s | %d | %.1f | | | %.3f | %.2f %% | %.2f° | |" % (
                    name, kind, reference["sweeps"], reference["seconds"], o["P99OddyDistortion"],
                    100 * o["MeanSideSizeError"], o["MeanAbsGrowthError"]))


if __name__ == "__main__":
    main(sys.argv[1])
