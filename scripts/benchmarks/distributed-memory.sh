#!/usr/bin/env bash
# Peak memory per rank (issue 29): the benchmark mesh of SIZE (default 1e6) given global
# point ids, cut over the ranks by RedistributeDataSet and smoothed with SWEEPS fixed sweeps
# (default 3) and 1 thread per rank, once per rank count of RANKS (default "1 2 4",
# oversubscribed beyond the cores: memory does not depend on them). Each pvbatch rank runs
# under /usr/bin/time -f %M (its resident high-water mark, the whole process: ParaView's own
# ~100 MB included). Prints one line per rank and a table of the max and mean over ranks;
# BENCHMARKS.md "Distributed: memory per rank" quotes it. BUILD_DIR may be absolute.
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${BUILD_DIR:-build}
case $build in /*) ;; *) build="$PWD/$build" ;; esac
size=${1:-1e6}
sweeps=${SWEEPS:-3}
ranks_list=${RANKS:-1 2 4}
plugin=$(ls "$build"/lib/paraview-5.11/plugins/ElasticQuadSmoothing/ElasticQuadSmoothing.so)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl=self,vader
work=$(mktemp -d /tmp/distributed-memory.XXXXXX)
mesh="$work/mesh-$size.vtp"
"$build/bin/ElasticQuadWriteMesh" "$size" "$mesh" >/dev/null
for ranks in $ranks_list; do
  mpiexec --allow-run-as-root --oversubscribe --bind-to none -np "$ranks" sh -c \
    'exec /usr/bin/time -f "memory ranks=$0 rank=$OMPI_COMM_WORLD_RANK max_rss_kb=%M" pvbatch --force-offscreen-rendering "$@" 2>&1' \
    "$ranks" scripts/benchmarks/distributed_benchmark.py "$plugin" "$mesh" "$sweeps" 1 |
    grep -E '^(memory|ranks=)' | tee -a "$work/runs.txt"
done
/usr/bin/python3 - "$work/runs.txt" <<'PY'
import sys
memory, walls = {}, {}
for line in open(sys.argv[1]):
    f = dict(kv.split("=") for kv in line.split() if "=" in kv)
    if line.startswith("memory"):
        memory.setdefault(int(f["ranks"]), {})[int(f["rank"])] = int(f["max_rss_kb"]) / 1024.0
    else:
        walls[int(f["ranks"])] = (float(f["wall"]), float(f["sweeps_seconds"]))
one = max(memory.get(1, {0: 1.0}).values())
print("| ranks | rank 0 MiB | other ranks MiB (max / min) | max over ranks MiB | max vs 1 rank | filter wall s | sweeps s |")
print("|---:|---:|---:|---:|---:|---:|---:|")
for ranks in sorted(memory):
    m = memory[ranks]
    others = [v for r, v in m.items() if r != 0]
    print("| %d | %.0f | %s | %.0f | %.2f | %.2f | %.2f |" % (ranks, m[0],
          "%.0f / %.0f" % (max(others), min(others)) if others else "-", max(m.values()),
          max(m.values()) / one, *walls.get(ranks, (0.0, 0.0))))
PY
rm -rf "$work"
