#!/usr/bin/env bash
# Install dependencies, build, then smooth the paper-like sample mesh with quadsmooth.
# Extra arguments go to quadsmooth before the file names.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
build_dir=${BUILD_DIR:-build}

tool="$build_dir/bin/quadsmooth"
if [[ ! -x "$tool" ]]; then  # in case its owner moves it elsewhere in the tree
  tool=$(find "$build_dir" -type f -name quadsmooth -perm -u+x -print -quit)
fi
[[ -n "$tool" && -x "$tool" ]] || { echo "demo: quadsmooth was not built" >&2; exit 1; }

input=Data/rectangle_circle.vtp  # the paper-like sample: rectangle joined to a half-disk
[[ -n "$input" ]] || { echo "demo: no Data/*.vtp sample mesh" >&2; exit 1; }
output_dir=$(mktemp -d /tmp/quadsmooth-demo.XXXXXX)
output="$output_dir/$(basename "$input" .vtp)-smoothed.vtp"

echo "demo: $tool $* $input $output"
"$tool" "$@" "$input" "$output"
echo "demo: wrote $output (open it in paraview; cell arrays OddyDistortion, SideSizeError, GrowthError)"
