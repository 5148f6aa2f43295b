// The filter's outputs as C++ sees them: port 0 the smoothed mesh, of the input's type
// (GetOutput() for a vtkPolyData only, GetPointSetOutput() for both,
// GetUnstructuredGridOutput() for a grid); port 1 the quality summary as a vtkTable; the
// cell array OddyDistortion as the active scalars, so ParaView colours by it.
#include "FilterTestUtilities.h"
#include "vtkElasticQuadSmoother.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <cstring>
#include <string>

namespace
{
// Whether some point of `output` is not where `input` has it.
bool SomePointMoved(vtkPointSet* input, vtkPointSet* output)
{
  for (vtkIdType v = 0; v < input->GetNumberOfPoints(); ++v)
  {
    double a[3], b[3];
    input->GetPoint(v, a);
    output->GetPoint(v, b);
    if (std::memcmp(a, b, sizeof a) != 0)
    {
      return true;
    }
  }
  return false;
}

// The table on port 1 holds the QualitySummary field array of port 0: a "Stage" row per
// tuple, a column per component, the same bits.
void ExpectTableIsTheSummary(vtkTable* table, vtkPointSet* mesh)
{
  ASSERT_NE(table, nullptr);
  vtkDataArray* summary = mesh->GetFieldData()->GetArray("QualitySummary");
  ASSERT_NE(summary, nullptr);
  const int figures = vtkElasticQuadSmoother::GetQualitySummaryNumberOfComponents();
  ASSERT_EQ(table->GetNumberOfColumns(), 1 + figures);
  ASSERT_EQ(table->GetNumberOfRows(), 2);
  auto* stage = vtkStringArray::SafeDownCast(table->GetColumnByName("Stage"));
  ASSERT_NE(stage, nullptr) << "a string column Stage";
  EXPECT_EQ(table->GetColumn(0), stage) << "Stage comes first";
  EXPECT_EQ(stage->GetValue(0), "input");
  EXPECT_EQ(stage->GetValue(1), "output");
  for (int c = 0; c < figures; ++c)
  {
    const char* name = vtkElasticQuadSmoother::GetQualitySummaryComponentName(c);
    EXPECT_STREQ(summary->GetComponentName(c), name);
    auto* column = vtkDoubleArray::SafeDownCast(table->GetColumn(1 + c));
    ASSERT_NE(column, nullptr) << "column " << 1 + c << " is not a vtkDoubleArray";
    EXPECT_STREQ(column->GetName(), name);
    for (int row = 0; row < 2; ++row)
    {
      const double value = column->GetValue(row);
      const double expected = summary->GetComponent(row, c);
      EXPECT_EQ(std::memcmp(&value, &expected, sizeof value), 0)
        << name << " row " << row << ": " << value << " in the table, " << expected
        << " in the field data";
    }
  }
}
} // namespace

TEST(OutputPorts, PortZeroIsTheMeshAndPortOneATable)
{
  vtkNew<vtkElasticQuadSmoother> smoother;
  ASSERT_EQ(smoother->GetNumberOfOutputPorts(), 2);
  EXPECT_STREQ(smoother->GetOutputPortInformation(0)->Get(vtkDataObject::DATA_TYPE_NAME()),
    "vtkPointSet");
  EXPECT_STREQ(smoother->GetOutputPortInformation(1)->Get(vtkDataObject::DATA_TYPE_NAME()),
    "vtkTable");
}

TEST(OutputPorts, AnUnstructuredGridComesOutOfTheGridAccessorOnly)
{
  vtkSmartPointer<vtkUnstructuredGrid> grid = AsUnstructuredGrid(MakeGrid(5, 5, 0.3));
  vtkNew<vtkElasticQuadSmoother> smoother;
  smoother->SetInputData(grid);
  smoother->Update();
  EXPECT_EQ(smoother->GetOutput(), nullptr) << "GetOutput() is vtkPolyDataAlgorithm's";
  vtkUnstructuredGrid* output = smoother->GetUnstructuredGridOutput();
  ASSERT_NE(output, nullptr);
  EXPECT_EQ(smoother->GetPointSetOutput(), output);
  EXPECT_EQ(output->GetNumberOfCells(), grid->GetNumberOfCells());
  EXPECT_TRUE(SomePointMoved(grid, output)) << "the grid was not smoothed";
  ExpectTableIsTheSummary(smoother->GetQualitySummaryOutput(), output);
}

TEST(OutputPorts, PolyDataComesOutOfGetOutputAndThePointSetAccessor)
{
  vtkSmartPointer<vtkPolyData> mesh = MakeGrid(5, 5, 0.3);
  vtkNew<vtkElasticQuadSmoother> smoother;
  smoother->SetInputData(mesh);
  smoother->Update();
  vtkPolyData* output = smoother->GetOutput();
  ASSERT_NE(output, nullptr);
  EXPECT_EQ(smoother->GetPointSetOutput(), output);
  EXPECT_EQ(smoother->GetUnstructuredGridOutput(), nullptr);
  EXPECT_TRUE(SomePointMoved(mesh, output)) << "the mesh was not smoothed";
  ExpectTableIsTheSummary(smoother->GetQualitySummaryOutput(), output);
}

TEST(OutputPorts, TheTableHoldsTheSummaryOfASampleMesh)
{
  vtkSmartPointer<vtkPolyData> mesh = ReadSampleMesh("l_shape.vtp");
  vtkNew<vtkElasticQuadSmoother> smoother;
  smoother->SetInputData(mesh);
  smoother->Update();
  ExpectTableIsTheSummary(smoother->GetQualitySummaryOutput(), smoother->GetPointSetOutput());
}

// An error empties both outputs; an input without quads gives the columns without rows.
TEST(OutputPorts, TheTableIsEmptyOnAnErrorAndHasNoRowsWhenNothingIsSmoothed)
{
  vtkSmartPointer<vtkPolyData> pentagon = MakeGrid(2, 2, 0.0);
  const vtkIdType five[5] = { 0, 1, 2, 5, 4 };
  pentagon->GetPolys()->InsertNextCell(5, five);
  vtkNew<vtkElasticQuadSmoother> smoother;
  vtkNew<MessageRecorder> messages;
  smoother->AddObserver(vtkCommand::ErrorEvent, messages);
  smoother->SetInputData(pentagon);
  smoother->Update();
  ASSERT_EQ(messages->Errors.size(), 1u);
  EXPECT_EQ(smoother->GetPointSetOutput()->GetNumberOfPoints(), 0);
  EXPECT_EQ(smoother->GetQualitySummaryOutput()->GetNumberOfColumns(), 0);

  const int columns = 1 + vtkElasticQuadSmoother::GetQualitySummaryNumberOfComponents();
  vtkNew<vtkPolyData> empty;
  smoother->SetInputData(empty);
  smoother->Update();
  EXPECT_EQ(smoother->GetQualitySummaryOutput()->GetNumberOfColumns(), columns);
  EXPECT_EQ(smoother->GetQualitySummaryOutput()->GetNumberOfRows(), 0);

  vtkSmartPointer<vtkPolyData> verticesOnly = MakeGrid(2, 2, 0.0);
  vtkNew<vtkCellArray> vertices;
  const vtkIdType one[1] = { 4 };
  vertices->InsertNextCell(1, one);
  vtkNew<vtkCellArray> noPolys;
  verticesOnly->SetPolys(noPolys);
  verticesOnly->SetVerts(vertices);
  smoother->SetInputData(verticesOnly);
  smoother->Update();
  EXPECT_EQ(messages->Errors.size(), 1u) << messages->Errors.back();
  EXPECT_EQ(smoother->GetQualitySummaryOutput()->GetNumberOfColumns(), columns);
  EXPECT_EQ(smoother->GetQualitySummaryOutput()->GetNumberOfRows(), 0);
}

// ParaView colours a dataset by its active point scalars first, then by its cell scalars:
// the output keeps every point array of the input but makes OddyDistortion the scalars.
TEST(OutputPorts, OddyDistortionIsTheActiveScalars)
{
  vtkSmartPointer<vtkPolyData> mesh = MakeGrid(4, 4, 0.3);
  mesh->GetPointData()->SetActiveScalars("size");
  vtkNew<vtkElasticQuadSmoother> smoother;
  smoother->SetInputData(mesh);
  smoother->Update();
  vtkPointSet* output = smoother->GetPointSetOutput();
  ASSERT_NE(output->GetCellData()->GetScalars(), nullptr);
  EXPECT_STREQ(output->GetCellData()->GetScalars()->GetName(), "OddyDistortion");
  EXPECT_EQ(output->GetPointData()->GetScalars(), nullptr);
  EXPECT_EQ(output->GetPointData()->GetArray("size"), mesh->GetPointData()->GetArray("size"))
    << "the input's point array is passed on";
  ASSERT_NE(mesh->GetPointData()->GetScalars(), nullptr) << "the input was changed";
  EXPECT_STREQ(mesh->GetPointData()->GetScalars()->GetName(), "size");
}
