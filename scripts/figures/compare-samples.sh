#!/usr/bin/env bash
# Regenerate the comparison of the sample meshes: `quadsmooth compare` on every Data/*.vtp
# (every method, default settings, the m_d and m_s sweeps), then
#   docs/compare/<mesh>.png   the contact sheet (methods x quantities, no edges, 1000 px wide)
#   docs/compare/tradeoff.png the trade-off figure of every mesh (Pareto front, target region)
#   docs/results.md           the block between the compare-samples markers: every mesh's
#                             table and figure, the trade-off figure and the shape-goal table
#   README.md                 the block between the results-summary markers: one table, the
#                             raw mesh, the elastic method and the best baseline per mesh
# (both written by scripts/figures/compare_readme.py from the same folders), and print the tables.
# Full results (meshes, per-method figures, JSON, CSV) stay in $COMPARE_DIR (default
# build-compare-samples/). Takes about 5 minutes per mesh on 2 busy cores.
# MESHES="Data/a.vtp Data/b.vtp" limits it to some meshes (both blocks then hold only those).
#
# SET=heldout does the same for the held-out meshes Data/heldout/*.vtp (issue 18: made after
# the shape candidates were chosen): docs/compare/heldout/, the compare-heldout block of
# docs/results.md, no README block; results in build-compare-heldout/.
#
# TRADEOFF_MAX_SWEEPS (default 1000) caps the trade-off runs only: m_d >= 2 settles very
# slowly; capped points are drawn hollow and marked in the CSV/JSON (converged false).
set -euo pipefail
cd "$(dirname "$0")/../.."
bash scripts/install-deps.sh
bash scripts/build.sh >/dev/null
build_dir=${BUILD_DIR:-build}
tool="$build_dir/bin/quadsmooth"
set_name=${SET:-samples}
case "$set_name" in
  samples) meshes=${MESHES:-Data/*.vtp}; figure_dir=docs/compare; block=compare-samples
           readme=README.md ;;
  heldout) meshes=${MESHES:-Data/heldout/*.vtp}; figure_dir=docs/compare/heldout
           block=compare-heldout; readme= ;;
  *) echo "compare-samples: SET must be samples or heldout, not '$set_name'" >&2; exit 2 ;;
esac
out_root=${COMPARE_DIR:-build-compare-$set_name}
tradeoff_cap=${TRADEOFF_MAX_SWEEPS:-1000}
figures="$build_dir/share/quadsmooth/compare_figures.py"

xvfb=()
# A display number of its own (see FigureRunner.cxx), 24-bit colour.
[[ -n "${DISPLAY:-}" ]] || xvfb=(xvfb-run -a -n $((100 + $$ % 800)) -s "-screen 0 1280x1024x24")

mkdir -p "$figure_dir" "$out_root"
folders=()
for mesh in $meshes; do
  name=$(basename "$mesh" .vtp)
  folder="$out_root/$name"
  echo "compare-samples: $name" >&2
  "$tool" compare "$mesh" --out "$folder" --tradeoff-max-sweeps "$tradeoff_cap" --quiet >/dev/null
  "${xvfb[@]}" pvpython "$figures" "$folder" --sheet-only "$figure_dir/$name.png" \
    --sheet-width 1000 --no-edges >/dev/null
  folders+=("$folder")
done
/usr/bin/python3 scripts/figures/plot_tradeoff.py --output "$figure_dir/tradeoff.png" "${folders[@]}" >/dev/null

/usr/bin/python3 scripts/figures/compare_readme.py --readme "$readme" --results docs/results.md \
  --block "$block" --figures "$figure_dir" "${folders[@]}"
echo "compare-samples: $figure_dir/*.png, docs/results.md${readme:+ and $readme} updated; full results in $out_root/" >&2
du -ch "$figure_dir"/*.png | tail -1 >&2
