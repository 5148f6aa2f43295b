// The result depends on the mesh, not on how it is numbered nor on the data type that holds
// it (Mesh/MergePieces.h): what makes a distributed run, whose ranks hold renumbered pieces,
// give the serial result. And a vtkUnstructuredGrid of quads is smoothed as such.
#include "FilterTestUtilities.h"

#include "vtkElasticQuadSmoother.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

namespace
{
// The polys of `mesh` (quads only) as a list of point id lists.
std::vector<std::array<vtkIdType, 4>> QuadsOf(vtkPolyData* mesh)
{
  std::vector<std::array<vtkIdType, 4>> quads;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    mesh->GetCellPoints(c, ids);
    quads.push_back({ ids->GetId(0), ids->GetId(1), ids->GetId(2), ids->GetId(3) });
  }
  return quads;
}

// `mesh` with its points renumbered by `pointOf` (new id of each old point), its cells in
// the order `cellOrder` and each rotated by a random amount; point data follows the points.
vtkSmartPointer<vtkPolyData> Renumbered(vtkPolyData* mesh, const std::vector<vtkIdType>& pointOf,
  const std::vector<vtkIdType>& cellOrder, std::mt19937_64& random)
{
  const vtkIdType n = mesh->GetNumberOfPoints();
  vtkNew<vtkPoints> points;
  points->SetDataType(mesh->GetPoints()->GetDataType());
  points->SetNumberOfPoints(n);
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->GetPointData()->CopyAllocate(mesh->GetPointData(), n);
  for (vtkIdType v = 0; v < n; ++v)
  {
    points->SetPoint(pointOf[v], mesh->GetPoint(v));
    out->GetPointData()->CopyData(mesh->GetPointData(), v, pointOf[v]);
  }
  out->SetPoints(points);
  const auto quads = QuadsOf(mesh);
  vtkNew<vtkCellArray> polys;
  for (vtkIdType c : cellOrder)
  {
    const int shift = static_cast<int>(random() % 4);
    vtkIdType ids[4];
    for (int i = 0; i < 4; ++i)
    {
      ids[i] = pointOf[quads[c][(i + shift) % 4]];
    }
    polys->InsertNextCell(4, ids);
  }
  out->SetPolys(polys);
  return out;
}

} // namespace

TEST(InputOrder, RenumberedPointsAndCellsGiveTheSameResult)
{
  vtkSmartPointer<vtkPolyData> input = ReadSampleMesh("two_holes.vtp"); // with 3 inverted cells
  const Outcome reference = Smooth(input);
  ASSERT_TRUE(reference.Errors.empty()) << reference.Errors.front();
  vtkDataArray* referenceOddy = reference.Output->GetCellData()->GetArray("OddyDistortion");
  for (std::uint64_t seed = 1; seed <= 3; ++seed)
  {
    std::mt19937_64 random(seed);
    std::vector<vtkIdType> pointOf(input->GetNumberOfPoints());
    std::iota(pointOf.begin(), pointOf.end(), 0);
    std::shuffle(pointOf.begin(), pointOf.end(), random);
    std::vector<vtkIdType> cellOrder(input->GetNumberOfCells());
    std::iota(cellOrder.begin(), cellOrder.end(), 0);
    std::shuffle(cellOrder.begin(), cellOrder.end(), random);
    const Outcome renumbered = Smooth(Renumbered(input, pointOf, cellOrder, random));
    ASSERT_TRUE(renumbered.Errors.empty()) << renumbered.Errors.front();
    int different = 0;
    for (vtkIdType v = 0; v < input->GetNumberOfPoints(); ++v)
    {
      double a[3], b[3];
      reference.Output->GetPoint(v, a);
      renumbered.Output->GetPoint(pointOf[v], b);
      different += std::equal(a, a + 3, b) ? 0 : 1;
    }
    EXPECT_EQ(different, 0) << "seed " << seed << ": points differ from the original numbering";
    vtkDataArray* oddy = renumbered.Output->GetCellData()->GetArray("OddyDistortion");
    for (vtkIdType k = 0; k < static_cast<vtkIdType>(cellOrder.size()); ++k)
    {
      ASSERT_EQ(oddy->GetComponent(k, 0), referenceOddy->GetComponent(cellOrder[k], 0));
    }
    for (const char* figure : { "P99OddyDistortion", "MeanSideSizeError", "InvertedCells", "Sweeps" })
    {
      EXPECT_EQ(Summary(renumbered.Output, 1, figure), Summary(reference.Output, 1, figure));
    }
  }
}

TEST(UnstructuredGridInput, IsSmoothedAsThePolyDataAndStaysAnUnstructuredGrid)
{
  vtkSmartPointer<vtkPolyData> input = ReadSampleMesh("l_shape.vtp");
  const Outcome polyData = Smooth(input);
  const GridOutcome grid = SmoothGrid(AsUnstructuredGrid(input));
  ASSERT_TRUE(grid.Errors.empty()) << grid.Errors.front();
  auto* output = vtkUnstructuredGrid::SafeDownCast(grid.Output);
  ASSERT_NE(output, nullptr) << grid.Output->GetClassName();
  ASSERT_EQ(output->GetNumberOfPoints(), input->GetNumberOfPoints());
  ASSERT_EQ(output->GetNumberOfCells(), input->GetNumberOfCells());
  int different = 0;
  for (vtkIdType v = 0; v < input->GetNumberOfPoints(); ++v)
  {
    double a[3], b[3];
    polyData.Output->GetPoint(v, a);
    output->GetPoint(v, b);
    different += std::equal(a, a + 3, b) ? 0 : 1;
  }
  EXPECT_EQ(different, 0);
  EXPECT_FALSE(SamePointsBitwise(input, polyData.Output, AllPoints(input))) << "nothing moved";
  for (const char* name : { "OddyDistortion", "SideSizeError", "GrowthError" })
  {
    vtkDataArray* a = polyData.Output->GetCellData()->GetArray(name);
    vtkDataArray* b = output->GetCellData()->GetArray(name);
    ASSERT_NE(b, nullptr) << name;
    for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
    {
      const double x = a->GetComponent(c, 0);
      const double y = b->GetComponent(c, 0);
      ASSERT_TRUE(x == y || (std::isnan(x) && std::isnan(y))) << name << " cell " << c;
    }
  }
  EXPECT_NE(output->GetFieldData()->GetArray("QualitySummary"), nullptr);
  EXPECT_EQ(output->GetCellType(0), VTK_QUAD);
}

TEST(UnstructuredGridInput, LinesPassThroughAndOtherCellsAreRefused)
{
  vtkSmartPointer<vtkUnstructuredGrid> grid = AsUnstructuredGrid(MakeGrid(4, 4, 0.2));
  const vtkIdType line[2] = { 6, 7 }; // interior points (5 per row)
  grid->InsertNextCell(VTK_LINE, 2, line);
  GridOutcome run = SmoothGrid(grid);
  ASSERT_TRUE(run.Errors.empty()) << run.Errors.front();
  auto* output = vtkUnstructuredGrid::SafeDownCast(run.Output);
  ASSERT_NE(output, nullptr);
  EXPECT_EQ(output->GetCellType(16), VTK_LINE);
  // An embedded line shows the worse of the two quads it runs between.
  vtkNew<vtkIdList> ends;
  ends->InsertNextId(line[0]);
  ends->InsertNextId(line[1]);
  vtkNew<vtkIdList> between;
  output->GetCellNeighbors(16, ends, between);
  ASSERT_EQ(between->GetNumberOfIds(), 2);
  for (const char* name : { "OddyDistortion", "SideSizeError" })
  {
    vtkDataArray* array = output->GetCellData()->GetArray(name);
    EXPECT_EQ(array->GetComponent(16, 0),
      std::max(array->GetComponent(between->GetId(0), 0), array->GetComponent(between->GetId(1), 0)))
      << name;
  }
  for (vtkIdType v : line)
  {
    double a[3], b[3];
    grid->GetPoint(v, a);
    output->GetPoint(v, b);
    EXPECT_TRUE(std::equal(a, a + 3, b)) << "a point of the line moved";
  }

  const vtkIdType hexahedron[8] = { 0, 1, 5, 4, 2, 3, 7, 6 };
  grid->InsertNextCell(VTK_HEXAHEDRON, 8, hexahedron);
  run = SmoothGrid(grid);
  ASSERT_EQ(run.Errors.size(), 1u);
  EXPECT_NE(run.Errors[0].find("cell 17 is a vtkHexahedron; only quads and triangles are "
                               "smoothed (vertex and line cells pass through)"),
    std::string::npos)
    << run.Errors[0];
  EXPECT_EQ(vtkUnstructuredGrid::SafeDownCast(run.Output)->GetNumberOfPoints(), 0);
}

TEST(UnstructuredGridInput, ClockwiseQuadsAreReorientedInTheGrid)
{
  vtkSmartPointer<vtkPolyData> mesh = MakeGrid(4, 4, 0.2);
  vtkSmartPointer<vtkUnstructuredGrid> grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->SetPoints(mesh->GetPoints());
  grid->GetPointData()->ShallowCopy(mesh->GetPointData());
  for (const auto& quad : QuadsOf(mesh))
  {
    const vtkIdType clockwise[4] = { quad[0], quad[3], quad[2], quad[1] };
    grid->InsertNextCell(VTK_QUAD, 4, clockwise);
  }
  const GridOutcome run = SmoothGrid(grid);
  ASSERT_TRUE(run.Errors.empty());
  ASSERT_EQ(run.Warnings.size(), 1u);
  EXPECT_NE(run.Warnings[0].find("16 of 16 quads were clockwise"), std::string::npos)
    << run.Warnings[0];
  auto* output = vtkUnstructuredGrid::SafeDownCast(run.Output);
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < output->GetNumberOfCells(); ++c)
  {
    output->GetCellPoints(c, ids);
    double area = 0.0;
    for (int i = 0; i < 4; ++i)
    {
      double a[3], b[3];
      output->GetPoint(ids->GetId(i), a);
      output->GetPoint(ids->GetId((i + 1) % 4), b);
      area += a[0] * b[1] - a[1] * b[0];
    }
    EXPECT_GT(area, 0.0) << "cell " << c;
  }
  // The input grid keeps its own (clockwise) cells.
  grid->GetCellPoints(0, ids);
  EXPECT_EQ(ids->GetId(1), QuadsOf(mesh)[0][3]);
}
