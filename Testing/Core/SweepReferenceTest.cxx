// The hot path of the sweeps (VertexSolver, IdealDiagonal, PolynomialRoots, Sweeps) was
// optimised guided by a profile (BENCHMARKS.md). These fingerprints of whole runs were
// recorded with the code before the optimisation; the optimised code must reproduce them.
//
// One sweep: 1e-12 of the mesh's extent on every fingerprint, a change in the last bits of
// rounding and nothing else. 25 sweeps: 1e-9. The first levers were bit-for-bit; the root
// finder's stopping test (PolynomialRoots.cxx, stop once |p(x)| is rounding noise) changes the
// last bits of some roots, and the undamped sweeps amplify such a change: measured on this
// mesh, the largest vertex difference from the old code is 6e-15 of the local size after 1
// sweep, 8e-9 after 5, 7e-8 after 25 (sums off by up to 3e-7, 5e-11 of extent x vertices) and
// 2e-4 after 100, where a few valence-3 vertices cycle (docs/method.md, "Oscillation damping"). A real
// change of a step moves them by orders of magnitude more. The oscillation damping came later
// and changes the trajectory by design, so these runs leave it off; its own tests are in
// OscillationDampingTest.cxx.
//
// The default path, damping on, has fingerprints of its own (DefaultPath*): recorded with
// the code of the commit that added them, they guard the default sweeps against any later
// change of result, like the ones above. The damped runs settle instead of cycling, so they
// hold the same tolerance at 100 sweeps. They were recorded again (g++ Release) when the
// default stiffness law became m_d D^2 + 1 (issue 26); the runs without damping keep the
// paper's law, p = 1, and their fingerprints.
#include "GradedQuadMesh.h"
#include "Solve/Sweeps.h"

#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>

using namespace ElasticQuad;
using namespace ElasticQuadTest;

namespace
{
// Sums of x, y and of x * (vertex index mod 7) over the vertices: a move of any vertex by
// more than the tolerance changes at least one of them.
struct Fingerprint
{
  double SumX = 0.0;
  double SumY = 0.0;
  double WeightedX = 0.0;
  int Sweeps = 0;
};

Fingerprint Run(SweepMode mode, int sweeps, int threads, bool damping)
{
  ElasticQuadMeshes::GradedQuadMeshOptions options;
  options.TargetVertices = 1500;
  options.Seed = 11;
  const ElasticQuadMeshes::GradedQuadMesh mesh = ElasticQuadMeshes::MakeGradedQuadMesh(options);
  const QuadMesh topology = BuildMeshOrFail(PlanarMesh{ mesh.Positions, mesh.Quads, mesh.Size });
  SmoothingSettings settings;
  settings.Mode = mode;
  settings.MaximumSweeps = sweeps;
  settings.Damping.Enabled = damping;
  if (!damping)
  {
    settings.Springs.ShapeExponent = 1.0; // the paper's stiffness, which they were recorded with
  }
  std::vector<Vector2> positions = mesh.Positions;
  const SmoothingResult result = SmoothMesh(topology, mesh.Size, MovableVertices(topology, {}),
    settings, threads == 1 ? ParallelFor(SerialFor) : ThreadedFor(threads), nullptr, positions);
  Fingerprint print;
  print.Sweeps = result.Sweeps;
  for (std::size_t v = 0; v < positions.size(); ++v)
  {
    print.SumX += positions[v].x();
    print.SumY += positions[v].y();
    print.WeightedX += positions[v].x() * static_cast<double>(v % 7);
  }
  return print;
}

void ExpectFingerprint(
  SweepMode mode, int sweeps, const Fingerprint& expected, bool damping = false)
{
  // The mesh spans radii 1 to 4: a fraction of that on sums of ~1500 coordinates.
  const double tolerance = (sweeps == 1 ? 1e-12 : 1e-9) * 4.0 * 1500;
  for (const int threads : { 1, 2 })
  {
    const Fingerprint got = Run(mode, sweeps, threads, damping);
    SCOPED_TRACE(::testing::Message() << std::setprecision(17) << "threads " << threads
                                      << ": got SumX " << got.SumX << " SumY " << got.SumY
                                      << " WeightedX " << got.WeightedX);
    EXPECT_EQ(got.Sweeps, expected.Sweeps);
    EXPECT_NEAR(got.SumX, expected.SumX, tolerance);
    EXPECT_NEAR(got.SumY, expected.SumY, tolerance);
    EXPECT_NEAR(got.WeightedX, expected.WeightedX, tolerance);
  }
}
} // namespace

TEST(SweepReference, ColoredGaussSeidelMatchesTheUnoptimisedCode)
{
  ExpectFingerprint(SweepMode::ColoredGaussSeidel, 25,
    { 2777.9828093743963, 1913.4375525488974, 8308.2421147815076, 25 });
}

TEST(SweepReference, JacobiMatchesTheUnoptimisedCode)
{
  ExpectFingerprint(SweepMode::Jacobi, 25,
    { 2788.1806721429261, 1918.7154069328324, 8338.9833171052487, 25 });
}

TEST(SweepReference, GaussSeidelMatchesTheUnoptimisedCode)
{
  ExpectFingerprint(SweepMode::GaussSeidel, 25,
    { 2776.4009048853836, 1915.0005150111226, 8303.5632354855734, 25 });
}

// Recorded with the code just before the root finder's stopping test, which reproduced the
// 25-sweep fingerprints above exactly.
TEST(SweepReference, OneSweepOfEachModeMatchesTheUnoptimisedCode)
{
  ExpectFingerprint(SweepMode::ColoredGaussSeidel, 1,
    { 2793.4830220320732, 1921.4750380007226, 8355.0947247197673, 1 });
  ExpectFingerprint(SweepMode::Jacobi, 1,
    { 2794.6292276561735, 1922.4090249217231, 8358.5934807662761, 1 });
  ExpectFingerprint(SweepMode::GaussSeidel, 1,
    { 2793.1159062226475, 1921.8237054010769, 8354.3569867147635, 1 });
}

// The default path: oscillation damping on (SmoothingSettings' default, and the filter's).
TEST(SweepReference, DefaultPathWithDampingColoredGaussSeidel)
{
  EXPECT_TRUE(SmoothingSettings().Damping.Enabled);
  ExpectFingerprint(SweepMode::ColoredGaussSeidel, 25,
    { 2780.171737027099, 1913.1228569806442, 8315.0223318316221, 25 }, true);
  ExpectFingerprint(SweepMode::ColoredGaussSeidel, 100,
    { 2752.884988259922, 1894.2311463405765, 8232.948586516959, 100 }, true);
}

TEST(SweepReference, DefaultPathWithDampingJacobi)
{
  ExpectFingerprint(SweepMode::Jacobi, 25,
    { 2788.0189617460642, 1918.3305283393345, 8338.5681684071606, 25 }, true);
}

TEST(SweepReference, DefaultPathWithDampingGaussSeidel)
{
  ExpectFingerprint(SweepMode::GaussSeidel, 25,
    { 2780.1849267346734, 1914.2385812115444, 8314.9636372218829, 25 }, true);
}
