"""The plugin's gmsh reader and writer as a ParaView user meets them: OpenDataFile on a .msh
picks the gmsh Mesh Reader, the smoother applies to it without a size array, and SaveData
to a .msh writes the smoothed nodes back into the original file's structure.

Run by pvpython with ELASTICQUAD_PLUGIN, ELASTICQUAD_GMSH_MESH (a real gmsh MSH 4.1 file with
physical groups, made by the gmsh.make_meshes fixture) and ELASTICQUAD_GMSH (gmsh's command
line). The round trip is checked twice over:
- the structure with gmsh itself, not with the plugin: both files converted by gmsh to ASCII
  MSH 4.1 and parsed here, must have the same physical names, entities with their physical
  groups, node tags on the same entities, and elements (tag, type, entity, nodes);
- the coordinates bit for bit, through the reader (binary doubles; ASCII keeps 16 digits):
  every node on a curve or a geometric point (entity dimension < 2, which includes the
  GmshGeometricPoint nodes) exactly where it was, most surface nodes moved, and the written
  nodes exactly the smoother's output points.
The smoother's quality arrays: one value per cell, finite on the polygons, and on the line and
vertex cells a value one of the polygons has (each takes the largest of the cells it touches,
so the outline is drawn in the mesh's colours), and the QualitySummary's mean and 99th percentile of the Oddy distortion
those of the OddyDistortion array.
"""
import math
import os
import subprocess
import sys
import tempfile

import eqtest
from paraview.simple import LoadPlugin, OpenDataFile, SaveData, servermanager

checks = eqtest.Checks("gmsh in ParaView")
checks.attempt("LoadPlugin", lambda: LoadPlugin(eqtest.plugin_path(), ns=globals()))
mesh_file = os.environ["ELASTICQUAD_GMSH_MESH"]
gmsh = os.environ.get("ELASTICQUAD_GMSH", "gmsh")
scratch = tempfile.mkdtemp(prefix="eqtest-gmsh-")


def parse_msh41(path):
    """An ASCII MSH 4.1 file as dicts: physical names {(dim, tag): name}, entities {(dim, tag):
    sorted physical tags}, nodes {tag: (dim, entity tag)}, elements {tag: (type, dim, entity
    tag, node tags)}."""
    with open(path) as f:
        lines = [line.strip() for line in f]
    section = {}
    i = 0
    while i < len(lines):
        if lines[i].startswith("$") and not lines[i].startswith("$End"):
            name = lines[i][1:]
            end = lines.index("$End" + name, i)
            section[name] = lines[i + 1:end]
            i = end
        i += 1
    names = {}
    for line in section.get("PhysicalNames", [])[1:]:
        dim, tag, name = line.split(maxsplit=2)
        names[(int(dim), int(tag))] = name
    entities = {}
    rows = section["Entities"]
    counts = [int(c) for c in rows[0].split()]
    row = 1
    for dim, count in enumerate(counts):
        for _ in range(count):
            fields = rows[row].split()
            row += 1
            first = 4 if dim == 0 else 7  # tag x y z | tag minX minY minZ maxX maxY maxZ
            physical = int(fields[first])
            entities[(dim, int(fields[0]))] = sorted(int(t) for t in fields[first + 1:first + 1 + physical])
    nodes = {}
    rows = section["Nodes"]
    row, blocks = 1, int(rows[0].split()[0])
    for _ in range(blocks):
        dim, tag, parametric, count = (int(v) for v in rows[row].split())
        row += 1
        for k in range(count):
            nodes[int(rows[row + k])] = (dim, tag)
        row += 2 * count
    elements = {}
    rows = section["Elements"]
    row, blocks = 1, int(rows[0].split()[0])
    for _ in range(blocks):
        dim, tag, kind, count = (int(v) for v in rows[row].split())
        row += 1
        for k in range(count):
            fields = [int(v) for v in rows[row + k].split()]
            elements[fields[0]] = (kind, dim, tag, tuple(fields[1:]))
        row += count
    return names, entities, nodes, elements


def as_ascii(path):
    """`path` converted by gmsh itself to ASCII MSH 4.1 (every element kept), parsed."""
    out = os.path.join(scratch, os.path.basename(path) + ".ascii.msh")
    subprocess.run([gmsh, "-0", path, "-format", "msh41", "-save_all", "-o", out],
                   check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return parse_msh41(out)


def points_by_tag(mesh):
    tags = mesh.GetPointData().GetArray("GmshNodeTag")
    return {int(tags.GetValue(p)): mesh.GetPoint(p) for p in range(mesh.GetNumberOfPoints())}


def check_quality_arrays(smoothed):
    """One value per cell, finite on the polygons (GrowthError may be NaN there: no structured
    neighbourhood), on each vertex and line cell a value of the polygons (that of the cells it
    touches), and QualitySummary's Oddy figures those of the OddyDistortion array."""
    polys_from = smoothed.GetNumberOfVerts() + smoothed.GetNumberOfLines()
    n = smoothed.GetNumberOfCells()
    for name in ("OddyDistortion", "SideSizeError", "GrowthError"):
        array = smoothed.GetCellData().GetArray(name)
        if not checks.check("%s: one value per cell" % name,
                            array is not None and array.GetNumberOfTuples() == n):
            continue
        values = [array.GetValue(c) for c in range(n)]
        on_polygons = set(v for v in values[polys_from:] if not math.isnan(v))
        checks.check("%s: the %d vertex and line cells take values of the polygons" %
                     (name, polys_from),
                     polys_from > 0 and all((math.isnan(v) and name == "GrowthError") or
                                            v in on_polygons for v in values[:polys_from]))
        if name != "GrowthError":
            checks.check("%s: finite on every polygon" % name,
                         all(math.isfinite(v) for v in values[polys_from:]))
    oddy = smoothed.GetCellData().GetArray("OddyDistortion")
    if oddy is None:
        return
    cells = sorted(oddy.GetValue(c) for c in range(polys_from, n))
    rank = 0.99 * (len(cells) - 1)
    below = int(math.floor(rank))
    above = min(below + 1, len(cells) - 1)
    p99 = cells[below] + (rank - below) * (cells[above] - cells[below])
    mean = sum(cells) / len(cells)
    checks.check("QualitySummary's P99OddyDistortion is the OddyDistortion array's",
                 eqtest.summary_value(smoothed, 1, "P99OddyDistortion") == p99,
                 "%r vs %r" % (eqtest.summary_value(smoothed, 1, "P99OddyDistortion"), p99))
    summary_mean = eqtest.summary_value(smoothed, 1, "MeanOddyDistortion")
    checks.check("QualitySummary's MeanOddyDistortion is the OddyDistortion array's",
                 summary_mean is not None and abs(summary_mean - mean) <= 1e-12 * mean,
                 "%r vs %r" % (summary_mean, mean))


reader = checks.attempt("OpenDataFile(.msh)", lambda: OpenDataFile(mesh_file))
if reader is not None:
    checks.check("the .msh opens with the gmsh Mesh Reader",
                 reader.GetXMLName() == "GmshMeshReader", reader.GetXMLName())
    mesh = servermanager.Fetch(reader)
    checks.check("nodes read", mesh.GetNumberOfPoints() > 1000, str(mesh.GetNumberOfPoints()))
    checks.check("node tags read", mesh.GetPointData().GetArray("GmshNodeTag") is not None)
    smoother = checks.attempt("apply the smoother to the bare mesh",
                              lambda: ElasticQuadSmoother(Input=reader))  # noqa: F821
    if smoother is not None:
        smoothed = servermanager.Fetch(smoother)
        summary = smoothed.GetFieldData().GetArray("QualitySummary")
        checks.check("smoothed with the mesh's own size (not with a point array such as the "
                     "node tags)", summary is not None
                     and smoothed.GetPointData().GetArray("DesiredSize") is not None,
                     "SizeArray %s" % list(smoother.SizeArray))
        if summary is not None:
            checks.check("p99 Oddy improves", summary.GetComponent(1, 1) < summary.GetComponent(0, 1),
                         "%g -> %g" % (summary.GetComponent(0, 1), summary.GetComponent(1, 1)))
            checks.check("nothing inverted", summary.GetComponent(1, 6) == 0)
            check_quality_arrays(smoothed)
        out = os.path.join(scratch, "smoothed.msh")
        checks.attempt("SaveData(.msh)", lambda: SaveData(out, proxy=smoother))
        checks.check("the .msh is written", os.path.isfile(out))
        if os.path.isfile(out):
            # The structure, as gmsh reads it.
            before = checks.attempt("gmsh reads the input", lambda: as_ascii(mesh_file))
            after = checks.attempt("gmsh reads the written file", lambda: as_ascii(out))
            if before is not None and after is not None:
                names, entities, nodes, elements = before
                checks.check("physical groups kept (names)", after[0] == names and names,
                             "%s vs %s" % (after[0], names))
                checks.check("entities and their physical groups kept", after[1] == entities,
                             "%d vs %d entities" % (len(after[1]), len(entities)))
                checks.check("every node tag kept, on its entity", after[2] == nodes,
                             "%d vs %d nodes" % (len(after[2]), len(nodes)))
                checks.check("every element kept (tag, type, entity, nodes)",
                             after[3] == elements and len(elements) > 1000,
                             "%d vs %d elements" % (len(after[3]), len(elements)))
            # The coordinates, bit for bit.
            again = servermanager.Fetch(OpenDataFile(out))
            checks.check("same nodes and cells when read back",
                         again.GetNumberOfPoints() == mesh.GetNumberOfPoints()
                         and again.GetNumberOfCells() == mesh.GetNumberOfCells(),
                         "%d points, %d cells" % (again.GetNumberOfPoints(), again.GetNumberOfCells()))
            original, written, result = points_by_tag(mesh), points_by_tag(again), points_by_tag(smoothed)
            checks.check("the written nodes are the smoother's output bit for bit",
                         written == result, "%d differ" % sum(written.get(t) != p for t, p in result.items()))
            if before is not None:
                fixed = [t for t, (dim, _) in before[2].items() if dim < 2]
                moved = [t for t in fixed if written.get(t) != original[t]]
                checks.check("the %d nodes on curves and geometric points are where they were, "
                             "bit for bit" % len(fixed), fixed and not moved, "%d moved" % len(moved))
                surface = [t for t, (dim, _) in before[2].items() if dim == 2]
                moved = [t for t in surface if written.get(t) != original[t]]
                checks.check("most of the %d surface nodes moved" % len(surface),
                             len(moved) > len(surface) // 2, "%d moved" % len(moved))
            flags = mesh.GetPointData().GetArray("GmshGeometricPoint")
            tags = mesh.GetPointData().GetArray("GmshNodeTag")
            corners = [int(tags.GetValue(p)) for p in range(mesh.GetNumberOfPoints())
                       if flags is not None and flags.GetValue(p) == 1]
            checks.check("the %d GmshGeometricPoint nodes are where they were, bit for bit"
                         % len(corners), corners and all(written.get(t) == original[t] for t in corners))
sys.exit(checks.summary())
