#!/usr/bin/env bash
# The benchmark: one command for every figure of BENCHMARKS.md.
#   bash scripts/benchmarks/benchmark.sh            # build (Release), run all sizes, rewrite the tables
# For each mesh size (1e4 1e5 1e6 4e6 vertices) it runs, in one process per size,
# ElasticQuadBenchmarks (Google Benchmark: sweeps, VTK smoothers, time to equilibrium) and then
# ElasticQuadPeakMemory under /usr/bin/time -v, and keeps the raw results in $BENCH_OUT
# (default Benchmarks/results/, committed). Resumable: a size whose results exist is skipped, so an
# interrupted run continues where it stopped (FORCE=1 reruns everything). At the end
# scripts/benchmarks/benchmark_tables.py regenerates the tables of BENCHMARKS.md from those files.
# Settings: BENCH_SIZES="1e4 1e5", BENCH_REPETITIONS=N (every size), BENCH_BUDGET_SECONDS=S
# (time budget of each convergence run), BENCH_FILTER=REGEX (a subset of one size's
# benchmarks, e.g. '(Sweep/ColoredGaussSeidel|VtkSmoothPolyData)/4e6'), BENCH_NO_BUILD=1,
# BUILD_DIR, BENCH_OUT.
# Takes about 36 minutes on 2 cores (all four sizes). Not part of ctest.
set -euo pipefail
cd "$(dirname "$0")/../.."
build_dir=${BUILD_DIR:-build}
out=${BENCH_OUT:-Benchmarks/results}
sizes=${BENCH_SIZES:-"1e4 1e5 1e6 4e6"}

if [[ -z ${BENCH_NO_BUILD:-} ]]; then
  BUILD_DIR=$build_dir bash scripts/build.sh
fi
bench=$build_dir/bin/ElasticQuadBenchmarks
memory=$build_dir/bin/ElasticQuadPeakMemory
if [[ ! -x $bench || ! -x $memory ]]; then
  echo "benchmark: $bench not built (is libbenchmark-dev installed? bash scripts/install-deps.sh)" >&2
  exit 1
fi
mkdir -p "$out"
[[ -n ${FORCE:-} ]] && rm -f "$out"/*.json "$out"/*.txt

# The machine, once per result set.
if [[ ! -s $out/machine.txt ]]; then
  { echo "date: $(date -u +%Y-%m-%dT%H:%M:%SZ)"; echo "nproc: $(nproc)";
    # The results folder itself does not count: FORCE=1 has just deleted its committed files.
    echo "commit: $(git rev-parse --short HEAD 2>/dev/null || echo unknown)$(git diff --quiet -- . ":(exclude)$out" 2>/dev/null || echo ' (with uncommitted changes)')";
    echo "command: bash scripts/benchmarks/benchmark.sh"; lscpu; free -m; } > "$out/machine.txt"
fi

repetitions_for() {
  if [[ -n ${BENCH_REPETITIONS:-} ]]; then echo "$BENCH_REPETITIONS"; return; fi
  case $1 in 1e4) echo 7 ;; 1e5) echo 5 ;; 1e6) echo 3 ;; *) echo 2 ;; esac
}

for size in $sizes; do
  result=$out/bench-$size.json
  if [[ -s $result ]]; then
    echo "benchmark: $size done already ($result)"
  else
    echo "benchmark: $size: timings ($(repetitions_for "$size") repetitions), load $(cut -d' ' -f1-3 /proc/loadavg)"
    echo "$size before $(cat /proc/loadavg)" >> "$out/load.txt"
    ELASTICQUAD_BENCH_REPETITIONS=$(repetitions_for "$size") \
    ELASTICQUAD_BENCH_BUDGET_SECONDS=${BENCH_BUDGET_SECONDS:-} \
      "$bench" --benchmark_filter="${BENCH_FILTER:-/$size(/|\$)}" \
        --benchmark_out="$result.partial" --benchmark_out_format=json
    echo "$size after $(cat /proc/loadavg)" >> "$out/load.txt"
    mv "$result.partial" "$result"
  fi
  peak=$out/memory-$size.json
  if [[ ! -s $peak ]]; then
    echo "benchmark: $size: peak memory"
    /usr/bin/time -v -o "$out/time-$size.txt" "$memory" "$size" > "$peak.partial"
    mv "$peak.partial" "$peak"
  fi
done

/usr/bin/python3 scripts/benchmarks/benchmark_tables.py "$out" BENCHMARKS.md
echo "benchmark: tables of BENCHMARKS.md rewritten from $out/"
