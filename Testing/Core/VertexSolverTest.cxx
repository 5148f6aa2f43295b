// VertexSolver.h: the ISP of one vertex: fixed points, Jacobian of f_P against finite
// differences, the return of a displaced vertex, both generalized Jacobians, the safeguard.
#include "Elastic/Guard.h"
#include "Elastic/VertexSolver.h"

#include "Quality/OddyDistortion.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <utility>
#include <vector>

using namespace ElasticQuad;
using namespace ElasticQuadTest;

namespace
{

// f_P(t) of eq. (7) from the gathered springs, written independently of Springs.cxx.
Vector2 ReferenceForce(const VertexSprings& springs, const SpringParameters& parameters,
  const Vector2& t)
{
  const Vector2 moved = springs.Position + t;
  Vector2 total = Vector2::Zero();
  for (std::size_t i = 0; i < springs.SideEnds.size(); ++i)
  {
    const Vector2 w = moved - springs.SideEnds[i];
    const double l = w.norm();
    const double L = springs.SideRestLengths[i];
    const double E = 1.0 +
      std::exp(parameters.SideStiffnessC * (std::abs(l - L) / l - parameters.SideStiffnessD));
    total += w / l * (l - L) / L * E;
  }
  for (const DiagonalSpringInput& d : springs.Diagonals)
  {
    const Vector2 w = moved - d.Pi;
    const double l = w.norm();
    const std::array<double, 4> c = ReferenceCorners(moved, d.J, d.Pi, d.K);
    // The stiffness law (m_d + m_s) D^p + 1 (p = 2 by default; the paper's is p = 1).
    const double E = (parameters.DiagonalWeight + parameters.ShapeWeight) *
        std::pow(std::max({ c[0], c[1], c[2], c[3] }), parameters.ShapeExponent) +
      1.0;
    total += w / l * (l - d.RestLength) / d.RestLength * E;
  }
  return total;
}

// True when f_P is smooth near t: no side at its rest length, every diagonal's quad valid with
// a unique active corner.
bool SmoothAt(const VertexSprings& springs, const Vector2& t, double margin)
{
  const Vector2 moved = springs.Position + t;
  for (std::size_t i = 0; i < springs.SideEnds.size(); ++i)
  {
    const double l = (moved - springs.SideEnds[i]).norm();
    if (std::abs(l - springs.SideRestLengths[i]) < margin * springs.SideRestLengths[i])
    {
      return false;
    }
  }
  for (const DiagonalSpringInput& d : springs.Diagonals)
  {
    std::array<double, 4> c = ReferenceCorners(moved, d.J, d.Pi, d.K);
    std::sort(c.begin(), c.end());
    if (c[3] > 1e4 || c[3] - c[2] < margin * (1.0 + c[3]))
    {
      return false;
    }
  }
  return true;
}

struct Patch
{
  PlanarMesh Geometry;
  QuadMesh Mesh;
};

Patch MakePatch(int nx, int ny, double h, const Vector2& origin = Vector2::Zero())
{
  Patch patch;
  patch.Geometry = UniformGrid(nx, ny, h, origin);
  patch.Mesh = BuildMeshOrFail(patch.Geometry);
  return patch;
}

VertexSprings Gather(const Patch& patch, const std::vector<Vector2>& positions,
  const SpringParameters& parameters, Index v)
{
  VertexSprings springs;
  GatherVertexSprings(patch.Mesh, positions, patch.Geometry.Size, parameters, v, springs);
  return springs;
}

// Repeats the ISP of vertex v (gather with the current positions, solve, move) until it stops
// moving; returns the number of solves.
int SolveRepeatedly(const Patch& patch, std::vector<Vector2>& positions,
  const SpringParameters& parameters, Index v, int maximum, double stopBelow)
{
  const NewtonSettings newton;
  for (int n = 1; n <= maximum; ++n)
  {
    const VertexSolution solution =
      SolveVertex(Gather(patch, positions, parameters, v), parameters, newton);
    positions[v] += solution.Displacement;
    if (solution.Displacement.norm() < stopBelow)
    {
      return n;
    }
  }
  return maximum;
}
} // namespace

TEST(VertexSolver, GatheredSpringsOfAGridVertex)
{
  const double h = 0.7;
  const Patch patch = MakePatch(2, 2, h, Vector2(5, -3));
  const Index centre = GridIndex(2, 1, 1);
  const VertexSprings springs = Gather(patch, patch.Geometry.Positions, SpringParameters{}, centre);
  EXPECT_EQ(springs.Position, patch.Geometry.Positions[centre]);
  EXPECT_EQ(springs.Size, h);
  ASSERT_EQ(springs.SideEnds.size(), 4u);
  ASSERT_EQ(springs.Diagonals.size(), 4u);
  for (const double L : springs.SideRestLengths)
  {
    EXPECT_DOUBLE_EQ(L, h);
  }
  for (const DiagonalSpringInput& d : springs.Diagonals)
  {
    // The square's own diagonal, no rescaling needed (desired = actual sides).
    EXPECT_NEAR(d.RestLength, std::sqrt(2.0) * h, 1e-12 * h);
    EXPECT_NEAR((d.P - d.Pi).norm(), std::sqrt(2.0) * h, 1e-12 * h);
    EXPECT_EQ(d.P, springs.Position);
  }
}

TEST(VertexSolver, SideRestLengthsAndDiagonalRescaling)
{
  // Sizes vary per vertex; the centre is moved along the (1,1) diagonal by delta, so for the
  // two cells whose far corner is on that line the ideal diagonal is the square's, sqrt(2) h
  // (closed form, see IdealDiagonal), rescaled by desired / actual side sums (Listing 1, l.21).
  const double h = 2.0;
  Patch patch = MakePatch(2, 2, h);
  std::vector<double>& size = patch.Geometry.Size;
  for (std::size_t v = 0; v < size.size(); ++v)
  {
    size[v] = h * (0.8 + 0.05 * v);
  }
  const Index centre = GridIndex(2, 1, 1);
  std::vector<Vector2> positions = patch.Geometry.Positions;
  const double delta = 0.15 * h;
  positions[centre] += Vector2(delta, delta);
  SpringParameters parameters;
  const VertexSprings springs = Gather(patch, positions, parameters, centre);
  ASSERT_EQ(springs.SideEnds.size(), 4u);
  for (std::size_t i = 0; i < springs.SideEnds.size(); ++i)
  {
    // Find which grid vertex the end is.
    Index end = -1;
    for (Index v = 0; v < static_cast<Index>(positions.size()); ++v)
    {
      end = positions[v] == springs.SideEnds[i] ? v : end;
    }
    ASSERT_GE(end, 0);
    EXPECT_DOUBLE_EQ(springs.SideRestLengths[i], 0.5 * (size[end] + size[centre]));
  }
  int checked = 0;
  for (const DiagonalSpringInput& d : springs.Diagonals)
  {
    const Vector2 toFar = d.Pi - positions[centre];
    if (std::abs(toFar.x() - toFar.y()) > 1e-12)
    {
      continue; // far corner not on the displacement line
    }
    ++checked;
    // The quad's vertex ids: P, J, Pi, K.
    auto id = [&](const Vector2& p) {
      for (Index v = 0; v < static_cast<Index>(positions.size()); ++v)
      {
        if (positions[v] == p)
        {
          return v;
        }
      }
      return Index(-1);
    };
    const Index ids[4] = { centre, id(d.J), id(d.Pi), id(d.K) };
    double desired = 0.0, actual = 0.0;
    for (int i = 0; i < 4; ++i)
    {
      desired += 0.5 * (size[ids[i]] + size[ids[(i + 1) % 4]]);
      actual += (positions[ids[i]] - positions[ids[(i + 1) % 4]]).norm();
    }
    // (to 5e-8: m* of a square is determined to about sqrt(epsilon), see IdealDiagonalTest)
    EXPECT_NEAR(d.RestLength, std::sqrt(2.0) * h * desired / actual, 5e-8 * h);

    // Without rescaling: the bare square diagonal.
    SpringParameters bare = parameters;
    bare.DiagonalRescaling = false;
    const VertexSprings unscaled = Gather(patch, positions, bare, centre);
    for (const DiagonalSpringInput& u : unscaled.Diagonals)
    {
      if (u.Pi == d.Pi)
      {
        EXPECT_NEAR(u.RestLength, std::sqrt(2.0) * h, 5e-8 * h);
      }
    }
  }
  EXPECT_EQ(checked, 2);
}

TEST(VertexSolver, UniformGridCentreIsAFixedPoint)
{
  for (const double h : { 1e-3, 0.7, 1e3 })
  {
    SCOPED_TRACE("h=" + std::to_string(h));
    const Patch patch = MakePatch(2, 2, h, Vector2(0.3 * h, -2.0 * h));
    const Index centre = GridIndex(2, 1, 1);
    for (const DiagonalJacobian jacobian :
      { DiagonalJacobian::ActiveCorner, DiagonalJacobian::PaperSecant })
    {
      SpringParameters parameters;
      parameters.Jacobian = jacobian;
      const VertexSprings springs = Gather(patch, patch.Geometry.Positions, parameters, centre);
      const SpringForce f = VertexForce(springs, parameters, Vector2::Zero());
      EXPECT_LE(f.Force.norm(), 1e-13);
      const VertexSolution solution = SolveVertex(springs, parameters, NewtonSettings{});
      EXPECT_LE(solution.Displacement.norm(), 1e-12 * h);
      EXPECT_LE(solution.Residual, 1e-10);
    }
  }
}

TEST(VertexSolver, ForceMatchesEquation7AndJacobianMatchesFiniteDifferences)
{
  const std::uint64_t seed = TestSeed(601);
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int checked = 0;
  for (int sample = 0; sample < 400; ++sample)
  {
    SCOPED_TRACE(CaseLabel(seed, sample));
    const double h = std::pow(10.0, 2.0 * unit(random));
    Patch patch = MakePatch(2, 2, h);
    PerturbGridInterior(patch.Geometry, 2, 2, h, 0.25, seed * 1000 + sample);
    // Perturb the ring too (it is just the neighbourhood here) and vary the sizes.
    for (Index v = 0; v < 9; ++v)
    {
      if (v != 4)
      {
        patch.Geometry.Positions[v] += 0.2 * h * Vector2(unit(random), unit(random));
      }
      patch.Geometry.Size[v] = h * (1.0 + 0.3 * unit(random));
    }
    SpringParameters parameters;
    parameters.SideStiffnessC = 1.0 + 0.5 * unit(random);
    parameters.SideStiffnessD = 0.3 * unit(random);
    parameters.DiagonalWeight = 0.5 + 0.4 * unit(random);
    const VertexSprings springs = Gather(patch, patch.Geometry.Positions, parameters, 4);
    const Vector2 t = 0.1 * h * Vector2(unit(random), unit(random));
    const SpringForce f = VertexForce(springs, parameters, t);
    const Vector2 expected = ReferenceForce(springs, parameters, t);
    EXPECT_LE((f.Force - expected).norm(), 1e-11 * (1.0 + expected.norm()));
    if (!SmoothAt(springs, t, 1e-3))
    {
      continue;
    }
    ++checked;
    const double step = 1e-7 * h;
    Matrix2 numeric;
    for (int k = 0; k < 2; ++k)
    {
      Vector2 plus = t, minus = t;
      plus[k] += step;
      minus[k] -= step;
      numeric.col(k) = (ReferenceForce(springs, parameters, plus) -
                         ReferenceForce(springs, parameters, minus)) /
        (2 * step);
    }
    EXPECT_LE((f.Jacobian - numeric).norm(), 1e-5 * numeric.norm())
      << "analytic\n" << f.Jacobian << "\nnumeric\n" << numeric;
  }
  EXPECT_GT(checked, 200);
}

TEST(VertexSolver, DisplacedCentreReturnsToTheCentre)
{
  // The only interior vertex of a 2 x 2-cell patch (3 x 3 vertices), displaced; each ISP
  // uses springs gathered at the displaced position, so it takes a few repeated solves.
  const std::uint64_t seed = TestSeed(602);
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (const double h : { 1e-3, 1.0, 50.0 })
  {
    for (int sample = 0; sample < 6; ++sample)
    {
      SCOPED_TRACE(CaseLabel(seed, sample) + " h=" + std::to_string(h));
      const Patch patch = MakePatch(2, 2, h, Vector2(h, 2 * h));
      const Index centre = GridIndex(2, 1, 1);
      std::vector<Vector2> positions = patch.Geometry.Positions;
      positions[centre] += 0.35 * h * Vector2(unit(random), unit(random));
      for (const DiagonalJacobian jacobian :
        { DiagonalJacobian::ActiveCorner, DiagonalJacobian::PaperSecant })
      {
        std::vector<Vector2> moving = positions;
        SpringParameters parameters;
        parameters.Jacobian = jacobian;
        const int solves = SolveRepeatedly(patch, moving, parameters, centre, 200, 1e-12 * h);
        EXPECT_LE((moving[centre] - patch.Geometry.Positions[centre]).norm(), 1e-8 * h)
          << "after " << solves << " solves, jacobian " << static_cast<int>(jacobian);
      }
    }
  }
}

TEST(VertexSolver, DisplacedVertexOfA3x3CellPatchReturns)
{
  // 3 x 3 cells: each of the four interior vertices, displaced alone (its neighbours at the
  // grid), comes back to its grid position.
  const double h = 0.25;
  const Patch patch = MakePatch(3, 3, h);
  const std::uint64_t seed = TestSeed(603);
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (const auto& [i, j] : { std::pair<int, int>{ 1, 1 }, { 2, 1 }, { 1, 2 }, { 2, 2 } })
  {
    SCOPED_TRACE("vertex (" + std::to_string(i) + "," + std::to_string(j) + ")");
    const Index v = GridIndex(3, i, j);
    std::vector<Vector2> positions = patch.Geometry.Positions;
    positions[v] += 0.3 * h * Vector2(unit(random), unit(random));
    const int solves = SolveRepeatedly(patch, positions, SpringParameters{}, v, 200, 1e-12 * h);
    EXPECT_LE((positions[v] - patch.Geometry.Positions[v]).norm(), 1e-8 * h)
      << "after " << solves << " solves";
  }
}

TEST(VertexSolver, ActiveCornerAndPaperSecantReachTheSameRoot)
{
  const std::uint64_t seed = TestSeed(604);
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int same = 0, tried = 0;
  int iterationsActive = 0, iterationsSecant = 0;
  for (int sample = 0; sample < 100; ++sample)
  {
    SCOPED_TRACE(CaseLabel(seed, sample));
    const double h = 1.0;
    Patch patch = MakePatch(2, 2, h);
    for (Index v = 0; v < 9; ++v)
    {
      patch.Geometry.Positions[v] += 0.15 * h * Vector2(unit(random), unit(random));
      patch.Geometry.Size[v] = h * (1.0 + 0.2 * unit(random));
    }
    SpringParameters active;
    active.Jacobian = DiagonalJacobian::ActiveCorner;
    SpringParameters secant;
    secant.Jacobian = DiagonalJacobian::PaperSecant;
    NewtonSettings newton;
    newton.MaximumIterations = 200; // the secant matrix is not a derivative: allow more
    const VertexSprings springsActive = Gather(patch, patch.Geometry.Positions, active, 4);
    const VertexSprings springsSecant = Gather(patch, patch.Geometry.Positions, secant, 4);
    const VertexSolution a = SolveVertex(springsActive, active, newton);
    const VertexSolution b = SolveVertex(springsSecant, secant, newton);
    ++tried;
    iterationsActive += a.Iterations;
    iterationsSecant += b.Iterations;
    // Both are roots of the same f (the force does not depend on the Jacobian choice).
    // (Newton also stops on a step below StepTolerance = 1e-8 size, so |f| ends near 1e-9.)
    EXPECT_LE(ReferenceForce(springsActive, active, a.Displacement).norm(), 1e-8);
    EXPECT_LE(ReferenceForce(springsSecant, secant, b.Displacement).norm(), 1e-8)
      << "PaperSecant did not converge: residual " << b.Residual << " after " << b.Iterations;
    const double gap = (a.Displacement - b.Displacement).norm();
    EXPECT_LE(gap, 1e-7 * h) << "ActiveCorner t=" << a.Displacement.transpose()
                             << " PaperSecant t=" << b.Displacement.transpose();
    same += gap <= 1e-7 * h ? 1 : 0;
  }
  RecordProperty("MeanIterationsActiveCorner", std::to_string(double(iterationsActive) / tried));
  RecordProperty("MeanIterationsPaperSecant", std::to_string(double(iterationsSecant) / tried));
  std::cout << "[ info ] mean Newton iterations: ActiveCorner "
            << double(iterationsActive) / tried << ", PaperSecant "
            << double(iterationsSecant) / tried << " (" << same << "/" << tried
            << " same root)\n";
}

TEST(VertexSolver, KeepsQuadsAcceptableRejectsAMoveAcrossANeighbour)
{
  // Validity alone: an infinite distortion bound.
  const double off = INFINITY;
  const double h = 1.0;
  const Patch patch = MakePatch(2, 2, h);
  const Index centre = GridIndex(2, 1, 1);
  const VertexSprings springs = Gather(patch, patch.Geometry.Positions, SpringParameters{}, centre);
  const Vector2 from = springs.Position; // (1, 1)
  EXPECT_TRUE(KeepsQuadsAcceptable(springs, from, from + Vector2(0.1, 0.1), off));
  EXPECT_TRUE(KeepsQuadsAcceptable(springs, from, from + Vector2(0.5, 0.0), off));
  EXPECT_TRUE(KeepsQuadsAcceptable(springs, from, from + Vector2(-0.4, 0.4), off));
  // Past the line J-K of cell (0, 1): its corner at P turns reflex.
  EXPECT_FALSE(KeepsQuadsAcceptable(springs, from, from + Vector2(-0.9, 0.9), off));
  // Across the right neighbour (2, 1), across the bottom one (1, 0), onto a neighbour.
  EXPECT_FALSE(KeepsQuadsAcceptable(springs, from, from + Vector2(1.5, 0.0), off));
  EXPECT_FALSE(KeepsQuadsAcceptable(springs, from, from + Vector2(0.0, -1.2), off));
  EXPECT_FALSE(KeepsQuadsAcceptable(springs, from, from + Vector2(1.0, 0.0), off));
  // Out past the far corner (2, 2).
  EXPECT_FALSE(KeepsQuadsAcceptable(springs, from, from + Vector2(1.2, 1.2), off));
  // Independent check on a ring of targets: the verdict equals "all cells valid".
  for (int n = 0; n < 72; ++n)
  {
    const double angle = 2.0 * std::acos(-1.0) * n / 72.0;
    for (const double radius : { 0.3, 0.9, 1.1, 1.6 })
    {
      std::vector<Vector2> positions = patch.Geometry.Positions;
      positions[centre] = from + radius * Vector2(std::cos(angle), std::sin(angle));
      const bool valid = CountInvertedCells(positions, patch.Geometry.Quads) == 0;
      EXPECT_EQ(KeepsQuadsAcceptable(springs, from, positions[centre], off), valid)
        << "target " << positions[centre].transpose();
    }
  }
}

TEST(VertexSolver, KeepsQuadsAcceptableDistortionGuard)
{
  // As VertexSolver.h states it: a move is refused when a quad at the vertex loses a valid
  // corner or ends above max(the worst of the vertex's quads before the move, bound). Checked
  // against the reference D_Oddy of the four cells of a 2 x 2 patch.
  const std::uint64_t seed = TestSeed(605);
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Patch patch = MakePatch(2, 2, 1.0);
  const Index centre = GridIndex(2, 1, 1);
  int refused = 0, allowed = 0;
  for (int sample = 0; sample < 2000; ++sample)
  {
    SCOPED_TRACE(CaseLabel(seed, sample));
    std::vector<Vector2> before = patch.Geometry.Positions;
    before[centre] += 0.4 * Vector2(unit(random), unit(random));
    std::vector<Vector2> after = before;
    after[centre] += 0.4 * Vector2(unit(random), unit(random));
    const double bound = 0.2 + 1.0 * (unit(random) + 1.0) / 2.0;
    const VertexSprings springs = Gather(patch, before, SpringParameters{}, centre);
    double worstBefore = 0.0;
    for (const Quad& q : patch.Geometry.Quads)
    {
      worstBefore = std::max(worstBefore, ReferenceQuadOddy(CornersOf(before, q)));
    }
    const double limit = std::max(worstBefore, bound);
    bool acceptable = CountInvertedCells(after, patch.Geometry.Quads) == 0;
    bool closeCall = false;
    for (const Quad& q : patch.Geometry.Quads)
    {
      const double d1 = ReferenceQuadOddy(CornersOf(after, q));
      closeCall = closeCall || std::abs(d1 - limit) < 1e-9 * (1.0 + limit);
      acceptable = acceptable && !(d1 > limit);
    }
    if (closeCall)
    {
      continue;
    }
    EXPECT_EQ(KeepsQuadsAcceptable(springs, before[centre], after[centre], bound), acceptable)
      << "from " << before[centre].transpose() << " to " << after[centre].transpose()
      << " bound " << bound << " worst before " << worstBefore;
    (acceptable ? allowed : refused) += 1;
  }
  EXPECT_GT(refused, 100);
  EXPECT_GT(allowed, 100);
  // QuadDistortionWithVertexAt is the quad's D_Oddy with P moved.
  const VertexSprings springs = Gather(patch, patch.Geometry.Positions, SpringParameters{}, centre);
  for (const DiagonalSpringInput& quad : springs.Diagonals)
  {
    const Vector2 p = quad.P + Vector2(0.1, -0.05);
    EXPECT_NEAR(QuadDistortionWithVertexAt(quad, p), ReferenceQuadOddy({ p, quad.J, quad.Pi, quad.K }),
      1e-12);
  }
}

TEST(VertexSolver, SolveNeverInvertsACell)
{
  // A strong pull: the left neighbour wants a side 10x too long, pushing the centre towards
  // the right neighbour. Repeated solves must keep every cell valid.
  const double h = 1.0;
  Patch patch = MakePatch(2, 2, h);
  const Index centre = GridIndex(2, 1, 1);
  patch.Geometry.Size[GridIndex(2, 0, 1)] = 20.0 * h;
  std::vector<Vector2> positions = patch.Geometry.Positions;
  for (int n = 0; n < 30; ++n)
  {
    const VertexSolution solution =
      SolveVertex(Gather(patch, positions, SpringParameters{}, centre), SpringParameters{},
        NewtonSettings{});
    positions[centre] += solution.Displacement;
    ASSERT_EQ(CountInvertedCells(positions, patch.Geometry.Quads), 0)
      << "solve " << n << " moved the centre to " << positions[centre].transpose();
  }
  EXPECT_GT(positions[centre].x(), 1.0 * h); // it did move right
}

TEST(VertexSolver, InfeasibleIdealDiagonalAimsAtTheSquareOfTheDesiredSize)
{
  // Pull the patch corner (2, 2) inside the centre's cell (1, 1) so that the cell's corner at
  // Pi is reflex: no slide of P along the diagonal makes that quad valid. The documented
  // fallback is the diagonal of a square of the desired size, sqrt(2) mean(desired sides).
  const double h = 1.0;
  Patch patch = MakePatch(2, 2, h);
  for (std::size_t v = 0; v < patch.Geometry.Size.size(); ++v)
  {
    patch.Geometry.Size[v] = 1.0 + 0.1 * v;
  }
  const Index centre = GridIndex(2, 1, 1);
  const Index corner = GridIndex(2, 2, 2);
  std::vector<Vector2> positions = patch.Geometry.Positions;
  positions[corner] = Vector2(1.3, 1.3);
  const VertexSprings springs = Gather(patch, positions, SpringParameters{}, centre);
  int found = 0;
  for (const DiagonalSpringInput& d : springs.Diagonals)
  {
    if (d.Pi != positions[corner])
    {
      continue;
    }
    ++found;
    ASSERT_LT(CrossReference(d.K - d.Pi, d.J - d.Pi), 0.0);
    const Quad& cell = patch.Geometry.Quads[1 + 2 * 1];
    double desired = 0.0;
    for (int i = 0; i < 4; ++i)
    {
      desired += 0.5 * (patch.Geometry.Size[cell[i]] + patch.Geometry.Size[cell[(i + 1) % 4]]);
    }
    EXPECT_NEAR(d.RestLength, std::sqrt(2.0) * desired / 4.0, 1e-14);
    EXPECT_NEAR((d.OptimalPosition - d.Pi).norm(), d.RestLength, 1e-14);
    EXPECT_NEAR(CrossReference(d.OptimalPosition - d.Pi, d.P - d.Pi), 0.0, 1e-14); // on the diagonal
    EXPECT_GT((d.OptimalPosition - d.Pi).dot(d.P - d.Pi), 0.0);
    EXPECT_EQ(d.OptimalDistortion, 0.0);
  }
  EXPECT_EQ(found, 1);
}

namespace
{
// Repeated solves of the centre of a 2 x 2-cell patch (displaced off both axes, so no spring
// direction has a zero component: inf * 0 would make the force NaN and hide an overflow):
// every solve finite, no cell inverted. Returns the centre's final position.
Vector2 SolveCentreRepeatedly(const Patch& patch, const SpringParameters& parameters,
  const Vector2& displacement, int solves)
{
  const Index centre = GridIndex(2, 1, 1);
  std::vector<Vector2> positions = patch.Geometry.Positions;
  positions[centre] += displacement;
  for (int n = 0; n < solves; ++n)
  {
    const VertexSolution solution =
      SolveVertex(Gather(patch, positions, parameters, centre), parameters, NewtonSettings{});
    EXPECT_TRUE(solution.Displacement.allFinite() && std::isfinite(solution.Residual))
      << "solve " << n << ": displacement " << solution.Displacement.transpose()
      << ", residual " << solution.Residual;
    if (!solution.Displacement.allFinite())
    {
      break;
    }
    positions[centre] += solution.Displacement;
    EXPECT_EQ(CountInvertedCells(positions, patch.Geometry.Quads), 0) << "solve " << n;
  }
  return positions[centre];
}

SpringParameters StiffnessParameters(double c, double d)
{
  SpringParameters parameters;
  parameters.SideStiffnessC = c;
  parameters.SideStiffnessD = d;
  return parameters;
}

std::string StiffnessLabel(double c, double d)
{
  std::ostringstream label;
  label << "c=" << c << " d=" << d;
  return label.str();
}
} // namespace

TEST(VertexSolver, OverflowingSideStiffnessStillFindsTheCentre)
{
  // Eq. (8) E = 1 + exp(c (|1 - L/l| - d)) overflows a double once its exponent passes ~709
  // (here through d, or through c times a strain of 0.2): f_P and its Jacobian become inf or
  // NaN, yet e^-k f_P has the same zero and the same Newton steps. The displaced centre of a
  // uniform grid has the grid centre as its equilibrium (by symmetry, for every c and d), and
  // must get there. (c = 1000 stays below the overflow but above the scaling threshold.)
  const double h = 1.0;
  const Patch patch = MakePatch(2, 2, h);
  const Vector2 grid = patch.Geometry.Positions[GridIndex(2, 1, 1)];
  for (const auto& [c, d] : std::vector<std::pair<double, double>>{
         { 1.0, -1e3 }, { 20.0, -50.0 }, { 5e3, 0.0 }, { 1e3, 0.0 }, { 100.0, 10.0 } })
  {
    SCOPED_TRACE(StiffnessLabel(c, d));
    const Vector2 end = SolveCentreRepeatedly(patch, StiffnessParameters(c, d), Vector2(0.2, 0.13) * h, 100);
    EXPECT_LE((end - grid).norm(), 1e-6 * h) << "the centre stopped at " << end.transpose();
  }
}

TEST(VertexSolver, OneOverflowingSideStiffnessStillPushesTheVertex)
{
  // The left neighbour wants a side 10x too long, so that side alone has an exponent
  // c (|1 - L/l| - d) far beyond 709 while the other three stay moderate: f_P is +-inf in
  // both components (no NaN) and its Jacobian not finite (the unscaled solve read an
  // uninitialised step there). The compressed side dominates every other spring, so the
  // centre must move right, away from it.
  const double h = 1.0;
  Patch patch = MakePatch(2, 2, h);
  patch.Geometry.Size[GridIndex(2, 0, 1)] = 20.0 * h;
  for (const double c : { 100.0, 300.0 })
  {
    SCOPED_TRACE(StiffnessLabel(c, 0.0));
    const Vector2 end = SolveCentreRepeatedly(patch, StiffnessParameters(c, 0.0), Vector2(0.1, 0.07) * h, 30);
    EXPECT_GT(end.x(), 1.3 * h) << "the centre stopped at " << end.transpose();
  }
}

TEST(VertexSolver, SideStiffnessBeyondNewtonsReachStaysFinite)
{
  // For c far beyond the filter's range, f_P grows like e^(c strain), whose Newton steps are
  // about 1/c of a strain: the solve crawls (section "Side stiffness" of ROBUSTNESS.md). It
  // must still be finite, keep every cell valid and never move the centre away from its
  // equilibrium; with c = 1e300 the exponents are ~1e299 and the Jacobian's determinant
  // overflows even after the scaling.
  const double h = 1.0;
  const Patch patch = MakePatch(2, 2, h);
  const Vector2 grid = patch.Geometry.Positions[GridIndex(2, 1, 1)];
  const Vector2 displacement = Vector2(0.2, 0.13) * h;
  for (const auto& [c, d] : std::vector<std::pair<double, double>>{
         { 1e4, 0.0 }, { 1e8, 0.0 }, { 1e300, 0.0 }, { 1e3, -1e5 } })
  {
    SCOPED_TRACE(StiffnessLabel(c, d));
    const Vector2 end = SolveCentreRepeatedly(patch, StiffnessParameters(c, d), displacement, 20);
    EXPECT_LE((end - grid).norm(), displacement.norm()) << "moved away to " << end.transpose();
  }
}
