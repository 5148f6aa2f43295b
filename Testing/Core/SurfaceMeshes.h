// Quad meshes on curved surfaces for the surface tests, built from closed-form surfaces.
#ifndef ElasticQuad_SurfaceMeshes_h
#define ElasticQuad_SurfaceMeshes_h

#include "Base/Geometry.h"
#include "Mesh/QuadMesh.h"

#include <cstdint>
#include <vector>

namespace ElasticQuadTest
{
using ElasticQuad::Index;
using ElasticQuad::Vector3;

struct SurfaceTestMesh
{
  std::vector<Vector3> Points;
  std::vector<ElasticQuad::Quad> Quads;
};

/// An n x n grid over [0, 1]^2 lifted onto the height field z = amplitude * f(x, y), f a sum
/// of three random smooth waves (of unit size) drawn from `seed`; the interior points are
/// first moved by up to `jitter` of a cell in x and y (they stay on the height field).
/// Quads counter-clockwise seen from +z.
SurfaceTestMesh WarpedSheet(int n, double amplitude, double jitter, std::uint64_t seed);

/// The height of WarpedSheet's field at (x, y) for `seed` and `amplitude`.
double WarpedHeight(double x, double y, double amplitude, std::uint64_t seed);

/// A tube of radius r around the z axis, nAround quads around and nAlong along [0, length]:
/// open at both ends (two boundary circles), its points on the circle, its quads planar.
SurfaceTestMesh OpenCylinder(int nAround, int nAlong, double radius, double length);

/// The surface of the cube [-1, 1]^3 with n x n quads per face (closed, consistently
/// oriented outwards), or with `sphere` its points pushed onto the sphere of radius 1
/// (the "cube sphere"). Interior points of the faces are moved by up to `jitter` of a cell
/// along their face before the push (random from `seed`; the face's edges stay).
SurfaceTestMesh CubeSurface(int n, bool sphere, double jitter = 0.0, std::uint64_t seed = 1);

/// A Moebius strip of nAround x nAcross quads: not orientable.
SurfaceTestMesh MoebiusStrip(int nAround, int nAcross);

/// BuildQuadMesh, failing the current test on an error.
ElasticQuad::QuadMesh BuildSurfaceOrFail(const SurfaceTestMesh& mesh);
} // namespace ElasticQuadTest

#endif
