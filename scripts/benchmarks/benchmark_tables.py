#!/usr/bin/python3
"""Rewrites the generated part of BENCHMARKS.md from the raw results of scripts/benchmark.sh.

Usage: benchmark_tables.py RESULTS_DIR BENCHMARKS.md
Everything between the markers <!-- tables:begin --> and <!-- tables:end --> is replaced;
the text around them (the reading of the numbers, the profile) is kept.
Timings are medians over the repetitions with [min-max]; ratios are of medians of one run.
"""
import json
import os
import re
import statistics
import sys

SIZES = ["1e4", "1e5", "1e6", "4e6"]
BEGIN, END = "<!-- tables:begin -->", "<!-- tables:end -->"


def load(results):
    runs, memory, wall = {}, {}, {}
    for size in SIZES:
        path = os.path.join(results, f"bench-{size}.json")
        if os.path.exists(path):
            with open(path) as f:
                data = json.load(f)
            for b in data["benchmarks"]:
                if b.get("run_type") == "aggregate":
                    continue
                name = re.sub(r"/(iterations:1|repeats:\d+|real_time|process_time)(?=/|$)", "",
                              b.get("run_name", b["name"]))
                runs.setdefault(name, []).append(b)
        path = os.path.join(results, f"memory-{size}.json")
        if os.path.exists(path):
            with open(path) as f:
                memory[size] = json.load(f)
        path = os.path.join(results, f"time-{size}.txt")
        if os.path.exists(path):
            with open(path) as f:
                m = re.search(r"Maximum resident set size \(kbytes\): (\d+)", f.read())
                wall[size] = int(m.group(1)) if m else None
    return runs, memory, wall


def seconds(b, key="real_time"):
    scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[b.get("time_unit", "ns")]
    return b[key] * scale


class Results:
    def __init__(self, runs):
        self.runs = runs

    def times(self, name):
        return [seconds(b) for b in self.runs.get(name, [])]

    def median(self, name):
        t = self.times(name)
        return statistics.median(t) if t else None

    def cpu_median(self, name):
        """Median process CPU time (all threads): the work itself, even on a loaded machine."""
        t = [seconds(b, "cpu_time") for b in self.runs.get(name, [])]
        return statistics.median(t) if t else None

    def counter(self, name, key):
        r = self.runs.get(name)
        return r[0].get(key) if r else None

    def threads(self):
        found = sorted({int(m.group(1)) for n in self.runs for m in [re.search(r"threads:(\d+)", n)] if m})
        return found or [1]


def ms(value):
    if value is None:
        return "–"
    return f"{value * 1e3:,.1f} ms" if value < 10 else f"{value:,.1f} s"


def spread(res, name, divide=1.0):
    t = res.times(name)
    if not t:
        return "–"
    med, lo, hi = (statistics.median(t) / divide, min(t) / divide, max(t) / divide)
    unit_ms = med < 10
    f = (lambda x: f"{x * 1e3:,.1f}") if unit_ms else (lambda x: f"{x:,.2f}")
    suffix = " ms" if unit_ms else " s"
    return f"{f(med)}{suffix} [{f(lo)}–{f(hi)}] ×{len(t)}"


def ratio(a, b):
    return a / b if a is not None and b not in (None, 0) else None


def fmt(x, digits=2):
    return "–" if x is None else f"{x:,.{digits}f}"


def tables(results_dir, res, memory, wall):
    out = []
    n = res.threads()[-1]
    machine = os.path.join(results_dir, "machine.txt")
    info = open(machine).read() if os.path.exists(machine) else ""
    get = lambda key: (re.search(rf"^{key}:\s*(.*)$", info, re.M) or [None, "?"])[1]
    load_path = os.path.join(results_dir, "load.txt")
    loads = open(load_path).read().split("\n") if os.path.exists(load_path) else []
    out.append("### Machine and run\n")
    out.append(f"- `{get('command')}` at commit `{get('commit')}`, {get('date')}")
    out.append(f"- CPU: {get('Model name')}, `nproc` = {get('nproc')}, "
               f"L2 {get('L2 cache')}, L3 {get('L3 cache')}")
    out.append("- load average (1, 5, 15 min) before/after each size: " +
               "; ".join(" ".join(l.split()[:5]) for l in loads if l.strip()))
    out.append("")

    out.append("### Meshes\n")
    out.append("| size | vertices | quads | input bytes (points + connectivity + offsets + size) |")
    out.append("|---|---|---|---|")
    for s in SIZES:
        v = res.counter(f"Setup/{s}", "vertices")
        q = res.counter(f"Setup/{s}", "quads")
        b = memory.get(s, {}).get("input_bytes")
        if v:
            out.append(f"| {s} | {v:,.0f} | {q:,.0f} | {b / 2**20:,.1f} MiB |" if b else
                       f"| {s} | {v:,.0f} | {q:,.0f} | – |")
    out.append("")

    sweeps = [("Jacobi", 1), ("Jacobi", n), ("GaussSeidel", 1), ("ColoredGaussSeidel", 1),
              ("ColoredGaussSeidel", n)]
    sweeps = list(dict.fromkeys(sweeps))
    out.append("### Time per sweep (core, flat arrays, one sweep from the input mesh)\n")
    out.append("Median [min–max] ×repetitions; µs/vertex = median time / vertices of the mesh.\n")
    out.append("| size | " + " | ".join(f"{m} {t}T" for m, t in sweeps) + " | setup (0 sweeps) |")
    out.append("|---|" + "---|" * (len(sweeps) + 1))
    for s in SIZES:
        if not res.times(f"Setup/{s}"):
            continue
        cells = [spread(res, f"Sweep/{m}/{s}/threads:{t}") for m, t in sweeps]
        out.append(f"| {s} | " + " | ".join(cells) + f" | {spread(res, f'Setup/{s}')} |")
    out.append("")
    out.append("| size | " + " | ".join(f"{m} {t}T µs/vertex" for m, t in sweeps) +
               f" | Jacobi {n}T speed-up | ColoredGS {n}T speed-up |")
    out.append("|---|" + "---|" * (len(sweeps) + 2))
    for s in SIZES:
        v = res.counter(f"Setup/{s}", "vertices")
        if not v:
            continue
        per = [ratio(res.median(f"Sweep/{m}/{s}/threads:{t}"), v / 1e6) for m, t in sweeps]
        sj = ratio(res.median(f"Sweep/Jacobi/{s}/threads:1"), res.median(f"Sweep/Jacobi/{s}/threads:{n}"))
        sc = ratio(res.median(f"Sweep/ColoredGaussSeidel/{s}/threads:1"),
                   res.median(f"Sweep/ColoredGaussSeidel/{s}/threads:{n}"))
        out.append(f"| {s} | " + " | ".join(fmt(p) for p in per) + f" | {fmt(sj)}× | {fmt(sc)}× |")
    out.append("")

    out.append("Process CPU time (median), 1 thread: less sensitive to other load on the machine.\n")
    ones = [(m, t) for m, t in sweeps if t == 1]
    out.append("| size | " + " | ".join(f"{m} 1T CPU" for m, _ in ones) + " | " +
               " | ".join(f"{m} 1T CPU µs/vertex" for m, _ in ones) + " |")
    out.append("|---|" + "---|" * (2 * len(ones)))
    for s in SIZES:
        v = res.counter(f"Setup/{s}", "vertices")
        if not v:
            continue
        cpu = [res.cpu_median(f"Sweep/{m}/{s}/threads:1") for m, _ in ones]
        out.append(f"| {s} | " + " | ".join(ms(c) for c in cpu) + " | " +
                   " | ".join(fmt(ratio(c, v / 1e6)) for c in cpu) + " |")
    out.append("")

    out.append("### The VTK smoothers on the same vtkPolyData, same run\n")
    out.append("Whole filter runs (setup included, as a user sees them); per iteration = run / iterations. "
               "Ratio = one elastic sweep on 1 thread (core) / one vtkSmoothPolyDataFilter iteration "
               "(of the 20-iteration run).\n")
    out.append("| size | vtkSmoothPolyData 20 it | per it | 100 it | vtkConstrainedSmoothing 20 it | per it | "
               "ElasticFilter 1 sweep 1T | ElasticFilter 1 sweep "
               f"{n}T | ratio ColoredGS 1T / Laplacian it | ratio Jacobi 1T / Laplacian it | same ratios by CPU time |")
    out.append("|---|---|---|---|---|---|---|---|---|---|---|")
    for s in SIZES:
        lap = res.median(f"VtkSmoothPolyData/{s}/its:20")
        if lap is None:
            continue
        con = res.median(f"VtkConstrainedSmoothing/{s}/its:20")
        r1 = ratio(res.median(f"Sweep/ColoredGaussSeidel/{s}/threads:1"), lap / 20)
        r2 = ratio(res.median(f"Sweep/Jacobi/{s}/threads:1"), lap / 20)
        lapc = res.cpu_median(f"VtkSmoothPolyData/{s}/its:20")
        c1 = ratio(res.cpu_median(f"Sweep/ColoredGaussSeidel/{s}/threads:1"), lapc / 20 if lapc else None)
        c2 = ratio(res.cpu_median(f"Sweep/Jacobi/{s}/threads:1"), lapc / 20 if lapc else None)
        out.append(f"| {s} | {spread(res, f'VtkSmoothPolyData/{s}/its:20')} | {ms(lap / 20)} | "
                   f"{spread(res, f'VtkSmoothPolyData/{s}/its:100')} | "
                   f"{spread(res, f'VtkConstrainedSmoothing/{s}/its:20')} | {ms(con / 20) if con else '–'} | "
                   f"{spread(res, f'ElasticFilter/{s}/threads:1')} | {spread(res, f'ElasticFilter/{s}/threads:{n}')} | "
                   f"{fmt(r1, 0)}× | {fmt(r2, 0)}× | {fmt(c1, 0)}×, {fmt(c2, 0)}× |")
    out.append("")

    out.append(f"### Time to equilibrium ({n} threads, default settings, tolerance 1e-4 × local size)\n")
    out.append("One run per mode and size with a time budget; a run the budget stopped shows the sweeps "
               "it made, the largest move of its last sweep, the rate at which the largest move fell "
               "per sweep (recent half of the run, at most 50 sweeps) and the sweeps/time that rate "
               "predicts to the tolerance (–: not falling). Never a sweep cap.\n")
    out.append("| size | mode | converged | sweeps | seconds | largest move | rate/sweep | "
               "predicted sweeps | predicted seconds | vtkSmoothPolyData 100 it |")
    out.append("|---|---|---|---|---|---|---|---|---|---|")
    for s in SIZES:
        for name in sorted(k for k in res.runs if k.startswith("Converge/") and f"/{s}/" in k):
            c = lambda key: res.counter(name, key)
            mode = name.split("/")[1]
            conv = c("converged") == 1
            pred = "" if conv else ("–" if c("extrapolated_sweeps") < 0 else f"{c('extrapolated_sweeps'):,.0f}")
            preds = "" if conv else ("–" if c("extrapolated_seconds") < 0 else f"{c('extrapolated_seconds'):,.0f}")
            out.append(f"| {s} | {mode} | {'yes' if conv else 'no (budget ' + format(c('budget_seconds'), '.0f') + ' s)'} | "
                       f"{c('sweeps'):,.0f} | {c('seconds'):,.1f} | {c('largest_move'):.2e} | "
                       f"{fmt(c('rate_per_sweep'), 4) if not conv and c('rate_per_sweep') > 0 else ('' if conv else '–')} | {pred} | {preds} | "
                       f"{ms(res.median(f'VtkSmoothPolyData/{s}/its:100'))} |")
    out.append("")

    out.append("### Peak memory (vtkElasticQuadSmoother, 1 sweep, all cores)\n")
    out.append("Peak = resident high-water mark while the filter runs (reset once the input exists, "
               "after the free heap is handed back with `malloc_trim`). Cold = the process's resident "
               "size with the libraries loaded; warm = after one filter run on a 2,000-vertex mesh "
               "(code pages, thread stacks and arenas: paid once per process). "
               "(peak − warm) / input is the filter's memory per mesh, the goal's measure; "
               "(peak − cold) / input is that of a first run in a fresh process. "
               "`/usr/bin/time -v` max RSS is of the whole process, mesh generation included.\n")
    out.append("| size | input mesh | RSS cold | RSS warm | RSS with input | peak during filter | "
               "(peak − warm) / input | (peak − cold) / input | /usr/bin/time max RSS |")
    out.append("|---|---|---|---|---|---|---|---|---|")
    for s in SIZES:
        m = memory.get(s)
        if not m:
            continue
        inp = m["input_bytes"] / 2**20
        cold = m.get("rss_cold_kib", m["rss_baseline_kib"])
        warm = (m["peak_kib"] - m["rss_baseline_kib"]) / 1024
        first = (m["peak_kib"] - cold) / 1024
        out.append(f"| {s} | {inp:,.1f} MiB | {cold / 1024:,.0f} MiB | "
                   f"{m['rss_baseline_kib'] / 1024:,.0f} MiB | "
                   f"{m['rss_with_input_kib'] / 1024:,.0f} MiB | {m['peak_kib'] / 1024:,.0f} MiB | "
                   f"{warm / inp:.2f}× | {first / inp:.2f}× | {wall.get(s, 0) / 1024:,.0f} MiB |")
    out.append("")

    out.append("### Goals\n")
    out.append("| goal | measured | met |")
    out.append("|---|---|---|")
    for s in SIZES:
        lap = res.median(f"VtkSmoothPolyData/{s}/its:20")
        r = ratio(res.median(f"Sweep/ColoredGaussSeidel/{s}/threads:1"), lap / 20 if lap else None)
        lapc = res.cpu_median(f"VtkSmoothPolyData/{s}/its:20")
        rc = ratio(res.cpu_median(f"Sweep/ColoredGaussSeidel/{s}/threads:1"), lapc / 20 if lapc else None)
        if r is not None:
            out.append(f"| {s}: one sweep on 1 thread ≤ 10 × one vtkSmoothPolyDataFilter iteration | "
                       f"{r:,.0f}× wall, {fmt(rc, 0)}× CPU (Colored Gauss-Seidel) | {'yes' if r <= 10 else 'no'} |")
    for s in SIZES:
        for m in ("Jacobi", "ColoredGaussSeidel"):
            sp = ratio(res.median(f"Sweep/{m}/{s}/threads:1"), res.median(f"Sweep/{m}/{s}/threads:{n}"))
            if sp is not None:
                out.append(f"| {s}: {n} threads ≥ 1.8 × faster than 1 thread ({m}) | {sp:.2f}× | "
                           f"{'yes' if sp >= 1.8 else 'no'} |")
    for m, t in (("ColoredGaussSeidel", 1), ("ColoredGaussSeidel", n), ("Jacobi", 1)):
        per = {s: ratio(res.median(f"Sweep/{m}/{s}/threads:{t}"), res.counter(f"Setup/{s}", "vertices"))
               for s in ("1e5", "1e6", "4e6")}
        per = {s: p for s, p in per.items() if p is not None}
        if len(per) >= 2:
            base = per["1e5"] if "1e5" in per else list(per.values())[0]
            worst = max(abs(p / base - 1) for p in per.values())
            out.append(f"| time per vertex within ±20 % from 1e5 to 4e6 ({m} {t}T) | "
                       + ", ".join(f"{s}: {p * 1e6:.2f} µs" for s, p in per.items())
                       + f" (largest deviation from 1e5: {worst * 100:.0f} %) | {'yes' if worst <= 0.2 else 'no'} |")
    # The same by process CPU time on 1 thread: the work per vertex, whatever the load.
    per = {s: ratio(res.cpu_median(f"Sweep/ColoredGaussSeidel/{s}/threads:1"), res.counter(f"Setup/{s}", "vertices"))
           for s in ("1e5", "1e6", "4e6")}
    per = {s: p for s, p in per.items() if p is not None}
    if len(per) >= 2 and "1e5" in per:
        worst = max(abs(p / per["1e5"] - 1) for p in per.values())
        out.append("| time per vertex within ±20 % from 1e5 to 4e6 (ColoredGaussSeidel 1T, process CPU time) | "
                   + ", ".join(f"{s}: {p * 1e6:.2f} µs" for s, p in per.items())
                   + f" (largest deviation from 1e5: {worst * 100:.0f} %) | {'yes' if worst <= 0.2 else 'no'} (CPU) |")
    name = f"Converge/ColoredGaussSeidel/1e6/threads:{n}"
    lap100 = res.median("VtkSmoothPolyData/1e6/its:100")
    if name in res.runs and lap100:
        conv = res.counter(name, "converged") == 1
        t = res.counter(name, "seconds") if conv else res.counter(name, "extrapolated_seconds")
        text = (f"{t:,.1f} s to equilibrium" if conv else
                (f"not reached in {res.counter(name, 'seconds'):,.0f} s; predicted {t:,.0f} s" if t and t > 0
                 else "not reached; no prediction (largest move not falling)"))
        out.append(f"| 1e6 to equilibrium on {n} threads (Colored Gauss-Seidel) < vtkSmoothPolyDataFilter "
                   f"100 iterations ({lap100:,.2f} s) | {text} | "
                   f"{'yes' if conv and t < lap100 else 'no'} |")
    for s in SIZES:
        mm = memory.get(s)
        if mm:
            used = (mm["peak_kib"] - mm["rss_baseline_kib"]) * 1024 / mm["input_bytes"]
            first = (mm["peak_kib"] - mm.get("rss_cold_kib", mm["rss_baseline_kib"])) * 1024 / mm["input_bytes"]
            out.append(f"| {s}: peak memory ≤ 3 × input mesh | {used:.2f}× ({first:.2f}× in a fresh "
                       f"process) | {'yes' if used <= 3 else 'no'} |")
    out.append("")
    return "\n".join(out)


def main():
    results_dir, doc = sys.argv[1], sys.argv[2]
    runs, memory, wall = load(results_dir)
    generated = tables(results_dir, Results(runs), memory, wall)
    text = open(doc).read() if os.path.exists(doc) else f"# Benchmarks\n\n{BEGIN}\n{END}\n"
    if BEGIN not in text or END not in text:
        text += f"\n{BEGIN}\n{END}\n"
    head, rest = text.split(BEGIN, 1)
    _, tail = rest.split(END, 1)
    with open(doc, "w") as f:
        f.write(f"{head}{BEGIN}\n<!-- generated by scripts/benchmarks/benchmark_tables.py from {results_dir}/ -->\n\n"
                f"{generated}\n{END}{tail}")


if __name__ == "__main__":
    main()
