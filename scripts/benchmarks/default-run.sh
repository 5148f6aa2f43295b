#!/usr/bin/env bash
# The default run against the paper's rule capped at 500 sweeps, per mesh (BENCHMARKS.md,
# "Default run: sweeps and time by mesh size"). For every mesh given (a .vtp file, or a
# benchmark size 1e4 / 1e5 / 1e6 / 4e6, written by build/bin/ElasticQuadWriteMesh into OUT),
# runs quadsmooth with the default settings and with --max-sweeps 500 --quality-patience 0,
# keeps each run's --metrics JSON in OUT (a mesh and run whose JSON exists is skipped; FORCE=1
# runs it again), then prints the table of scripts/default_run_table.py.
#
#   bash scripts/benchmarks/default-run.sh Data/*.vtp 1e4 1e5 1e6
#
# Knobs: BUILD_DIR (build), OUT ($BUILD_DIR/default-run), RUNS ("default reference"),
# DEFAULT_ARGS (extra quadsmooth options of the default run, e.g. "--quality-patience 20").
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${BUILD_DIR:-build}
[[ $build = /* ]] || build=$root/$build
quadsmooth=${QUADSMOOTH:-$build/bin/quadsmooth}
out=${OUT:-$build/default-run}
runs=${RUNS:-default reference}
mkdir -p "$out"
source "$root/scripts/benchmarks/mesh-file.sh"
for mesh in "$@"; do
  benchmark_mesh "$mesh" "$out" "$build"
  for run in $runs; do
    json=$out/$name.$run.json
    if [[ -s $json && -z ${FORCE:-} ]]; then
      continue
    fi
    case $run in
      default) read -r -a args <<< "${DEFAULT_ARGS:-}" ;;
      reference) args=(--max-sweeps 500 --quality-patience 0) ;;
      *) echo "unknown run $run" >&2; exit 2 ;;
    esac
    echo "$(date -u +%H:%M:%S) $name $run ${args[*]}" >&2
    "$quadsmooth" --quiet "${args[@]}" --metrics "$json.part" "$file" "$out/$name.$run.vtp"
    mv "$json.part" "$json"
    rm -f "$out/$name.$run.vtp"
  done
done
/usr/bin/python3 "$root/scripts/benchmarks/default_run_table.py" "$out"
