#!/usr/bin/env python3
"""Writes the fuzzers' seed corpora: corpus/*.bin (ElasticQuadFuzzCore) holds small valid
meshes in MeshBytes.h's encoding, one per sweep mode, plain, tilted, pinned, clockwise and
with an extreme scale, so the fuzzer starts from inputs that reach the smoother;
corpus-filter/*.bin (ElasticQuadFuzzFilter) holds the same meshes behind FuzzFilter.cxx's
two option bytes, plus a few with their VTK-side oddities (a fixed-point mask of the right
and of the wrong length, in cell data, line cells, float arrays, a vtkUnstructuredGrid, one
with a cell whose point count its type cannot have). Rerun after changing MeshBytes or the
option bytes; the findings kept in corpus-filter/ (no_quads*.bin, float_rounding_inverts.bin)
are not written here."""
import os
import random

WIDTH = 6  # MeshBytes.cxx: LatticeWidth


def mesh(rows, cols, mode=0, sweeps=4, tilted=False, pinned=False, clockwise=False,
         scale_exponent=0, jitter=40, seed=1):
    rng = random.Random(seed)
    n = rows * WIDTH
    corners = [r * WIDTH + c for r in range(rows - 1) for c in range(cols - 1)]
    flags = (1 if tilted else 0) | (4 if pinned else 0)
    out = bytearray([n - 1, len(corners), mode + 3 * (sweeps - 1), flags, 128 + scale_exponent])
    for i in range(n):
        interior = 0 < i % WIDTH < cols - 1 and 0 < i // WIDTH < rows - 1
        for _ in range(3 if tilted else 2):
            out += bytes([0, rng.randrange(-jitter, jitter + 1) % 256 if interior else 0])
    for c in corners:
        out += bytes([4 if clockwise else 0, c])
    out += bytes([64 + rng.randrange(-20, 21) for _ in range(n)])  # sizes about 1
    if pinned:
        out += bytes([rng.randrange(2) for _ in range(n)])
    return bytes(out)


def main():
    folder = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus")
    os.makedirs(folder, exist_ok=True)
    cases = {
        "jacobi": mesh(4, 5, mode=0),
        "gauss_seidel": mesh(4, 5, mode=1),
        "colored": mesh(5, 6, mode=2, sweeps=8),
        "tilted": mesh(4, 4, mode=2, tilted=True),
        "pinned": mesh(5, 5, mode=1, pinned=True),
        "clockwise": mesh(4, 4, mode=2, clockwise=True),
        "tiny_scale": mesh(4, 4, mode=2, scale_exponent=-40),
        "huge_scale": mesh(4, 4, mode=0, scale_exponent=40),
        "rough": mesh(5, 6, mode=2, jitter=120, seed=3),
    }
    for name, data in cases.items():
        with open(os.path.join(folder, name + ".bin"), "wb") as f:
            f.write(data)

    # FuzzFilter.cxx: byte 0 = options (bits 0-1 mask mode, 2 long mask, 3 lines,
    # 4 float points, 5 float sizes, 6 a vertex cell, 7 two-component sizes); byte 1 = the
    # container (bit 0 a vtkUnstructuredGrid, 1 one cell of a type its point count does not
    # fit, number byte 1 >> 3; 2 the 3-id line as a VTK_LINE).
    filter_cases = {name: bytes([0, 0]) + data for name, data in cases.items()}
    filter_cases.update({
        "mask": bytes([1, 0]) + cases["pinned"],
        "mask_short": bytes([2, 0]) + cases["pinned"],
        "mask_long": bytes([2 | 4, 0]) + cases["pinned"],
        "mask_cells": bytes([3, 0]) + cases["colored"],
        "lines": bytes([8, 0]) + cases["jacobi"],
        "float_arrays": bytes([16 | 32, 0]) + cases["rough"],
        "vertex": bytes([64, 0]) + cases["gauss_seidel"],
        "grid": bytes([0, 1]) + cases["colored"],
        "grid_lines_vertex_mask": bytes([1 | 8 | 64, 1]) + cases["pinned"],
        "grid_quad_as_triangle": bytes([0, 1 | 2 | (5 << 3)]) + cases["jacobi"],
        "grid_line_of_3": bytes([8, 1 | 4]) + cases["gauss_seidel"],
    })
    folder = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus-filter")
    os.makedirs(folder, exist_ok=True)
    for name, data in filter_cases.items():
        with open(os.path.join(folder, name + ".bin"), "wb") as f:
            f.write(data)


if __name__ == "__main__":
    main()
