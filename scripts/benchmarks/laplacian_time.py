"""The reference of goal 1: N iterations of VTK's Laplacian smoother (vtkSmoothPolyDataFilter,
SetConvergence(0), boundary and feature-edge smoothing off) on a .vtp mesh; writes the seconds
of the filter's Update (the reading is not timed) as JSON. Run with pvpython:
    pvpython scripts/benchmarks/laplacian_time.py MESH.vtp ITERATIONS OUT.json"""
import json
import sys
import time

from vtkmodules.vtkFiltersCore import vtkSmoothPolyDataFilter
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader


def main(mesh, iterations, out):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(mesh)
    reader.Update()
    laplacian = vtkSmoothPolyDataFilter()
    laplacian.SetInputData(reader.GetOutput())
    laplacian.SetNumberOfIterations(iterations)
    laplacian.SetConvergence(0.0)
    laplacian.BoundarySmoothingOff()
    laplacian.FeatureEdgeSmoothingOff()
    start = time.perf_counter()
    laplacian.Update()
    seconds = time.perf_counter() - start
    with open(out, "w") as f:
        json.dump({"seconds": seconds, "iterations": iterations,
                   "points": reader.GetOutput().GetNumberOfPoints()}, f)


if __name__ == "__main__":
    main(sys.argv[1], int(sys.argv[2]), sys.argv[3])
