// Mesh generators and independent reference formulas shared by the core tests.
//
// Everything here is written from the paper and from first principles, not from the core's
// code, so that the tests compare the core against a second computation.
#ifndef ElasticQuad_TestMeshes_h
#define ElasticQuad_TestMeshes_h

#include "Base/Geometry.h"
#include "Mesh/MergePieces.h"
#include "Mesh/QuadMesh.h"
#include "Solve/Sweeps.h"

#include <gtest/gtest.h>

#include <array>
#include <random>
#include <string>
#include <vector>

namespace ElasticQuadTest
{
using ElasticQuad::Index;
using ElasticQuad::Matrix2;
using ElasticQuad::Quad;
using ElasticQuad::Vector2;

/// A planar quad mesh with a size field (one desired side length per vertex).
struct PlanarMesh
{
  std::vector<Vector2> Positions;
  std::vector<Quad> Quads;
  std::vector<double> Size;
};

/// Index of grid vertex (i, j) of a grid with nx cells along x: i + (nx + 1) j.
inline Index GridIndex(int nx, int i, int j)
{
  return static_cast<Index>(i) + static_cast<Index>(nx + 1) * j;
}

/// nx x ny square cells of side h, vertex (i, j) at origin + h (i, j), quads counter-clockwise
/// (cell (i, j) is quad i + nx j), size field = h everywhere.
PlanarMesh UniformGrid(int nx, int ny, double h, const Vector2& origin = Vector2::Zero());

/// True for the vertices on the outer ring of an nx x ny grid.
inline bool OnGridRing(int nx, int ny, int i, int j)
{
  return i == 0 || j == 0 || i == nx || j == ny;
}

/// Moves every vertex off the outer ring of a UniformGrid by a uniform random offset in
/// [-amplitude h, amplitude h]^2.
void PerturbGridInterior(PlanarMesh& mesh, int nx, int ny, double h, double amplitude,
  std::uint64_t seed);

/// A graded unstructured quad mesh: a triangular lattice with n spacings along u and about
/// 0.8 / spacing rows along v, interior lattice points perturbed by `perturbation` times the
/// spacing, mapped conformally by (u, v) -> e^u (cos v, sin v) onto an annular sector with
/// radii 1 to 2; each triangle is cut into three quads through its centroid and edge
/// midpoints. Interior vertices have valence 6 (lattice points), 4 (edge midpoints) and 3
/// (centroids). The size field is proportional to the radius, so it doubles across the domain.
PlanarMesh GradedUnstructuredMesh(int n, double perturbation, std::uint64_t seed);

/// The rough mesh of the sweep tests: GradedUnstructuredMesh(4, 0.35, 2), p99 Oddy about 20.
const PlanarMesh& RoughGradedMesh();

/// Fails the current test for every vertex that is not movable and yet moved (bitwise);
/// returns how many of the movable ones moved.
int ExpectOnlyMovableVerticesMoved(const std::vector<Vector2>& before,
  const std::vector<Vector2>& after, const std::vector<std::uint8_t>& movable);

/// BuildQuadMesh, failing the current test (and returning an empty mesh) on an error.
ElasticQuad::QuadMesh BuildMeshOrFail(const PlanarMesh& mesh);

/// Positions of the four corners of quad q.
std::array<Vector2, 4> CornersOf(const std::vector<Vector2>& positions, const Quad& quad);

// --- Independent reference formulas ------------------------------------------------------

/// a x b written out.
inline double CrossReference(const Vector2& a, const Vector2& b)
{
  return a[0] * b[1] - a[1] * b[0];
}

/// Verdict's form of the Oddy corner value, ((|a|^2-|b|^2)^2 + 4 (a.b)^2) / (2 (a x b)^2).
/// No orientation check: the caller decides whether the corner is valid.
double VerdictCornerOddy(const Vector2& a, const Vector2& b);

/// The four corner values of {P, J, Pi, K} from the Verdict form, with the cap for invalid
/// corners: [P, J, Pi, K].
std::array<double, 4> ReferenceCorners(
  const Vector2& p, const Vector2& j, const Vector2& pi, const Vector2& k);

/// Number of corners (0-4) of the quad whose local parallelogram has area <= 0.
int InvalidCornerCount(const std::array<Vector2, 4>& q);

/// Number of quads of the mesh with an invalid corner.
Index CountInvertedCells(const std::vector<Vector2>& positions, const std::vector<Quad>& quads);

/// Largest Verdict corner value of a valid quad (the reference D_Oddy).
double ReferenceQuadOddy(const std::array<Vector2, 4>& q);

/// The largest ReferenceQuadOddy over `quads` at `positions`.
double WorstReferenceOddy(const std::vector<Vector2>& positions, const std::vector<Quad>& quads);

/// A random convex counter-clockwise quad: every corner has sin(angle) >= minimumSine.
/// Random rotation, translation, anisotropic stretch and scale.
std::array<Vector2, 4> RandomConvexQuad(std::mt19937_64& random, double minimumSine = 0.05);

/// A ParallelFor that splits [0, n) into `threads` contiguous chunks, each run on its own
/// std::thread (chunk c is [n c / k, n (c + 1) / k)).
ElasticQuad::ParallelFor ThreadedFor(int threads);

/// Seed for the random tests: ELASTICQUAD_TEST_SEED from the environment if set, else
/// `fallback`. Printed by the tests through SCOPED_TRACE.
std::uint64_t TestSeed(std::uint64_t fallback);

/// Bit-for-bit equality of two position lists; on failure names the first vertex that
/// differs and how far apart the lists are at most.
::testing::AssertionResult IdenticalPositions(
  const std::vector<Vector2>& a, const std::vector<Vector2>& b);

/// Success when `part` occurs in `text` (an error message), with both shown on failure.
::testing::AssertionResult ContainsText(const std::string& text, const std::string& part);

/// "seed=<seed> case=<case>" for SCOPED_TRACE.
std::string CaseLabel(std::uint64_t seed, int sample);
/// The pieces of a serial run: `piece` alone (PieceSmoothing's input).
std::vector<ElasticQuad::MeshPiece> OnePiece(ElasticQuad::MeshPiece piece);

} // namespace ElasticQuadTest

#endif
