#!/usr/bin/env bash
# Runs the libFuzzer targets from their seed corpora, in the build that scripts/checks/sanitize.sh
# made (run that first), FUZZ_SECONDS (default 60) split evenly between them, side by side:
#   ElasticQuadFuzzCore    the core alone (Testing/Fuzz/corpus/)
#   ElasticQuadFuzzFilter  vtkElasticQuadSmoother through VTK (Testing/Fuzz/corpus-filter/)
# A finding stops with the crashing input written to $build_dir/fuzz-findings/ and a
# non-zero exit; replay it with the target that found it, e.g.
#   build-sanitize/bin/ElasticQuadFuzzFilter build-sanitize/fuzz-findings/crash-...
set -euo pipefail
cd "$(dirname "$0")/../.."
root=$PWD
build_dir=${SANITIZE_BUILD_DIR:-build-sanitize}
seconds=${FUZZ_SECONDS:-60}
source scripts/checks/sanitizer-options.sh
findings="$build_dir/fuzz-findings"
mkdir -p "$findings"
targets=(ElasticQuadFuzzCore:corpus ElasticQuadFuzzFilter:corpus-filter)
share=$(( seconds / ${#targets[@]} ))
(( share > 0 )) || share=1
# The targets run side by side (libFuzzer runs one process, on one core), each for its share,
# each into its own log, printed when both have ended.
pids=() logs=() works=()
for entry in "${targets[@]}"; do
  target=${entry%%:*}
  corpus=Testing/Fuzz/${entry#*:}
  binary="$build_dir/bin/$target"
  [[ -x "$binary" ]] || { echo "fuzz: $binary is missing: run scripts/checks/sanitize.sh first" >&2; exit 1; }
  # A scratch copy of the corpus: what the run discovers does not land in the source tree.
  work=$(mktemp -d "/tmp/$target.XXXXXX")
  cp "$corpus"/* "$work/"
  echo "fuzz: $target for $share s"
  "$binary" -max_total_time="$share" -max_len=4096 -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$findings/" "$work" > "$work.log" 2>&1 &
  pids+=($!) logs+=("$work.log") works+=("$work")
done
failed=0
for i in "${!pids[@]}"; do
  wait "${pids[$i]}" || failed=1
  echo "fuzz: ${targets[$i]%%:*}:"
  cat "${logs[$i]}"
  rm -rf "${works[$i]}" "${logs[$i]}"
done
((failed == 0)) || { echo "fuzz: a target found a crash: see $findings/" >&2; exit 1; }
echo "fuzz: no finding"
