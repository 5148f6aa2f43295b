// Reading one piece of the input (the whole input in a serial run, a rank's share in a
// distributed one) into the core's MeshPiece, and checking it: every error names the
// piece's own point and cell ids, as the user sees them in the input.
#ifndef ElasticQuad_PieceInput_h
#define ElasticQuad_PieceInput_h

#include "Mesh/MergePieces.h"
#include "Pipeline/PieceSmoothing.h" // PointFlag

#include "vtkDataObject.h"
#include "vtkType.h"

#include <string>
#include <vector>

class vtkDataArray;
class vtkPointSet;

namespace ElasticQuadPiece
{
/// An input array the user selected with SetInputArrayToProcess, as the algorithm's own
/// lookup found it (so with the association the user set), or none.
struct SelectedArray
{
  std::string Name; ///< "" when none was asked for
  vtkDataArray* Array = nullptr;
  int Association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
};

struct PieceOptions
{
  SelectedArray Size;  ///< read when SizeFromArray
  bool SizeFromArray = false;
  SelectedArray Fixed; ///< the fixed-point mask, if Name is set
  bool GlobalIds = false; ///< take the point data's global ids as the points' identity
  bool BoundarySliding = false; ///< line cells flag their points OnLineCell, not PinnedPoint
};

struct InputPiece
{
  ElasticQuad::MeshPiece Mesh;
  std::vector<vtkIdType> QuadCells;     ///< the input cell id of each of Mesh.Quads
  std::vector<vtkIdType> TriangleCells; ///< the input cell id of each of Mesh.Triangles
  int PointType = VTK_DOUBLE;           ///< the input points' data type: float or double
};

/// Reads a vtkPolyData or vtkUnstructuredGrid: its quads and triangles, the points, the sizes
/// (when SizeFromArray), the pins (the fixed-point mask and the points of vertex and line
/// cells; ElasticQuad::PointFlag), and checks that the points are float or double (the
/// output keeps their type, and the result is checked as stored: Pipeline/StoredPoints.h)
/// and that the cells form a valid, planar, consistently orientable mesh. Returns an error
/// message, or "" on success.
std::string ReadInputPiece(vtkPointSet* input, const PieceOptions& options, InputPiece& piece);
} // namespace ElasticQuadPiece

#endif
