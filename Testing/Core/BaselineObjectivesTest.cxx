// The baselines' per-vertex objectives (LaplacianSmoothing, GiulianiSmoothing,
// SarrateHuertaSmoothing, ProductSmoothing) and their shared minimiser (VertexStar):
// closed-form values, gradients against central finite differences, each method's defining
// property, and the minimiser against a brute-force scan.
#include "Baselines/CornerTriangles.h"
#include "Baselines/GiulianiSmoothing.h"
#include "Baselines/LaplacianSmoothing.h"
#include "Baselines/ProductSmoothing.h"
#include "Baselines/SarrateHuertaSmoothing.h"
#include "Baselines/VertexStar.h"

#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace ElasticQuad;
using namespace ElasticQuadTest;

namespace
{
struct NamedObjective
{
  const char* Name;
  VertexObjective Function;
};

const NamedObjective Objectives[] = { { "laplacian", LaplacianObjective },
  { "giuliani distortion", GiulianiDistortion }, { "giuliani squeeze", GiulianiSqueeze },
  { "sarrate-huerta squeeze", SarrateHuertaSqueeze }, { "product", ProductObjective } };

// The star of vertex v of a mesh.
VertexSprings StarOf(const PlanarMesh& geometry, Index v)
{
  const QuadMesh mesh = BuildMeshOrFail(geometry);
  VertexSprings star;
  GatherVertexStar(mesh, geometry.Positions, geometry.Size, v, star);
  return star;
}

// A 2 x 2 block of rectangles with x-lines at xs and y-lines at ys; the centre vertex is 4.
PlanarMesh RectangleBlock(const std::array<double, 3>& xs, const std::array<double, 3>& ys)
{
  PlanarMesh block = UniformGrid(2, 2, 1.0);
  for (int j = 0; j <= 2; ++j)
  {
    for (int i = 0; i <= 2; ++i)
    {
      block.Positions[GridIndex(2, i, j)] = Vector2(xs[i], ys[j]);
    }
  }
  return block;
}

// Interior vertices of a perturbed graded unstructured mesh: stars of valence 3, 4 and 6.
std::vector<Index> SampleInteriorVertices(const PlanarMesh& geometry, int count, std::uint64_t seed)
{
  const QuadMesh mesh = BuildMeshOrFail(geometry);
  std::vector<Index> interior;
  for (Index v = 0; v < mesh.NumberOfPoints; ++v)
  {
    if (!mesh.OnBoundary[v])
    {
      interior.push_back(v);
    }
  }
  std::mt19937_64 random(seed);
  std::shuffle(interior.begin(), interior.end(), random);
  interior.resize(std::min<std::size_t>(interior.size(), count));
  return interior;
}

const PlanarMesh& Graded()
{
  static const PlanarMesh mesh = GradedUnstructuredMesh(4, 0.2, 711);
  return mesh;
}
} // namespace

TEST(BaselineObjectives, UniformGridCentreIsTheMinimumWithClosedFormValues)
{
  const double h = 0.7;
  const PlanarMesh grid = UniformGrid(2, 2, h, Vector2(3, -1));
  const VertexSprings star = StarOf(grid, GridIndex(2, 1, 1));
  const Vector2 centre = star.Position;
  // Four squares of the desired size: 16 right isosceles corners (Q = 1) whose areas c are
  // all h^2 (Giuliani's squeeze sum (c / h^2)^2 = 16, Sarrate-Huerta's sum (c / cbar_e)^2 =
  // 16); each element's product 1 x 1; the Laplacian's (1/2) sum |p - N|^2 / h^2 = 4 / 2.
  EXPECT_NEAR(GiulianiDistortion(star, centre).Value, 16.0, 1e-12);
  EXPECT_NEAR(GiulianiSqueeze(star, centre).Value, 16.0, 1e-12);
  EXPECT_NEAR(SarrateHuertaSqueeze(star, centre).Value, 16.0, 1e-12);
  EXPECT_NEAR(ProductObjective(star, centre).Value, 4.0, 1e-12);
  EXPECT_NEAR(LaplacianObjective(star, centre).Value, 2.0, 1e-12);
  for (const NamedObjective& objective : Objectives)
  {
    SCOPED_TRACE(objective.Name);
    EXPECT_LT(objective.Function(star, centre).Gradient.norm() * h, 1e-12);
    // Every nearby point scores higher: a strict minimum.
    for (int k = 0; k < 8; ++k)
    {
      const double angle = k * M_PI / 4.0 + 0.1;
      const Vector2 offset = 0.05 * h * Vector2(std::cos(angle), std::sin(angle));
      EXPECT_GT(objective.Function(star, centre + offset).Value,
        objective.Function(star, centre).Value);
    }
  }
}

TEST(BaselineObjectives, CornerShapeMatchesTheOddyCornerValue)
{
  // Q of CornerTriangles against Verdict's form of the Oddy corner value, D = 2 (Q^2 - 1).
  std::mt19937_64 random(TestSeed(17));
  for (int sample = 0; sample < 50; ++sample)
  {
    const std::array<Vector2, 4> q = RandomConvexQuad(random);
    DiagonalSpringInput quad;
    quad.J = q[1];
    quad.Pi = q[2];
    quad.K = q[3];
    const std::array<CornerTriangle, 4> corners = QuadCornerTriangles(quad, q[0]);
    for (int i = 0; i < 4; ++i)
    {
      const Vector2 a = q[(i + 1) % 4] - q[i];
      const Vector2 b = q[(i + 3) % 4] - q[i];
      const double Q = corners[i].Shape;
      EXPECT_NEAR(2.0 * (Q * Q - 1.0), VerdictCornerOddy(a, b), 1e-9 * (1.0 + VerdictCornerOddy(a, b)));
      EXPECT_NEAR(corners[i].Area, CrossReference(a, b), 1e-12 * a.norm() * b.norm());
    }
    // The corner at Pi does not move with P.
    EXPECT_EQ(corners[2].AreaGradient, Vector2::Zero());
    EXPECT_EQ(corners[2].ShapeGradient, Vector2::Zero());
  }
}

TEST(BaselineObjectives, GradientsMatchCentralDifferences)
{
  const PlanarMesh& graded = Graded();
  const std::uint64_t seed = TestSeed(23);
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> offset(-0.1, 0.1);
  for (const Index v : SampleInteriorVertices(graded, 25, seed))
  {
    const VertexSprings star = StarOf(graded, v);
    const Vector2 p = star.Position + star.Size * Vector2(offset(random), offset(random));
    ASSERT_TRUE(StarIsValidAt(star, p));
    const double h = 1e-6 * star.Size;
    for (const NamedObjective& objective : Objectives)
    {
      SCOPED_TRACE(std::string(objective.Name) + " vertex " + std::to_string(v));
      const ObjectiveValue value = objective.Function(star, p);
      Vector2 differenced;
      for (int k = 0; k < 2; ++k)
      {
        const Vector2 e = Vector2::Unit(k) * h;
        differenced[k] =
          (objective.Function(star, p + e).Value - objective.Function(star, p - e).Value) / (2 * h);
      }
      EXPECT_NEAR(value.Gradient.x(), differenced.x(), 1e-6 * (1.0 + differenced.norm()));
      EXPECT_NEAR(value.Gradient.y(), differenced.y(), 1e-6 * (1.0 + differenced.norm()));
    }
  }
}

TEST(BaselineObjectives, ObjectivesAreInfiniteOnceACornerInverts)
{
  const PlanarMesh grid = UniformGrid(2, 2, 1.0);
  const VertexSprings star = StarOf(grid, GridIndex(2, 1, 1));
  // Past the neighbour at (2, 1): the quads on the left get a reflex corner.
  const Vector2 outside(2.2, 1.0);
  ASSERT_FALSE(StarIsValidAt(star, outside));
  for (const VertexObjective objective : { GiulianiDistortion, ProductObjective })
  {
    EXPECT_EQ(objective(star, outside).Value, std::numeric_limits<double>::infinity());
  }
}

TEST(BaselineObjectives, LaplacianTargetIsTheNeighbourMean)
{
  PlanarMesh grid = UniformGrid(2, 2, 1.0);
  PerturbGridInterior(grid, 2, 2, 1.0, 0.3, 5);
  const VertexSprings star = StarOf(grid, GridIndex(2, 1, 1));
  // The side neighbours of the centre of a 2 x 2 block are the edge midpoints (i +- 1, j),
  // (i, j +- 1), which the perturbation (interior only) does not move.
  const Vector2 mean = 0.25 * (grid.Positions[GridIndex(2, 0, 1)] + grid.Positions[GridIndex(2, 2, 1)] +
                                grid.Positions[GridIndex(2, 1, 0)] + grid.Positions[GridIndex(2, 1, 2)]);
  EXPECT_NEAR((LaplacianTarget(star) - mean).norm(), 0.0, 1e-15);
  EXPECT_LT(LaplacianObjective(star, mean).Gradient.norm(), 1e-14);
}

TEST(BaselineObjectives, SarrateHuertaRespectsElementSizesWhereGiulianiEqualisesThem)
{
  // Rectangles of widths 1 (left) and 2 (right), height 1, sizes 1: every corner triangle of
  // a rectangle has the rectangle's area as c.
  const PlanarMesh block = RectangleBlock({ 0.0, 1.0, 3.0 }, { 0.0, 1.0, 2.0 });
  const VertexSprings star = StarOf(block, GridIndex(2, 1, 1));
  // Giuliani: 8 triangles with c = 1 and 8 with c = 2: 8 + 32. Sarrate-Huerta: each
  // triangle's c^2 over its own element's mean c, 4 x (1 + 2 + 1 + 2).
  EXPECT_NEAR(GiulianiSqueeze(star, star.Position).Value, 40.0, 1e-12);
  EXPECT_NEAR(SarrateHuertaSqueeze(star, star.Position).Value, 24.0, 1e-12);
  // The distortion term: 8 corners of unit squares (Q = 1), 8 of 2 x 1 rectangles
  // (Q = (4 + 1) / (2 x 2)).
  EXPECT_NEAR(GiulianiDistortion(star, star.Position).Value, 8.0 + 8.0 * 1.25, 1e-12);
  // Giuliani's squeeze moves the vertex into the larger elements (equalising areas);
  // Sarrate-Huerta's leaves a star of rectangles of any sizes where it is.
  const Vector2 giuliani = QuadraticMinimiser(star, GiulianiSqueeze);
  const Vector2 sarrateHuerta = QuadraticMinimiser(star, SarrateHuertaSqueeze);
  EXPECT_GT(giuliani.x(), 1.01);
  EXPECT_NEAR(giuliani.y(), 1.0, 1e-9);
  EXPECT_LT((sarrateHuerta - star.Position).norm(), 1e-9);
  EXPECT_LT(SarrateHuertaSqueeze(star, star.Position).Gradient.norm(), 1e-12);
}

TEST(BaselineObjectives, SarrateHuertaSqueezeIsStationaryOnAnyStarOfParallelograms)
{
  // A sheared, stretched 2 x 2 block with uneven spacing: all cells are parallelograms.
  PlanarMesh block = RectangleBlock({ 0.0, 0.7, 2.0 }, { 0.0, 1.5, 2.0 });
  const Matrix2 shear = (Matrix2() << 1.3, 0.4, -0.2, 0.9).finished();
  for (Vector2& p : block.Positions)
  {
    p = shear * p;
  }
  const VertexSprings star = StarOf(block, GridIndex(2, 1, 1));
  EXPECT_LT(SarrateHuertaSqueeze(star, star.Position).Gradient.norm(), 1e-12);
  EXPECT_GT(GiulianiSqueeze(star, star.Position).Gradient.norm(), 0.1);
}

TEST(BaselineObjectives, ProductOfElementClosedForms)
{
  // A square of side s with desired side L: shape 1, sigma = s^2 / L^2.
  DiagonalSpringInput square;
  square.J = Vector2(2, 0);
  square.Pi = Vector2(2, 2);
  square.K = Vector2(0, 2);
  const ElementProduct same = ProductOfElement(square, 2.0, Vector2::Zero());
  EXPECT_NEAR(same.Shape.Value, 1.0, 1e-14);
  EXPECT_NEAR(same.Size.Value, 1.0, 1e-14);
  const ElementProduct halfSize = ProductOfElement(square, 1.0, Vector2::Zero());
  EXPECT_NEAR(halfSize.Size.Value, 0.5 * (4.0 + 0.25), 1e-14);
  EXPECT_NEAR(halfSize.Product.Value, 2.125, 1e-14);
  // An r:1 rectangle of the desired area: every corner D = (r^2 - 1)^2 / (2 r^2), size 1.
  const double r = 3.0;
  DiagonalSpringInput rectangle;
  rectangle.J = Vector2(r, 0);
  rectangle.Pi = Vector2(r, 1);
  rectangle.K = Vector2(0, 1);
  const ElementProduct stretched = ProductOfElement(rectangle, std::sqrt(r), Vector2::Zero());
  EXPECT_NEAR(stretched.Shape.Value, 1.0 + (r * r - 1) * (r * r - 1) / (2 * r * r), 1e-12);
  EXPECT_NEAR(stretched.Size.Value, 1.0, 1e-14);
}

TEST(BaselineObjectives, ProductMovesTowardsTheDesiredSize)
{
  // Four unit squares; the desired size is larger on the right (sizes 1 on the left
  // column, 2 on the right): the vertex moves left to give the right-hand elements more
  // area. Giuliani, which does not read sizes, stays.
  PlanarMesh block = UniformGrid(2, 2, 1.0);
  for (int j = 0; j <= 2; ++j)
  {
    block.Size[GridIndex(2, 2, j)] = 2.0;
  }
  const QuadMesh mesh = BuildMeshOrFail(block);
  VertexSprings star;
  GatherVertexStar(mesh, block.Positions, block.Size, GridIndex(2, 1, 1), star);
  NewtonSettings settings;
  settings.DistortionBound = std::numeric_limits<double>::infinity();
  EXPECT_LT(MinimizeVertexObjective(star, ProductObjective, settings).Displacement.x(), -1e-3);
  EXPECT_LT(GiulianiStep(star, settings).Displacement.norm(), 1e-9);
}

TEST(BaselineObjectives, MinimisersFindTheBruteForceScanMinimum)
{
  const PlanarMesh& graded = Graded();
  const std::uint64_t seed = TestSeed(29);
  NewtonSettings settings;
  settings.MaximumIterations = 200;
  settings.StepTolerance = 1e-12;
  settings.DistortionBound = std::numeric_limits<double>::infinity();
  using Minimiser = Vector2 (*)(const VertexSprings&, const NewtonSettings&);
  struct Case
  {
    VertexObjective Objective;
    Minimiser Find;
    const char* Name;
  };
  const Case cases[] = {
    { LaplacianObjective, [](const VertexSprings& star, const NewtonSettings&) { return LaplacianTarget(star); },
      "laplacian target" },
    { GiulianiDistortion, GiulianiDistortionMinimiser, "giuliani distortion" },
    { GiulianiSqueeze, [](const VertexSprings& star, const NewtonSettings&) { return QuadraticMinimiser(star, GiulianiSqueeze); },
      "giuliani squeeze" },
    { SarrateHuertaSqueeze, [](const VertexSprings& star, const NewtonSettings&) { return QuadraticMinimiser(star, SarrateHuertaSqueeze); },
      "sarrate-huerta squeeze" },
    { ProductObjective, [](const VertexSprings& star, const NewtonSettings& s) -> Vector2 {
        return star.Position + MinimizeVertexObjective(star, ProductObjective, s).Displacement; },
      "product" },
  };
  for (const Index v : SampleInteriorVertices(graded, 6, seed))
  {
    const VertexSprings star = StarOf(graded, v);
    for (const Case& c : cases)
    {
      SCOPED_TRACE(std::string(c.Name) + " " + CaseLabel(seed, int(v)));
      // Scan a box of +-0.6 sizes on a 241 x 241 grid, then twice +-2 cells of the previous
      // grid around its best point.
      Vector2 best = star.Position;
      double bestValue = c.Objective(star, best).Value;
      double half = 0.6 * star.Size;
      for (int level = 0; level < 3; ++level)
      {
        const Vector2 centre = best;
        for (int i = -120; i <= 120; ++i)
        {
          for (int j = -120; j <= 120; ++j)
          {
            const Vector2 p = centre + half / 120.0 * Vector2(i, j);
            const double value = c.Objective(star, p).Value;
            if (value < bestValue)
            {
              bestValue = value;
              best = p;
            }
          }
        }
        half *= 2.0 / 120.0;
      }
      const Vector2 found = c.Find(star, settings);
      EXPECT_LE(c.Objective(star, found).Value, bestValue + 1e-9 * std::abs(bestValue));
      EXPECT_LT((found - best).norm(), 1e-3 * star.Size);
    }
  }
}

TEST(BaselineObjectives, GuardedMoveStopsShortOfAnInvertingTarget)
{
  const PlanarMesh grid = UniformGrid(2, 2, 1.0);
  const VertexSprings star = StarOf(grid, GridIndex(2, 1, 1));
  NewtonSettings settings;
  settings.DistortionBound = std::numeric_limits<double>::infinity();
  // Straight at the neighbour (2, 1) and beyond: the corner of the quads to the right flips
  // at x = 2, so the guard halves the move until the vertex stays short of it.
  const VertexSolution solution = GuardedMoveTowards(star, Vector2(3.5, 1.0), settings);
  EXPECT_NEAR(solution.Displacement.x(), 0.625, 1e-15); // 2.5 / 4
  EXPECT_EQ(solution.Displacement.y(), 0.0);
  EXPECT_TRUE(StarIsValidAt(star, star.Position + solution.Displacement));
}
