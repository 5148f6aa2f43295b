#!/usr/bin/env bash
# Run a test script inside the paraview GUI under a virtual X server.
# usage: run_gui_test.sh <xvfb-run> <paraview> <script.py> [paraview arguments...]
# The GUI does not turn a Python error into an exit code (the traceback only
# goes to its output window/stderr), so the script writes OK/FAIL into
# $ELASTICQUAD_MARKER and this driver fails unless it reads OK, or if the GUI printed a
# warning or error (e.g. about the XML's panel hints).
set -euo pipefail
xvfb_run=$1 paraview=$2 script=$3
shift 3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export ELASTICQUAD_MARKER="$work/marker"
# A throwaway HOME: no user settings/plugins leak in, nothing is left behind.
# --dr also skips any settings file; QT_QPA_PLATFORM stays xcb (Xvfb).
mkdir -p -m 700 "$work/home" "$work/run"
status=0
env HOME="$work/home" XDG_RUNTIME_DIR="$work/run" \
  timeout 240 "$xvfb_run" -a -s "-screen 0 1280x1024x24" \
  "$paraview" --dr "$@" --script="$script" --exit > "$work/output" 2>&1 || status=$?
cat "$work/output"
echo "paraview exited with $status; marker: $(cat "$ELASTICQUAD_MARKER" 2>/dev/null || echo '<none>')"
# The GUI reports what it cannot use in the XML (a decorator type, a domain, a property a hint
# names) only as a warning in its output, when the Properties panel is built for the filter
# the script creates: any warning or error line fails the test.
if grep -E -i '^(warning|error|critical)\b' "$work/output" > "$work/warnings"; then
  echo "the GUI printed $(wc -l < "$work/warnings") warning/error line(s):"
  cat "$work/warnings"
  exit 1
fi
[[ "$(cat "$ELASTICQUAD_MARKER" 2>/dev/null)" == OK ]]
