// libFuzzer target: arbitrary bytes -> a vtkPolyData or a vtkUnstructuredGrid ->
// vtkElasticQuadSmoother::Update(). Where FuzzCore replays the filter's checks without VTK,
// this one runs the filter itself: the VTK-side reading of cells, points and arrays, the
// array lookups, the exception barrier and the output.
//
// Input: bytes 0 and 1 choose the VTK-side oddities (below); the rest is a mesh in
// MeshBytes.h's encoding (points, polys of 3-6 points with possibly bad ids, a size array
// possibly of the wrong length, pins, method, sweep mode, sweep cap). Byte 0:
//   bits 0-1  fixed-point mask: 0 none; 1 the pins as a point array of one value per point;
//             2 the same but one value short (bit 2 clear) or one too many (bit 2 set);
//             3 a cell array of one value per cell
//   bit 3     one or two line cells as well        bit 4  float points (else double)
//   bit 5     the sizes as a float array           bit 6  a vertex cell as well
//   bit 7     a second component in the size array
// Byte 1:
//   bit 0     a vtkUnstructuredGrid (else a vtkPolyData): 4 ids a VTK_QUAD, 3 a VTK_TRIANGLE,
//             more a VTK_POLYGON, the lines VTK_LINE (2 ids) and VTK_POLY_LINE (3 ids)
//   bit 1     (grid) one cell, number byte 1 >> 3 modulo the cells, given a type whose point
//             count its ids do not have: a quad's as VTK_TRIANGLE, any other's as VTK_QUAD
//   bit 2     (grid, with lines) the 3-id line as a VTK_LINE, which has exactly 2
//
// A finding (abort) is a crash, a sanitizer report, an exception out of Update(), or a broken
// promise: an error must leave the output empty; a run without one must give as many points
// and cells as the input, boundary, pinned and unused points bit for bit as they came, finite
// coordinates, no more inverted cells than the input (QualitySummary InvertedCells); an input
// that is bad on the VTK side (wrong mask, lines, vertices, wrong sizes, a cell whose point
// count its type cannot have) must be an error.
#include "MeshBytes.h"

#include "vtkElasticQuadSmoother.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkLogger.h"
#include "vtkNew.h"
#include "vtkOutputWindow.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkCellType.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <utility>
#include <vector>

namespace
{
void Finding(const char* what)
{
  std::fprintf(stderr, "FuzzFilter: %s\n", what);
  std::abort();
}

// Counts the errors the filter reports (an observed event is not printed).
class ErrorCounter : public vtkCommand
{
public:
  static ErrorCounter* New() { return new ErrorCounter; }
  void Execute(vtkObject*, unsigned long event, void*) override
  {
    if (event == vtkCommand::ErrorEvent)
    {
      ++this->Errors;
    }
  }
  int Errors = 0;
};

double SummaryInvertedCells(vtkPointSet* output, int row)
{
  vtkDataArray* summary = output->GetFieldData()->GetArray("QualitySummary");
  if (!summary || summary->GetNumberOfTuples() != 2)
  {
    Finding("a successful run without a two-tuple QualitySummary");
  }
  for (int c = 0; c < summary->GetNumberOfComponents(); ++c)
  {
    const char* name = summary->GetComponentName(c);
    if (name && std::strcmp(name, "InvertedCells") == 0)
    {
      return summary->GetComponent(row, c);
    }
  }
  Finding("QualitySummary has no InvertedCells component");
  return 0.0;
}

bool SameBits(const double a[3], const double b[3])
{
  return std::memcmp(a, b, 3 * sizeof(double)) == 0;
}
} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  // One thread, deterministic: the filter honours an explicit backend choice.
  setenv("VTK_SMP_BACKEND_IN_USE", "Sequential", 1);
  // The executive's "returned failure" and any other VTK message: not on stderr (VTK logs
  // an unobserved error both through vtkLogger and the output window).
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  vtkOutputWindow::GetInstance()->SetDisplayModeToNever();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if (size < 2)
  {
    return 0;
  }
  const std::uint8_t options = data[0];
  const std::uint8_t container = data[1];
  const ElasticQuadFuzz::DecodedMesh decoded = ElasticQuadFuzz::DecodeMesh(data + 2, size - 2);
  const vtkIdType numberOfPoints = static_cast<vtkIdType>(decoded.Points.size());
  const int maskMode = options & 3;
  const bool maskTooLong = options & 4;
  const bool withLines = options & 8;
  const bool floatPoints = options & 16;
  const bool floatSizes = options & 32;
  const bool withVertex = options & 64;
  const bool twoComponentSizes = options & 128;
  const bool asGrid = container & 1;
  const bool brokenCell = asGrid && (container & 2) && !decoded.Cells.empty();
  const std::size_t brokenIndex = decoded.Cells.empty() ? 0 : (container >> 3) % decoded.Cells.size();

  vtkNew<vtkPoints> points;
  points->SetDataType(floatPoints ? VTK_FLOAT : VTK_DOUBLE);
  for (const auto& p : decoded.Points)
  {
    points->InsertNextPoint(p.x(), p.y(), p.z());
  }
  // The vertex and line cells: their ids, and whether the grid stores the 3-id line as a
  // VTK_LINE (a broken cell).
  std::vector<std::vector<vtkIdType>> vertexCells, lineCells;
  if (withVertex)
  {
    vertexCells.push_back({ 0 });
  }
  if (withLines)
  {
    lineCells.push_back({ 0, numberOfPoints - 1 });
    if (numberOfPoints > 2)
    {
      lineCells.push_back({ 0, 1, 2 });
    }
  }
  const bool brokenLine = asGrid && (container & 4) && lineCells.size() == 2;
  bool quadsAndTriangles = true;
  for (const auto& cell : decoded.Cells)
  {
    quadsAndTriangles = quadsAndTriangles && (cell.size() == 4 || cell.size() == 3);
  }
  vtkSmartPointer<vtkPointSet> input;
  if (asGrid)
  {
    // The grid's cells in the order vtkPolyData would number them: verts, lines, polys.
    auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
    grid->SetPoints(points);
    grid->Allocate(static_cast<vtkIdType>(decoded.Cells.size() + 3));
    for (const auto& ids : vertexCells)
    {
      grid->InsertNextCell(VTK_VERTEX, 1, ids.data());
    }
    for (const auto& ids : lineCells)
    {
      const int type = ids.size() == 2 || brokenLine ? VTK_LINE : VTK_POLY_LINE;
      grid->InsertNextCell(type, static_cast<vtkIdType>(ids.size()), ids.data());
    }
    for (std::size_t c = 0; c < decoded.Cells.size(); ++c)
    {
      const std::vector<vtkIdType> ids(decoded.Cells[c].begin(), decoded.Cells[c].end());
      int type = ids.size() == 4 ? VTK_QUAD : ids.size() == 3 ? VTK_TRIANGLE : VTK_POLYGON;
      if (brokenCell && c == brokenIndex)
      {
        type = ids.size() == 4 ? VTK_TRIANGLE : VTK_QUAD;
      }
      grid->InsertNextCell(type, static_cast<vtkIdType>(ids.size()), ids.data());
    }
    input = grid;
  }
  else
  {
    auto polyData = vtkSmartPointer<vtkPolyData>::New();
    polyData->SetPoints(points);
    vtkNew<vtkCellArray> polys;
    for (const auto& cell : decoded.Cells)
    {
      std::vector<vtkIdType> ids(cell.begin(), cell.end());
      polys->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    }
    polyData->SetPolys(polys);
    for (auto [cells, kind] : { std::make_pair(&lineCells, 1), std::make_pair(&vertexCells, 0) })
    {
      if (cells->empty())
      {
        continue;
      }
      vtkNew<vtkCellArray> array;
      for (const auto& ids : *cells)
      {
        array->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
      }
      kind == 1 ? polyData->SetLines(array) : polyData->SetVerts(array);
    }
    input = polyData;
  }
  vtkSmartPointer<vtkDataArray> sizes;
  if (floatSizes)
  {
    sizes = vtkSmartPointer<vtkFloatArray>::New();
  }
  else
  {
    sizes = vtkSmartPointer<vtkDoubleArray>::New();
  }
  sizes->SetName("size");
  sizes->SetNumberOfComponents(twoComponentSizes ? 2 : 1);
  sizes->SetNumberOfTuples(static_cast<vtkIdType>(decoded.Sizes.size()));
  for (std::size_t i = 0; i < decoded.Sizes.size(); ++i)
  {
    for (int c = 0; c < sizes->GetNumberOfComponents(); ++c)
    {
      sizes->SetComponent(static_cast<vtkIdType>(i), c, decoded.Sizes[i]);
    }
  }
  input->GetPointData()->AddArray(sizes);
  std::vector<std::uint8_t> pinned(numberOfPoints, 0);
  if (maskMode != 0)
  {
    vtkNew<vtkIntArray> mask;
    mask->SetName("pins");
    const vtkIdType tuples = maskMode == 3 ? input->GetNumberOfCells()
      : maskMode == 2                      ? numberOfPoints + (maskTooLong ? 1 : -1)
                                           : numberOfPoints;
    mask->SetNumberOfTuples(tuples);
    for (vtkIdType i = 0; i < tuples; ++i)
    {
      const std::uint8_t pin = i < static_cast<vtkIdType>(decoded.Pinned.size())
        ? decoded.Pinned[static_cast<std::size_t>(i)]
        : static_cast<std::uint8_t>(i % 3 == 0);
      mask->SetValue(i, pin);
      if (maskMode == 1)
      {
        pinned[static_cast<std::size_t>(i)] = pin;
      }
    }
    (maskMode == 3 ? static_cast<vtkDataSetAttributes*>(input->GetCellData())
                   : static_cast<vtkDataSetAttributes*>(input->GetPointData()))
      ->AddArray(mask);
  }

  vtkNew<ErrorCounter> errors;
  vtkNew<vtkElasticQuadSmoother> smoother;
  smoother->AddObserver(vtkCommand::ErrorEvent, errors);
  smoother->AddObserver(vtkCommand::WarningEvent, errors);
  smoother->SetInputData(input);
  if (maskMode != 0)
  {
    // Points-then-cells: a cell array of that name is found, and must be refused.
    smoother->SetInputArrayToProcess(
      1, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS_THEN_CELLS, "pins");
  }
  smoother->SetMethod(static_cast<int>(decoded.Method));
  smoother->SetSweepMode(static_cast<int>(decoded.Mode));
  smoother->SetMaximumNumberOfSweeps(decoded.MaximumSweeps < 5 ? decoded.MaximumSweeps : 5);
  smoother->SetNumberOfThreads(1);
  try
  {
    smoother->Update();
  }
  catch (...)
  {
    Finding("an exception left Update()");
  }
  vtkPointSet* output = vtkPointSet::SafeDownCast(smoother->GetOutputDataObject(0));
  if (!output || std::strcmp(output->GetClassName(), input->GetClassName()) != 0)
  {
    Finding("the output is not of the input's type");
  }

  const vtkIdType numberOfCells = input->GetNumberOfCells();
  if (errors->Errors > 0)
  {
    if (output->GetNumberOfPoints() != 0 || output->GetNumberOfCells() != 0)
    {
      Finding("an error left a non-empty output");
    }
    return 0;
  }
  // Without a quad nothing is smoothed: the points stay where they were (checked below) and
  // there is no QualitySummary; without a quad or a triangle the size array and the mask are
  // not read either (as for a rank's empty piece; ROBUSTNESS.md, "cells but no quad").
  const bool anyQuad = std::any_of(decoded.Cells.begin(), decoded.Cells.end(),
    [](const std::vector<ElasticQuad::Index>& cell) { return cell.size() == 4; });
  const bool anyQuadOrTriangle = std::any_of(decoded.Cells.begin(), decoded.Cells.end(),
    [](const std::vector<ElasticQuad::Index>& cell) { return cell.size() == 4 || cell.size() == 3; });
  if (numberOfCells > 0)
  {
    // Vertex and line cells are accepted (they pass through and pin their points), and so are
    // triangles (smoothed with the quads).
    const bool badArrays = maskMode >= 2 || twoComponentSizes ||
      static_cast<vtkIdType>(decoded.Sizes.size()) != numberOfPoints;
    const bool badOnTheVTKSide =
      (anyQuadOrTriangle && badArrays) || !quadsAndTriangles || brokenCell || brokenLine;
    if (badOnTheVTKSide)
    {
      Finding("a bad mask, size array or cell type was accepted without an error");
    }
  }
  if (output->GetNumberOfPoints() != numberOfPoints || output->GetNumberOfCells() != numberOfCells)
  {
    Finding("a run without an error changed the number of points or cells");
  }
  if (numberOfCells == 0)
  {
    return 0;
  }

  // Which points may move: interior points of the quads that are not pinned.
  std::vector<int> uses(static_cast<std::size_t>(numberOfPoints), 0);
  std::map<std::pair<vtkIdType, vtkIdType>, int> edgeUses;
  for (const auto& cell : decoded.Cells)
  {
    for (std::size_t i = 0; i < cell.size(); ++i)
    {
      const vtkIdType a = cell[i];
      const vtkIdType b = cell[(i + 1) % cell.size()];
      ++uses[static_cast<std::size_t>(a)];
      ++edgeUses[{ a < b ? a : b, a < b ? b : a }];
    }
  }
  std::vector<std::uint8_t> fixed(static_cast<std::size_t>(numberOfPoints), 0);
  for (vtkIdType v = 0; v < numberOfPoints; ++v)
  {
    fixed[v] = uses[v] == 0 || pinned[v];
  }
  // The points of vertex and line cells never move, nor those of triangles under a baseline
  // (only the elastic method has springs for triangles).
  const bool trianglesMove = decoded.Method == ElasticQuad::SmoothingMethod::Elastic;
  for (const auto& cell : decoded.Cells)
  {
    for (std::size_t i = 0; !trianglesMove && cell.size() == 3 && i < 3; ++i)
    {
      fixed[cell[i]] = 1;
    }
  }
  for (const auto* cells : { &vertexCells, &lineCells })
  {
    for (const auto& ids : *cells)
    {
      for (const vtkIdType id : ids)
      {
        if (id >= 0 && id < numberOfPoints)
        {
          fixed[id] = 1;
        }
      }
    }
  }
  for (const auto& [edge, count] : edgeUses)
  {
    if (count == 1)
    {
      fixed[edge.first] = fixed[edge.second] = 1;
    }
  }
  for (vtkIdType v = 0; v < numberOfPoints; ++v)
  {
    double before[3], after[3];
    input->GetPoint(v, before);
    output->GetPoint(v, after);
    if (fixed[v] && !SameBits(before, after))
    {
      Finding("a boundary, pinned or unused point moved");
    }
    if (uses[v] > 0 && !(std::isfinite(after[0]) && std::isfinite(after[1]) && std::isfinite(after[2])))
    {
      Finding("a coordinate became non-finite");
    }
  }
  if (anyQuad && SummaryInvertedCells(output, 1) > SummaryInvertedCells(output, 0))
  {
    Finding("the number of inverted cells rose");
  }
  return 0;
}
