#!/usr/bin/env pvpython
"""Convert a gmsh 2D quad mesh (MSH 2.2 ASCII) into a .vtp sample mesh.

Usage (run with ParaView's pvpython, which ships VTK's Python modules):

    pvpython gmsh_to_vtp.py MESH.msh MESH.geo OUT.vtp

What it does
  * reads the nodes and elements of MESH.msh (``gmsh -2 -format msh2``);
  * keeps only the 2D 4-node quadrangles (gmsh element type 3); any 2D
    triangle (type 2) or higher-order 2D element is an error, since
    dropping it would leave a hole in the domain;
  * re-orients every quad counter-clockwise seen from +z (shoelace signed
    area > 0; a clockwise quad (a,b,c,d) becomes (a,d,c,b));
  * drops nodes not used by any quad, checks there are no duplicate
    points, and sets z = 0 exactly;
  * evaluates the analytic size function at every vertex and stores it as
    the point-data array ``size`` (double, 1 component, > 0);
  * writes OUT.vtp (zlib-compressed, appended, base64-encoded XML).

Single source of truth for the size function
  The size function is NOT duplicated here: it is read from MESH.geo, which
  must contain exactly one MathEval field, selected as the background field:

      Field[1] = MathEval;
      Field[1].F = "0.08 - 0.04*x/3";
      Background Field = 1;

  The same string that gmsh evaluates to grade the mesh is evaluated here
  (in Python) at every vertex.  Keep the formulas to the common subset of
  gmsh's MathEval syntax and Python: numbers, x, y, z, + - * / ( ) and
  the functions sqrt, abs, exp, log, tanh, min, max (two arguments).
  Anything else is rejected.
"""

import math
import re
import sys

from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

GMSH_LINE, GMSH_TRI, GMSH_QUAD, GMSH_POINT = 1, 2, 3, 15
GMSH_2D_TYPES = {2, 3, 9, 10, 16, 20, 21, 22, 23, 24, 25}  # tri/quad, any order

SIZE_FUNCTIONS = {
    "sqrt": math.sqrt, "abs": abs, "exp": math.exp, "log": math.log,
    "tanh": math.tanh, "min": min, "max": max,
}
_TOKEN = re.compile(r"\s*(?:(\d+\.?\d*(?:[eE][-+]?\d+)?|\.\d+(?:[eE][-+]?\d+)?)"
                    r"|([A-Za-z_]\w*)|([-+*/(),]))")


def read_size_formula(geo_path):
    """Return the MathEval string used as background field in a .geo file."""
    text = open(geo_path).read()
    text = re.sub(r"//[^\n]*", "", text)                  # strip // comments
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)     # strip /* */ comments
    bg = re.findall(r"Background\s+Field\s*=\s*(\d+)\s*;", text)
    mathevals = re.findall(r"Field\s*\[\s*(\d+)\s*\]\s*=\s*MathEval\s*;", text)
    formulas = dict(re.findall(
        r"Field\s*\[\s*(\d+)\s*\]\s*\.\s*F\s*=\s*\"([^\"]*)\"\s*;", text))
    if len(bg) != 1 or len(mathevals) != 1 or bg[0] != mathevals[0] \
            or bg[0] not in formulas:
        sys.exit("%s: need exactly one MathEval field, used as the Background "
                 "Field, with a literal string F" % geo_path)
    return formulas[bg[0]]


def compile_size_formula(formula):
    """Validate the formula token by token and compile it as Python."""
    pos, out = 0, []
    while pos < len(formula):
        m = _TOKEN.match(formula, pos)
        if not m or m.end() == pos:
            if formula[pos:].strip() == "":
                break
            sys.exit("size formula %r: unsupported text at %r"
                     % (formula, formula[pos:]))
        num, name, op = m.groups()
        if name is not None:
            if name not in ("x", "y", "z") and name not in SIZE_FUNCTIONS:
                sys.exit("size formula %r: unsupported name %r" % (formula, name))
        out.append(num or name or op)
        pos = m.end()
    code = compile(" ".join(out), "<size formula>", "eval")
    return lambda x, y, z: eval(code, {"__builtins__": {}},
                                dict(SIZE_FUNCTIONS, x=x, y=y, z=z))


def read_msh2(path):
    """Minimal MSH 2.2 ASCII reader: {id: (x,y,z)}, [(type, [node ids])]."""
    nodes, elements = {}, []
    with open(path) as f:
        lines = iter(f.read().splitlines())
    for line in lines:
        line = line.strip()
        if line == "$MeshFormat":
            version, ftype = next(lines).split()[:2]
            if not version.startswith("2") or ftype != "0":
                sys.exit("%s: expected ASCII MSH 2.x (gmsh -format msh2)" % path)
        elif line == "$Nodes":
            for _ in range(int(next(lines))):
                w = next(lines).split()
                nodes[int(w[0])] = tuple(float(v) for v in w[1:4])
        elif line == "$Elements":
            for _ in range(int(next(lines))):
                w = [int(v) for v in next(lines).split()]
                etype, ntags = w[1], w[2]
                elements.append((etype, w[3 + ntags:]))
    return nodes, elements


def shoelace(pts):
    a = 0.0
    for i in range(len(pts)):
        x0, y0 = pts[i][0], pts[i][1]
        x1, y1 = pts[(i + 1) % len(pts)][0], pts[(i + 1) % len(pts)][1]
        a += x0 * y1 - x1 * y0
    return 0.5 * a


def main(argv):
    if len(argv) != 4:
        sys.exit(__doc__)
    msh_path, geo_path, out_path = argv[1:]
    formula = read_size_formula(geo_path)
    size_fn = compile_size_formula(formula)

    nodes, elements = read_msh2(msh_path)
    counts = {}
    for etype, _ in elements:
        counts[etype] = counts.get(etype, 0) + 1
    bad2d = {t: n for t, n in counts.items() if t in GMSH_2D_TYPES and t != GMSH_QUAD}
    if bad2d:
        sys.exit("%s: non-quad 2D elements present (gmsh type: count) %r; "
                 "use Mesh.SubdivisionAlgorithm = 1 or fix the .geo" % (msh_path, bad2d))
    quads = [conn for etype, conn in elements if etype == GMSH_QUAD]
    if not quads:
        sys.exit("%s: no quadrangles" % msh_path)

    # Re-orient counter-clockwise (seen from +z).
    flipped = 0
    for q in quads:
        a = shoelace([nodes[n] for n in q])
        if a == 0.0:
            sys.exit("degenerate quad %r" % (q,))
        if a < 0.0:
            q[1], q[3] = q[3], q[1]
            flipped += 1

    # Keep used nodes only, in increasing gmsh id order (deterministic).
    used = sorted({n for q in quads for n in q})
    new_id = {n: i for i, n in enumerate(used)}
    zmax = max(abs(nodes[n][2]) for n in used)
    if zmax > 1e-12:
        sys.exit("mesh is not planar in z = 0 (max |z| = %g)" % zmax)
    if len({(nodes[n][0], nodes[n][1]) for n in used}) != len(used):
        sys.exit("duplicate points in %s" % msh_path)

    points = vtkPoints()
    points.SetDataTypeToDouble()
    size = vtkDoubleArray()
    size.SetName("size")
    size.SetNumberOfComponents(1)
    for n in used:
        x, y, _ = nodes[n]
        points.InsertNextPoint(x, y, 0.0)
        h = float(size_fn(x, y, 0.0))
        if not (h > 0.0 and math.isfinite(h)):
            sys.exit("size function %r is %r at (%g, %g)" % (formula, h, x, y))
        size.InsertNextValue(h)

    polys = vtkCellArray()
    for q in quads:
        polys.InsertNextCell(4, [new_id[n] for n in q])
    polys.ConvertTo32BitStorage()

    pd = vtkPolyData()
    pd.SetPoints(points)
    pd.SetPolys(polys)
    pd.GetPointData().AddArray(size)
    pd.GetPointData().SetActiveScalars("size")

    w = vtkXMLPolyDataWriter()
    w.SetFileName(out_path)
    w.SetInputData(pd)
    w.SetDataModeToAppended()
    w.EncodeAppendedDataOn()
    w.SetCompressorTypeToZLib()
    if not w.Write():
        sys.exit("failed to write %s" % out_path)
    print("%s: %d points, %d quads (%d flipped to CCW, %d unused nodes dropped), "
          "size = %s" % (out_path, len(used), len(quads), flipped,
                         len(nodes) - len(used), formula))


if __name__ == "__main__":
    main(sys.argv)
