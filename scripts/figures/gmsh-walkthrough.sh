#!/usr/bin/env bash
# What a gmsh user does, end to end (docs/gmsh.md): a .geo -> gmsh -> quadsmooth -> gmsh reads
# the smoothed .msh back, then before/after .vtp files with the quality arrays and the figure.
#
#   bash scripts/figures/gmsh-walkthrough.sh              # everything, figure into docs/gmsh_walkthrough.png
#   bash scripts/figures/gmsh-walkthrough.sh --no-figure  # the checks only (the ctest gmsh.walkthrough)
#
# Options: --no-figure; --geo FILE (default Data/walkthrough_bracket.geo); --figure PNG;
# --keep DIR (work in DIR and keep the files there; default a temporary folder, removed).
# Environment: QUADSMOOTH (default $BUILD_DIR/bin/quadsmooth, BUILD_DIR=build), GMSH (gmsh),
# PVPYTHON (pvpython), PYTHON (/usr/bin/python3, reads quadsmooth's metrics JSON),
# QUADSMOOTH_OPTIONS (extra options of the smoothing run; the tests use it to make a check fail).
#
# Checks, each one a 'check failed: ...' line on stderr and exit 1:
#   gmsh meshes the .geo; quadsmooth smooths the .msh with no option (the mesh's own size);
#   'gmsh out.msh -check' reads it, warns about nothing it does not warn about in.msh, and
#   finds as many nodes and elements as in the input; 'gmsh out.msh -save' writes it again;
#   the $PhysicalNames of the input, the smoothed .msh and gmsh's rewrite are the same and not
#   empty; the mesh gmsh wrote back has the p99 Oddy distortion quadsmooth reported for its
#   output; no output cell is inverted; the p99 Oddy distortion improves.
set -euo pipefail
repo=$(cd "$(dirname "$0")/../.." && pwd)

figure=1
geo="$repo/Data/walkthrough_bracket.geo"
png="$repo/docs/gmsh_walkthrough.png"
keep=
while [ $# -gt 0 ]; do
  case "$1" in
    --no-figure) figure=0 ;;
    --geo) geo=$(realpath "$2"); shift ;;
    --figure) png=$(realpath -m "$2"); shift ;;
    --keep) keep=$2; shift ;;
    -h|--help) sed -n '2,20p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "gmsh-walkthrough: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
  shift
done

quadsmooth=${QUADSMOOTH:-$repo/${BUILD_DIR:-build}/bin/quadsmooth}
gmsh=${GMSH:-gmsh}
pvpython=${PVPYTHON:-pvpython}
python=${PYTHON:-/usr/bin/python3}
read -r -a extra <<< "${QUADSMOOTH_OPTIONS:-}"

fail() { echo "gmsh-walkthrough: check failed: $*" >&2; exit 1; }
[ -x "$quadsmooth" ] || fail "no quadsmooth at $quadsmooth (build first: bash scripts/build.sh, or set QUADSMOOTH)"
command -v "$gmsh" > /dev/null || fail "no gmsh (apt-get install gmsh, or set GMSH)"
[ -f "$geo" ] || fail "no such .geo: $geo"

if [ -n "$keep" ]; then
  mkdir -p "$keep"; work=$(cd "$keep" && pwd)
else
  work=$(mktemp -d "${TMPDIR:-/tmp}/gmsh-walkthrough.XXXXXX")
  trap 'rm -rf "$work"' EXIT
fi
cd "$work"
cp "$geo" bracket.geo
echo "gmsh-walkthrough: in $work, from $geo"

# Show each step's command as the user would type it, then run it; its output goes to a log.
run() {
  local log=$1; shift
  echo "+ $*"
  "$@" > "$log" 2>&1
}
step() {
  local status=0
  run "$@" || status=$?
  [ "$status" = 0 ] || { cat "$1" >&2; shift; fail "'$*' exited with status $status"; }
}
# A number of quadsmooth's metrics JSON: json FILE input|output KEY
json() { "$python" -c 'import json, sys; print(repr(json.load(open(sys.argv[1]))[sys.argv[2]][sys.argv[3]]))' "$@"; }

# 1. Mesh the .geo with gmsh, as MSH 4.1 (gmsh's default format, spelled out).
step gmsh-mesh.log "$gmsh" bracket.geo -2 -nt 1 -format msh41 -o in.msh

# 2. Smooth it: no option, the size comes from the mesh itself.
step quadsmooth.log "$quadsmooth" in.msh out.msh --metrics out.json "${extra[@]}"
sed '/quadsmooth: smoothing [0-9]*%/d' quadsmooth.log   # its table, without the progress line

# 3. gmsh reads the smoothed mesh back: its own consistency check, then a rewrite.
step gmsh-check-in.log "$gmsh" in.msh -check
step gmsh-check.log "$gmsh" out.msh -check
# gmsh's warnings about out.msh must be those it gives about in.msh (none for the bracket).
warnings() { grep -E '^(Warning|Error)' "$1" || true; }
if ! warnings gmsh-check.log | cmp -s - <(warnings gmsh-check-in.log); then
  warnings gmsh-check.log >&2; fail "gmsh -check warns about out.msh, not about in.msh"
fi
count() { sed -n "s/^Info *: \([0-9]*\) $2\$/\1/p" "$1"; }
for what in nodes elements; do
  before=$(count gmsh-check-in.log "$what"); after=$(count gmsh-check.log "$what")
  if [ -z "$before" ] || [ "$before" != "$after" ]; then
    fail "gmsh counts ${after:-no} $what in out.msh, ${before:-no} in in.msh"
  fi
done
echo "gmsh reads out.msh back: $after elements, $(count gmsh-check.log nodes) nodes, as in in.msh"
step gmsh-save.log "$gmsh" out.msh -save -format msh41 -o reread.msh

# 4. The physical groups are still there, in the smoothed file and in gmsh's rewrite of it.
# shellcheck disable=SC2016  # the $ is sed's, a literal
groups() { sed -n '/^\$PhysicalNames/,/^\$EndPhysicalNames/p' "$1"; }
groups in.msh > groups-in.txt
[ "$(wc -l < groups-in.txt)" -gt 3 ] || fail "in.msh has no physical groups (\$PhysicalNames)"
for f in out.msh reread.msh; do
  groups "$f" | cmp -s - groups-in.txt ||
    fail "the physical groups of $f differ from in.msh's: $(groups "$f" | tr '\n' ' ')"
done
echo "physical groups kept in out.msh and gmsh's rewrite:" \
  "$(awk 'NR > 2 && !/^\$/ { d = $1; t = $2; $1 = $2 = ""; sub(/^ */, ""); printf "%s%s (dim %s, tag %s)", n++ ? ", " : "", $0, d, t }' groups-in.txt)"

# 5. The mesh gmsh wrote back carries the smoothed nodes: its p99 Oddy distortion is the one
#    quadsmooth reported for out.msh (the Oddy distortion needs no size).
step reread.log "$quadsmooth" --max-sweeps 0 reread.msh reread.vtp --metrics reread.json
p99_out=$(json out.json output P99OddyDistortion)
p99_reread=$(json reread.json input P99OddyDistortion)
"$python" -c 'import sys; a, b = map(float, sys.argv[1:]); sys.exit(abs(a - b) > 1e-9 * max(1.0, abs(a)))' \
  "$p99_out" "$p99_reread" || fail "gmsh's rewrite has p99 Oddy $p99_reread, quadsmooth wrote $p99_out"

# 6. The result: before and after, from quadsmooth's QualitySummary.
p99_in=$(json out.json input P99OddyDistortion)
err_in=$(json out.json input MeanSideSizeError); err_out=$(json out.json output MeanSideSizeError)
inverted=$(json out.json output InvertedCells)
"$python" - "$p99_in" "$p99_out" "$err_in" "$err_out" "$(json out.json input MeanOddyDistortion)" \
  "$(json out.json output MeanOddyDistortion)" "$(json out.json output SidesWithin10Percent)" \
  "$(json out.json input SidesWithin10Percent)" <<'EOF'
import sys
p99_in, p99_out, err_in, err_out, mean_in, mean_out, within_out, within_in = map(float, sys.argv[1:])
print("QualitySummary            before     after")
print("p99 Oddy distortion   %10.4g %9.4g" % (p99_in, p99_out))
print("mean Oddy distortion  %10.4g %9.4g" % (mean_in, mean_out))
print("mean side size error  %9.2f%% %8.2f%%" % (100 * err_in, 100 * err_out))
print("sides within 10%%      %9.2f%% %8.2f%%" % (100 * within_in, 100 * within_out))
EOF
[ "$inverted" = 0 ] || fail "$inverted inverted cells in out.msh"
"$python" -c 'import sys; a, b = map(float, sys.argv[1:]); sys.exit(not b < a)' "$p99_in" "$p99_out" ||
  fail "p99 Oddy distortion did not improve: $p99_in before, $p99_out after"

[ "$figure" = 1 ] || { echo "gmsh-walkthrough: all checks passed (no figure)"; exit 0; }

# 7. Before/after .vtp files with the quality arrays, and the figure.
step before.log "$quadsmooth" --max-sweeps 0 in.msh before.vtp
step after.log "$quadsmooth" in.msh after.vtp "${extra[@]}"
render=(xvfb-run -a "$pvpython" "$repo/scripts/figures/render_figure.py"
        --input before.vtp --smoothed after.vtp --output "$png")
# pvpython sometimes loses its display to another xvfb-run -a (SIGABRT): try three times.
for attempt in 1 2 3; do
  if run render.log "${render[@]}"; then break; fi
  [ "$attempt" -lt 3 ] || { cat render.log >&2; fail "rendering the figure failed three times"; }
  echo "gmsh-walkthrough: rendering failed, trying again" >&2
done
grep '^render_figure' render.log
echo "gmsh-walkthrough: all checks passed; figure $png"
