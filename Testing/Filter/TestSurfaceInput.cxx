// Quad meshes on curved surfaces at the VTK level: a non-planar mesh is smoothed on its own
// surface instead of refused (poly data and unstructured grids, open and closed), its points
// stay on the input's faces (checked with vtkStaticCellLocator on the four-triangle fans of
// the input quads), its boundary keeps its bits, its quality arrays agree with Verdict where
// the definitions do (planar quads in space), and bad surfaces get specific errors.
#include "FilterTestUtilities.h"
#include "vtkElasticQuadSmoother.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkGenericCell.h"
#include "vtkMath.h"
#include "vtkMeshQuality.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStaticCellLocator.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace
{
constexpr double Pi = 3.14159265358979323846;

// An n x n sheet over [0, 1]^2 bent onto z = 0.3 sin(2x) cos(1.5y), interior points moved by
// up to 0.3 of a cell (on the bent surface): the mesh of the report.
vtkSmartPointer<vtkPolyData> CurvedSheet(int n, unsigned seed = 3)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      double x = static_cast<double>(i) / n;
      double y = static_cast<double>(j) / n;
      if (i > 0 && j > 0 && i < n && j < n)
      {
        x += 0.3 * unit(random) / n;
        y += 0.3 * unit(random) / n;
      }
      points->InsertNextPoint(x, y, 0.3 * std::sin(2.0 * x) * std::cos(1.5 * y));
    }
  }
  vtkNew<vtkCellArray> quads;
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const vtkIdType a = i + (n + 1) * j;
      const vtkIdType quad[4] = { a, a + 1, a + n + 2, a + n + 1 };
      quads->InsertNextCell(4, quad);
    }
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(quads);
  return mesh;
}

// A tube around z of nAround x nAlong quads with every point moved along the axis by up to
// 0.3 of a cell (seeded): each quad has its corners on two rulings, so it stays planar.
vtkSmartPointer<vtkPolyData> JitteredTube(int nAround, int nAlong)
{
  std::mt19937 random(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (int j = 0; j <= nAlong; ++j)
  {
    for (int i = 0; i < nAround; ++i)
    {
      const double angle = 2.0 * Pi * i / nAround;
      const double z = (j + (j > 0 && j < nAlong ? 0.3 * unit(random) : 0.0)) / nAlong;
      points->InsertNextPoint(std::cos(angle), std::sin(angle), 2.0 * z);
    }
  }
  vtkNew<vtkCellArray> quads;
  for (int j = 0; j < nAlong; ++j)
  {
    for (int i = 0; i < nAround; ++i)
    {
      const vtkIdType a = i + nAround * j;
      const vtkIdType b = (i + 1) % nAround + nAround * j;
      const vtkIdType quad[4] = { a, b, b + nAround, a + nAround };
      quads->InsertNextCell(4, quad);
    }
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(quads);
  return mesh;
}

// The input's surface as VTK triangles: each quad as the four triangles from its sides to its
// centroid (the smoother's own representation of a non-planar quad).
vtkSmartPointer<vtkPolyData> FanTriangles(vtkPolyData* mesh)
{
  vtkNew<vtkPoints> points;
  points->DeepCopy(mesh->GetPoints());
  vtkNew<vtkCellArray> triangles;
  vtkIdType count;
  const vtkIdType* ids;
  vtkCellArray* polys = mesh->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(count, ids);)
  {
    double centroid[3] = { 0.0, 0.0, 0.0 };
    for (vtkIdType k = 0; k < count; ++k)
    {
      double p[3];
      mesh->GetPoint(ids[k], p);
      for (int d = 0; d < 3; ++d)
      {
        centroid[d] += p[d] / static_cast<double>(count);
      }
    }
    const vtkIdType c = points->InsertNextPoint(centroid);
    for (vtkIdType k = 0; k < count; ++k)
    {
      const vtkIdType triangle[3] = { ids[k], ids[(k + 1) % count], c };
      triangles->InsertNextCell(3, triangle);
    }
  }
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->SetPoints(points);
  surface->SetPolys(triangles);
  return surface;
}

double MeanEdgeLength(vtkPolyData* mesh)
{
  double total = 0.0;
  int edges = 0;
  vtkIdType count;
  const vtkIdType* ids;
  vtkCellArray* polys = mesh->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(count, ids);)
  {
    for (vtkIdType k = 0; k < count; ++k)
    {
      double a[3], b[3];
      mesh->GetPoint(ids[k], a);
      mesh->GetPoint(ids[(k + 1) % count], b);
      total += std::sqrt(vtkMath::Distance2BetweenPoints(a, b));
      ++edges;
    }
  }
  return total / edges;
}

// The largest distance from an output point to the input's surface.
double LargestDistanceToSurface(vtkPolyData* input, vtkPolyData* output)
{
  vtkSmartPointer<vtkPolyData> surface = FanTriangles(input);
  vtkNew<vtkStaticCellLocator> locator;
  locator->SetDataSet(surface);
  locator->BuildLocator();
  double largest = 0.0;
  vtkNew<vtkGenericCell> cell;
  for (vtkIdType v = 0; v < output->GetNumberOfPoints(); ++v)
  {
    double p[3], closest[3], distance2;
    vtkIdType cellId;
    int subId;
    output->GetPoint(v, p);
    locator->FindClosestPoint(p, closest, cell, cellId, subId, distance2);
    largest = std::max(largest, std::sqrt(distance2));
  }
  return largest;
}

int MovedPoints(vtkPolyData* a, vtkPolyData* b)
{
  int moved = 0;
  for (vtkIdType v = 0; v < a->GetNumberOfPoints(); ++v)
  {
    double p[3], q[3];
    a->GetPoint(v, p);
    b->GetPoint(v, q);
    moved += p[0] != q[0] || p[1] != q[1] || p[2] != q[2];
  }
  return moved;
}

bool Mentions(const std::vector<std::string>& messages, const std::string& part)
{
  for (const std::string& message : messages)
  {
    if (message.find(part) != std::string::npos)
    {
      return true;
    }
  }
  return false;
}
} // namespace

TEST(SurfaceInput, CurvedSheetIsSmoothedOnItsSurface)
{
  vtkSmartPointer<vtkPolyData> input = CurvedSheet(20);
  const Outcome run = Smooth(input);
  ASSERT_TRUE(run.Errors.empty()) << run.Errors.front();
  ASSERT_EQ(run.Output->GetNumberOfPoints(), input->GetNumberOfPoints());
  EXPECT_GT(MovedPoints(input, run.Output), 300); // of 361 interior points
  EXPECT_TRUE(SamePointsBitwise(input, run.Output, BoundaryPoints(input)));
  EXPECT_LE(LargestDistanceToSurface(input, run.Output), 1e-6 * MeanEdgeLength(input));
  EXPECT_EQ(Summary(run.Output, 1, "InvertedCells"), 0.0);
  EXPECT_LT(Summary(run.Output, 1, "P99OddyDistortion"), 0.2 * Summary(run.Output, 0, "P99OddyDistortion"));
  EXPECT_LT(Summary(run.Output, 1, "MeanSideSizeError"), 0.5 * Summary(run.Output, 0, "MeanSideSizeError"));
  EXPECT_EQ(Summary(run.Output, 1, "Converged"), 1.0); // the quality rule's stop (the default)
  // The size from the mesh by default, written out.
  EXPECT_NE(run.Output->GetPointData()->GetArray("DesiredSize"), nullptr);
  EXPECT_TRUE(run.Warnings.empty()) << run.Warnings.front();
}

TEST(SurfaceInput, UnstructuredGridAndOpenTubeAreSmoothedToo)
{
  vtkSmartPointer<vtkPolyData> sheet = CurvedSheet(10);
  const GridOutcome grid = SmoothGrid(AsUnstructuredGrid(sheet));
  ASSERT_TRUE(grid.Errors.empty()) << grid.Errors.front();
  auto* output = vtkUnstructuredGrid::SafeDownCast(grid.Output);
  ASSERT_NE(output, nullptr);
  int moved = 0;
  for (vtkIdType v = 0; v < sheet->GetNumberOfPoints(); ++v)
  {
    double p[3], q[3];
    sheet->GetPoint(v, p);
    output->GetPoint(v, q);
    moved += p[0] != q[0] || p[1] != q[1] || p[2] != q[2];
  }
  EXPECT_GT(moved, 60);

  vtkSmartPointer<vtkPolyData> tube = JitteredTube(24, 10);
  const Outcome run = Smooth(tube);
  ASSERT_TRUE(run.Errors.empty()) << run.Errors.front();
  EXPECT_GT(MovedPoints(tube, run.Output), 200);
  EXPECT_TRUE(SamePointsBitwise(tube, run.Output, BoundaryPoints(tube)));
  EXPECT_LE(LargestDistanceToSurface(tube, run.Output), 1e-6 * MeanEdgeLength(tube));
  EXPECT_LT(Summary(run.Output, 1, "MeanSideSizeError"), Summary(run.Output, 0, "MeanSideSizeError"));
}

TEST(SurfaceInput, OddyArrayOfPlanarQuadsInSpaceMatchesVerdict)
{
  // The tube's quads are planar (corners on two rulings) but lie in many planes: Verdict's
  // Oddy, which works on the corners in space, and ours in the quad's own plane agree.
  vtkSmartPointer<vtkPolyData> tube = JitteredTube(16, 6);
  const Outcome run = Smooth(tube, [](vtkElasticQuadSmoother* s) { s->SetMaximumNumberOfSweeps(0); });
  ASSERT_TRUE(run.Errors.empty()) << run.Errors.front();
  vtkNew<vtkMeshQuality> verdict;
  verdict->SetInputData(run.Output);
  verdict->SetQuadQualityMeasureToOddy();
  verdict->Update();
  vtkDataArray* ours = run.Output->GetCellData()->GetArray("OddyDistortion");
  vtkDataArray* theirs = verdict->GetOutput()->GetCellData()->GetArray("Quality");
  ASSERT_NE(ours, nullptr);
  ASSERT_NE(theirs, nullptr);
  double largest = 0.0;
  for (vtkIdType c = 0; c < ours->GetNumberOfTuples(); ++c)
  {
    const double expected = theirs->GetTuple1(c);
    largest = std::max(largest, expected);
    EXPECT_NEAR(ours->GetTuple1(c), expected, 1e-9 * std::max(1.0, expected)) << "cell " << c;
  }
  EXPECT_GT(largest, 0.05); // the jitter made them far from square
}

TEST(SurfaceInput, BadSurfacesGetSpecificErrors)
{
  // A Moebius strip of 24 x 3 quads.
  vtkNew<vtkPoints> points;
  const int around = 24, across = 3;
  for (int i = 0; i < around; ++i)
  {
    const double t = 2.0 * Pi * i / around;
    for (int j = 0; j <= across; ++j)
    {
      const double s = -0.3 + 0.6 * j / across;
      points->InsertNextPoint((1.0 + s * std::cos(t / 2)) * std::cos(t),
        (1.0 + s * std::cos(t / 2)) * std::sin(t), s * std::sin(t / 2));
    }
  }
  vtkNew<vtkCellArray> quads;
  const auto at = [&](int i, int j) -> vtkIdType {
    return i == around ? across - j : i * (across + 1) + j;
  };
  for (int i = 0; i < around; ++i)
  {
    for (int j = 0; j < across; ++j)
    {
      const vtkIdType quad[4] = { at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1) };
      quads->InsertNextCell(4, quad);
    }
  }
  vtkNew<vtkPolyData> strip;
  strip->SetPoints(points);
  strip->SetPolys(quads);
  const Outcome moebius = Smooth(strip);
  ASSERT_EQ(moebius.Errors.size(), 1u);
  EXPECT_NE(moebius.Errors[0].find("not orientable"), std::string::npos) << moebius.Errors[0];
  EXPECT_EQ(moebius.Output->GetNumberOfPoints(), 0); // nothing half-written

  vtkSmartPointer<vtkPolyData> collapsed = CurvedSheet(6);
  double p[3];
  collapsed->GetPoint(1, p);
  collapsed->GetPoints()->SetPoint(0, p); // quad 0 has two corners at one point
  const Outcome degenerate = Smooth(collapsed);
  ASSERT_EQ(degenerate.Errors.size(), 1u);
  EXPECT_NE(degenerate.Errors[0].find("is degenerate"), std::string::npos) << degenerate.Errors[0];

  vtkSmartPointer<vtkPolyData> fin = CurvedSheet(6);
  const vtkIdType a = fin->GetPoints()->InsertNextPoint(0.5, 0.5, 1.0);
  const vtkIdType b = fin->GetPoints()->InsertNextPoint(0.6, 0.5, 1.0);
  const vtkIdType third[4] = { 8, 9, b, a }; // a third quad on the edge 8-9
  fin->GetPolys()->InsertNextCell(4, third);
  const Outcome nonManifold = Smooth(fin);
  ASSERT_EQ(nonManifold.Errors.size(), 1u);
  EXPECT_NE(nonManifold.Errors[0].find("shared by 3 quads"), std::string::npos) << nonManifold.Errors[0];

  // What surfaces do not support yet is an error, not a silently different result.
  const Outcome laplacian = Smooth(CurvedSheet(6), [](vtkElasticQuadSmoother* s) { s->SetMethodToLaplacian(); });
  ASSERT_EQ(laplacian.Errors.size(), 1u);
  EXPECT_NE(laplacian.Errors[0].find("not supported on surfaces yet"), std::string::npos);
  const Outcome sliding = Smooth(CurvedSheet(6), [](vtkElasticQuadSmoother* s) { s->BoundarySlidingOn(); });
  ASSERT_EQ(sliding.Errors.size(), 1u);
  EXPECT_NE(sliding.Errors[0].find("boundary sliding is not supported on surfaces yet"), std::string::npos);
}
