#!/usr/bin/env bash
# Issue 26's measurements of the new default and the Shape Emphasis knob, on the sample meshes
# (Data/*.vtp) and the held-out set (Data/heldout/*.vtp): per mesh
#   - `quadsmooth compare MESH --no-figures` (every method and both trade-off sweeps, with the
#     new defaults),
#   - the old default (the diagonal stiffness m_d D + 1, no shape phase:
#     `--shape-exponent 1 --shape-phase 0`),
#   - the knob at every value of $EMPHASES (default 0 0.25 0.5 0.55 0.6 0.75 0.9 1),
# then scripts/benchmarks/shape_emphasis_table.py prints the Markdown tables (old default,
# new default, shape end, as p99 over the best baseline's, side and growth errors, whether
# both errors are strictly the lowest of all methods, whether the new default is on the
# Pareto front of every run compare makes) and draws the front figure of $FIGURE_MESHES.
# Results in $OUT (default build-shape-emphasis/). MESHES="a.vtp b.vtp" limits the meshes.
set -euo pipefail
cd "$(dirname "$0")/../.."
build_dir=${BUILD_DIR:-build}
tool="$build_dir/bin/quadsmooth"
out=${OUT:-build-shape-emphasis}
emphases=${EMPHASES:-0 0.25 0.5 0.55 0.6 0.75 0.9 1}
meshes=${MESHES:-Data/*.vtp Data/heldout/*.vtp}
figure_meshes=${FIGURE_MESHES:-plate_with_hole,perturbed_grid}
mkdir -p "$out"
folders=()
for mesh in $meshes; do
  name=$(basename "$mesh" .vtp)
  folder="$out/$name"
  mkdir -p "$folder"
  echo "shape-emphasis: $name" >&2
  "$tool" compare "$mesh" --out "$folder" --no-figures --tradeoff-max-sweeps 1000 --quiet >/dev/null
  "$tool" "$mesh" "$folder/old-default.vtp" --shape-exponent 1 --shape-phase 0 -q \
    --metrics "$folder/old-default.json" >/dev/null
  for e in $emphases; do
    "$tool" "$mesh" "$folder/emphasis-$e.vtp" --shape-emphasis "$e" -q --metrics "$folder/emphasis-$e.json" >/dev/null
  done
  folders+=("$folder")
done
/usr/bin/python3 scripts/benchmarks/shape_emphasis_table.py --figure "$out/front.png" \
  --figure-meshes "$figure_meshes" "${folders[@]}"
