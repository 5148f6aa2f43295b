#!/bin/sh
# Renders the figures of a `quadsmooth compare` folder: compare_figures.py (beside this
# script) under pvpython. quadsmooth runs it with stdout and stderr in FOLDER/figures.log.
#
#   compare_figures.sh FOLDER
#
# pvpython is $QUADSMOOTH_PVPYTHON if set (quadsmooth sets it to the pvpython found when it
# was built unless the user did), else the first on PATH. Debian's pvpython needs an X
# display even offscreen: with DISPLAY set it runs directly, otherwise under `xvfb-run -a`
# (24-bit screen). -a picks the first free display from -n on, but two xvfb-runs started
# together can pick the same one, and the loser's pvpython aborts with "bad X server
# connection"; on a loaded machine a fresh Xvfb is sometimes not ready in time either: that
# failure, and only that, is tried again from another display, four times at most. Exit status: pvpython's; 127 with a one-line reason as the last line when pvpython or
# xvfb-run is missing. POSIX sh and shell built-ins until the tools are found (quadsmooth
# may run with a bare PATH).
set -u
folder=${1:?usage: compare_figures.sh FOLDER}
here=${0%/*}
[ "$here" = "$0" ] && here=.
script=$here/compare_figures.py

if [ -n "${QUADSMOOTH_PVPYTHON+set}" ]; then
  pvpython=$QUADSMOOTH_PVPYTHON
  if [ ! -f "$pvpython" ] || [ ! -x "$pvpython" ]; then
    echo "QUADSMOOTH_PVPYTHON='$pvpython' is not an executable file (unset it, or pass --no-figures)" >&2
    exit 127
  fi
elif ! pvpython=$(command -v pvpython); then
  echo "pvpython not found, needed for the figures (apt-get install paraview python3-paraview, set QUADSMOOTH_PVPYTHON, or pass --no-figures)" >&2
  exit 127
fi

if [ -n "${DISPLAY:-}" ]; then
  exec "$pvpython" "$script" "$folder"
fi

if ! xvfb=$(command -v xvfb-run); then
  echo "no DISPLAY and xvfb-run not found, needed for the figures (apt-get install xvfb xauth, or pass --no-figures)" >&2
  exit 127
fi
attempt_log=$folder/.figures-attempt.log
attempt=0
while :; do
  # A different search start per process and per attempt.
  start=$((100 + ($$ + 269 * attempt) % 800))
  "$xvfb" -a -n "$start" -s "-screen 0 1280x1024x24" "$pvpython" "$script" "$folder" \
    > "$attempt_log" 2>&1
  code=$?
  cat "$attempt_log"
  attempt=$((attempt + 1))
  if [ "$code" -eq 0 ] || [ "$attempt" -ge 5 ] ||
    ! grep -q "bad X server connection" "$attempt_log"; then
    break
  fi
  echo "compare_figures.sh: display lost to another X server (attempt $attempt), trying another" >&2
done
rm -f "$attempt_log"
exit "$code"
