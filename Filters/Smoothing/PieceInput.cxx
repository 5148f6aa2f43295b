#include "PieceInput.h"

#include "CellPointCount.h"

#include "Mesh/Orientation.h"
#include "Mesh/PlanarFrame.h"
#include "Mesh/QuadMesh.h"
#include "Mesh/SurfaceFeatures.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <sstream>

namespace ElasticQuadPiece
{
namespace
{
using namespace ElasticQuad;

const char* const OnlyQuads =
  "only quads and triangles are smoothed (vertex and line cells pass through)";

// A polygon other than a triangle or a quad; `kind` is how the input calls it.
std::string PolygonError(vtkIdType cellId, const std::string& kind, vtkIdType size)
{
  return "cell " + std::to_string(cellId) + " is " + kind + " with " + std::to_string(size) +
    " points; only quads and triangles are accepted (split it into quads and triangles)";
}

// One cell's points: a quad or a triangle goes to the piece, the points of vertex and line
// cells are pinned (a gmsh line element marks a boundary or an embedded curve, a point
// element a geometric point: they stay where they are). With boundary sliding a line's points
// are only flagged (OnLineCell): on the boundary they may slide along it.
struct CellReader
{
  vtkIdType NumberOfPoints;
  InputPiece& Piece;

  std::string CheckIds(vtkIdType cellId, vtkIdType size, const vtkIdType* ids) const
  {
    for (vtkIdType i = 0; i < size; ++i)
    {
      if (ids[i] < 0 || ids[i] >= this->NumberOfPoints)
      {
        return MissingPointMessage(cellId, ids[i]); // before it is narrowed to an Index
      }
    }
    return {};
  }

  std::string AddQuad(vtkIdType cellId, const vtkIdType* ids)
  {
    std::string error = this->CheckIds(cellId, 4, ids);
    if (error.empty())
    {
      this->Piece.Mesh.Quads.push_back({ static_cast<Index>(ids[0]), static_cast<Index>(ids[1]),
        static_cast<Index>(ids[2]), static_cast<Index>(ids[3]) });
      this->Piece.QuadCells.push_back(cellId);
    }
    return error;
  }

  std::string AddTriangle(vtkIdType cellId, const vtkIdType* ids)
  {
    std::string error = this->CheckIds(cellId, 3, ids);
    if (error.empty())
    {
      this->Piece.Mesh.Triangles.push_back({ static_cast<Index>(ids[0]),
        static_cast<Index>(ids[1]), static_cast<Index>(ids[2]) });
      this->Piece.TriangleCells.push_back(cellId);
    }
    return error;
  }

  std::string Pin(
    vtkIdType cellId, vtkIdType size, const vtkIdType* ids, std::uint8_t flag = PinnedPoint)
  {
    std::string error = this->CheckIds(cellId, size, ids);
    std::vector<std::uint8_t>& pinned = this->Piece.Mesh.Pinned;
    for (vtkIdType i = 0; i < size && error.empty(); ++i)
    {
      pinned.resize(this->NumberOfPoints, 0);
      pinned[ids[i]] |= flag;
    }
    return error;
  }

  /// How a line cell's points are flagged.
  std::uint8_t LineFlag = PinnedPoint;
};

// The polys, verts and lines of a vtkPolyData (cell ids: verts, then lines, then polys).
std::string ReadPolyDataCells(vtkPolyData* input, CellReader& reader)
{
  if (input->GetNumberOfStrips() > 0)
  {
    return "the input has " + std::to_string(input->GetNumberOfStrips()) + " triangle strips; " +
      OnlyQuads;
  }
  vtkIdType cellId = 0;
  for (vtkCellArray* cells : { input->GetVerts(), input->GetLines(), input->GetPolys() })
  {
    if (!cells)
    {
      continue;
    }
    const bool polys = cells == input->GetPolys();
    const std::uint8_t flag = cells == input->GetLines() ? reader.LineFlag : PinnedPoint;
    auto iterator = vtk::TakeSmartPointer(cells->NewIterator());
    for (iterator->GoToFirstCell(); !iterator->IsDoneWithTraversal();
         iterator->GoToNextCell(), ++cellId)
    {
      vtkIdType size;
      const vtkIdType* ids;
      iterator->GetCurrentCell(size, ids);
      if (polys && size != 4 && size != 3)
      {
        return PolygonError(cellId, "a polygon", size);
      }
      std::string error = !polys ? reader.Pin(cellId, size, ids, flag)
        : size == 4             ? reader.AddQuad(cellId, ids)
                                : reader.AddTriangle(cellId, ids);
      if (!error.empty())
      {
        return error;
      }
    }
  }
  return {};
}

std::string ReadUnstructuredGridCells(vtkUnstructuredGrid* input, CellReader& reader)
{
  vtkNew<vtkIdList> points;
  for (vtkIdType cellId = 0; cellId < input->GetNumberOfCells(); ++cellId)
  {
    const int type = input->GetCellType(cellId);
    vtkIdType size;
    const vtkIdType* ids;
    input->GetCellPoints(cellId, size, ids, points);
    // Before its ids are read as a quad's four or a triangle's three.
    std::string error = ElasticQuadCells::CheckPointCount(cellId, type, size);
    if (!error.empty())
    {
      return error;
    }
    switch (type)
    {
      case VTK_QUAD:
        error = reader.AddQuad(cellId, ids);
        break;
      case VTK_VERTEX:
      case VTK_POLY_VERTEX:
        error = reader.Pin(cellId, size, ids);
        break;
      case VTK_LINE:
      case VTK_POLY_LINE:
        error = reader.Pin(cellId, size, ids, reader.LineFlag);
        break;
      case VTK_TRIANGLE:
        error = reader.AddTriangle(cellId, ids);
        break;
      case VTK_POLYGON:
        // A grid's polygon is not read as a quad or a triangle even with 4 or 3 points: its
        // type says it is neither.
        if (size == 4 || size == 3)
        {
          return "cell " + std::to_string(cellId) + " is a vtkPolygon with " +
            std::to_string(size) + " points; only vtkQuad and vtkTriangle cells are smoothed: " +
            "give it the cell type " + (size == 4 ? "VTK_QUAD (9)" : "VTK_TRIANGLE (5)");
        }
        return PolygonError(cellId, "a vtkPolygon", size);
      default:
        return "cell " + std::to_string(cellId) + " is a " +
          ElasticQuadCells::CellTypeName(type) + "; " + OnlyQuads;
    }
    if (!error.empty())
    {
      return error;
    }
  }
  return {};
}

// 1 for each point a quad or a triangle uses.
void MarkUsedPoints(const MeshPiece& mesh, std::vector<std::uint8_t>& used)
{
  for (const Quad& quad : mesh.Quads)
  {
    for (Index v : quad)
    {
      used[v] = 1;
    }
  }
  for (const Triangle& triangle : mesh.Triangles)
  {
    for (Index v : triangle)
    {
      used[v] = 1;
    }
  }
}

std::string ReadPoints(vtkPointSet* input, MeshPiece& mesh)
{
  const vtkIdType count = input->GetNumberOfPoints();
  std::vector<std::uint8_t> used(count, 0);
  MarkUsedPoints(mesh, used);
  mesh.Points.resize(count);
  for (vtkIdType v = 0; v < count; ++v)
  {
    input->GetPoint(v, mesh.Points[v].data());
    if (used[v] && !mesh.Points[v].allFinite())
    {
      return "point " + std::to_string(v) + " has a non-finite coordinate (NaN or infinity)";
    }
  }
  return {};
}

std::string ReadSizes(const SelectedArray& selected, const MeshPiece& mesh, std::vector<double>& size)
{
  const std::string name = selected.Name.empty() ? "size" : selected.Name;
  vtkDataArray* array = selected.Array;
  const vtkIdType numberOfPoints = static_cast<vtkIdType>(mesh.Points.size());
  if (!array)
  {
    // Only Size Source Point Array reads a missing array (Automatic then takes the mesh's own
    // size): say which setting asked for it, in ParaView's words and VTK's.
    return "no point array named '" + name +
      "' holds the desired sizes, which Size Source 'Point Array' (SetSizeSourceToPointArray) "
      "requires: choose the array that does (Size Array; SetInputArrayToProcess(0, ...)), or "
      "set Size Source to 'Automatic' or 'Mesh' to use the mesh's own size";
  }
  if (array->GetNumberOfComponents() != 1)
  {
    return "the size array '" + name + "' has " + std::to_string(array->GetNumberOfComponents()) +
      " components; it needs exactly 1";
  }
  if (array->GetNumberOfTuples() != numberOfPoints)
  {
    return "the size array '" + name + "' has " + std::to_string(array->GetNumberOfTuples()) +
      " values for " + std::to_string(numberOfPoints) + " points";
  }
  std::vector<std::uint8_t> used(numberOfPoints, 0);
  MarkUsedPoints(mesh, used);
  size.resize(numberOfPoints);
  for (vtkIdType v = 0; v < numberOfPoints; ++v)
  {
    size[v] = array->GetComponent(v, 0);
    if (used[v] && !(std::isfinite(size[v]) && size[v] > 0.0))
    {
      std::ostringstream message;
      message << "the size array '" << name << "' has the value " << size[v] << " at point " << v
              << "; sizes must be finite and positive";
      return message.str();
    }
  }
  return {};
}

const char* DescribeAssociation(int association)
{
  switch (association)
  {
    case vtkDataObject::FIELD_ASSOCIATION_CELLS:
      return "a cell array";
    case vtkDataObject::FIELD_ASSOCIATION_NONE:
      return "a field array";
    default:
      return "not a point array";
  }
}

// The fixed-point mask: a point array of one component and exactly one value per point.
std::string ReadFixedPoints(
  const SelectedArray& fixed, vtkIdType numberOfPoints, std::vector<std::uint8_t>& pinned)
{
  const std::string& name = fixed.Name;
  vtkDataArray* mask = fixed.Array;
  if (!mask)
  {
    return "no point array named '" + name + "' for the fixed points";
  }
  if (fixed.Association != vtkDataObject::FIELD_ASSOCIATION_POINTS)
  {
    return "the fixed-point array '" + name + "' is " + DescribeAssociation(fixed.Association) +
      "; the fixed points need a point array (one value per point)";
  }
  if (mask->GetNumberOfComponents() != 1)
  {
    return "the fixed-point array '" + name + "' has " +
      std::to_string(mask->GetNumberOfComponents()) + " components; it needs exactly 1";
  }
  if (mask->GetNumberOfTuples() != numberOfPoints)
  {
    return "the fixed-point array '" + name + "' has " + std::to_string(mask->GetNumberOfTuples()) +
      " values for " + std::to_string(numberOfPoints) + " points";
  }
  pinned.resize(numberOfPoints, 0);
  for (vtkIdType v = 0; v < numberOfPoints; ++v)
  {
    if (mask->GetComponent(v, 0) != 0.0)
    {
      pinned[v] |= PinnedPoint;
    }
  }
  return {};
}

// What the smoothing of the merged mesh would find wrong with this piece, said in the piece's
// own ids: a cell naming a point twice, an edge shared by more than two cells, no area, not
// planar, cells that cannot be oriented consistently.
std::string CheckTopologyAndPlane(const MeshPiece& piece)
{
  QuadMeshOrError built =
    BuildQuadMesh(static_cast<Index>(piece.Points.size()), piece.Quads, piece.Triangles);
  if (!built.Error.empty())
  {
    return built.Error;
  }
  const PlanarFrameOrError frame =
    FitPlanarFrame(piece.Points, built.Mesh.Quads, built.Mesh.Triangles);
  if (frame.NotPlanar)
  {
    // A surface mesh (Pipeline/SurfaceSmoothing.h): orientable, no degenerate cell.
    const std::string orientation = OrientSurfaceCells(built.Mesh).Error;
    return orientation.empty() ? DegenerateCellError(piece.Points, built.Mesh) : orientation;
  }
  if (!frame.Error.empty())
  {
    return frame.Error;
  }
  std::vector<Vector2> positions(piece.Points.size(), Vector2::Zero());
  for (std::size_t v = 0; v < piece.Points.size(); ++v)
  {
    if (built.Mesh.IsUsed(static_cast<Index>(v)))
    {
      positions[v] = frame.Frame.ToPlane(piece.Points[v]);
    }
  }
  return OrientQuadsCounterClockwise(built.Mesh, positions).Error;
}
} // namespace

std::string ReadInputPiece(vtkPointSet* input, const PieceOptions& options, InputPiece& piece)
{
  const vtkIdType numberOfPoints = input->GetNumberOfPoints();
  if (numberOfPoints > MaximumIndex || input->GetNumberOfCells() > MaximumQuads)
  {
    return "the input has " + std::to_string(numberOfPoints) + " points and " +
      std::to_string(input->GetNumberOfCells()) + " cells; at most " +
      std::to_string(MaximumIndex) + " points and " + std::to_string(MaximumQuads) +
      " cells are supported (32-bit indices)";
  }
  piece.PointType = input->GetPoints() ? input->GetPoints()->GetDataType() : VTK_DOUBLE;
  if (piece.PointType != VTK_FLOAT && piece.PointType != VTK_DOUBLE)
  {
    return std::string("the points are of type ") +
      input->GetPoints()->GetData()->GetDataTypeAsString() +
      "; only float and double points can be smoothed (the output keeps the input's type)";
  }
  CellReader reader{ numberOfPoints, piece };
  reader.LineFlag = options.BoundarySliding ? OnLineCell : PinnedPoint;
  // Room for every quad at once: growing by doubling would set the peak memory.
  auto* polyData = vtkPolyData::SafeDownCast(input);
  const vtkIdType quadsAtMost =
    polyData ? polyData->GetNumberOfPolys() : input->GetNumberOfCells();
  piece.Mesh.Quads.reserve(quadsAtMost);
  piece.QuadCells.reserve(quadsAtMost);
  // Triangles are few in a quad-dominant mesh: no room is kept for them.
  std::string error;
  if (polyData)
  {
    error = ReadPolyDataCells(polyData, reader);
  }
  else if (auto* grid = vtkUnstructuredGrid::SafeDownCast(input))
  {
    error = ReadUnstructuredGridCells(grid, reader);
  }
  else
  {
    error = std::string("the input is a ") + input->GetClassName() +
      "; a vtkPolyData or a vtkUnstructuredGrid is needed";
  }
  MeshPiece& mesh = piece.Mesh;
  if (!error.empty() || !(error = ReadPoints(input, mesh)).empty())
  {
    return error;
  }
  if (mesh.Quads.empty() && mesh.Triangles.empty())
  {
    return {}; // nothing here to smooth (a rank with an empty piece): its arrays do not matter
  }
  // A piece of triangles alone is read whole: on one rank of a distributed run its sizes,
  // pins and ids belong to the merged mesh like any piece's.
  if (options.SizeFromArray && !(error = ReadSizes(options.Size, mesh, mesh.Size)).empty())
  {
    return error;
  }
  if (!options.Fixed.Name.empty() &&
    !(error = ReadFixedPoints(options.Fixed, numberOfPoints, mesh.Pinned)).empty())
  {
    return error;
  }
  if (!mesh.Pinned.empty())
  {
    mesh.Pinned.resize(numberOfPoints, 0);
  }
  vtkDataArray* ids = options.GlobalIds ? input->GetPointData()->GetGlobalIds() : nullptr;
  if (ids && (ids->GetNumberOfComponents() != 1 || ids->GetNumberOfTuples() != numberOfPoints))
  {
    // Taken as no ids, the pieces could not be joined, and the error would blame their absence.
    const std::string name = ids->GetName() ? ids->GetName() : "";
    return "the point data's global ids '" + name + "' have " +
      std::to_string(ids->GetNumberOfComponents()) + " components and " +
      std::to_string(ids->GetNumberOfTuples()) + " values for " + std::to_string(numberOfPoints) +
      " points; a distributed run joins the pieces by one global id per point";
  }
  if (ids)
  {
    mesh.Identity.resize(numberOfPoints);
    for (vtkIdType v = 0; v < numberOfPoints; ++v)
    {
      mesh.Identity[v] = static_cast<std::int64_t>(ids->GetComponent(v, 0));
    }
  }
  return CheckTopologyAndPlane(mesh);
}
} // namespace ElasticQuadPiece
