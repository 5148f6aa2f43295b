// GlobalNewton.h: the assembled Jacobian against finite differences of the stacked residual,
// the active-corner gradients against finite differences of the quad distortion, the same
// equilibrium as coloured Gauss-Seidel, fewer outer iterations than sweeps, validity,
// untouched boundary, thread-count independence.
#include "GlobalNewton.h"

#include "OddyDistortion.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

using namespace ElasticQuad;
using namespace ElasticQuadTest;

namespace
{
struct Case
{
  PlanarMesh Geometry;
  QuadMesh Mesh;
  std::vector<std::uint8_t> Movable;
};

Case MakeCase(const PlanarMesh& geometry)
{
  Case result{ geometry, BuildMeshOrFail(geometry), {} };
  result.Movable = MovableVertices(result.Mesh, {});
  return result;
}

SmoothingResult Smooth(const Case& c, SweepMode mode, double tolerance, double distortionBound,
  const ParallelFor& parallelFor, std::vector<Vector2>& positions, int maximumSweeps = 3000)
{
  SmoothingSettings settings;
  settings.Mode = mode;
  settings.Tolerance = tolerance;
  settings.MaximumSweeps = maximumSweeps;
  settings.Newton.DistortionBound = distortionBound;
  positions = c.Geometry.Positions;
  return SmoothMesh(c.Mesh, c.Geometry.Size, c.Movable, settings, parallelFor, nullptr, positions);
}

double LargestRelativeDistance(const Case& c, const std::vector<Vector2>& a,
  const std::vector<Vector2>& b)
{
  double largest = 0.0;
  for (std::size_t v = 0; v < a.size(); ++v)
  {
    largest = std::max(largest, (a[v] - b[v]).norm() / c.Geometry.Size[v]);
  }
  return largest;
}

// Central differences of `residual` with respect to every unknown, step h * size.
template <typename Residual>
Eigen::MatrixXd DifferenceQuotients(const Case& c, const std::vector<Index>& vertices,
  const std::vector<Vector2>& at, double h, Residual residual)
{
  const Index unknowns = static_cast<Index>(vertices.size());
  Eigen::MatrixXd result(2 * unknowns, 2 * unknowns);
  for (Index i = 0; i < unknowns; ++i)
  {
    for (int coordinate = 0; coordinate < 2; ++coordinate)
    {
      const Index v = vertices[i];
      const double step = h * c.Geometry.Size[v];
      std::vector<Vector2> plus = at;
      std::vector<Vector2> minus = at;
      plus[v][coordinate] += step;
      minus[v][coordinate] -= step;
      result.col(2 * i + coordinate) = (residual(plus) - residual(minus)) / (2.0 * step);
    }
  }
  return result;
}

const double NoGuard = std::numeric_limits<double>::infinity();
} // namespace

TEST(GlobalNewton, ActiveCornerGradientsMatchFiniteDifferences)
{
  const std::uint64_t seed = TestSeed(811);
  SCOPED_TRACE(CaseLabel(seed, 0));
  std::mt19937_64 random(seed);
  for (int sample = 0; sample < 200; ++sample)
  {
    const std::array<Vector2, 4> q = RandomConvexQuad(random, 0.2);
    const QuadDistortionGradients result = ActiveCornerGradients(q[0], q[1], q[2], q[3]);
    EXPECT_NEAR(result.Value, ReferenceQuadOddy(q), 1e-9 * (1.0 + result.Value));
    const double scale = (q[2] - q[0]).norm();
    for (int vertex = 0; vertex < 4; ++vertex)
    {
      for (int coordinate = 0; coordinate < 2; ++coordinate)
      {
        const double h = 1e-7 * scale;
        std::array<Vector2, 4> plus = q;
        std::array<Vector2, 4> minus = q;
        plus[vertex][coordinate] += h;
        minus[vertex][coordinate] -= h;
        const double quotient = (ReferenceQuadOddy(plus) - ReferenceQuadOddy(minus)) / (2.0 * h);
        EXPECT_NEAR(result.Gradient[vertex][coordinate], quotient,
          1e-5 * (1.0 + std::abs(quotient)) / scale)
          << "sample " << sample << " vertex " << vertex;
      }
    }
  }
}

// With the rest lengths frozen the assembled matrix is the exact derivative of F (a smooth
// function away from active-corner switches, which a 1e-6 step does not cross here).
TEST(GlobalNewton, FrozenJacobianMatchesFiniteDifferencesOfTheResidual)
{
  const Case c = MakeCase(GradedUnstructuredMesh(4, 0.2, 701));
  const SpringParameters parameters;
  const std::vector<Vector2>& at = c.Geometry.Positions;
  const GlobalSystem system =
    AssembleGlobalSystem(c.Mesh, c.Geometry.Size, c.Movable, parameters, at, SerialFor, false);
  const Eigen::MatrixXd jacobian(system.Jacobian);
  const Eigen::MatrixXd quotients =
    DifferenceQuotients(c, system.Vertices, at, 1e-6, [&](const std::vector<Vector2>& x) {
      return ResidualWithRestLengthsOf(c.Mesh, c.Geometry.Size, c.Movable, parameters, at, x);
    });
  const double largest = jacobian.cwiseAbs().maxCoeff();
  const double error = (jacobian - quotients).cwiseAbs().maxCoeff();
  std::cout << "[ info ] frozen Jacobian: largest entry " << largest << ", largest error "
            << error << "\n";
  EXPECT_LE(error, 1e-7 * largest);
  // F itself is the per-vertex residual of the sweeps.
  EXPECT_LE((system.Residual - ResidualWithRestLengthsOf(c.Mesh, c.Geometry.Size, c.Movable,
                                 parameters, at, at))
              .cwiseAbs()
              .maxCoeff(),
    1e-12);
}

// With the rest lengths' derivative the matrix approximates the derivative of F as the sweeps
// define it (rest lengths recomputed), at a smoothed mesh where the ideal diagonals have no
// kinks; frozen, it misses a large part of it.
TEST(GlobalNewton, FullJacobianMatchesFiniteDifferencesAtASmoothedMesh)
{
  const Case c = MakeCase(GradedUnstructuredMesh(4, 0.2, 701));
  std::vector<Vector2> at;
  ASSERT_TRUE(Smooth(c, SweepMode::ColoredGaussSeidel, 1e-4, 2.0, SerialFor, at).Converged);
  const SpringParameters parameters;
  const GlobalSystem full =
    AssembleGlobalSystem(c.Mesh, c.Geometry.Size, c.Movable, parameters, at, SerialFor, true);
  const GlobalSystem frozen =
    AssembleGlobalSystem(c.Mesh, c.Geometry.Size, c.Movable, parameters, at, SerialFor, false);
  const Eigen::MatrixXd quotients =
    DifferenceQuotients(c, full.Vertices, at, 1e-6, [&](const std::vector<Vector2>& x) {
      return AssembleGlobalSystem(c.Mesh, c.Geometry.Size, c.Movable, parameters, x, SerialFor,
        false)
        .Residual;
    });
  const double norm = quotients.norm();
  const double fullError = (Eigen::MatrixXd(full.Jacobian) - quotients).norm() / norm;
  const double frozenError = (Eigen::MatrixXd(frozen.Jacobian) - quotients).norm() / norm;
  std::cout << "[ info ] relative Frobenius error against dF/dx: with the rest-length derivative "
            << fullError << ", frozen " << frozenError << "\n";
  EXPECT_LE(fullError, 1e-4);
  EXPECT_GE(frozenError, 0.05) << "the rest lengths' share is not small, or this test is moot";
}

// Without the guard the equilibrium is the root of F: both methods must find the same one.
TEST(GlobalNewton, ReachesTheGaussSeidelEquilibrium)
{
  const PlanarMesh grid = [] {
    PlanarMesh mesh = UniformGrid(10, 10, 0.5);
    PerturbGridInterior(mesh, 10, 10, 0.5, 0.25, 709);
    return mesh;
  }();
  for (const PlanarMesh& geometry : { GradedUnstructuredMesh(4, 0.2, 701), grid })
  {
    const Case c = MakeCase(geometry);
    std::vector<Vector2> newton;
    std::vector<Vector2> sweeps;
    const SmoothingResult n = Smooth(c, SweepMode::GlobalNewton, 1e-8, NoGuard, SerialFor, newton);
    const SmoothingResult s =
      Smooth(c, SweepMode::ColoredGaussSeidel, 1e-8, NoGuard, SerialFor, sweeps);
    ASSERT_TRUE(n.Converged && s.Converged);
    const double distance = LargestRelativeDistance(c, newton, sweeps);
    std::cout << "[ info ] " << c.Geometry.Positions.size() << " vertices, tolerance 1e-8, no "
              << "guard: global Newton " << n.Sweeps << " outer iterations (" << n.PolishSweeps
              << " sweeps after), coloured Gauss-Seidel " << s.Sweeps
              << " sweeps; largest distance / size " << distance << "\n";
    EXPECT_LE(distance, 1e-6);
    EXPECT_EQ(n.PolishSweeps, 0);
    EXPECT_LT(2 * n.Sweeps, s.Sweeps);
  }
}

// The default guard on graded meshes of three sizes: converged, valid, boundary untouched,
// in fewer counted iterations (outer iterations plus any fallback sweeps) than 100. The count
// is sensitive to the last bits of the ideal diagonals: on the largest mesh it was 42 before
// the root finder's stopping test (PolynomialRoots.cxx), 74 with that test alone (Newton
// stalled and 20 sweeps finished), 41-66 with its threshold scaled by 0.5-4, and is 43 with
// the cubic guesses from one cosine and one sine as well; the coloured sweeps (damped, the
// default) need 67, 141 and 177.
TEST(GlobalNewton, SettlesGradedMeshesWithTheDefaultGuard)
{
  for (const int n : { 4, 6, 8 })
  {
    const Case c = MakeCase(GradedUnstructuredMesh(n, 0.2, 701));
    std::vector<Vector2> newton;
    std::vector<Vector2> sweeps;
    const SmoothingResult result = Smooth(c, SweepMode::GlobalNewton, 1e-4, 2.0, SerialFor, newton);
    const SmoothingResult s =
      Smooth(c, SweepMode::ColoredGaussSeidel, 1e-4, 2.0, SerialFor, sweeps, 500);
    std::cout << "[ info ] graded mesh n=" << n << " (" << c.Geometry.Positions.size()
              << " vertices), default guard: global Newton " << result.Sweeps
              << " outer iterations, " << result.LinearIterations << " BiCGSTAB iterations, "
              << result.PolishSweeps << " sweeps after; coloured Gauss-Seidel " << s.Sweeps
              << " sweeps, converged " << s.Converged << "; largest distance / size "
              << LargestRelativeDistance(c, newton, sweeps) << "\n";
    EXPECT_TRUE(result.Converged);
    EXPECT_LT(result.Sweeps, 100);
    EXPECT_EQ(CountInvertedCells(newton, c.Geometry.Quads), 0);
    for (std::size_t v = 0; v < newton.size(); ++v)
    {
      if (!c.Movable[v])
      {
        EXPECT_TRUE(newton[v].x() == c.Geometry.Positions[v].x() &&
          newton[v].y() == c.Geometry.Positions[v].y())
          << "vertex " << v;
      }
    }
  }
}

TEST(GlobalNewton, IsIndependentOfTheThreadCount)
{
  const Case c = MakeCase(GradedUnstructuredMesh(6, 0.2, 701));
  std::vector<Vector2> serial;
  std::vector<Vector2> threaded;
  const SmoothingResult a = Smooth(c, SweepMode::GlobalNewton, 1e-4, 2.0, SerialFor, serial);
  const SmoothingResult b = Smooth(c, SweepMode::GlobalNewton, 1e-4, 2.0, ThreadedFor(2), threaded);
  EXPECT_EQ(a.Sweeps, b.Sweeps);
  EXPECT_EQ(a.LinearIterations, b.LinearIterations);
  for (std::size_t v = 0; v < serial.size(); ++v)
  {
    ASSERT_TRUE(serial[v].x() == threaded[v].x() && serial[v].y() == threaded[v].y())
      << "vertex " << v;
  }
}

TEST(GlobalNewton, UniformGridIsAFixedPointAndNothingMovableConvergesAtOnce)
{
  const Case grid = MakeCase(UniformGrid(5, 5, 0.3));
  std::vector<Vector2> positions;
  const SmoothingResult result = Smooth(grid, SweepMode::GlobalNewton, 1e-4, 2.0, SerialFor, positions);
  EXPECT_TRUE(result.Converged);
  EXPECT_EQ(result.Sweeps, 1);
  EXPECT_EQ(result.NewtonIterations, 0);
  const Case square = MakeCase(UniformGrid(1, 1, 1.0)); // four boundary vertices
  const SmoothingResult none = Smooth(square, SweepMode::GlobalNewton, 1e-4, 2.0, SerialFor, positions);
  EXPECT_TRUE(none.Converged);
  EXPECT_EQ(none.Sweeps, 0);
}

// The observer is asked between the stages of an outer iteration as well (Sweeps.h): an abort
// at the k-th question stops the run there, with the positions of the last accepted iterate.
TEST(GlobalNewton, AbortsBetweenTheStagesOfAnOuterIteration)
{
  const Case c = MakeCase(GradedUnstructuredMesh(4, 0.2, 701));
  SmoothingSettings settings;
  settings.Mode = SweepMode::GlobalNewton;
  // The count each question of the first two iterations carries, in order.
  std::vector<int> asked;
  std::vector<Vector2> positions = c.Geometry.Positions;
  SmoothMesh(c.Mesh, c.Geometry.Size, c.Movable, settings, SerialFor,
    [&](int sweep, double) {
      asked.push_back(sweep);
      return sweep < 3;
    },
    positions);
  // Iteration 1: the count after its evaluation, then after the factorisation and the Krylov
  // solve (and after each rejected line-search trial): more than one question per count.
  ASSERT_GE(asked.size(), 7u);
  EXPECT_EQ(asked[0], 1);
  EXPECT_EQ(asked[1], 1);
  EXPECT_EQ(asked[2], 1);
  for (std::size_t question = 0; question < asked.size(); ++question)
  {
    std::vector<Vector2> stopped = c.Geometry.Positions;
    int count = 0;
    const SmoothingResult result = SmoothMesh(c.Mesh, c.Geometry.Size, c.Movable, settings,
      SerialFor, [&](int, double) { return count++ < static_cast<int>(question); }, stopped);
    SCOPED_TRACE("abort at question " + std::to_string(question));
    EXPECT_TRUE(result.Aborted);
    EXPECT_FALSE(result.Converged);
    EXPECT_EQ(count, static_cast<int>(question) + 1); // nothing asked after the abort
    EXPECT_EQ(result.Sweeps, asked[question]);
    // Within the first iteration nothing is accepted yet: the input itself, bit for bit.
    if (asked[question] == 1)
    {
      for (std::size_t v = 0; v < stopped.size(); ++v)
      {
        ASSERT_TRUE(stopped[v].x() == c.Geometry.Positions[v].x() &&
          stopped[v].y() == c.Geometry.Positions[v].y())
          << "vertex " << v;
      }
    }
    EXPECT_EQ(CountInvertedCells(stopped, c.Geometry.Quads), 0);
  }
}
