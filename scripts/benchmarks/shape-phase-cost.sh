#!/usr/bin/env bash
# Issue 26: the run time of the new default (p 2, the parallel shape phase's 20 sweeps) against
# the old one (--shape-exponent 1 --shape-phase 0) on the benchmark meshes, and the shape
# phase's share (the new default less the same run with --shape-phase 0), on 2 threads and,
# for the phase's speed-up, the new default on 1 thread. The runs alternate, REPEATS times
# (default 3), so a load change hits every kind alike; the table gives each kind's median of
# the filter's SmoothingSeconds.
#   bash scripts/benchmarks/shape-phase-cost.sh 1e5 [1e6 ...]
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${BUILD_DIR:-build}
out=${OUT:-build-shape-phase-cost}
repeats=${REPEATS:-3}
mkdir -p "$out"
declare -A options=(
  [old-default]="--shape-exponent 1 --shape-phase 0 --threads 2"
  [new-default]="--threads 2"
  [new-default-no-phase]="--shape-phase 0 --threads 2"
  [new-default-1-thread]="--threads 1"
)
# KINDS="old-default new-default new-default-no-phase" leaves out the 1-thread run.
read -r -a kinds <<<"${KINDS:-old-default new-default new-default-no-phase new-default-1-thread}"
for size in "$@"; do
  mesh="$out/bench_$size.vtp"
  [[ -s $mesh ]] || "$build/bin/ElasticQuadWriteMesh" "$size" "$mesh" >/dev/null
  for ((r = 1; r <= repeats; ++r)); do
    for kind in "${kinds[@]}"; do
      # shellcheck disable=SC2086
      "$build/bin/quadsmooth" -q ${options[$kind]} --metrics "$out/$size.$kind.$r.json" \
        "$mesh" "$out/out.vtp" >/dev/null
    done
  done
done
rm -f "$out/out.vtp"
/usr/bin/python3 - "$out" "$@" <<'PY'
import json, statistics, sys
out, sizes = sys.argv[1], sys.argv[2:]
import glob
print("| mesh | run | sweeps | seconds (median) | p99 Oddy | mean side size error | mean abs growth error |")
print("|---|---|---:|---:|---:|---:|---:|")
for size in sizes:
    medians = {}
    for kind in ("old-default", "new-default", "new-default-no-phase", "new-default-1-thread"):
        runs = [json.load(open(p)) for p in sorted(glob.glob("%s/%s.%s.*.json" % (out, size, kind)))]
        if not runs:
            continue
        seconds = statistics.median(r["seconds"] for r in runs)
        medians[kind] = seconds
        o = runs[0]["output"]
        print("| %s | %s | %d | %.2f (%d runs) | %.4g | %.2f %% | %.2f deg |" % (
            size, kind, runs[0]["sweeps"], seconds, len(runs), o["P99OddyDistortion"],
            100 * o["MeanSideSizeError"], o["MeanAbsGrowthError"]))
    # Ratios within each repeat (its runs ran back to back), then their median.
    def seconds_of(kind):
        return [json.load(open(p))["seconds"]
                for p in sorted(glob.glob("%s/%s.%s.*.json" % (out, size, kind)))]
    new, old, bare = seconds_of("new-default"), seconds_of("old-default"), seconds_of("new-default-no-phase")
    ratios = [n / o for n, o in zip(new, old)]
    shares = [(n - b) / n for n, b in zip(new, bare)]
    print("| %s | new / old default, per repeat | | %s (median %.2f x) | | | |" % (
        size, ", ".join("%.2f" % r for r in ratios), statistics.median(ratios)))
    print("| %s | shape phase share (new less no-phase), per repeat | | %s (median %.0f %%) | | | |" % (
        size, ", ".join("%.0f %%" % (100 * s) for s in shares), 100 * statistics.median(shares)))
PY
