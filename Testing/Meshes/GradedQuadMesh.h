// Graded, unstructured-looking all-quad meshes of any size, for the tests and the benchmarks.
//
// Made like a gmsh "triangles then recombine/split" mesh, but in O(n) and reproducibly:
// 1. a triangular lattice in (u, v), interior points perturbed, mapped by the conformal map
//    (u, v) -> e^u (cos v, sin v) onto an annular sector with radii 1 to 4, so cells keep
//    their shape and their size grows fourfold from the inner to the outer arc;
// 2. a random share of neighbouring triangle pairs merged into quads (removing their shared
//    edge lowers the valence of its two lattice ends from 6 to 5 or 4);
// 3. every triangle split into 3 quads and every merged quad into 4, through the centroid and
//    the edge midpoints; the new interior points are then jittered a little.
// Interior vertices therefore have valence 3 (triangle centroids), 4 (midpoints, quad
// centres), 5 and 6 (lattice points). No VTK: plain arrays in the core's types.
#ifndef ElasticQuad_GradedQuadMesh_h
#define ElasticQuad_GradedQuadMesh_h

#include "Base/Geometry.h"

#include <cstdint>
#include <vector>

namespace ElasticQuadMeshes
{
struct GradedQuadMesh
{
  std::vector<ElasticQuad::Vector2> Positions;
  std::vector<ElasticQuad::Quad> Quads; ///< counter-clockwise
  std::vector<double> Size;             ///< desired side length at each vertex
};

struct GradedQuadMeshOptions
{
  /// About this many vertices (within a few per cent).
  ElasticQuad::Index TargetVertices = 10000;
  /// Lattice perturbation, in lattice spacings (0.2 keeps every quad valid).
  double Perturbation = 0.2;
  /// Probability that a triangle pair is merged into a quad before the split.
  double MergeProbability = 0.3;
  std::uint64_t Seed = 1;
};

GradedQuadMesh MakeGradedQuadMesh(const GradedQuadMeshOptions& options);
} // namespace ElasticQuadMeshes

#endif
