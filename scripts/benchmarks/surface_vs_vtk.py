"""The surface quality table of docs/surfaces.md: each sample surface as gmsh made it, smoothed
by quadsmooth (default settings) and by VTK's vtkSmoothPolyDataFilter constrained to the input
surface (its source: the input's triangles, each quad as the four triangles from its sides to
its centroid; 100 iterations, relaxation 0.1, feature-edge smoothing on at the same feature
angle, boundary smoothing off), measured here in one run with one independent implementation
(numpy, not the smoother's code):

  - mean side size error: over unique edges, |l - L| / L, L the mean of the desired sizes at
    the ends (the smoother's own size from the input mesh, its DesiredSize output);
  - p99 Oddy distortion: per quad in its own plane (normal: the cross product of its
    diagonals), the largest corner value 2 (Q^2 - 1), Q = (|a|^2 + |b|^2) / (2 a x b), 1e6
    for a corner with a x b <= 0;
  - distance to the surface: the largest distance of a point from the input's triangles
    (vtkStaticCellLocator), over the mean input edge length;
  - inverted cells: quads with a corner whose cross product points against the input
    surface there (the normal of the input triangle closest to the corner, turned to agree
    with the quad's own input normal).

    pvpython scripts/benchmarks/surface_vs_vtk.py BUILD_DIR Data/surfaces/*.msh
"""
import os
import subprocess
import sys
import tempfile

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkGenericCell, vtkPolyData, vtkStaticCellLocator
from vtkmodules.vtkFiltersCore import vtkSmoothPolyDataFilter
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

FEATURE_ANGLE = 30.0  # the smoother's default, used by both


def read(path):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def quads_of(mesh):
    polys = mesh.GetPolys()
    offsets = vtk_to_numpy(polys.GetOffsetsArray())
    connectivity = vtk_to_numpy(polys.GetConnectivityArray())
    assert np.all(np.diff(offsets) == 4), "quads only"
    return connectivity.reshape(-1, 4).astype(np.int64)


def only_quads(mesh, points=None):
    out = vtkPolyData()
    p = vtkPoints()
    p.SetData(numpy_to_vtk(vtk_to_numpy(mesh.GetPoints().GetData()) if points is None else points, deep=1))
    out.SetPoints(p)
    cells = vtkCellArray()
    for q in quads_of(mesh):
        cells.InsertNextCell(4, [int(v) for v in q])
    out.SetPolys(cells)
    return out


def fan_triangles(points, quads):
    centroids = points[quads].mean(axis=1)
    all_points = np.vstack([points, centroids])
    c = np.arange(len(quads)) + len(points)
    triangles = np.vstack([np.stack([quads[:, i], quads[:, (i + 1) % 4], c], axis=1) for i in range(4)])
    quad_of = np.concatenate([np.arange(len(quads))] * 4)
    surface = vtkPolyData()
    p = vtkPoints()
    p.SetData(numpy_to_vtk(all_points, deep=1))
    surface.SetPoints(p)
    cells = vtkCellArray()
    for t in triangles:
        cells.InsertNextCell(3, [int(v) for v in t])
    surface.SetPolys(cells)
    a, b, cc = all_points[triangles[:, 0]], all_points[triangles[:, 1]], all_points[triangles[:, 2]]
    normals = np.cross(b - a, cc - a)
    normals /= np.linalg.norm(normals, axis=1)[:, None]
    return surface, normals, quad_of


def oddy_in_own_plane(points, quads):
    c = points[quads]
    n = np.cross(c[:, 2] - c[:, 0], c[:, 3] - c[:, 1])
    n /= np.linalg.norm(n, axis=1)[:, None]
    worst = np.zeros(len(quads))
    for i in range(4):
        a = c[:, (i + 1) % 4] - c[:, i]
        b = c[:, (i + 3) % 4] - c[:, i]
        a = a - (a * n).sum(1)[:, None] * n
        b = b - (b * n).sum(1)[:, None] * n
        area = (np.cross(a, b) * n).sum(1)
        with np.errstate(divide="ignore", invalid="ignore"):
            q = ((a * a).sum(1) + (b * b).sum(1)) / (2.0 * area)
            d = np.where(area > 0.0, np.minimum(2.0 * (q * q - 1.0), 1e6), 1e6)
        worst = np.maximum(worst, d)
    return worst


def edges_of(quads):
    e = np.vstack([np.sort(np.stack([quads[:, i], quads[:, (i + 1) % 4]], 1), 1) for i in range(4)])
    return np.unique(e, axis=0)


def measure(points, quads, size, input_points, surface, locator, normals):
    e = edges_of(quads)
    lengths = np.linalg.norm(points[e[:, 0]] - points[e[:, 1]], axis=1)
    desired = 0.5 * (size[e[:, 0]] + size[e[:, 1]])
    side = np.mean(np.abs(lengths - desired) / desired)
    oddy = np.percentile(oddy_in_own_plane(points, quads), 99.0)
    input_edges = np.linalg.norm(input_points[e[:, 0]] - input_points[e[:, 1]], axis=1).mean()
    # Per point: its distance from the surface, and the input triangles it lies on (within
    # 1e-9 of the mean edge: one inside a face, those of both faces on a feature edge).
    from vtkmodules.vtkCommonCore import reference, vtkIdList
    cell = vtkGenericCell()
    closest = [0.0, 0.0, 0.0]
    cell_id, sub_id, d2 = reference(0), reference(0), reference(0.0)
    candidates = vtkIdList()
    tolerance = 1e-9 * input_edges
    distance = 0.0
    on = []
    pcoords, weights = [0.0, 0.0, 0.0], [0.0, 0.0, 0.0]
    for v in range(len(points)):
        p = points[v]
        locator.FindClosestPoint(p, closest, cell, cell_id, sub_id, d2)
        distance = max(distance, np.sqrt(float(d2)))
        reach = np.sqrt(float(d2)) + tolerance
        locator.FindCellsWithinBounds([p[0] - reach, p[0] + reach, p[1] - reach, p[1] + reach,
                                       p[2] - reach, p[2] + reach], candidates)
        here = []
        for k in range(candidates.GetNumberOfIds()):
            t = candidates.GetId(k)
            surface.GetCell(t, cell)
            cell.EvaluatePosition(p, closest, sub_id, pcoords, d2, weights)
            if np.sqrt(max(float(d2), 0.0)) <= reach:
                here.append(t)
        on.append(np.array(here or [int(cell_id)], dtype=np.int64))
    # A corner is inverted when its cross product points against the surface's normal there:
    # of the triangles the corner lies on, the one closest in direction to its quad's input
    # normal (on a feature edge, the face the quad is on), turned to agree with it.
    input_normals = np.cross(input_points[quads[:, 2]] - input_points[quads[:, 0]],
                             input_points[quads[:, 3]] - input_points[quads[:, 1]])
    inverted = np.zeros(len(quads), dtype=bool)
    c = points[quads]
    for i in range(4):
        corner = np.cross(c[:, (i + 1) % 4] - c[:, i], c[:, (i + 3) % 4] - c[:, i])
        for q in range(len(quads)):
            options = normals[on[quads[q, i]]]
            alignment = options @ input_normals[q]
            best = options[np.argmax(np.abs(alignment))] * np.sign(alignment[np.argmax(np.abs(alignment))])
            inverted[q] |= corner[q] @ best <= 0.0
    return side, oddy, distance / input_edges, int(inverted.sum())


def main():
    build = sys.argv[1]
    quadsmooth = os.path.join(build, "bin", "quadsmooth")
    print("| mesh | points | quads | mesh | mean side size error | p99 Oddy | max distance / mean edge | inverted cells |")
    print("|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for msh in sys.argv[2:]:
            name = os.path.splitext(os.path.basename(msh))[0]
            start = os.path.join(tmp, name + "-input.vtp")
            ours = os.path.join(tmp, name + "-ours.vtp")
            subprocess.run([quadsmooth, msh, start, "--max-sweeps", "0"], check=True, capture_output=True)
            subprocess.run([quadsmooth, msh, ours], check=True, capture_output=True)
            given = read(start)
            size = vtk_to_numpy(given.GetPointData().GetArray("DesiredSize")).astype(float)
            input_points = vtk_to_numpy(given.GetPoints().GetData()).astype(float)
            quads = quads_of(given)
            surface, normals, quad_of = fan_triangles(input_points, quads)
            locator = vtkStaticCellLocator()
            locator.SetDataSet(surface)
            locator.BuildLocator()
            laplacian = vtkSmoothPolyDataFilter()
            laplacian.SetInputData(only_quads(given))
            laplacian.SetSourceData(surface)
            laplacian.SetNumberOfIterations(100)
            laplacian.SetRelaxationFactor(0.1)
            laplacian.FeatureEdgeSmoothingOn()
            laplacian.SetFeatureAngle(FEATURE_ANGLE)
            laplacian.BoundarySmoothingOff()
            laplacian.Update()
            rows = [("input", input_points),
                    ("elastic (quadsmooth)", vtk_to_numpy(read(ours).GetPoints().GetData()).astype(float)),
                    ("vtkSmoothPolyDataFilter", vtk_to_numpy(laplacian.GetOutput().GetPoints().GetData()).astype(float))]
            used = np.unique(quads)
            for label, points in rows:
                side, oddy, distance, inverted = measure(points, quads, size, input_points, surface, locator, normals)
                print(f"| {name} | {len(used)} | {len(quads)} | {label} | {100 * side:.2f} % | {oddy:.3f} | {distance:.1e} | {inverted} |")


if __name__ == "__main__":
    main()
