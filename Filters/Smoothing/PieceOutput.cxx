#include "PieceOutput.h"

#include "Pipeline/SummaryRow.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace ElasticQuadPiece
{
namespace
{
using ElasticQuad::PieceResult;
using ElasticQuad::RunReport;

constexpr int NumberOfCellMeasures = 3; // PieceResult::CellValues per cell
const char* const CellMeasureNames[NumberOfCellMeasures] = { "OddyDistortion", "SideSizeError",
  "GrowthError" };

// The points of the input's cells by cell id, without building the polydata's cell map.
class InputCells
{
public:
  explicit InputCells(vtkPointSet* input)
    : PolyData(vtkPolyData::SafeDownCast(input))
    , Grid(vtkUnstructuredGrid::SafeDownCast(input))
  {
    if (this->PolyData)
    {
      this->FirstLine = this->PolyData->GetNumberOfVerts();
      this->FirstPoly = this->FirstLine + this->PolyData->GetNumberOfLines();
    }
  }

  /// Vertex and line cells: the cells that pass through unsmoothed.
  bool PassesThrough(vtkIdType id) const
  {
    if (this->PolyData)
    {
      return id < this->FirstPoly;
    }
    const int type = this->Grid->GetCellType(id);
    return type == VTK_VERTEX || type == VTK_POLY_VERTEX || type == VTK_LINE ||
      type == VTK_POLY_LINE;
  }

  bool IsLine(vtkIdType id) const
  {
    if (this->PolyData)
    {
      return id >= this->FirstLine && id < this->FirstPoly;
    }
    const int type = this->Grid->GetCellType(id);
    return type == VTK_LINE || type == VTK_POLY_LINE;
  }

  void Points(vtkIdType id, vtkIdType& size, const vtkIdType*& ids)
  {
    if (!this->PolyData)
    {
      this->Grid->GetCellPoints(id, size, ids, this->Scratch);
    }
    else if (id < this->FirstLine)
    {
      this->PolyData->GetVerts()->GetCellAtId(id, size, ids);
    }
    else if (id < this->FirstPoly)
    {
      this->PolyData->GetLines()->GetCellAtId(id - this->FirstLine, size, ids);
    }
    else
    {
      this->PolyData->GetPolys()->GetCellAtId(id - this->FirstPoly, size, ids);
    }
  }

private:
  vtkPolyData* PolyData;
  vtkUnstructuredGrid* Grid;
  vtkIdType FirstLine = 0;
  vtkIdType FirstPoly = 0;
  vtkNew<vtkIdList> Scratch;
};

using Measures = std::array<double, NumberOfCellMeasures>;

// Fills the measures of the vertex and line cells (see WriteSmoothedMesh). What they touch
// is keyed by a pair of points: a side (a, b) for a segment, (p, p) for a vertex's point;
// only the pairs some vertex or line cell uses are kept, so the memory follows those cells,
// not the mesh.
void FillPassThroughCells(vtkPointSet* input, const InputPiece& piece, const PieceResult& result,
  vtkDoubleArray* const arrays[NumberOfCellMeasures])
{
  InputCells cells(input);
  const vtkIdType numberOfCells = input->GetNumberOfCells();
  const auto numberOfPoints = static_cast<std::uint64_t>(input->GetNumberOfPoints());
  const auto key = [numberOfPoints](vtkIdType a, vtkIdType b) {
    return static_cast<std::uint64_t>(std::min(a, b)) * numberOfPoints +
      static_cast<std::uint64_t>(std::max(a, b));
  };
  const Measures none = { std::nan(""), std::nan(""), std::nan("") };
  std::unordered_map<std::uint64_t, Measures> touched;
  // What one pass-through cell touches, as the keys of `touched`.
  const auto forEachKey = [&](vtkIdType id, auto&& visit) {
    vtkIdType size;
    const vtkIdType* ids;
    cells.Points(id, size, ids);
    const bool line = cells.IsLine(id);
    for (vtkIdType i = 0; i < size; ++i)
    {
      if (!line)
      {
        visit(key(ids[i], ids[i]));
      }
      else if (i + 1 < size)
      {
        visit(key(ids[i], ids[i + 1]));
      }
    }
    if (line && size == 1) // a line of one point touches what its point does
    {
      visit(key(ids[0], ids[0]));
    }
  };
  for (vtkIdType id = 0; id < numberOfCells; ++id)
  {
    if (cells.PassesThrough(id))
    {
      forEachKey(id, [&](std::uint64_t k) { touched.emplace(k, none); });
    }
  }
  if (touched.empty())
  {
    return;
  }
  // std::fmax skips NaN: a cell without a value (a triangle's growth error) adds nothing.
  const auto take = [&](std::uint64_t k, const double* values) {
    const auto found = touched.find(k);
    if (found != touched.end())
    {
      for (int m = 0; m < NumberOfCellMeasures; ++m)
      {
        found->second[m] = std::fmax(found->second[m], values[m]);
      }
    }
  };
  const std::size_t numberOfQuads = piece.QuadCells.size();
  for (std::size_t c = 0; c < numberOfQuads + piece.TriangleCells.size(); ++c)
  {
    const vtkIdType id =
      c < numberOfQuads ? piece.QuadCells[c] : piece.TriangleCells[c - numberOfQuads];
    const double* values = &result.CellValues[NumberOfCellMeasures * c];
    vtkIdType size;
    const vtkIdType* ids;
    cells.Points(id, size, ids);
    for (vtkIdType i = 0; i < size; ++i)
    {
      take(key(ids[i], ids[i]), values);
      take(key(ids[i], ids[(i + 1) % size]), values);
    }
  }
  for (vtkIdType id = 0; id < numberOfCells; ++id)
  {
    if (cells.PassesThrough(id))
    {
      Measures worst = none;
      forEachKey(id, [&](std::uint64_t k) {
        for (int m = 0; m < NumberOfCellMeasures; ++m)
        {
          worst[m] = std::fmax(worst[m], touched[k][m]);
        }
      });
      for (int m = 0; m < NumberOfCellMeasures; ++m)
      {
        arrays[m]->SetValue(id, worst[m]);
      }
    }
  }
}

// {a, b, c, d} -> {a, d, c, b} and {a, b, c} -> {a, c, b} for the cells the run re-oriented.
void ReorientFlippedCells(vtkPointSet* input, const InputPiece& piece, const PieceResult& result,
  vtkPointSet* output)
{
  auto* polyData = vtkPolyData::SafeDownCast(output);
  auto* grid = vtkUnstructuredGrid::SafeDownCast(output);
  vtkNew<vtkCellArray> cells;
  cells->DeepCopy(polyData ? polyData->GetPolys() : grid->GetCells());
  // Poly cell ids come after the vertex and line cells.
  const vtkIdType offset =
    polyData ? polyData->GetNumberOfVerts() + polyData->GetNumberOfLines() : 0;
  const std::size_t quads = piece.QuadCells.size();
  for (std::size_t c = 0; c < result.Flipped.size(); ++c)
  {
    if (result.Flipped[c])
    {
      const vtkIdType id =
        (c < quads ? piece.QuadCells[c] : piece.TriangleCells[c - quads]) - offset;
      vtkIdType size;
      const vtkIdType* corners;
      cells->GetCellAtId(id, size, corners);
      vtkIdType reversed[4] = { corners[0], corners[size - 1], corners[size - 2], 0 };
      if (size == 4)
      {
        reversed[3] = corners[1];
      }
      cells->ReplaceCellAtId(id, size, reversed);
    }
  }
  if (polyData)
  {
    polyData->SetPolys(cells);
  }
  else
  {
    grid->SetCells(vtkUnstructuredGrid::SafeDownCast(input)->GetCellTypesArray(), cells);
  }
}

void WriteCellMeasures(vtkPointSet* input, const InputPiece& piece, const PieceResult& result,
  vtkPointSet* output)
{
  const vtkIdType numberOfCells = input->GetNumberOfCells();
  vtkNew<vtkDoubleArray> arrays[NumberOfCellMeasures];
  vtkDoubleArray* const filled[NumberOfCellMeasures] = { arrays[0], arrays[1], arrays[2] };
  const std::size_t numberOfQuads = piece.QuadCells.size();
  for (int m = 0; m < NumberOfCellMeasures; ++m)
  {
    arrays[m]->SetName(CellMeasureNames[m]);
    arrays[m]->SetNumberOfTuples(numberOfCells);
    std::fill_n(arrays[m]->GetPointer(0), numberOfCells, std::nan(""));
    for (std::size_t c = 0; c < numberOfQuads + piece.TriangleCells.size(); ++c)
    {
      const vtkIdType id =
        c < numberOfQuads ? piece.QuadCells[c] : piece.TriangleCells[c - numberOfQuads];
      arrays[m]->SetValue(id, result.CellValues[NumberOfCellMeasures * c + m]);
    }
  }
  FillPassThroughCells(input, piece, result, filled);
  for (int m = 0; m < NumberOfCellMeasures; ++m)
  {
    output->GetCellData()->AddArray(arrays[m]);
  }
  // What ParaView colours the output by when it is shown. It takes active point scalars
  // first (the sample meshes' size), so the point data keeps its arrays but loses that flag.
  output->GetCellData()->SetActiveScalars(CellMeasureNames[0]);
  output->GetPointData()->SetActiveAttribute(-1, vtkDataSetAttributes::SCALARS);
}

void WriteFieldData(vtkPointSet* input, const RunReport& report, vtkPointSet* output)
{
  vtkNew<vtkDoubleArray> summary;
  summary->SetName("QualitySummary");
  summary->SetNumberOfComponents(ElasticQuad::NumberOfSummaryFigures);
  for (int c = 0; c < ElasticQuad::NumberOfSummaryFigures; ++c)
  {
    summary->SetComponentName(c, ElasticQuad::SummaryFigureNames[c]);
  }
  summary->SetNumberOfTuples(2);
  std::copy(report.Summary.begin(), report.Summary.end(), summary->GetPointer(0));
  vtkNew<vtkFieldData> fieldData;
  fieldData->ShallowCopy(input->GetFieldData());
  fieldData->AddArray(summary);
  vtkNew<vtkStringArray> sizeSource;
  sizeSource->SetName("SizeSource");
  sizeSource->InsertNextValue(report.SizeDescription);
  fieldData->AddArray(sizeSource);
  vtkNew<vtkIntArray> sweepRanks;
  sweepRanks->SetName("SweepRanks");
  sweepRanks->InsertNextValue(report.SweepRanks);
  fieldData->AddArray(sweepRanks);
  output->SetFieldData(fieldData);
}
} // namespace

void WriteSmoothedMesh(vtkPointSet* input, const InputPiece& piece, PieceResult& result,
  const RunReport& report, vtkPointSet* output)
{
  // Each part of the result is freed once written: beside the output's arrays it would set
  // the filter's peak memory (BENCHMARKS.md, memory).
  output->ShallowCopy(input);
  if (report.Summary.empty())
  {
    return; // nothing was smoothed
  }
  const vtkIdType numberOfPoints = input->GetNumberOfPoints();
  if (std::find(result.Moved.begin(), result.Moved.end(), 1) != result.Moved.end())
  {
    vtkNew<vtkPoints> points;
    points->SetDataType(input->GetPoints()->GetDataType());
    points->DeepCopy(input->GetPoints());
    for (vtkIdType v = 0; v < numberOfPoints; ++v)
    {
      if (result.Moved[v])
      {
        points->SetPoint(v, &result.Points[3 * v]);
      }
    }
    output->SetPoints(points);
  }
  std::vector<double>().swap(result.Points);

  if (std::find(result.Flipped.begin(), result.Flipped.end(), 1) != result.Flipped.end())
  {
    ReorientFlippedCells(input, piece, result, output);
  }
  if (!result.DesiredSize.empty())
  {
    vtkNew<vtkDoubleArray> desiredSize;
    desiredSize->SetName("DesiredSize");
    desiredSize->SetNumberOfTuples(numberOfPoints);
    std::copy(result.DesiredSize.begin(), result.DesiredSize.end(), desiredSize->GetPointer(0));
    output->GetPointData()->AddArray(desiredSize);
    std::vector<double>().swap(result.DesiredSize);
  }
  WriteCellMeasures(input, piece, result, output);
  WriteFieldData(input, report, output);
}

void WriteSummaryTable(const RunReport& report, vtkTable* table)
{
  table->Initialize();
  const vtkIdType rows = report.Summary.empty() ? 0 : 2; // input and output, or nothing
  vtkNew<vtkStringArray> stage;
  stage->SetName("Stage");
  const char* const stages[2] = { "input", "output" };
  for (vtkIdType row = 0; row < rows; ++row)
  {
    stage->InsertNextValue(stages[row]);
  }
  table->AddColumn(stage);
  for (int c = 0; c < ElasticQuad::NumberOfSummaryFigures; ++c)
  {
    vtkNew<vtkDoubleArray> column;
    column->SetName(ElasticQuad::SummaryFigureNames[c]);
    column->SetNumberOfTuples(rows);
    for (vtkIdType row = 0; row < rows; ++row)
    {
      column->SetValue(row, report.Summary[ElasticQuad::NumberOfSummaryFigures * row + c]);
    }
    table->AddColumn(column);
  }
}
} // namespace ElasticQuadPiece
