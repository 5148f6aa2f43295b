#!/usr/bin/python3
"""The table of scripts/benchmarks/default-run.sh: per mesh, the default run's sweeps, seconds and
quality beside the 500-sweep reference's, and each quality figure as a ratio to it
(<= 1.02 is "equal quality", issue 14). Usage: default_run_table.py OUT_DIR."""
import json
import os
import sys

FIGURES = [("P99OddyDistortion", "p99 Oddy"), ("MeanSideSizeError", "mean side size error"),
           ("MeanAbsGrowthError", "mean growth error")]


def load(path):
    try:
        with open(path) as f:
            return json.load(f)
    except OSError:
        return None


def cell(run, key):
    if run is None:
        return "–"
    value = run["output"][key]
    return "%.2f %%" % (100 * value) if key == "MeanSideSizeError" else "%.4g" % value


def main(out):
    names = sorted({f.split(".")[0] for f in os.listdir(out) if f.endswith(".json")},
                   key=lambda n: (n.startswith("bench_"), n))
    print("| mesh | default sweeps | default s | reference sweeps | reference s | "
          + " | ".join("%s default / reference (ratio)" % label for _, label in FIGURES) + " |")
    print("|---" * (5 + len(FIGURES)) + "|")
    for name in names:
        default = load(os.path.join(out, name + ".default.json"))
        reference = load(os.path.join(out, name + ".reference.json"))
        row = [name]
        for run in (default, reference):
            row += ["–", "–"] if run is None else [
                str(run["sweeps"]) + ("" if run["converged"] else " (cap)"),
                "%.1f" % run["seconds"]]
        for key, _ in FIGURES:
            text = "%s / %s" % (cell(default, key), cell(reference, key))
            if default and reference and reference["output"][key] > 0:
                text += " (%.3f)" % (default["output"][key] / reference["output"][key])
            row.append(text)
        print("| " + " | ".join(row) + " |")


if __name__ == "__main__":
    main(sys.argv[1])
