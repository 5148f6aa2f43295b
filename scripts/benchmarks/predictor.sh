#!/usr/bin/env bash
# Issue 28: the default run with the global predictor (--global-predictor) and without it (the
# default) against 100 iterations of vtkSmoothPolyDataFilter
# (laplacian_time.py), alternated REPEATS times (default 3) per mesh on THREADS threads
# (default 2), each quadsmooth run's peak memory from /usr/bin/time; with REFERENCE=1 also the
# 500-sweep reference of each (--max-sweeps 500 --quality-patience 0, once, predictor on and
# off), for the quality ratios. Meshes: .vtp files or benchmark sizes (1e4, 1e5, 1e6, 4e6,
# written by ElasticQuadWriteMesh into OUT). Then the table (predictor_table.py).
#   REFERENCE=1 bash scripts/benchmarks/predictor.sh Data/*.vtp Data/heldout/*.vtp 1e4 1e5
#   bash scripts/benchmarks/predictor.sh 1e6
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${BUILD_DIR:-build}
[[ $build = /* ]] || build=$root/$build
out=${OUT:-$build/predictor-benchmark}
repeats=${REPEATS:-3}
threads=${THREADS:-2}
mkdir -p "$out"
quadsmooth() { # json, then quadsmooth's options and paths; the peak memory goes beside the json
  local json=$1
  shift
  /usr/bin/time -f %M -o "$json.rss" "$build/bin/quadsmooth" -q --threads "$threads" \
    --metrics "$json" "$@" >/dev/null
}
source "$root/scripts/benchmarks/mesh-file.sh"
for mesh in "$@"; do
  benchmark_mesh "$mesh" "$out" "$build"
  for ((r = 1; r <= repeats; ++r)); do
    echo "$(date -u +%H:%M:%S) $name repeat $r" >&2
    pvpython "$root/scripts/benchmarks/laplacian_time.py" "$file" 100 "$out/$name.laplacian.$r.json"
    quadsmooth "$out/$name.predictor.$r.json" --global-predictor "$file" "$out/out.vtp"
    quadsmooth "$out/$name.no-predictor.$r.json" "$file" "$out/out.vtp"
  done
  if [[ -n ${REFERENCE:-} ]]; then
    echo "$(date -u +%H:%M:%S) $name references" >&2
    [[ -s $out/$name.reference.json ]] ||
      quadsmooth "$out/$name.reference.json" --max-sweeps 500 --quality-patience 0 \
        --global-predictor "$file" "$out/out.vtp"
    [[ -s $out/$name.reference-no-predictor.json ]] ||
      quadsmooth "$out/$name.reference-no-predictor.json" --max-sweeps 500 --quality-patience 0 \
        "$file" "$out/out.vtp"
  fi
done
rm -f "$out/out.vtp"
/usr/bin/python3 "$root/scripts/benchmarks/predictor_table.py" "$out"
