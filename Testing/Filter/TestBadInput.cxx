// Every kind of bad input gets a specific error and an empty output; fixable ones (clockwise
// cells) a warning and a good output; an empty input an empty output.
#include "FilterTestUtilities.h"
#include "vtkElasticQuadSmoother.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDoubleArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <utility>

namespace
{
void ExpectRejected(vtkPolyData* input, const std::string& phrase,
  const std::function<void(vtkElasticQuadSmoother*)>& setup = {})
{
  const Outcome outcome = Smooth(input, setup);
  ASSERT_EQ(outcome.Errors.size(), 1u);
  EXPECT_NE(outcome.Errors[0].find(phrase), std::string::npos) << outcome.Errors[0];
  EXPECT_EQ(outcome.Output->GetNumberOfPoints(), 0);
  EXPECT_EQ(outcome.Output->GetNumberOfCells(), 0);
}

void SetSize(vtkPolyData* mesh, vtkIdType point, double value)
{
  vtkDataArray::SafeDownCast(mesh->GetPointData()->GetArray("size"))->SetTuple1(point, value);
}

TEST(BadInput, PolygonIsRejected)
{
  auto mesh = MakeGrid(3, 3, 0.1);
  const vtkIdType pentagon[5] = { 0, 1, 2, 6, 5 };
  mesh->GetPolys()->InsertNextCell(5, pentagon);
  ExpectRejected(mesh,
    "cell 9 is a polygon with 5 points; only quads and triangles are accepted (split it into "
    "quads and triangles)");
}

// A 3x3 grid of VTK_QUAD cells (16 points) and one more cell of `type` on `ids`.
vtkSmartPointer<vtkUnstructuredGrid> GridWithCell(int type, const std::vector<vtkIdType>& ids)
{
  vtkSmartPointer<vtkUnstructuredGrid> grid = AsUnstructuredGrid(MakeGrid(3, 3, 0.1));
  grid->InsertNextCell(type, static_cast<vtkIdType>(ids.size()), ids.data());
  return grid;
}

void ExpectGridRejected(vtkUnstructuredGrid* grid, const std::string& message)
{
  const GridOutcome outcome = SmoothGrid(grid);
  ASSERT_EQ(outcome.Errors.size(), 1u);
  EXPECT_NE(outcome.Errors[0].find(message), std::string::npos) << outcome.Errors[0];
  EXPECT_EQ(vtkUnstructuredGrid::SafeDownCast(outcome.Output)->GetNumberOfPoints(), 0);
}

TEST(BadInput, GridCellWithAPointCountItsTypeCannotHaveIsRejected)
{
  // The cell's ids are checked before they are read as a quad's four or a triangle's three
  // (a VTK_QUAD of 3 ids read the id after its end).
  const char* const broken = ": the input's cell connectivity is broken (repair or re-export the file)";
  const struct
  {
    int Type;
    std::vector<vtkIdType> Ids;
    const char* Message;
  } cases[] = {
    { VTK_QUAD, { 5, 6, 10 }, "cell 9 is a vtkQuad with 3 points, but a vtkQuad has exactly 4" },
    { VTK_QUAD, { 5, 6, 10, 9, 8 }, "cell 9 is a vtkQuad with 5 points, but a vtkQuad has exactly 4" },
    { VTK_TRIANGLE, { 5, 6, 10, 9 },
      "cell 9 is a vtkTriangle with 4 points, but a vtkTriangle has exactly 3" },
    { VTK_TRIANGLE, { 5, 6 }, "cell 9 is a vtkTriangle with 2 points, but a vtkTriangle has exactly 3" },
    { VTK_VERTEX, { 5, 6 }, "cell 9 is a vtkVertex with 2 points, but a vtkVertex has exactly 1" },
    { VTK_LINE, { 5 }, "cell 9 is a vtkLine with 1 point, but a vtkLine has exactly 2" },
    { VTK_LINE, { 5, 6, 7 }, "cell 9 is a vtkLine with 3 points, but a vtkLine has exactly 2" },
    { VTK_POLY_LINE, { 5 }, "cell 9 is a vtkPolyLine with 1 point, but a vtkPolyLine has at least 2" },
  };
  for (const auto& bad : cases)
  {
    SCOPED_TRACE(bad.Message);
    ExpectGridRejected(GridWithCell(bad.Type, bad.Ids), std::string(bad.Message) + broken);
  }
}

TEST(BadInput, GridPolygonsAreNotCalledQuads)
{
  ExpectGridRejected(GridWithCell(VTK_POLYGON, { 5, 6, 10, 9 }),
    "cell 9 is a vtkPolygon with 4 points; only vtkQuad and vtkTriangle cells are smoothed: give "
    "it the cell type VTK_QUAD (9)");
  ExpectGridRejected(GridWithCell(VTK_POLYGON, { 5, 6, 10 }),
    "cell 9 is a vtkPolygon with 3 points; only vtkQuad and vtkTriangle cells are smoothed: give "
    "it the cell type VTK_TRIANGLE (5)");
  ExpectGridRejected(GridWithCell(VTK_POLYGON, { 5, 6, 10, 9, 8 }),
    "cell 9 is a vtkPolygon with 5 points; only quads and triangles are accepted (split it into "
    "quads and triangles)");
}

TEST(BadInput, TriangleStripsAreRejected)
{
  auto mesh = MakeGrid(3, 3, 0.1);
  vtkNew<vtkCellArray> strips;
  const vtkIdType strip[4] = { 0, 4, 1, 5 };
  strips->InsertNextCell(4, strip);
  mesh->SetStrips(strips);
  ExpectRejected(mesh, "the input has 1 triangle strips; only quads and triangles are smoothed (vertex and line cells pass through)");
}

TEST(BadInput, SizeArrayOfTheWrongLengthIsRejected)
{
  for (const vtkIdType values : { vtkIdType(15), vtkIdType(17) }) // the grid has 16 points
  {
    auto mesh = MakeGrid(3, 3, 0.1);
    vtkDataArray::SafeDownCast(mesh->GetPointData()->GetArray("size"))->SetNumberOfTuples(values);
    vtkDataArray::SafeDownCast(mesh->GetPointData()->GetArray("size"))->Fill(1.0);
    ExpectRejected(
      mesh, "the size array 'size' has " + std::to_string(values) + " values for 16 points");
  }
}

TEST(BadInput, MissingSizeArrayIsRejected)
{
  auto mesh = MakeGrid(3, 3, 0.1);
  mesh->GetPointData()->RemoveArray("size");
  // Required only when asked for: by default a mesh without one gets its own local size
  // (TestGmshInput.cxx).
  ExpectRejected(mesh,
    "no point array named 'size' holds the desired sizes, which Size Source 'Point Array' "
    "(SetSizeSourceToPointArray) requires: choose the array that does (Size Array; "
    "SetInputArrayToProcess(0, ...)), or set Size Source to 'Automatic' or 'Mesh' to use the "
    "mesh's own size",
    [](vtkElasticQuadSmoother* smoother) { smoother->SetSizeSourceToPointArray(); });
}

TEST(BadInput, OtherSizeArrayNameIsUsedAndChecked)
{
  auto mesh = MakeGrid(3, 3, 0.1);
  ExpectRejected(mesh, "no point array named 'h' holds the desired sizes", [](vtkElasticQuadSmoother* smoother) {
    smoother->SetSizeSourceToPointArray();
    smoother->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "h");
  });
  mesh->GetPointData()->GetArray("size")->SetName("h");
  const Outcome renamed = Smooth(mesh, [](vtkElasticQuadSmoother* smoother) {
    smoother->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "h");
  });
  EXPECT_TRUE(renamed.Errors.empty());
  EXPECT_EQ(renamed.Output->GetNumberOfCells(), 9);
}

TEST(BadInput, NonPositiveOrNonFiniteSizesAreRejected)
{
  const std::pair<double, const char*> cases[] = { { 0.0, "0" }, { -1.0, "-1" },
    { std::numeric_limits<double>::quiet_NaN(), "nan" },
    { std::numeric_limits<double>::infinity(), "inf" } };
  for (const auto& [bad, printed] : cases)
  {
    auto mesh = MakeGrid(3, 3, 0.1);
    SetSize(mesh, 5, bad);
    SCOPED_TRACE(bad);
    ExpectRejected(mesh, std::string("the size array 'size' has the value ") + printed +
        " at point 5; sizes must be finite and positive");
  }
}

TEST(BadInput, MultiComponentSizeIsRejected)
{
  auto mesh = MakeGrid(3, 3, 0.1);
  vtkNew<vtkDoubleArray> size;
  size->SetName("size");
  size->SetNumberOfComponents(2);
  size->SetNumberOfTuples(mesh->GetNumberOfPoints());
  size->Fill(1.0);
  mesh->GetPointData()->AddArray(size);
  ExpectRejected(mesh, "the size array 'size' has 2 components; it needs exactly 1");
}

TEST(BadInput, NonFiniteCoordinatesAreRejected)
{
  auto mesh = MakeGrid(3, 3, 0.1);
  mesh->GetPoints()->SetPoint(6, std::numeric_limits<double>::quiet_NaN(), 1.0, 0.0);
  ExpectRejected(mesh, "point 6 has a non-finite coordinate (NaN or infinity)");
  mesh->GetPoints()->SetPoint(6, 1.0, std::numeric_limits<double>::infinity(), 0.0);
  ExpectRejected(mesh, "point 6 has a non-finite coordinate (NaN or infinity)");
}

// The output keeps the input's point type and is checked as stored, which the core does
// for float and double only.
TEST(BadInput, PointsOtherThanFloatOrDoubleAreRejected)
{
  auto mesh = MakeGrid(3, 3, 0.0);
  vtkNew<vtkPoints> integers;
  integers->SetDataTypeToInt();
  integers->DeepCopy(mesh->GetPoints());
  mesh->SetPoints(integers);
  ExpectRejected(mesh, "the points are of type int; only float and double points can be smoothed");
}

// A mesh out of its plane was refused before surfaces were supported; now it is smoothed on
// its surface (TestSurfaceInput.cxx), and its bad forms are refused there.
TEST(BadInput, NonPlanarMeshIsSmoothedOnItsSurfaceNotRejected)
{
  auto mesh = MakeGrid(3, 3, 0.1);
  double p[3];
  mesh->GetPoint(5, p);
  mesh->GetPoints()->SetPoint(5, p[0], p[1], 0.3);
  const Outcome run = Smooth(mesh);
  EXPECT_TRUE(run.Errors.empty()) << run.Errors.front();
  ASSERT_EQ(run.Output->GetNumberOfPoints(), mesh->GetNumberOfPoints());
  double q[3];
  run.Output->GetPoint(6, q);
  mesh->GetPoint(6, p);
  EXPECT_TRUE(p[0] != q[0] || p[1] != q[1] || p[2] != q[2]) << "an interior point moved";
}

TEST(BadInput, EdgeSharedByThreeQuadsIsRejected)
{
  auto mesh = MakeGrid(2, 1, 0.0);
  // A third quad on the edge between points 1 and 4 (shared by the two grid quads already).
  const vtkIdType extra = mesh->GetPoints()->InsertNextPoint(1.0, 0.5, 0.0);
  const vtkIdType extra2 = mesh->GetPoints()->InsertNextPoint(1.5, 0.5, 0.0);
  vtkDataArray::SafeDownCast(mesh->GetPointData()->GetArray("size"))->InsertNextTuple1(1.0);
  vtkDataArray::SafeDownCast(mesh->GetPointData()->GetArray("size"))->InsertNextTuple1(1.0);
  const vtkIdType quad[4] = { 1, 4, extra2, extra };
  mesh->GetPolys()->InsertNextCell(4, quad);
  ExpectRejected(
    mesh, "the edge between points 1 and 4 is shared by 3 quads (at most 2 allowed)");
}

TEST(BadInput, DegenerateQuadIsRejected)
{
  auto mesh = MakeGrid(2, 2, 0.0);
  const vtkIdType quad[4] = { 0, 1, 1, 3 };
  mesh->GetPolys()->InsertNextCell(4, quad);
  ExpectRejected(mesh, "cell 4 uses point 1 twice (a degenerate quad)");
}

TEST(BadInput, MissingFixedPointArrayIsRejected)
{
  auto mesh = MakeGrid(3, 3, 0.1);
  ExpectRejected(mesh, "no point array named 'pins' for the fixed points",
    [](vtkElasticQuadSmoother* smoother) {
      smoother->SetInputArrayToProcess(1, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "pins");
    });
}

// A mask of `tuples` values and `components` components named `name`, in point or cell
// data, pinning its first value.
void AddMask(vtkPolyData* mesh, const char* name, vtkIdType tuples, int components = 1,
  bool cellData = false)
{
  vtkNew<vtkIntArray> mask;
  mask->SetName(name);
  mask->SetNumberOfComponents(components);
  mask->SetNumberOfTuples(tuples);
  mask->Fill(0);
  if (tuples > 0)
  {
    mask->SetComponent(0, 0, 1);
  }
  (cellData ? static_cast<vtkDataSetAttributes*>(mesh->GetCellData())
            : static_cast<vtkDataSetAttributes*>(mesh->GetPointData()))
    ->AddArray(mask);
}

void ChoosePins(vtkElasticQuadSmoother* smoother, int association)
{
  smoother->SetInputArrayToProcess(1, 0, 0, association, "pins");
}

TEST(BadInput, FixedPointArrayOfTheWrongLengthIsRejected)
{
  // In memory nothing guarantees one value per point (a reader would refuse such a file):
  // a short mask must not be read past its end, a long one not silently cut.
  for (const vtkIdType values : { vtkIdType(0), vtkIdType(1), vtkIdType(15), vtkIdType(17) })
  {
    auto mesh = MakeGrid(3, 3, 0.1); // 16 points
    AddMask(mesh, "pins", values);
    SCOPED_TRACE(values);
    ExpectRejected(mesh,
      "the fixed-point array 'pins' has " + std::to_string(values) + " values for 16 points",
      [](vtkElasticQuadSmoother* smoother) {
        ChoosePins(smoother, vtkDataObject::FIELD_ASSOCIATION_POINTS);
      });
  }
}

TEST(BadInput, MultiComponentFixedPointArrayIsRejected)
{
  auto mesh = MakeGrid(3, 3, 0.1);
  AddMask(mesh, "pins", mesh->GetNumberOfPoints(), 3);
  ExpectRejected(mesh, "the fixed-point array 'pins' has 3 components; it needs exactly 1",
    [](vtkElasticQuadSmoother* smoother) {
      ChoosePins(smoother, vtkDataObject::FIELD_ASSOCIATION_POINTS);
    });
}

TEST(BadInput, CellDataFixedPointArrayIsNotTaken)
{
  const std::string notPointData = "the fixed-point array 'pins' is a cell array; the fixed "
                                   "points need a point array (one value per point)";
  // Only a cell array of that name: asked for in cell data (or points-then-cells, which falls
  // back on it), it is named as the wrong kind; asked for in point data, it is not found.
  {
    auto mesh = MakeGrid(3, 3, 0.1);
    AddMask(mesh, "pins", mesh->GetNumberOfCells(), 1, true);
    for (const int association :
      { vtkDataObject::FIELD_ASSOCIATION_CELLS, vtkDataObject::FIELD_ASSOCIATION_POINTS_THEN_CELLS })
    {
      SCOPED_TRACE(association);
      ExpectRejected(mesh, notPointData,
        [association](vtkElasticQuadSmoother* smoother) { ChoosePins(smoother, association); });
    }
    ExpectRejected(mesh, "no point array named 'pins' for the fixed points",
      [](vtkElasticQuadSmoother* smoother) {
        ChoosePins(smoother, vtkDataObject::FIELD_ASSOCIATION_POINTS);
      });
  }
  // A point and a cell array of that name: the user's choice of the cell one is not
  // silently replaced by the point one.
  {
    auto mesh = MakeGrid(3, 3, 0.1);
    AddMask(mesh, "pins", mesh->GetNumberOfPoints());
    AddMask(mesh, "pins", mesh->GetNumberOfCells(), 1, true);
    ExpectRejected(mesh, notPointData, [](vtkElasticQuadSmoother* smoother) {
      ChoosePins(smoother, vtkDataObject::FIELD_ASSOCIATION_CELLS);
    });
    const Outcome points = Smooth(mesh, [](vtkElasticQuadSmoother* smoother) {
      ChoosePins(smoother, vtkDataObject::FIELD_ASSOCIATION_POINTS);
    });
    EXPECT_TRUE(points.Errors.empty());
    EXPECT_EQ(points.Output->GetNumberOfCells(), 9);
  }
}

TEST(FixableInput, ClockwiseCellIsReorientedWithAWarning)
{
  auto mesh = MakeGrid(4, 4, 0.1);
  // Reverse cell 5's order: {a, b, c, d} -> {a, d, c, b}.
  vtkNew<vtkCellArray> polys;
  vtkIdType count;
  const vtkIdType* ids;
  vtkIdType cell = 0;
  for (mesh->GetPolys()->InitTraversal(); mesh->GetPolys()->GetNextCell(count, ids); ++cell)
  {
    const vtkIdType reversed[4] = { ids[0], ids[3], ids[2], ids[1] };
    polys->InsertNextCell(4, cell == 5 ? reversed : ids);
  }
  mesh->SetPolys(polys);
  const Outcome outcome = Smooth(mesh);
  EXPECT_TRUE(outcome.Errors.empty());
  ASSERT_EQ(outcome.Warnings.size(), 1u);
  EXPECT_NE(outcome.Warnings[0].find("1 of 16 quads were clockwise"), std::string::npos)
    << outcome.Warnings[0];
  EXPECT_EQ(CountInvertedQuads(outcome.Output), 0);
}

TEST(FixableInput, WhollyClockwiseMeshIsReoriented)
{
  auto mesh = MakeGrid(4, 4, 0.1);
  for (vtkIdType c = 0; c < mesh->GetNumberOfPolys(); ++c)
  {
    mesh->GetPolys()->ReverseCellAtId(c);
  }
  const Outcome outcome = Smooth(mesh);
  EXPECT_TRUE(outcome.Errors.empty());
  ASSERT_EQ(outcome.Warnings.size(), 1u);
  EXPECT_NE(outcome.Warnings[0].find("16 of 16 quads"), std::string::npos);
  EXPECT_EQ(CountInvertedQuads(outcome.Output), 0);
  EXPECT_LT(Summary(outcome.Output, 1, "MeanOddyDistortion"),
    Summary(outcome.Output, 0, "MeanOddyDistortion"));
}

TEST(FixableInput, EmptyInputGivesEmptyOutput)
{
  vtkNew<vtkPolyData> empty;
  const Outcome outcome = Smooth(empty);
  EXPECT_TRUE(outcome.Errors.empty());
  EXPECT_TRUE(outcome.Warnings.empty());
  EXPECT_EQ(outcome.Output->GetNumberOfPoints(), 0);
  EXPECT_EQ(outcome.Output->GetNumberOfCells(), 0);
}
} // namespace
