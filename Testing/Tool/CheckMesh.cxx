// Verifies that a file written by quadsmooth is a readable mesh of the expected size.
//
//   QuadsmoothCheckMesh FILE POINTS QUADS [REFERENCE [PINNED_ARRAY]]
//   QuadsmoothCheckMesh --same A B | --differ A B
//
// Reads FILE (.vtp or .vtk) with its own error observer and fails (exit 1, one message on
// stderr) unless it has POINTS points, QUADS four-point polys, the "size" point array passed
// through and, when the smoother reported a QualitySummary, its three quality cell arrays.
// With REFERENCE (the input mesh, any format quadsmooth reads) the points on the reference's
// bounding box - the fixture grids' boundary - and the points where PINNED_ARRAY is non-zero
// must be bit-for-bit unchanged: the tool's readers, conversion and writers must not round.
// Every point of a quad must be finite.
// --same and --differ compare the points of two meshes (.vtp or .vtk, or any format quadsmooth
// reads) bit for bit: --same fails unless all are equal (e.g. one thread and two), --differ
// unless one differs (an option that must change the result; a smoother that passes its
// input through fails every such check).
#include "vtkAlgorithm.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataSet.h"
#include "vtkFieldData.h"
#include "vtkGenericDataObjectReader.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataReader.h"
#include "vtkSmartPointer.h"
#include "vtkPointSet.h"
#include "vtkXMLGenericDataObjectReader.h"
#include "vtkXMLPolyDataReader.h"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>

namespace
{
class Failed : public vtkCommand
{
public:
  static Failed* New() { return new Failed; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    this->Error = true;
    this->Message = data ? static_cast<const char*>(data) : "";
  }
  bool Error = false;
  std::string Message;
};

int Fail(const std::string& message)
{
  std::cerr << "QuadsmoothCheckMesh: " << message << "\n";
  return 1;
}

bool EndsWith(const std::string& s, const std::string& tail)
{
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}
vtkSmartPointer<vtkPointSet> ReadReference(const std::string& path, Failed* failed)
{
  vtkSmartPointer<vtkDataObject> data;
  if (EndsWith(path, ".vtk"))
  {
    vtkNew<vtkGenericDataObjectReader> reader;
    reader->AddObserver(vtkCommand::ErrorEvent, failed);
    reader->SetFileName(path.c_str());
    reader->ReadAllScalarsOn();
    reader->ReadAllFieldsOn();
    reader->Update();
    data = reader->GetOutput();
  }
  else
  {
    vtkNew<vtkXMLGenericDataObjectReader> reader;
    reader->AddObserver(vtkCommand::ErrorEvent, failed);
    reader->SetFileName(path.c_str());
    reader->Update();
    data = reader->GetOutput();
  }
  return vtkPointSet::SafeDownCast(data);
}

// Compares the points that must not move, bit for bit.
std::string CompareFixedPoints(vtkPointSet* reference, vtkPolyData* mesh, const char* pinnedName)
{
  if (reference->GetNumberOfPoints() != mesh->GetNumberOfPoints())
  {
    return "the reference has a different number of points";
  }
  double bounds[6];
  reference->GetBounds(bounds);
  vtkDataArray* pinned =
    pinnedName ? reference->GetPointData()->GetArray(pinnedName) : nullptr;
  if (pinnedName && !pinned)
  {
    return std::string("the reference has no point array '") + pinnedName + "'";
  }
  int compared = 0;
  for (vtkIdType v = 0; v < reference->GetNumberOfPoints(); ++v)
  {
    double r[3];
    double m[3];
    reference->GetPoint(v, r);
    mesh->GetPoint(v, m);
    const bool onBox = r[0] == bounds[0] || r[0] == bounds[1] || r[1] == bounds[2] ||
      r[1] == bounds[3];
    const bool isPinned = pinned && pinned->GetComponent(v, 0) != 0;
    if (!onBox && !isPinned)
    {
      continue;
    }
    ++compared;
    if (std::memcmp(r, m, sizeof(r)) != 0)
    {
      return "point " + std::to_string(v) + (isPinned ? " (pinned)" : " (boundary)") +
        " changed: reference (" + std::to_string(r[0]) + ", " + std::to_string(r[1]) + ", " +
        std::to_string(r[2]) + ") output (" + std::to_string(m[0]) + ", " +
        std::to_string(m[1]) + ", " + std::to_string(m[2]) + ")";
    }
  }
  return compared > 0 ? std::string() : std::string("no boundary point to compare");
}
} // namespace

// --same / --differ: 0 when the comparison holds, 1 (with a message) when not.
int ComparePoints(const std::string& mode, const char* pathA, const char* pathB)
{
  vtkNew<Failed> failed;
  auto a = ReadReference(pathA, failed);
  auto b = ReadReference(pathB, failed);
  if (failed->Error || !a || !b)
  {
    return Fail(std::string("cannot read ") + pathA + " or " + pathB + ": " + failed->Message);
  }
  if (a->GetNumberOfPoints() != b->GetNumberOfPoints())
  {
    return mode == "--differ" ? 0 : Fail(std::string(pathA) + " and " + pathB + " differ in point count");
  }
  vtkIdType firstDifferent = -1;
  for (vtkIdType v = 0; v < a->GetNumberOfPoints() && firstDifferent < 0; ++v)
  {
    double p[3];
    double q[3];
    a->GetPoint(v, p);
    b->GetPoint(v, q);
    firstDifferent = std::memcmp(p, q, sizeof(p)) != 0 ? v : -1;
  }
  if (mode == "--same" && firstDifferent >= 0)
  {
    return Fail(std::string(pathA) + " and " + pathB + " differ at point " +
      std::to_string(firstDifferent) + ": expected the same points bit for bit");
  }
  if (mode == "--differ" && firstDifferent < 0)
  {
    return Fail(std::string(pathA) + " and " + pathB +
      " have the same points bit for bit: expected the run to change them");
  }
  std::cout << pathA << " and " << pathB << ": as expected (" << mode << ")\n";
  return 0;
}

int main(int argc, char* argv[])
{
  if (argc == 4 && (std::string(argv[1]) == "--same" || std::string(argv[1]) == "--differ"))
  {
    return ComparePoints(argv[1], argv[2], argv[3]);
  }
  if (argc < 4 || argc > 6)
  {
    return Fail("usage: QuadsmoothCheckMesh FILE POINTS QUADS [REFERENCE [PINNED_ARRAY]]");
  }
  const std::string path = argv[1];
  const long long points = std::atoll(argv[2]);
  const long long quads = std::atoll(argv[3]);

  vtkNew<Failed> failed;
  vtkSmartPointer<vtkPolyData> mesh;
  if (EndsWith(path, ".vtp"))
  {
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->AddObserver(vtkCommand::ErrorEvent, failed);
    reader->SetFileName(path.c_str());
    reader->Update();
    mesh = reader->GetOutput();
  }
  else if (EndsWith(path, ".vtk"))
  {
    vtkNew<vtkPolyDataReader> reader;
    reader->AddObserver(vtkCommand::ErrorEvent, failed);
    reader->SetFileName(path.c_str());
    reader->ReadAllScalarsOn();
    reader->ReadAllFieldsOn();
    reader->Update();
    mesh = reader->GetOutput();
  }
  else
  {
    return Fail("cannot check " + path + ": not .vtp or .vtk");
  }
  if (failed->Error || !mesh)
  {
    return Fail("cannot read " + path + ": " + failed->Message);
  }
  if (mesh->GetNumberOfPoints() != points)
  {
    return Fail(path + " has " + std::to_string(mesh->GetNumberOfPoints()) + " points, expected " +
      std::to_string(points));
  }
  // (the points of the quads: an unused point passes through as it came, NaN included)
  vtkIdType cellSize = 0;
  const vtkIdType* cellPoints = nullptr;
  vtkCellArray* cells = mesh->GetPolys();
  for (cells->InitTraversal(); cells->GetNextCell(cellSize, cellPoints);)
  {
    for (vtkIdType i = 0; i < cellSize; ++i)
    {
      double p[3];
      mesh->GetPoint(cellPoints[i], p);
      if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      {
        return Fail(path + ": point " + std::to_string(cellPoints[i]) +
          " of a quad has a non-finite coordinate");
      }
    }
  }
  if (mesh->GetNumberOfPolys() != quads || mesh->GetPolys()->IsHomogeneous() != 4)
  {
    return Fail(path + " has " + std::to_string(mesh->GetNumberOfPolys()) +
      " polys (or not all quads), expected " + std::to_string(quads) + " quads");
  }
  // The input's size array passes through; a mesh without one gets its own local size,
  // which the output carries as DesiredSize.
  if (!mesh->GetPointData()->GetArray("size") && !mesh->GetPointData()->GetArray("DesiredSize"))
  {
    return Fail(path + " has neither the input's 'size' point array nor a DesiredSize one");
  }
  if (mesh->GetFieldData()->GetArray("QualitySummary"))
  {
    for (const char* name : { "OddyDistortion", "SideSizeError", "GrowthError" })
    {
      if (!mesh->GetCellData()->GetArray(name))
      {
        return Fail(path + " has a QualitySummary but no '" + std::string(name) + "' cell array");
      }
    }
  }
  if (argc >= 5)
  {
    vtkNew<Failed> referenceFailed;
    auto reference = ReadReference(argv[4], referenceFailed);
    if (referenceFailed->Error || !reference)
    {
      return Fail(std::string("cannot read the reference ") + argv[4]);
    }
    const std::string problem = CompareFixedPoints(reference, mesh, argc >= 6 ? argv[5] : nullptr);
    if (!problem.empty())
    {
      return Fail(path + " vs " + argv[4] + ": " + problem);
    }
  }
  std::cout << path << ": " << mesh->GetNumberOfPoints() << " points, "
            << mesh->GetNumberOfPolys() << " quads\n";
  return 0;
}
