#!/usr/bin/env bash
# Peak memory per rank (issue 29): the benchmark mesh of SIZE (default 1e6) given global
# point ids, cut over the ranks by RedistributeDataSet and smoothed with SWEEPS fixed sweeps
# (default 3) and 1 thread per rank, once per rank count of RANKS (default "1 2 4",
# oversubscribed beyond the cores: memory does not depend on them). Every rank runs
# distributed_memory.py (pvbatch --symmetric) under /usr/bin/time -f %M: two figures per rank,
# the whole process's resident high-water mark (ParaView, the reader's and the cut's data
# included) and the filter's own peak (the high-water mark during its update less the
# resident size before it). Prints one line per rank and a table; BENCHMARKS.md "Distributed:
# memory per rank" quotes it. BUILD_DIR may be absolute.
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
    'exec /usr/bin/time -f "memory ranks=$0 rank=$OMPI_COMM_WORLD_RANK max_rss_kb=%M" pvbatch --symmetric --force-offscreen-rendering "$@" 2>&1' \
    "$ranks" scripts/benchmarks/distributed_memory.py "$plugin" "$mesh" "$sweeps" |
    grep -oE '(memory|filter) ranks=.*' | tee -a "$work/runs.txt"
done
/usr/bin/python3 - "$work/runs.txt" <<'PY'
import sys
process, own, walls = {}, {}, {}
for line in open(sys.argv[1]):
    f = dict(kv.split("=") for kv in line.split() if "=" in kv)
    ranks, rank = int(f["ranks"]), int(f["rank"])
    if line.startswith("memory"):
        process.setdefault(ranks, {})[rank] = int(f["max_rss_kb"]) / 1024.0
    else:
        own.setdefault(ranks, {})[rank] = int(f["filter_peak_kb"]) / 1024.0
        walls[ranks] = max(walls.get(ranks, 0.0), float(f["wall"]))
def split(m):
    others = [v for r, v in m.items() if r != 0]
    return m[0], ("%.0f / %.0f" % (max(others), min(others))) if others else "-", max(m.values())
one = max(own.get(1, {0: 1.0}).values())
print("| ranks | process peak MiB: rank 0 | others (max / min) | filter's own peak MiB: rank 0 | others (max / min) | max over ranks vs 1 rank | others' max vs 1 rank | filter wall s |")
print("|---:|---:|---:|---:|---:|---:|---:|---:|")
for ranks in sorted(own):
    p0, pothers, _ = split(process[ranks])
    o0, oothers, omax = split(own[ranks])
    others = [v for r, v in own[ranks].items() if r != 0]
    print("| %d | %.0f | %s | %.0f | %s | %.2f | %s | %.2f |" % (ranks, p0, pothers, o0, oothers,
          omax / one, "%.2f" % (max(others) / one) if others else "-", walls[ranks]))
PY
rm -rf "$work"
