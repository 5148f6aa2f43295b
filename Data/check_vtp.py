#!/usr/bin/env pvpython
"""Read sample meshes back and check them; print the numbers for README.md.

Usage:  pvpython check_vtp.py FILE.vtp [FILE.vtp ...]

Checks (exit status 1 if any fails): polys only (no verts/lines/strips),
every cell is a VTK_QUAD, every quad CCW seen from +z (shoelace signed area
> 0), z == 0 exactly, no duplicate points, no unused points, point array
`size` present, double, 1 component, > 0 everywhere, closed manifold-with-
boundary connectivity (each edge used by 1 or 2 quads).

Reports: points, cells, valence histogram of interior vertices (valence =
number of incident edges), boundary vertex count, size min/max, the ratio
edge length / size (size averaged at the two edge ends), number of
non-convex quads and the minimum corner scaled Jacobian
(sin of the corner angle, 1 for a square; <= 0 means a non-convex quad).
"""

import math
import sys

from vtkmodules.vtkCommonDataModel import VTK_QUAD
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader


def check(path):
    r = vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    pd = r.GetOutput()
    errors = []
    npts, ncells = pd.GetNumberOfPoints(), pd.GetNumberOfCells()
    if pd.GetNumberOfVerts() or pd.GetNumberOfLines() or pd.GetNumberOfStrips():
        errors.append("has verts/lines/strips")
    if pd.GetNumberOfPolys() != ncells:
        errors.append("cells are not all polys")
    pts = [pd.GetPoint(i) for i in range(npts)]
    if any(p[2] != 0.0 for p in pts):
        errors.append("z != 0")
    if len(set(pts)) != npts:
        errors.append("duplicate points")
    arr = pd.GetPointData().GetArray("size")
    if arr is None:
        errors.append("no point array 'size'")
        size = [float("nan")] * npts
    else:
        if arr.GetDataTypeAsString() != "double" or arr.GetNumberOfComponents() != 1:
            errors.append("'size' is %s x %d" % (arr.GetDataTypeAsString(),
                                                arr.GetNumberOfComponents()))
        size = [arr.GetValue(i) for i in range(npts)]
        if not all(s > 0.0 for s in size):
            errors.append("size not > 0 everywhere")

    used = [False] * npts
    edges = {}
    cw = nonconvex = 0
    min_sj = 1.0
    for c in range(ncells):
        if pd.GetCellType(c) != VTK_QUAD:
            errors.append("cell %d is not VTK_QUAD" % c)
            continue
        ids = pd.GetCell(c).GetPointIds()
        q = [ids.GetId(k) for k in range(4)]
        area = 0.0
        for k in range(4):
            a, b = pts[q[k]], pts[q[(k + 1) % 4]]
            area += a[0] * b[1] - b[0] * a[1]
            e = (min(q[k], q[(k + 1) % 4]), max(q[k], q[(k + 1) % 4]))
            edges[e] = edges.get(e, 0) + 1
            used[q[k]] = True
        if area <= 0.0:
            cw += 1
        for k in range(4):
            p, a, b = pts[q[k]], pts[q[(k + 1) % 4]], pts[q[k - 1]]
            ux, uy = a[0] - p[0], a[1] - p[1]
            vx, vy = b[0] - p[0], b[1] - p[1]
            sj = (ux * vy - uy * vx) / (math.hypot(ux, uy) * math.hypot(vx, vy))
            min_sj = min(min_sj, sj)
            if sj <= 0.0:
                nonconvex += 1
    if cw:
        errors.append("%d cells not CCW" % cw)
    if not all(used):
        errors.append("%d unused points" % used.count(False))
    if any(n > 2 for n in edges.values()):
        errors.append("non-manifold edges")

    boundary = set()
    valence = [0] * npts
    ratios = []
    for (a, b), n in edges.items():
        valence[a] += 1
        valence[b] += 1
        if n == 1:
            boundary.update((a, b))
        pa, pb = pts[a], pts[b]
        ratios.append(math.hypot(pb[0] - pa[0], pb[1] - pa[1])
                      / (0.5 * (size[a] + size[b])))
    hist = {}
    for i in range(npts):
        if i not in boundary:
            hist[valence[i]] = hist.get(valence[i], 0) + 1
    ratios.sort()
    res = dict(points=npts, cells=ncells, boundary=len(boundary),
               hist=dict(sorted(hist.items())), smin=min(size), smax=max(size),
               ratio_mean=sum(ratios) / len(ratios),
               ratio_p5=ratios[len(ratios) // 20],
               ratio_p95=ratios[(19 * len(ratios)) // 20],
               nonconvex_corners=nonconvex, min_sj=min_sj)
    return res, errors


def main(paths):
    ok = True
    for path in paths:
        res, errors = check(path)
        hist = ", ".join("%d: %d" % kv for kv in res["hist"].items())
        print("%s: %d points, %d quads (all VTK_QUAD, CCW), %d boundary vertices;"
              " interior valence {%s}; size in [%.6g, %.6g]; edge/size mean %.3f"
              " (5%%-95%%: %.3f-%.3f); min corner sin %.3f, non-convex corners %d"
              % (path, res["points"], res["cells"], res["boundary"], hist,
                 res["smin"], res["smax"], res["ratio_mean"], res["ratio_p5"],
                 res["ratio_p95"], res["min_sj"], res["nonconvex_corners"]))
        for e in errors:
            ok = False
            print("  ERROR: %s" % e)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
