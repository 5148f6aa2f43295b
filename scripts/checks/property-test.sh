#!/usr/bin/env bash
# The long property-based run: N random valid meshes, N random tangled ones and N
# quad-dominant ones (default 10000), every smoothing configuration, split over $JOBS processes (default 2), in the build
# at $BUILD_DIR (default build; built first if needed). Prints each part's summary and the
# total wall time; exits non-zero on any failure, whose seed the output names
# (replay: ELASTICQUAD_PROPERTY_SEED=<seed> build/bin/ElasticQuadCoreTests --gtest_filter='Property.*').
set -euo pipefail
cd "$(dirname "$0")/../.."
count=${1:-10000}
jobs=${JOBS:-2}
build_dir=${BUILD_DIR:-build}
cmake --build "$build_dir" -j"$jobs" --target ElasticQuadCoreTests >/dev/null
logs=$(mktemp -d /tmp/property-test.XXXXXX)
# A copy, so that rebuilding during the run does not swap the binary under it.
binary="$logs/ElasticQuadCoreTests"
cp "$build_dir/bin/ElasticQuadCoreTests" "$binary"
start=$(date +%s)
pids=()
for ((part = 0; part < jobs; ++part)); do
  first=$((1 + part * count / jobs))
  last=$(((part + 1) * count / jobs))
  ELASTICQUAD_PROPERTY_FIRST_SEED=$first ELASTICQUAD_PROPERTY_MESHES=$((last - first + 1)) \
    "$binary" --gtest_filter='Property.ValidMeshes*:Property.TangledMeshes*:Property.QuadDominant*' \
    >"$logs/part$part.log" 2>&1 &
  pids+=($!)
done
status=0
for ((part = 0; part < jobs; ++part)); do
  wait "${pids[$part]}" || status=1
  grep -E '^property:|Failure|seed [0-9]+ \[|replay:' "$logs/part$part.log" | sed "s/^/part $part: /"
done
echo "property-test: $count valid + $count tangled seeds in $(( $(date +%s) - start )) s, logs in $logs"
if ((status != 0)); then
  echo "property-test: FAILED" >&2
fi
exit $status
