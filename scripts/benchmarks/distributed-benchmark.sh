#!/usr/bin/env bash
# Ranks against threads (issue 15): the benchmark mesh of each SIZE (default 1e5 1e6) given
# global point ids (GenerateGlobalIds), cut over the ranks by RedistributeDataSet and smoothed with SWEEPS fixed sweeps (0, the default:
# the default run, quality stop included), once per RANKS:THREADS pair of RUNS (default
# "1:1 2:1 1:2"), REPEAT times (default 3), the pairs alternated so all see the same machine
# load. No binding (OpenMPI binds up to 2 ranks to one core each, which would put a rank's
# threads on one core). Prints every run and the medians; BENCHMARKS.md "Distributed" quotes
# them.
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${BUILD_DIR:-build}
sweeps=${SWEEPS:-0}
repeat=${REPEAT:-3}
runs=${RUNS:-1:1 2:1 1:2}
plugin=$(ls "$PWD/$build"/lib/paraview-5.11/plugins/ElasticQuadSmoothing/ElasticQuadSmoothing.so)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl=self,vader
work=$(mktemp -d /tmp/distributed-benchmark.XXXXXX)
for size in ${*:-1e5 1e6}; do
  mesh="$work/mesh-$size.vtp"
  "$build/bin/ElasticQuadWriteMesh" "$size" "$mesh" >/dev/null
  for ((r = 0; r < repeat; ++r)); do
    for run in $runs; do
      ranks=${run%:*} threads=${run#*:}
      mpiexec --allow-run-as-root --oversubscribe --bind-to none -np "$ranks" pvbatch --force-offscreen-rendering \
        scripts/benchmarks/distributed_benchmark.py "$plugin" "$mesh" "$sweeps" "$threads" 2>/dev/null |
        grep '^ranks=' | sed "s/^/size=$size /" | tee -a "$work/runs.txt"
    done
  done
done
/usr/bin/python3 - "$work/runs.txt" <<'PY'
import statistics, sys
runs = {}
for line in open(sys.argv[1]):
    f = dict(kv.split("=") for kv in line.split())
    runs.setdefault((f["size"], int(f["ranks"]), int(f["threads"])), []).append(f)
print("| mesh | ranks × threads | sweeps | shared by | filter wall s (median) | of which sweeps s | rest s | sweeps s vs 1 × 1 |")
print("|---|---|---:|---:|---:|---:|---:|---:|")
for (size, ranks, threads), values in sorted(runs.items()):
    wall = statistics.median(float(v["wall"]) for v in values)
    sweeps = statistics.median(float(v["sweeps_seconds"]) for v in values)
    base = statistics.median(float(v["sweeps_seconds"]) for v in runs.get((size, 1, 1), values))
    print("| %s | %d × %d | %s | %s | %.2f | %.2f | %.2f | %.2f |" %
          (size, ranks, threads, values[0]["sweeps"], values[0]["shared_by"], wall, sweeps,
           wall - sweeps, sweeps / base))
PY
rm -rf "$work"
