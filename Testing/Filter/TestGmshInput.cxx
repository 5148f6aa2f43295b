// Meshes as gmsh writes them: point and boundary line elements along with the quads, and no
// size array. Data/gmsh/l_shape_save_all.vtk is gmsh 4.8's own output
// (`gmsh -2 -nt 1 -save_all -format vtk Data/l_shape.geo -o ...`): 6 vertex cells, 160 line
// cells, 1,546 quads, no point data.
#include "FilterTestUtilities.h"
#include "vtkElasticQuadSmoother.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkGeometryFilter.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkUnstructuredGridReader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace
{
vtkSmartPointer<vtkPolyData> ReadGmshVtk(const std::string& name)
{
  vtkNew<vtkUnstructuredGridReader> reader;
  reader->SetFileName((std::string(ELASTICQUAD_DATA_DIR) + "/gmsh/" + name).c_str());
  vtkNew<vtkGeometryFilter> geometry; // keeps vertex and line cells as verts and lines
  geometry->SetInputConnection(reader->GetOutputPort());
  geometry->Update();
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->DeepCopy(geometry->GetOutput());
  return mesh;
}

// The point ids of the vertex and line cells.
std::vector<vtkIdType> PointsOfVertsAndLines(vtkPolyData* mesh)
{
  std::set<vtkIdType> ids;
  for (vtkCellArray* cells : { mesh->GetVerts(), mesh->GetLines() })
  {
    vtkIdType size;
    const vtkIdType* points;
    for (cells->InitTraversal(); cells->GetNextCell(size, points);)
    {
      ids.insert(points, points + size);
    }
  }
  return { ids.begin(), ids.end() };
}

bool SameCells(vtkCellArray* a, vtkCellArray* b)
{
  if (a->GetNumberOfCells() != b->GetNumberOfCells())
  {
    return false;
  }
  vtkIdType sizeA, sizeB;
  const vtkIdType *idsA, *idsB;
  a->InitTraversal();
  b->InitTraversal();
  while (a->GetNextCell(sizeA, idsA))
  {
    b->GetNextCell(sizeB, idsB);
    if (sizeA != sizeB || !std::equal(idsA, idsA + sizeA, idsB))
    {
      return false;
    }
  }
  return true;
}

std::string SizeSourceOf(vtkPolyData* output)
{
  auto* array = vtkStringArray::SafeDownCast(output->GetFieldData()->GetAbstractArray("SizeSource"));
  return array && array->GetNumberOfValues() == 1 ? array->GetValue(0) : std::string("(none)");
}
} // namespace

TEST(GmshInput, SaveAllVtkIsSmoothedWithItsOwnSizeAndKeepsEveryCell)
{
  vtkSmartPointer<vtkPolyData> input = ReadGmshVtk("l_shape_save_all.vtk");
  ASSERT_EQ(input->GetNumberOfVerts(), 6);
  ASSERT_EQ(input->GetNumberOfLines(), 160);
  ASSERT_EQ(input->GetNumberOfPolys(), 1546);
  ASSERT_EQ(input->GetPointData()->GetArray("size"), nullptr) << "gmsh writes no size";

  const Outcome run = Smooth(input);
  ASSERT_TRUE(run.Errors.empty()) << run.Errors.front();
  vtkPolyData* output = run.Output;
  // Every node and every cell kept, the vertex and line cells unchanged.
  EXPECT_EQ(output->GetNumberOfPoints(), input->GetNumberOfPoints());
  EXPECT_TRUE(SameCells(output->GetVerts(), input->GetVerts()));
  EXPECT_TRUE(SameCells(output->GetLines(), input->GetLines()));
  EXPECT_TRUE(SameCells(output->GetPolys(), input->GetPolys()));
  // Their points, and the boundary, stay bit for bit; the interior moved.
  EXPECT_TRUE(SamePointsBitwise(input, output, PointsOfVertsAndLines(input)));
  EXPECT_TRUE(SamePointsBitwise(input, output, BoundaryPoints(input)));
  EXPECT_FALSE(SamePointsBitwise(input, output, AllPoints(input))) << "nothing moved";
  EXPECT_EQ(CountInvertedQuads(output), 0);
  EXPECT_LT(Summary(output, 1, "P99OddyDistortion"), Summary(output, 0, "P99OddyDistortion"));
  // The size the run used is the mesh's own, and is in the output.
  EXPECT_NE(SizeSourceOf(output).find("mesh's own local size"), std::string::npos)
    << SizeSourceOf(output);
  vtkDataArray* desired = output->GetPointData()->GetArray("DesiredSize");
  ASSERT_NE(desired, nullptr);
  EXPECT_EQ(desired->GetNumberOfTuples(), input->GetNumberOfPoints());
  // One quality value per cell, finite on every quad.
  vtkDataArray* oddy = output->GetCellData()->GetArray("OddyDistortion");
  ASSERT_NE(oddy, nullptr);
  ASSERT_EQ(oddy->GetNumberOfTuples(), output->GetNumberOfCells());
  for (vtkIdType c = 166; c < output->GetNumberOfCells(); ++c)
  {
    EXPECT_TRUE(std::isfinite(oddy->GetComponent(c, 0))) << "cell " << c;
  }
}

namespace
{
// The largest of `array` over the quads and triangles among `cells` (ids from `firstPoly`
// on), NaN values skipped; NaN when there is none.
double WorstOfPolys(vtkDataArray* array, vtkIdList* cells, vtkIdType firstPoly)
{
  double worst = std::nan("");
  for (vtkIdType i = 0; i < cells->GetNumberOfIds(); ++i)
  {
    const double value = array->GetComponent(cells->GetId(i), 0);
    if (cells->GetId(i) >= firstPoly && !std::isnan(value) && !(value <= worst))
    {
      worst = value;
    }
  }
  return worst;
}
} // namespace

// A line cell shows what the cell it borders shows (the worse of two for a curve between
// cells), a vertex cell the worst cell at its point: the outline is drawn in the colours of
// the mesh, not in ParaView's NaN colour. The measures of the mesh are still the quads'.
TEST(GmshInput, VertexAndLineCellsTakeTheValuesOfTheCellsTheyTouch)
{
  vtkSmartPointer<vtkPolyData> input = ReadGmshVtk("l_shape_save_all.vtk");
  const Outcome run = Smooth(input);
  ASSERT_TRUE(run.Errors.empty()) << run.Errors.front();
  vtkPolyData* output = run.Output;
  output->BuildLinks();
  const vtkIdType firstPoly = output->GetNumberOfVerts() + output->GetNumberOfLines();
  ASSERT_EQ(firstPoly, 166);
  vtkNew<vtkIdList> points;
  vtkNew<vtkIdList> around;
  for (const char* name : { "OddyDistortion", "SideSizeError", "GrowthError" })
  {
    vtkDataArray* array = output->GetCellData()->GetArray(name);
    ASSERT_NE(array, nullptr) << name;
    for (vtkIdType c = 0; c < firstPoly; ++c)
    {
      output->GetCellPoints(c, points);
      if (c < output->GetNumberOfVerts())
      {
        ASSERT_EQ(points->GetNumberOfIds(), 1);
        output->GetPointCells(points->GetId(0), around);
      }
      else
      {
        ASSERT_EQ(points->GetNumberOfIds(), 2) << "gmsh writes two-point lines";
        output->GetCellEdgeNeighbors(c, points->GetId(0), points->GetId(1), around);
        const vtkIdType* ids = around->GetPointer(0);
        EXPECT_EQ(std::count_if(ids, ids + around->GetNumberOfIds(),
                    [&](vtkIdType id) { return id >= firstPoly; }),
          1)
          << "boundary line " << c << " borders one quad";
      }
      const double expected = WorstOfPolys(array, around, firstPoly);
      const double value = array->GetComponent(c, 0);
      EXPECT_TRUE(value == expected || (std::isnan(value) && std::isnan(expected)))
        << name << " of cell " << c << ": " << value << ", expected " << expected;
      if (std::string(name) == "OddyDistortion")
      {
        EXPECT_TRUE(std::isfinite(value)) << "cell " << c << " touches no quad";
      }
    }
  }
}

namespace
{
// Oddy's value of a triangle through its mean ratio eta = 4 sqrt(3) A / (sum of squared
// sides): D = 2 (1/eta^2 - 1), computed here from the output's points.
double MeanRatioDistortion(vtkPolyData* mesh, vtkIdType cell)
{
  vtkNew<vtkIdList> ids;
  mesh->GetCellPoints(cell, ids);
  double p[3][3];
  for (int i = 0; i < 3; ++i)
  {
    mesh->GetPoint(ids->GetId(i), p[i]);
  }
  const double area =
    0.5 * ((p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[1][1] - p[0][1]) * (p[2][0] - p[0][0]));
  double squares = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    const int j = (i + 1) % 3;
    squares += std::pow(p[j][0] - p[i][0], 2) + std::pow(p[j][1] - p[i][1], 2);
  }
  const double q = squares / (4.0 * std::sqrt(3.0) * area);
  return 2.0 * (q * q - 1.0);
}
} // namespace

TEST(GmshInput, TrianglesOfAQuadDominantMeshAreSmoothedToo)
{
  // A jittered grid whose middle quad is split into two triangles: the elastic method moves
  // their points too (their own shape springs), inverts nothing and gives them their
  // triangle distortion; a baseline leaves their points fixed and says so.
  auto grid = MakeGrid(5, 5, 0.2);
  auto input = vtkSmartPointer<vtkPolyData>::New();
  input->DeepCopy(grid);
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkIdList> ids;
  const vtkIdType split = 12; // the middle quad: points 14, 15, 21, 20, all interior
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    grid->GetCellPoints(c, ids);
    if (c == split)
    {
      const vtkIdType first[3] = { ids->GetId(0), ids->GetId(1), ids->GetId(2) };
      const vtkIdType second[3] = { ids->GetId(0), ids->GetId(2), ids->GetId(3) };
      polys->InsertNextCell(3, first);
      polys->InsertNextCell(3, second);
    }
    else
    {
      polys->InsertNextCell(ids);
    }
  }
  input->SetPolys(polys);
  grid->GetCellPoints(split, ids);
  const std::vector<vtkIdType> corners = { ids->GetId(0), ids->GetId(1), ids->GetId(2),
    ids->GetId(3) };
  const Outcome run = Smooth(input);
  ASSERT_TRUE(run.Errors.empty()) << run.Errors.front();
  EXPECT_TRUE(run.Warnings.empty()) << run.Warnings.front();
  EXPECT_EQ(run.Output->GetNumberOfCells(), input->GetNumberOfCells());
  for (const vtkIdType corner : corners)
  {
    EXPECT_FALSE(SamePointsBitwise(input, run.Output, { corner })) << "point " << corner;
  }
  EXPECT_TRUE(SamePointsBitwise(input, run.Output, BoundaryPoints(grid)));
  EXPECT_EQ(Summary(run.Output, 1, "InvertedCells"), 0.0);
  EXPECT_LT(
    Summary(run.Output, 1, "P99OddyDistortion"), Summary(run.Output, 0, "P99OddyDistortion"));
  vtkDataArray* oddy = run.Output->GetCellData()->GetArray("OddyDistortion");
  vtkDataArray* growth = run.Output->GetCellData()->GetArray("GrowthError");
  ASSERT_NE(oddy, nullptr);
  ASSERT_NE(growth, nullptr);
  for (vtkIdType c = 0; c < oddy->GetNumberOfTuples(); ++c)
  {
    EXPECT_TRUE(std::isfinite(oddy->GetComponent(c, 0))) << "cell " << c;
  }
  for (const vtkIdType triangle : { split, split + 1 })
  {
    const double reference = MeanRatioDistortion(run.Output, triangle);
    EXPECT_NEAR(oddy->GetComponent(triangle, 0), reference, 1e-9 * (1.0 + reference));
    EXPECT_TRUE(std::isnan(growth->GetComponent(triangle, 0)));
  }

  const Outcome laplacian = Smooth(
    input, [](vtkElasticQuadSmoother* f) { f->SetMethod(vtkElasticQuadSmoother::LAPLACIAN); });
  ASSERT_TRUE(laplacian.Errors.empty()) << laplacian.Errors.front();
  ASSERT_EQ(laplacian.Warnings.size(), 1u);
  EXPECT_NE(laplacian.Warnings[0].find("the points of the 2 triangles stay fixed: only the "
                                       "elastic method has springs for triangles"),
    std::string::npos)
    << laplacian.Warnings[0];
  EXPECT_TRUE(SamePointsBitwise(input, laplacian.Output, corners));
  EXPECT_FALSE(SamePointsBitwise(input, laplacian.Output, { 7, 8, 9 })) << "nothing moved";
}

TEST(GmshInput, AnEmbeddedLineStaysWhereItIs)
{
  // A line cell across the interior of a jittered grid (an embedded curve): its points do
  // not move, the other interior points do.
  auto input = MakeGrid(6, 6, 0.2);
  vtkNew<vtkCellArray> lines;
  const vtkIdType line[3] = { 8, 9, 10 }; // interior points of the second row
  lines->InsertNextCell(3, line);
  input->SetLines(lines);
  const Outcome run = Smooth(input);
  ASSERT_TRUE(run.Errors.empty()) << run.Errors.front();
  EXPECT_TRUE(SamePointsBitwise(input, run.Output, { 8, 9, 10 }));
  EXPECT_FALSE(SamePointsBitwise(input, run.Output, { 15, 16, 22 }));
  EXPECT_EQ(SizeSourceOf(run.Output), "point array 'size'");
  EXPECT_EQ(run.Output->GetPointData()->GetArray("DesiredSize"), nullptr);
}

namespace
{
// Moves the inner points of the bottom side of a MakeGrid(6, n) mesh to x = 6 (i / 6)^2:
// bunched to the left, so the bottom cells are badly sized and sliding has work to do.
void BunchBottomSide(vtkPolyData* grid)
{
  for (vtkIdType i = 1; i < 6; ++i)
  {
    double x[3];
    grid->GetPoint(i, x);
    x[0] = 6.0 * (i / 6.0) * (i / 6.0);
    grid->GetPoints()->SetPoint(i, x);
  }
}
} // namespace

TEST(GmshInput, WithBoundarySlidingBoundaryLinesSlideAndTheRestStays)
{
  // A 6 x 6 grid whose bottom side's points are bunched to the left, with gmsh's kind of
  // cells: the bottom side as line cells, an embedded line across the interior and a vertex
  // cell in the middle of the bottom side. With sliding the bottom points slide along it,
  // the vertex cell's point, the embedded line and the corners stay; without, the whole
  // boundary stays.
  auto input = MakeGrid(6, 6, 0.2);
  BunchBottomSide(input);
  vtkNew<vtkCellArray> lines;
  for (vtkIdType i = 0; i < 6; ++i)
  {
    const vtkIdType side[2] = { i, i + 1 };
    lines->InsertNextCell(2, side);
  }
  const vtkIdType embedded[3] = { 8, 9, 10 };
  lines->InsertNextCell(3, embedded);
  input->SetLines(lines);
  vtkNew<vtkCellArray> verts;
  const vtkIdType middle = 3;
  verts->InsertNextCell(1, &middle);
  input->SetVerts(verts);

  // The paper's stiffness law (p = 1), as in BoundarySliding.EvensOutABunchedStraightSide...:
  // with the default p = 2 the diagonals of the bunched cells outweigh their sides, and
  // whether bottom point 2 moves then turns on the last bits (it stays under clang's code).
  // This test is about gmsh's cell kinds under sliding, not about the stiffness law.
  const auto paperLaw = [](vtkElasticQuadSmoother* s) { s->SetDiagonalShapeExponent(1.0); };
  const Outcome fixed = Smooth(input, paperLaw);
  ASSERT_TRUE(fixed.Errors.empty()) << fixed.Errors.front();
  EXPECT_TRUE(SamePointsBitwise(input, fixed.Output, BoundaryPoints(input)));
  const Outcome slid = Smooth(input, [&](vtkElasticQuadSmoother* s) {
    paperLaw(s);
    s->BoundarySlidingOn();
  });
  ASSERT_TRUE(slid.Errors.empty()) << slid.Errors.front();
  EXPECT_TRUE(SamePointsBitwise(input, slid.Output, { 0, 3, 6, 42, 48, 8, 9, 10 }));
  for (const vtkIdType p : { 1, 2, 4, 5 })
  {
    double before[3], after[3];
    input->GetPoint(p, before);
    slid.Output->GetPoint(p, after);
    EXPECT_NE(after[0], before[0]) << "bottom point " << p << " did not slide";
    EXPECT_EQ(after[1], 0.0) << "bottom point " << p << " left the bottom side";
  }
  EXPECT_EQ(CountInvertedQuads(slid.Output), 0);
  EXPECT_LT(
    Summary(slid.Output, 1, "MeanSideSizeError"), Summary(fixed.Output, 1, "MeanSideSizeError"));
}

TEST(GmshInput, WithBoundarySlidingAMeshWithoutInteriorPointsStillMoves)
{
  // One row of quads: every point is on the boundary, so only sliding points move.
  auto strip = MakeGrid(6, 1, 0.0);
  BunchBottomSide(strip);
  const Outcome slid = Smooth(strip, [](vtkElasticQuadSmoother* s) { s->BoundarySlidingOn(); });
  ASSERT_TRUE(slid.Errors.empty()) << slid.Errors.front();
  EXPECT_FALSE(SamePointsBitwise(strip, slid.Output, { 1, 2, 4, 5 }));
  EXPECT_TRUE(SamePointsBitwise(strip, slid.Output, { 0, 6, 7, 13 })); // the corners
  EXPECT_EQ(CountInvertedQuads(slid.Output), 0);
}

TEST(GmshInput, SizeSources)
{
  auto input = MakeGrid(5, 5, 0.2);
  // Automatic with a size array present takes the array.
  EXPECT_EQ(SizeSourceOf(Smooth(input).Output), "point array 'size'");
  // The mesh's own size, asked for, ignores the array.
  const Outcome mesh = Smooth(input, [](vtkElasticQuadSmoother* s) { s->SetSizeSourceToMesh(); });
  ASSERT_TRUE(mesh.Errors.empty());
  EXPECT_NE(SizeSourceOf(mesh.Output).find("averaged over 2 rings"), std::string::npos);
  // A constant: every desired size is that value.
  const Outcome constant = Smooth(input, [](vtkElasticQuadSmoother* s) {
    s->SetSizeSourceToConstant();
    s->SetConstantSize(0.75);
  });
  ASSERT_TRUE(constant.Errors.empty());
  vtkDataArray* desired = constant.Output->GetPointData()->GetArray("DesiredSize");
  ASSERT_NE(desired, nullptr);
  double range[2];
  desired->GetRange(range);
  EXPECT_EQ(range[0], 0.75);
  EXPECT_EQ(range[1], 0.75);
  // Unit cells asked to be 0.75: the smoother must have changed the interior.
  EXPECT_FALSE(SamePointsBitwise(input, constant.Output, AllPoints(input)));
}
