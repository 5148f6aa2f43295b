#include "FilterTestUtilities.h"
#include "vtkElasticQuadSmoother.h"

#include "vtkCellArray.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLPolyDataReader.h"

#include <algorithm>
#include <cstring>
#include <map>
#include <numeric>
#include <random>

vtkSmartPointer<vtkPolyData> MakeGrid(int nx, int ny, double jitter, unsigned seed)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> offset(-jitter, jitter);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> size;
  size->SetName("size");
  for (int j = 0; j <= ny; ++j)
  {
    for (int i = 0; i <= nx; ++i)
    {
      const bool interior = i > 0 && j > 0 && i < nx && j < ny;
      points->InsertNextPoint(
        i + (interior ? offset(random) : 0.0), j + (interior ? offset(random) : 0.0), 0.0);
      size->InsertNextValue(1.0);
    }
  }
  vtkNew<vtkCellArray> polys;
  for (int j = 0; j < ny; ++j)
  {
    for (int i = 0; i < nx; ++i)
    {
      const vtkIdType a = j * (nx + 1) + i;
      const vtkIdType ids[4] = { a, a + 1, a + nx + 2, a + nx + 1 };
      polys->InsertNextCell(4, ids);
    }
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  mesh->GetPointData()->AddArray(size);
  return mesh;
}

vtkSmartPointer<vtkUnstructuredGrid> AsUnstructuredGrid(vtkPolyData* mesh)
{
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->SetPoints(mesh->GetPoints());
  grid->GetPointData()->ShallowCopy(mesh->GetPointData());
  grid->Allocate(mesh->GetNumberOfCells());
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    mesh->GetCellPoints(c, ids);
    grid->InsertNextCell(VTK_QUAD, ids);
  }
  return grid;
}

vtkSmartPointer<vtkPolyData> ReadSampleMesh(const std::string& name)
{
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName((std::string(ELASTICQUAD_DATA_DIR) + "/" + name).c_str());
  reader->Update();
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->DeepCopy(reader->GetOutput());
  return mesh;
}

void MessageRecorder::Execute(vtkObject*, unsigned long event, void* data)
{
  const std::string text = data ? static_cast<const char*>(data) : "";
  (event == vtkCommand::ErrorEvent ? this->Errors : this->Warnings).push_back(text);
}

bool SamePointsBitwise(vtkPolyData* a, vtkPolyData* b, const std::vector<vtkIdType>& ids)
{
  for (const vtkIdType id : ids)
  {
    double pa[3], pb[3];
    a->GetPoint(id, pa);
    b->GetPoint(id, pb);
    if (std::memcmp(pa, pb, sizeof(pa)) != 0)
    {
      return false;
    }
  }
  return true;
}

std::vector<vtkIdType> AllPoints(vtkPolyData* mesh)
{
  std::vector<vtkIdType> ids(mesh->GetNumberOfPoints());
  std::iota(ids.begin(), ids.end(), 0);
  return ids;
}

std::vector<vtkIdType> BoundaryPoints(vtkPolyData* mesh)
{
  std::map<std::pair<vtkIdType, vtkIdType>, int> edgeUses;
  vtkCellArray* polys = mesh->GetPolys();
  vtkIdType size;
  const vtkIdType* ids;
  for (polys->InitTraversal(); polys->GetNextCell(size, ids);)
  {
    for (vtkIdType i = 0; i < size; ++i)
    {
      const vtkIdType a = ids[i];
      const vtkIdType b = ids[(i + 1) % size];
      ++edgeUses[{ std::min(a, b), std::max(a, b) }];
    }
  }
  std::vector<vtkIdType> boundary;
  for (const auto& [edge, uses] : edgeUses)
  {
    if (uses == 1)
    {
      boundary.push_back(edge.first);
      boundary.push_back(edge.second);
    }
  }
  std::sort(boundary.begin(), boundary.end());
  boundary.erase(std::unique(boundary.begin(), boundary.end()), boundary.end());
  return boundary;
}

int CountInvertedQuads(vtkPolyData* mesh)
{
  int inverted = 0;
  vtkCellArray* polys = mesh->GetPolys();
  vtkIdType size;
  const vtkIdType* ids;
  for (polys->InitTraversal(); polys->GetNextCell(size, ids);)
  {
    double p[4][3];
    for (int i = 0; i < 4; ++i)
    {
      mesh->GetPoint(ids[i], p[i]);
    }
    bool bad = false;
    for (int i = 0; i < 4; ++i)
    {
      const double* here = p[i];
      const double* next = p[(i + 1) % 4];
      const double* previous = p[(i + 3) % 4];
      const double cross = (next[0] - here[0]) * (previous[1] - here[1]) -
        (next[1] - here[1]) * (previous[0] - here[0]);
      bad = bad || !(cross > 0.0);
    }
    inverted += bad ? 1 : 0;
  }
  return inverted;
}

double Summary(vtkPolyData* output, int row, const std::string& name)
{
  vtkDataArray* summary = output->GetFieldData()->GetArray("QualitySummary");
  if (!summary)
  {
    return NAN;
  }
  for (int c = 0; c < summary->GetNumberOfComponents(); ++c)
  {
    if (summary->GetComponentName(c) && name == summary->GetComponentName(c))
    {
      return summary->GetComponent(row, c);
    }
  }
  return NAN;
}

Outcome Smooth(vtkPolyData* input, const std::function<void(vtkElasticQuadSmoother*)>& setup)
{
  vtkNew<MessageRecorder> messages;
  vtkNew<vtkElasticQuadSmoother> smoother;
  smoother->AddObserver(vtkCommand::ErrorEvent, messages);
  smoother->AddObserver(vtkCommand::WarningEvent, messages);
  smoother->SetInputData(input);
  if (setup)
  {
    setup(smoother);
  }
  smoother->Update();
  Outcome outcome{ messages->Errors, messages->Warnings, vtkSmartPointer<vtkPolyData>::New() };
  outcome.Output->DeepCopy(smoother->GetOutput());
  return outcome;
}

GridOutcome SmoothGrid(vtkUnstructuredGrid* input)
{
  vtkNew<vtkElasticQuadSmoother> smoother;
  vtkNew<MessageRecorder> recorder;
  smoother->AddObserver(vtkCommand::ErrorEvent, recorder);
  smoother->AddObserver(vtkCommand::WarningEvent, recorder);
  smoother->SetInputData(input);
  smoother->Update();
  GridOutcome outcome{ recorder->Errors, recorder->Warnings, nullptr };
  outcome.Output = vtk::TakeSmartPointer(smoother->GetOutputDataObject(0)->NewInstance());
  outcome.Output->DeepCopy(smoother->GetOutputDataObject(0));
  return outcome;
}
