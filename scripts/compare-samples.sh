#!/usr/bin/env bash
# Regenerate the comparison of the sample meshes: `quadsmooth compare` on every Data/*.vtp
# (every method, default settings, the m_d sweep), then
#   docs/compare/<mesh>.png   the contact sheet (methods x quantities, no edges, 1000 px wide)
#   docs/compare/tradeoff.png the m_d trade-off of every mesh
#   docs/results.md           the block between the compare-samples markers: every mesh's
#                             table and figure, then the trade-off plot
#   README.md                 the block between the results-summary markers: one table, the
#                             raw mesh, the elastic method and the best baseline per mesh
# (both written by scripts/compare_readme.py from the same table.md files), and print the
# tables. Full results (meshes, per-method figures, JSON, CSV) stay in $COMPARE_DIR (default
# build-compare-samples/). Takes about 5 minutes per mesh on 2 busy cores.
# MESHES="Data/a.vtp Data/b.vtp" limits it to some meshes (both blocks then hold only those).
#
# TRADEOFF_MAX_SWEEPS (default 1000) caps the trade-off runs only: m_d >= 2 settles very
# slowly; capped points are drawn hollow and marked in the CSV/JSON (converged false).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh >/dev/null
build_dir=${BUILD_DIR:-build}
tool="$build_dir/bin/quadsmooth"
out_root=${COMPARE_DIR:-build-compare-samples}
tradeoff_cap=${TRADEOFF_MAX_SWEEPS:-1000}
figures="$build_dir/share/quadsmooth/compare_figures.py"

xvfb=()
# A display number of its own (see FigureRunner.cxx), 24-bit colour.
[[ -n "${DISPLAY:-}" ]] || xvfb=(xvfb-run -a -n $((100 + $$ % 800)) -s "-screen 0 1280x1024x24")

mkdir -p docs/compare "$out_root"
folders=()
for mesh in ${MESHES:-Data/*.vtp}; do
  name=$(basename "$mesh" .vtp)
  folder="$out_root/$name"
  echo "compare-samples: $name" >&2
  "$tool" compare "$mesh" --out "$folder" --tradeoff-max-sweeps "$tradeoff_cap" --quiet >/dev/null
  "${xvfb[@]}" pvpython "$figures" "$folder" --sheet-only "docs/compare/$name.png" \
    --sheet-width 1000 --no-edges >/dev/null
  folders+=("$folder")
done
/usr/bin/python3 scripts/plot_tradeoff.py --output docs/compare/tradeoff.png "${folders[@]}" >/dev/null

/usr/bin/python3 scripts/compare_readme.py --readme README.md --results docs/results.md \
  --figures docs/compare "${folders[@]}"
echo "compare-samples: docs/compare/*.png, docs/results.md and README.md updated; full results in $out_root/" >&2
du -ch docs/compare/*.png | tail -1 >&2
