// Meshes and checks shared by the filter tests.
#ifndef FilterTestUtilities_h
#define FilterTestUtilities_h

#include "vtkCommand.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <functional>
#include <string>
#include <vector>

class vtkElasticQuadSmoother;
class vtkUnstructuredGrid;

/// An nx-by-ny grid of unit-spaced quads (counter-clockwise) with a `size` point array of 1,
/// interior points perturbed by up to `jitter` (seeded).
vtkSmartPointer<vtkPolyData> MakeGrid(int nx, int ny, double jitter, unsigned seed = 7);

/// The same points, point data and quads as a vtkUnstructuredGrid of VTK_QUAD cells.
vtkSmartPointer<vtkUnstructuredGrid> AsUnstructuredGrid(vtkPolyData* mesh);

/// A sample mesh from Data/.
vtkSmartPointer<vtkPolyData> ReadSampleMesh(const std::string& name);

/// Records the text of every error and warning an object emits.
class MessageRecorder : public vtkCommand
{
public:
  static MessageRecorder* New() { return new MessageRecorder; }
  void Execute(vtkObject*, unsigned long event, void* data) override;
  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;
};

/// What one run of the smoother gave: its error and warning messages and a copy of its output.
struct Outcome
{
  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;
  vtkSmartPointer<vtkPolyData> Output;
};

/// Runs a fresh smoother on `input`, after `setup` if given.
Outcome Smooth(vtkPolyData* input, const std::function<void(vtkElasticQuadSmoother*)>& setup = {});

/// What one run of the smoother on a vtkUnstructuredGrid gave (its output is one too).
struct GridOutcome
{
  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;
  vtkSmartPointer<vtkDataObject> Output;
};

/// Runs a fresh smoother on `input`.
GridOutcome SmoothGrid(vtkUnstructuredGrid* input);

/// True when points `ids` of a and b are bitwise identical.
bool SamePointsBitwise(vtkPolyData* a, vtkPolyData* b, const std::vector<vtkIdType>& ids);

/// Every point id of the mesh, 0 .. n-1.
std::vector<vtkIdType> AllPoints(vtkPolyData* mesh);

/// The points on edges used by exactly one quad.
std::vector<vtkIdType> BoundaryPoints(vtkPolyData* mesh);

/// Number of quads with a corner whose local area (counter-clockwise) is <= 0.
int CountInvertedQuads(vtkPolyData* mesh);

/// Component `name` of tuple `row` (0 input, 1 output) of the QualitySummary field array.
double Summary(vtkPolyData* output, int row, const std::string& name);

#endif
