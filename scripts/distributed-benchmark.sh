#!/usr/bin/env bash
# 1 against 2 ranks (issue 15): the benchmark mesh of each SIZE (default 1e5 1e6) cut over the
# ranks by RedistributeDataSet and smoothed with SWEEPS fixed sweeps (default 10), REPEAT
# times each (default 3), alternating 1 and 2 ranks so both see the same machine load.
# Prints every run and the medians; BENCHMARKS.md "Distributed" quotes them.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${BUILD_DIR:-build}
sweeps=${SWEEPS:-10}
repeat=${REPEAT:-3}
plugin=$(ls "$PWD/$build"/lib/paraview-5.11/plugins/ElasticQuadSmoothing/ElasticQuadSmoothing.so)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl=self,vader
work=$(mktemp -d /tmp/distributed-benchmark.XXXXXX)
for size in ${*:-1e5 1e6}; do
  mesh="$work/mesh-$size.vtp"
  "$build/bin/ElasticQuadWriteMesh" "$size" "$mesh" >/dev/null
  for ((r = 0; r < repeat; ++r)); do
    for ranks in 1 2; do
      mpiexec --allow-run-as-root -np "$ranks" pvbatch --force-offscreen-rendering \
        scripts/distributed_benchmark.py "$plugin" "$mesh" "$sweeps" 2>/dev/null |
        grep '^ranks=' | sed "s/^/size=$size /" | tee -a "$work/runs.txt"
    done
  done
done
/usr/bin/python3 - "$work/runs.txt" <<'PY'
import re, statistics, sys
runs = {}
for line in open(sys.argv[1]):
    f = dict(kv.split("=") for kv in line.split())
    runs.setdefault((f["size"], int(f["ranks"])), []).append(
        (float(f["wall"]), float(f["sweeps_seconds"]), int(f["points"])))
print("| mesh | ranks | points (with seam copies) | filter wall s (median) | of which sweeps s | rest s | wall vs 1 rank |")
print("|---|---:|---:|---:|---:|---:|---:|")
for (size, ranks), values in sorted(runs.items()):
    wall = statistics.median(v[0] for v in values)
    sweeps = statistics.median(v[1] for v in values)
    base = statistics.median(v[0] for v in runs[(size, 1)])
    print("| %s | %d | %d | %.2f | %.2f | %.2f | %.2f |" %
          (size, ranks, values[0][2], wall, sweeps, wall - sweeps, wall / base))
PY
rm -rf "$work"
