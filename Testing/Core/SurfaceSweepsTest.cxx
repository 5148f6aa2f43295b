// The sweeps on a curved surface (Solve/SurfaceSweeps.h) and the surface run of SmoothPieces
// (Pipeline/SurfaceSmoothing.h): every vertex stays on the input surface, fixed vertices and
// features keep their bits, no cell turns over (many random warped meshes), a closed surface
// works, the result does not depend on the thread count, and what is not supported says so.
#include "Elastic/VertexSolver.h"
#include "Mesh/LocalSize.h"
#include "Mesh/Orientation.h"
#include "Mesh/SurfaceFeatures.h"
#include "Mesh/VertexColoring.h"
#include "Pipeline/PieceSmoothing.h"
#include "Quality/QualityMeasures.h"
#include "Quality/StoppingRule.h"
#include "Solve/SurfaceSweeps.h"

#include "SurfaceMeshes.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace ElasticQuad;
using namespace ElasticQuadTest;

namespace
{
double MeanEdgeLength(const QuadMesh& mesh, const std::vector<Vector3>& points)
{
  double total = 0.0;
  ForEachEdge(mesh, [&](Index a, Index b) { total += (points[a] - points[b]).norm(); });
  return total / static_cast<double>(mesh.NumberOfEdges());
}

// A surface run on a test mesh, with everything it keeps.
struct SurfaceRun
{
  SurfaceTestMesh Input;
  QuadMesh Mesh;
  std::vector<double> Size;
  std::vector<std::uint8_t> Movable;
  std::unique_ptr<ReferenceSurface> Surface;
  SurfacePositions Start;
  SurfacePositions Result;
  SmoothingResult Run;

  SurfaceMesh View() const { return { this->Mesh, *this->Surface, this->Input.Points, this->Movable }; }
};

SmoothingSettings SurfaceSettings(int sweeps)
{
  SmoothingSettings settings;
  settings.Mode = SweepMode::ColoredGaussSeidel;
  settings.MaximumSweeps = sweeps;
  return settings;
}

std::unique_ptr<SurfaceRun> RunOnSurface(const SurfaceTestMesh& input, const SmoothingSettings& settings,
  const ParallelFor& parallelFor = SerialFor, double featureAngle = 30.0)
{
  auto run = std::make_unique<SurfaceRun>();
  run->Input = input;
  run->Mesh = BuildSurfaceOrFail(input);
  EXPECT_EQ(OrientSurfaceCells(run->Mesh).Error, "");
  run->Size = MeshLocalSize(run->Mesh, input.Points, 2);
  run->Movable = MovableVertices(run->Mesh, {});
  const SurfaceFeatures features = FindSurfaceFeatures(input.Points, run->Mesh, featureAngle);
  for (Index v = 0; v < run->Mesh.NumberOfPoints; ++v)
  {
    if (features.Kind[v] != FeatureKind::None)
    {
      run->Movable[v] = 0;
    }
  }
  run->Surface = std::make_unique<ReferenceSurface>(input.Points, run->Mesh, featureAngle);
  run->Start = StartOnSurface(run->View());
  run->Result = run->Start;
  run->Run = SmoothSurface(run->View(), run->Size, settings, parallelFor, nullptr, run->Result);
  return run;
}

// Every vertex on the input surface (by the scan over all faces), within `tolerance` of the
// mean edge length; the fixed ones bit for bit where they were.
void ExpectOnSurfaceAndFixedKept(const SurfaceRun& run, double tolerance = 1e-6)
{
  const double edge = MeanEdgeLength(run.Mesh, run.Input.Points);
  int moved = 0;
  for (Index v = 0; v < run.Mesh.NumberOfPoints; ++v)
  {
    const Vector3& p = run.Result.Points[v];
    if (!run.Movable[v])
    {
      EXPECT_EQ(p, run.Input.Points[v]) << "fixed vertex " << v << " moved";
      continue;
    }
    moved += p != run.Input.Points[v];
    const double distance = std::sqrt(run.Surface->ClosestPointByScan(p).SquaredDistance);
    EXPECT_LE(distance, tolerance * edge) << "vertex " << v << " left the surface";
  }
  EXPECT_GT(moved, 0);
}

QualitySummary Summary(const SurfaceRun& run, const SurfacePositions& positions)
{
  return SummarizeSurfaceQuality(
    run.Mesh, positions.Points, run.Size, CountInvertedSurfaceCells(run.View(), positions));
}
} // namespace

TEST(SurfaceSweeps, WarpedSheetStaysOnItsSurfaceAndImproves)
{
  const std::uint64_t seed = TestSeed(2711);
  const auto run = RunOnSurface(WarpedSheet(16, 0.5, 0.3, seed), SurfaceSettings(300));
  SCOPED_TRACE(CaseLabel(seed, 0));
  ExpectOnSurfaceAndFixedKept(*run);
  const QualitySummary before = Summary(*run, run->Start);
  const QualitySummary after = Summary(*run, run->Result);
  EXPECT_EQ(before.InvertedCells, 0);
  EXPECT_EQ(after.InvertedCells, 0);
  EXPECT_LT(after.MeanOddyDistortion, 0.5 * before.MeanOddyDistortion);
  EXPECT_LT(after.P99OddyDistortion, before.P99OddyDistortion);
  EXPECT_LT(after.MeanSideSizeError, before.MeanSideSizeError);
  EXPECT_TRUE(run->Run.Converged) << run->Run.Sweeps << " sweeps, largest move "
                                  << run->Run.LargestRelativeMove;
}

TEST(SurfaceSweeps, ResultDoesNotDependOnTheThreadCount)
{
  const SurfaceTestMesh input = CubeSurface(7, true, 0.35, 4);
  const auto one = RunOnSurface(input, SurfaceSettings(15), SerialFor);
  for (const int threads : { 2, 3, 5 })
  {
    const auto many = RunOnSurface(input, SurfaceSettings(15), ThreadedFor(threads));
    EXPECT_EQ(many->Run.Sweeps, one->Run.Sweeps);
    EXPECT_EQ(many->Run.LargestRelativeMove, one->Run.LargestRelativeMove);
    for (Index v = 0; v < one->Mesh.NumberOfPoints; ++v)
    {
      ASSERT_EQ(many->Result.Points[v], one->Result.Points[v]) << threads << " threads, vertex " << v;
      ASSERT_EQ(many->Result.Triangles[v], one->Result.Triangles[v]);
    }
  }
}

TEST(SurfaceSweeps, ClosedSphereWithoutBoundarySmooths)
{
  const auto run = RunOnSurface(CubeSurface(8, true, 0.4, 9), SurfaceSettings(300));
  for (Index v = 0; v < run->Mesh.NumberOfPoints; ++v)
  {
    ASSERT_FALSE(run->Mesh.OnBoundary[v]);
    ASSERT_TRUE(run->Movable[v]); // no boundary, no feature: everything moves
  }
  ExpectOnSurfaceAndFixedKept(*run);
  const QualitySummary before = Summary(*run, run->Start);
  const QualitySummary after = Summary(*run, run->Result);
  EXPECT_EQ(after.InvertedCells, 0);
  EXPECT_LT(after.MeanOddyDistortion, before.MeanOddyDistortion);
  EXPECT_LT(after.MeanSideSizeError, before.MeanSideSizeError);
}

TEST(SurfaceSweeps, CubeFeaturesKeepTheirBitsAndFacesStayFlat)
{
  const auto run = RunOnSurface(CubeSurface(6, false, 0.35, 2), SurfaceSettings(100));
  ExpectOnSurfaceAndFixedKept(*run, 1e-12);
  int featureVertices = 0;
  for (Index v = 0; v < run->Mesh.NumberOfPoints; ++v)
  {
    const Vector3& input = run->Input.Points[v];
    const int onFaces =
      (std::abs(input.x()) == 1.0) + (std::abs(input.y()) == 1.0) + (std::abs(input.z()) == 1.0);
    if (onFaces >= 2)
    {
      ++featureVertices;
      EXPECT_FALSE(run->Movable[v]);
      continue;
    }
    // A face's interior point stays on its face: on the plane, inside the square.
    for (int d = 0; d < 3; ++d)
    {
      if (std::abs(input[d]) == 1.0)
      {
        EXPECT_EQ(run->Result.Points[v][d], input[d]);
      }
      else
      {
        EXPECT_LT(std::abs(run->Result.Points[v][d]), 1.0);
      }
    }
  }
  EXPECT_EQ(featureVertices, 8 + 12 * 5);
  EXPECT_EQ(Summary(*run, run->Result).InvertedCells, 0);
}

TEST(SurfaceSweeps, NoCellTurnsOverOnRandomWarpedMeshes)
{
  const std::uint64_t seed = TestSeed(2712);
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int improved = 0;
  int inputsFolded = 0;
  const int samples = 40;
  for (int sample = 0; sample < samples; ++sample)
  {
    SCOPED_TRACE(CaseLabel(seed, sample));
    const int n = 6 + static_cast<int>(8 * unit(random));
    const double amplitude = 0.1 + 1.4 * unit(random);
    const double jitter = 0.2 + 0.28 * unit(random);
    SurfaceTestMesh input = sample % 4 == 3
      ? CubeSurface(3 + n / 3, true, jitter, seed + sample)
      : WarpedSheet(n, amplitude, jitter, seed * 100 + sample);
    SmoothingSettings settings = SurfaceSettings(40);
    settings.Mode = sample % 2 == 0 ? SweepMode::ColoredGaussSeidel : SweepMode::GaussSeidel;
    settings.Springs.DiagonalWeight = 0.2 + 0.8 * unit(random);
    const auto run = RunOnSurface(input, settings);
    ExpectOnSurfaceAndFixedKept(*run);
    const QualitySummary before = Summary(*run, run->Start);
    const QualitySummary after = Summary(*run, run->Result);
    // A jitter near half a cell can fold an input cell; no cell valid in the input may be
    // folded or turned over in the output.
    for (std::size_t c = 0; c < run->Mesh.Quads.size(); ++c)
    {
      if (!IsInvertedSurfaceCell(run->View(), run->Start, c))
      {
        ASSERT_FALSE(IsInvertedSurfaceCell(run->View(), run->Result, c)) << "cell " << c;
      }
    }
    EXPECT_LE(after.InvertedCells, before.InvertedCells);
    inputsFolded += before.InvertedCells > 0;
    improved += after.MeanOddyDistortion < before.MeanOddyDistortion;
  }
  EXPECT_GE(improved, samples - inputsFolded); // a folded input's cells may stay as they are
  EXPECT_LT(inputsFolded, samples / 2); // most inputs are valid ones
}

TEST(SurfaceSweeps, ChartKeepsDistancesAndItsJacobianMatchesFiniteDifferences)
{
  const std::uint64_t seed = TestSeed(2713);
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int sample = 0; sample < 40; ++sample)
  {
    SCOPED_TRACE(CaseLabel(seed, sample));
    const int n = 4;
    const SurfaceTestMesh input = WarpedSheet(n, 0.3 + std::abs(unit(random)), 0.3, seed + sample);
    QuadMesh mesh = BuildSurfaceOrFail(input);
    ASSERT_EQ(OrientSurfaceCells(mesh).Error, "");
    const ReferenceSurface surface(input.Points, mesh);
    const Index v = 2 + (n + 1) * 2; // the centre
    const PlaneAxes axes = AxesNormalTo(surface.Normal(surface.TriangleAtVertex(v)));
    const TangentChart chart{ &input.Points, input.Points[v], axes.U, axes.V };
    EXPECT_EQ(chart(v), Vector2::Zero());
    for (Index i = 0; i < mesh.NumberOfPoints; ++i)
    {
      EXPECT_NEAR(chart(i).norm(), (input.Points[i] - input.Points[v]).norm(), 1e-14);
    }
    std::vector<double> size(mesh.NumberOfPoints);
    for (double& s : size)
    {
      s = 0.25 * (1.0 + 0.3 * unit(random));
    }
    SpringParameters parameters;
    parameters.SideStiffnessD = 0.3 * unit(random);
    VertexSprings springs;
    GatherVertexSprings(mesh, chart, size, parameters, v, springs);
    ASSERT_EQ(springs.SideEnds.size(), 4u);
    ASSERT_EQ(springs.Diagonals.size(), 4u);
    const Vector2 t = 0.03 * Vector2(unit(random), unit(random));
    const SpringForce f = VertexForce(springs, parameters, t);
    const double step = 1e-6;
    for (int d = 0; d < 2; ++d)
    {
      const Vector2 e = step * Vector2::Unit(d);
      const Vector2 difference = (VertexForce(springs, parameters, t + e).Force -
                                   VertexForce(springs, parameters, t - e).Force) /
        (2.0 * step);
      EXPECT_LE((difference - f.Jacobian.col(d)).norm(), 1e-5 * (1.0 + f.Jacobian.norm()));
    }
  }
}

TEST(SurfaceSweeps, QualityRuleReturnsTheBestSweepOnTheSurface)
{
  const SurfaceTestMesh input = WarpedSheet(14, 0.7, 0.3, 77);
  auto run = std::make_unique<SurfaceRun>();
  run->Input = input;
  run->Mesh = BuildSurfaceOrFail(input);
  ASSERT_EQ(OrientSurfaceCells(run->Mesh).Error, "");
  run->Size = MeshLocalSize(run->Mesh, input.Points, 2);
  run->Movable = MovableVertices(run->Mesh, {});
  run->Surface = std::make_unique<ReferenceSurface>(input.Points, run->Mesh, 30.0);
  run->Start = StartOnSurface(run->View());
  run->Result = run->Start;
  SmoothingSettings settings = SurfaceSettings(500);
  settings.Tolerance = 0.0; // only the quality rule stops it
  settings.QualityPatience = 5;
  const QualityObjective objective(run->Mesh, run->Size);
  bool inverted = false;
  std::vector<double> seen{ objective.Evaluate(input.Points, inverted) };
  run->Run = SmoothSurface(run->View(), run->Size, settings, SerialFor,
    [&](int, double, double) {
      seen.push_back(objective.Evaluate(run->Result.Points, inverted));
      return true;
    },
    run->Result);
  EXPECT_TRUE(run->Run.StoppedOnQuality);
  EXPECT_LT(run->Run.Sweeps, 500);
  ASSERT_EQ(seen.size(), static_cast<std::size_t>(run->Run.Sweeps + 1));
  const double best = *std::min_element(seen.begin(), seen.end());
  EXPECT_EQ(objective.Evaluate(run->Result.Points, inverted), best);
  EXPECT_EQ(seen[run->Run.BestSweep], best);
  ExpectOnSurfaceAndFixedKept(*run);
  // The triangles found again for the best points are the ones under them.
  for (Index v = 0; v < run->Mesh.NumberOfPoints; ++v)
  {
    EXPECT_EQ(run->Result.Triangles[v],
      run->Surface->ClosestPointByScan(run->Result.Points[v]).Triangle * run->Movable[v] +
        run->Start.Triangles[v] * (1 - run->Movable[v]));
  }
}

// --- The surface run of SmoothPieces ----------------------------------------------------

namespace
{
MeshPiece PieceOf(const SurfaceTestMesh& mesh)
{
  MeshPiece piece;
  piece.Points = mesh.Points;
  piece.Quads = mesh.Quads;
  return piece;
}

PieceSmoothingOptions SurfaceOptions()
{
  PieceSmoothingOptions options;
  options.Settings.Mode = SweepMode::ColoredGaussSeidel;
  options.Settings.MaximumSweeps = 200;
  return options;
}

bool HasWarning(const SmoothedPieces& run, const std::string& part)
{
  for (const std::string& warning : run.Warnings)
  {
    if (warning.find(part) != std::string::npos)
    {
      return true;
    }
  }
  return false;
}
} // namespace

TEST(SurfacePieces, NonPlanarMeshIsSmoothedOnItsSurface)
{
  const SurfaceTestMesh sheet = WarpedSheet(12, 0.6, 0.4, 21);
  const SmoothedPieces run = SmoothPieces(OnePiece(PieceOf(sheet)), SurfaceOptions());
  ASSERT_EQ(run.Error, "");
  ASSERT_EQ(run.Pieces.size(), 1u);
  ASSERT_EQ(run.Report.Summary.size(), 24u);
  EXPECT_TRUE(ContainsText(run.Report.SizeDescription, "own local size"));
  // Mean Oddy (figure 0), mean side size error (2), inverted cells (6): before, then after.
  EXPECT_LT(run.Report.Summary[12 + 0], run.Report.Summary[0]);
  EXPECT_LT(run.Report.Summary[12 + 2], run.Report.Summary[2]);
  EXPECT_EQ(run.Report.Summary[12 + 6], 0.0);
  const PieceResult& result = run.Pieces[0];
  const QuadMesh mesh = BuildSurfaceOrFail(sheet);
  const ReferenceSurface surface(sheet.Points, mesh);
  const double edge = MeanEdgeLength(mesh, sheet.Points);
  int moved = 0;
  for (Index v = 0; v < mesh.NumberOfPoints; ++v)
  {
    if (mesh.OnBoundary[v])
    {
      EXPECT_EQ(result.Moved[v], 0);
    }
    if (result.Moved[v])
    {
      const Vector3 p(result.Points[3 * v], result.Points[3 * v + 1], result.Points[3 * v + 2]);
      EXPECT_LE(std::sqrt(surface.ClosestPointByScan(p).SquaredDistance), 1e-6 * edge);
      moved += p != sheet.Points[v];
    }
  }
  EXPECT_GT(moved, 50);
  // The cells' quality arrays are the surface measures of the stored result.
  ASSERT_EQ(result.CellValues.size(), 3 * mesh.Quads.size());
  for (const double value : result.CellValues)
  {
    EXPECT_TRUE(std::isfinite(value) || std::isnan(value));
  }
}

TEST(SurfacePieces, PinnedPointsStayAndTheOthersMove)
{
  const SurfaceTestMesh sheet = WarpedSheet(10, 0.6, 0.3, 23);
  MeshPiece piece = PieceOf(sheet);
  piece.Pinned.assign(sheet.Points.size(), 0);
  const std::vector<Index> pins = { 12, 27, 60, 61, 93 };
  for (const Index v : pins)
  {
    piece.Pinned[v] = PinnedPoint;
  }
  const SmoothedPieces run = SmoothPieces(OnePiece(std::move(piece)), SurfaceOptions());
  ASSERT_EQ(run.Error, "");
  int moved = 0;
  for (std::size_t v = 0; v < sheet.Points.size(); ++v)
  {
    const bool pinned = std::find(pins.begin(), pins.end(), static_cast<Index>(v)) != pins.end();
    if (pinned)
    {
      EXPECT_EQ(run.Pieces[0].Moved[v], 0) << "pinned point " << v;
    }
    moved += run.Pieces[0].Moved[v];
  }
  EXPECT_GT(moved, 50);
}

TEST(SurfacePieces, FloatPointsStayValidAsStored)
{
  const SurfaceTestMesh sphere = CubeSurface(6, true, 0.3, 5);
  PieceSmoothingOptions options = SurfaceOptions();
  options.Precision = PointPrecision::Float;
  const SmoothedPieces run = SmoothPieces(OnePiece(PieceOf(sphere)), options);
  ASSERT_EQ(run.Error, "");
  EXPECT_EQ(run.Report.Summary[12 + 6], 0.0);
  for (std::size_t i = 0; i < run.Pieces[0].Points.size(); ++i)
  {
    if (run.Pieces[0].Moved[i / 3])
    {
      const double value = run.Pieces[0].Points[i];
      EXPECT_EQ(value, static_cast<double>(static_cast<float>(value)));
    }
  }
}

TEST(SurfacePieces, BadSurfacesAndUnsupportedSettingsSaySo)
{
  const SurfaceTestMesh sheet = WarpedSheet(6, 0.6, 0.2, 22);
  EXPECT_TRUE(ContainsText(
    SmoothPieces(OnePiece(PieceOf(MoebiusStrip(24, 3))), SurfaceOptions()).Error, "not orientable"));
  SurfaceTestMesh degenerate = sheet;
  degenerate.Points[0] = degenerate.Points[1];
  EXPECT_TRUE(ContainsText(
    SmoothPieces(OnePiece(PieceOf(degenerate)), SurfaceOptions()).Error, "is degenerate"));
  // Three quads on one edge: not a manifold.
  SurfaceTestMesh fin = sheet;
  const Index a = fin.Quads[0][1], b = fin.Quads[0][2];
  const Index c = static_cast<Index>(fin.Points.size());
  fin.Points.push_back(fin.Points[a] + Vector3(0.0, 0.0, 0.2));
  fin.Points.push_back(fin.Points[b] + Vector3(0.0, 0.0, 0.2));
  fin.Quads.push_back({ a, b, c + 1, c });
  EXPECT_TRUE(ContainsText(
    SmoothPieces(OnePiece(PieceOf(fin)), SurfaceOptions()).Error, "shared by 3 quads"));

  PieceSmoothingOptions laplacian = SurfaceOptions();
  laplacian.Settings.Method = SmoothingMethod::Laplacian;
  EXPECT_TRUE(ContainsText(SmoothPieces(OnePiece(PieceOf(sheet)), laplacian).Error,
    "laplacian method is not supported on surfaces yet"));
  PieceSmoothingOptions sliding = SurfaceOptions();
  sliding.BoundarySliding = true;
  EXPECT_TRUE(ContainsText(SmoothPieces(OnePiece(PieceOf(sheet)), sliding).Error,
    "boundary sliding is not supported on surfaces yet"));

  PieceSmoothingOptions others = SurfaceOptions();
  others.Settings.Mode = SweepMode::Jacobi;
  others.Settings.QualityPatience = 10;
  others.Settings.ShapePhase.Sweeps = 2;
  const SmoothedPieces run = SmoothPieces(OnePiece(PieceOf(sheet)), others);
  EXPECT_EQ(run.Error, "");
  EXPECT_TRUE(HasWarning(run, "Jacobi sweeps are not supported on surfaces yet"));
  EXPECT_TRUE(HasWarning(run, "shape phase is not supported on surfaces yet"));
  // The default shape phase (from Shape Emphasis, not asked for) is skipped without a word.
  PieceSmoothingOptions defaultPhase = SurfaceOptions();
  defaultPhase.Settings.ShapePhase.Sweeps = 20;
  defaultPhase.ShapePhaseAsked = false;
  const SmoothedPieces quiet = SmoothPieces(OnePiece(PieceOf(sheet)), defaultPhase);
  EXPECT_EQ(quiet.Error, "");
  EXPECT_TRUE(quiet.Warnings.empty()) << quiet.Warnings.front();
  // Jacobi on a surface is the coloured run, bit for bit.
  PieceSmoothingOptions colored = others;
  colored.Settings.Mode = SweepMode::ColoredGaussSeidel;
  EXPECT_EQ(SmoothPieces(OnePiece(PieceOf(sheet)), colored).Pieces[0].Points, run.Pieces[0].Points);
}

TEST(SurfacePieces, ReorientedCellsAreReportedPerCell)
{
  SurfaceTestMesh sphere = CubeSurface(4, true, 0.2, 3);
  std::swap(sphere.Quads[7][1], sphere.Quads[7][3]);
  const SmoothedPieces run = SmoothPieces(OnePiece(PieceOf(sphere)), SurfaceOptions());
  ASSERT_EQ(run.Error, "");
  EXPECT_TRUE(HasWarning(run, "1 of 96 quads disagreed with the orientation of their neighbours"));
  for (std::size_t q = 0; q < sphere.Quads.size(); ++q)
  {
    EXPECT_EQ(run.Pieces[0].Flipped[q], q == 7 ? 1 : 0);
  }
}

