#!/usr/bin/env bash
# Run a test script inside the paraview GUI under a virtual X server.
# usage: run_gui_test.sh <xvfb-run> <paraview> <script.py>
# The GUI does not turn a Python error into an exit code (the traceback only
# goes to its output window/stderr), so the script writes OK/FAIL into
# $ELASTICQUAD_MARKER and this driver fails unless it reads OK.
set -euo pipefail
xvfb_run=$1 paraview=$2 script=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export ELASTICQUAD_MARKER="$work/marker"
# A throwaway HOME: no user settings/plugins leak in, nothing is left behind.
# --dr also skips any settings file; QT_QPA_PLATFORM stays xcb (Xvfb).
mkdir -p -m 700 "$work/home" "$work/run"
status=0
env HOME="$work/home" XDG_RUNTIME_DIR="$work/run" \
  timeout 240 "$xvfb_run" -a -s "-screen 0 1280x1024x24" \
  "$paraview" --dr --script="$script" --exit || status=$?
echo "paraview exited with $status; marker: $(cat "$ELASTICQUAD_MARKER" 2>/dev/null || echo '<none>')"
[[ "$(cat "$ELASTICQUAD_MARKER" 2>/dev/null)" == OK ]]
