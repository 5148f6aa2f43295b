#!/usr/bin/env bash
# Figures of the filter's result as a GUI user sees it after Apply, for the README:
#   docs/plugin_result.png         the render view, coloured as Apply colours the result
#   docs/plugin_quality_table.png  output port 1, the quality table, in a spreadsheet view
#
# usage: scripts/figures/result_screenshots.sh [OUTPUT_DIR]      (default docs)
#
# Under a virtual X server it starts the real paraview GUI (ParaView's default settings, a
# throwaway HOME), loads the built plugin, opens $MESH (Data/plate_with_hole.vtp), creates
# the Elastic Quad Smoother from the Filters menu and presses Apply, as the GUI test does
# (Testing/Python/eqgui.py), then saves the two views with SaveScreenshot and makes them
# small palette PNGs. Needs a build (BUILD_DIR, default build), paraview, xvfb-run, PyQt5
# and Pillow (scripts/install-deps.sh).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
output_dir=$(realpath -m "${1:-$root/docs}")
build_dir=$(realpath -m "${BUILD_DIR:-$root/build}")
plugin="$build_dir/lib/paraview-5.11/plugins/ElasticQuadSmoothing/ElasticQuadSmoothing.so"
mesh=$(realpath -m "${MESH:-$root/Data/plate_with_hole.vtp}")
[[ -f "$plugin" ]] || { echo "result_screenshots: no plugin at $plugin: build first" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p -m 700 "$work/home" "$work/run" "$output_dir"
status=0
env HOME="$work/home" XDG_RUNTIME_DIR="$work/run" PYTHONPATH="$root/Testing/Python" \
  RESULT_PLUGIN="$plugin" RESULT_MESH="$mesh" RESULT_DIR="$output_dir" \
  RESULT_MARKER="$work/marker" \
  timeout 300 xvfb-run -a -s "-screen 0 1600x1200x24" \
  paraview --dr --script="$root/scripts/figures/result_screenshots.py" --exit > "$work/output" 2>&1 ||
  status=$?
cat "$work/output"
if [[ $status -ne 0 || "$(head -n 1 "$work/marker" 2> /dev/null)" != OK ]]; then
  echo "result_screenshots: the GUI run failed (exit $status):" >&2
  cat "$work/marker" >&2 2> /dev/null || true
  exit 1
fi
cat "$work/marker"
