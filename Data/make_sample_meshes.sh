#!/bin/bash
# Regenerate the sample quad meshes Data/*.vtp from their gmsh scripts.
#
#   bash Data/make_sample_meshes.sh            (from anywhere)
#   bash Data/make_sample_meshes.sh heldout    the held-out meshes Data/heldout/*.vtp
#
# Needs Debian's gmsh (apt-get install gmsh; tested with 4.8.4) and ParaView's
# pvpython (for VTK's Python modules).  For each NAME.geo this runs
#   gmsh -2 -nt 1 -format msh2 NAME.geo -o TMP/NAME.msh
#   pvpython gmsh_to_vtp.py TMP/NAME.msh NAME.geo NAME.vtp
# and finally checks every .vtp with check_vtp.py.  The gmsh runs are
# single-threaded with fixed options, so reruns give identical files.
set -euo pipefail

DATA_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
GMSH="${GMSH:-gmsh}"
PVPYTHON="${PVPYTHON:-pvpython}"
TOOLS="$DATA_DIR"   # gmsh_to_vtp.py and check_vtp.py
case "${1:-samples}" in
    samples) MESHES="rectangle_circle plate_with_hole l_shape holdout_channel two_holes" ;;
    heldout) MESHES="ellipse_wake shear_layer notched_disc"; DATA_DIR="$DATA_DIR/heldout" ;;
    *) echo "usage: $0 [samples|heldout]" >&2; exit 2 ;;
esac

TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT

cd "$DATA_DIR"
for name in $MESHES; do
    if ! "$GMSH" -2 -nt 1 -format msh2 "$name.geo" -o "$TMP/$name.msh" \
            > "$TMP/$name.log" 2>&1; then
        cat "$TMP/$name.log" >&2
        echo "gmsh failed on $name.geo" >&2
        exit 1
    fi
    grep -E '^(Warning|Error)' "$TMP/$name.log" >&2 || true
    "$PVPYTHON" "$TOOLS/gmsh_to_vtp.py" "$TMP/$name.msh" "$name.geo" "$name.vtp"
done

vtps=""
for name in $MESHES; do vtps="$vtps $name.vtp"; done
# shellcheck disable=SC2086
"$PVPYTHON" "$TOOLS/check_vtp.py" $vtps
