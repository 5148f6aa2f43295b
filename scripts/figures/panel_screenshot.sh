#!/usr/bin/env bash
# Screenshot of the plugin's Properties panel for the README: docs/plugin_panel.png.
#
# usage: scripts/figures/panel_screenshot.sh [OUTPUT.png]      (default docs/plugin_panel.png)
#
# Under a virtual X server (xvfb-run -a) it starts the real paraview GUI with the built
# plugin, opens Data/plate_with_hole.vtp, applies the Elastic Quad Smoother so its Properties
# panel shows, takes a screenshot of the screen (ImageMagick's `import -window root`), cuts
# out the Pipeline Browser and the Properties panel and writes a small palette PNG. Runs in
# about 30 s.
#
# Needs: a build (BUILD_DIR, default build: scripts/build.sh), paraview, xvfb-run and xauth,
# Pillow for /usr/bin/python3 (all from scripts/install-deps.sh), ImageMagick for the
# screenshot and Qt's SVG plugins (without them the GUI's icons are blank), which
# install-deps.sh leaves out because no test uses this script:
#     apt-get install --no-install-recommends imagemagick libqt5svg5
#
# Environment: BUILD_DIR (build), MESH (Data/plate_with_hole.vtp), ADVANCED (1: the panel
# with the gear button on, so every group shows; 0: the default panel), SCREEN (1600x1200:
# the virtual screen; the main window fills it), DOCK_WIDTH (470: the panel's width in
# pixels), SETTLE (5: seconds to let the GUI paint after the filter is applied), METHOD and
# SWEEP_MODE and SIZE_SOURCE (the filter's defaults unless set, e.g. METHOD=Laplacian SWEEP_MODE=Jacobi: to
# see which properties the panel hides for them).
#
# ParaView's settings go to a throwaway HOME: a first, empty GUI run writes the default ones,
# panel_screenshot.py then hides the welcome dialog, puts the Properties panel on its own
# (the Display and View properties in tabs of their own), turns the advanced properties on
# or off and widens the left dock column, and the second run takes the screenshot. The GUI's
# output is printed, and a warning or error in it (e.g. about the XML's decorators or
# domains) fails the script. KEEP_SCREEN=FILE.png also keeps the whole screen.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
output=$(realpath -m "${1:-$root/docs/plugin_panel.png}")
cd "$root"
build_dir=$(realpath -m "${BUILD_DIR:-build}")
plugin="$build_dir/lib/paraview-5.11/plugins/ElasticQuadSmoothing/ElasticQuadSmoothing.so"
mesh=$(realpath -m "${MESH:-Data/plate_with_hole.vtp}")
screen=${SCREEN:-1600x1200}
dock_width=${DOCK_WIDTH:-470}
advanced=${ADVANCED:-1}
settle=${SETTLE:-5}
helper="$root/scripts/figures/panel_screenshot.py"

fail() { echo "panel_screenshot: $*" >&2; exit 1; }
[[ -f "$plugin" ]] || fail "no plugin at $plugin: build first (scripts/build.sh)"
[[ -f "$mesh" ]] || fail "no mesh $mesh"
for tool in paraview xvfb-run import; do
  command -v "$tool" > /dev/null ||
    fail "$tool not found (import: apt-get install imagemagick; the others: scripts/install-deps.sh)"
done
/usr/bin/python3 -c "import PIL" 2> /dev/null || fail "Pillow missing: apt-get install python3-pil"
[[ "$(dpkg-query -W -f='${db:Status-Status}' libqt5svg5 2> /dev/null)" == installed ]] ||
  fail "libqt5svg5 missing (the GUI's icons would be blank): apt-get install libqt5svg5"

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p -m 700 "$work/home" "$work/run"
echo "pass" > "$work/empty.py"

# What runs on the virtual display: two GUI runs and the screenshot, in one xvfb-run so that
# the screenshot is taken from the display paraview draws on.
cat > "$work/on_display.sh" << 'EOF'
set -euo pipefail
# 1. An empty run that exits: ParaView writes its default settings, main window layout included.
paraview --script="$work/empty.py" --exit > "$work/first-run.log" 2>&1
/usr/bin/python3 "$helper" settings "$HOME/.config/ParaView" "${screen%x*}" "${screen#*x}" \
  "$dock_width" "$advanced"
# 2. The run to photograph; it stays up (no --exit) until the screenshot is taken.
paraview --script="$helper" > "$work/paraview.log" 2>&1 &
pid=$!
for _ in $(seq 1 120); do
  [[ -s "$PANEL_MARKER" ]] && break
  kill -0 "$pid" 2> /dev/null || break
  sleep 1
done
if [[ "$(head -n 1 "$PANEL_MARKER" 2> /dev/null)" != OK ]]; then
  kill "$pid" 2> /dev/null || true
  echo "panel_screenshot: the GUI script did not finish:" >&2
  cat "$PANEL_MARKER" >&2 2> /dev/null || true
  exit 1
fi
sleep "$settle"
import -window root "$work/screen.png"
cp "$work/paraview.log" "$work/paraview-shown.log"  # before the kill adds its stack trace
kill "$pid"
wait "$pid" 2> /dev/null || true
EOF

status=0
env HOME="$work/home" XDG_RUNTIME_DIR="$work/run" work="$work" helper="$helper" \
  screen="$screen" dock_width="$dock_width" advanced="$advanced" settle="$settle" \
  PANEL_PLUGIN="$plugin" PANEL_MESH="$mesh" PANEL_MARKER="$work/marker" \
  PANEL_METHOD="${METHOD:-}" PANEL_SWEEP_MODE="${SWEEP_MODE:-}" PANEL_SIZE_SOURCE="${SIZE_SOURCE:-}" \
  timeout 300 xvfb-run -a -s "-screen 0 ${screen}x24" bash "$work/on_display.sh" || status=$?
# The GUI's messages (ParaView's own startup noise aside, none is expected).
echo "---- paraview output (screenshot run) ----"
cat "$work/paraview-shown.log" 2> /dev/null || cat "$work/paraview.log" 2> /dev/null || true
echo "------------------------------------------"
((status == 0)) || fail "the GUI run failed (exit $status)"
if grep -E -i '^(warning|error|critical)\b' "$work/paraview-shown.log" > /dev/null; then
  fail "the GUI printed warnings or errors (above)"
fi
[[ -z "${KEEP_SCREEN:-}" ]] || cp "$work/screen.png" "$KEEP_SCREEN"  # the whole screen, to debug
/usr/bin/python3 "$helper" crop "$work/screen.png" "$output" "$dock_width"
