#!/usr/bin/env bash
# The cost of one surface sweep against one planar sweep of the same vertex count
# (docs/surfaces.md, "Cost of a sweep"): the same jittered n x n sheet flat and bent
# (surface_sheet.py), each smoothed for a fixed number of sweeps (--tolerance 0
# --quality-patience 0, so both run every sweep), REPEATS times in alternation; prints the
# median SmoothingSeconds per sweep of each and their ratio. A benchmark, not a test: the
# machine is shared, so only the ratio measured in one run means much.
#
#   bash scripts/benchmarks/surface-sweep-cost.sh [N ...]        (default: 100 300)
#
# Knobs: BUILD_DIR (build), SWEEPS (20), REPEATS (5), THREADS (1), PVPYTHON (pvpython).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${BUILD_DIR:-build}
[[ $build = /* ]] || build=$root/$build
quadsmooth=$build/bin/quadsmooth
sweeps=${SWEEPS:-20}
repeats=${REPEATS:-5}
threads=${THREADS:-1}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
sizes=("$@")
[[ ${#sizes[@]} -gt 0 ]] || sizes=(100 300)
echo "n vertices sweeps threads planar_ms_per_sweep surface_ms_per_sweep ratio"
for n in "${sizes[@]}"; do
  for shape in flat bent; do
    "${PVPYTHON:-pvpython}" "$root/scripts/benchmarks/surface_sheet.py" "$n" "$shape" "$tmp/$shape.vtp"
  done
  for ((r = 0; r < repeats; ++r)); do
    for shape in flat bent; do
      "$quadsmooth" "$tmp/$shape.vtp" "$tmp/out.vtp" --max-sweeps "$sweeps" --tolerance 0 \
        --quality-patience 0 --threads "$threads" --metrics "$tmp/$shape.$r.json" > /dev/null 2>&1
    done
  done
  /usr/bin/python3 - "$tmp" "$n" "$sweeps" "$repeats" "$threads" <<'PY'
import json, statistics, sys
tmp, n, sweeps, repeats, threads = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4]), sys.argv[5]
def per_sweep(shape):
    times = []
    for r in range(repeats):
        run = json.load(open(f"{tmp}/{shape}.{r}.json"))
        assert run["sweeps"] == sweeps, run["sweeps"]
        times.append(1000.0 * run["seconds"] / sweeps)
    return statistics.median(times)
flat, bent = per_sweep("flat"), per_sweep("bent")
print(f"{n} {(n + 1) ** 2} {sweeps} {threads} {flat:.3f} {bent:.3f} {bent / flat:.2f}")
PY
done
