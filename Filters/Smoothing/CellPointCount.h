// How many points each cell type of an unstructured grid must have, and the message for a
// cell whose point list does not fit its type (a VTK_QUAD with 3 ids, a VTK_TRIANGLE with 4):
// a broken file, which the filter (PieceInput.cxx) and quadsmooth's grid conversion
// (Tools/quadsmooth/QuadGridConversion.cxx) refuse in the same words, before they read the
// cell's ids as a quad's four or a triangle's three.
#ifndef ElasticQuad_CellPointCount_h
#define ElasticQuad_CellPointCount_h

#include "vtkCellType.h"
#include "vtkCellTypes.h"
#include "vtkType.h"

#include <string>

namespace ElasticQuadCells
{
/// The number of points a cell of `type` has: exactly Exact, or when Exact is 0 at least
/// AtLeast (0 and 0: a type the smoother does not read, which is refused for its type).
struct PointCount
{
  vtkIdType Exact = 0;
  vtkIdType AtLeast = 0;
};

inline PointCount PointCountOf(int type)
{
  switch (type)
  {
    case VTK_VERTEX:
      return { 1, 1 };
    case VTK_LINE:
      return { 2, 2 };
    case VTK_TRIANGLE:
      return { 3, 3 };
    case VTK_QUAD:
    case VTK_PIXEL:
      return { 4, 4 };
    case VTK_POLY_VERTEX:
      return { 0, 1 };
    case VTK_POLY_LINE:
      return { 0, 2 };
    case VTK_POLYGON:
      return { 0, 3 };
    default:
      return {};
  }
}

/// VTK's class name of a cell type ("vtkQuad"), or "cell of VTK type N" for an unknown one.
inline std::string CellTypeName(int type)
{
  const char* name = vtkCellTypes::GetClassNameFromTypeId(type);
  return name && *name && std::string(name) != "UnknownClass"
    ? std::string(name)
    : "cell of VTK type " + std::to_string(type);
}

/// "" when cell `cellId`, of `type`, has a number of points (`size`) its type can have; else
/// the one-line error, which names the cell, its type, its count, the count needed and what
/// to do.
inline std::string CheckPointCount(vtkIdType cellId, int type, vtkIdType size)
{
  const PointCount needed = PointCountOf(type);
  const bool fits = needed.Exact > 0 ? size == needed.Exact : size >= needed.AtLeast;
  if (fits)
  {
    return {};
  }
  const std::string name = CellTypeName(type);
  return "cell " + std::to_string(cellId) + " is a " + name + " with " + std::to_string(size) +
    (size == 1 ? " point" : " points") + ", but a " + name + " has " +
    (needed.Exact > 0 ? "exactly " + std::to_string(needed.Exact)
                      : "at least " + std::to_string(needed.AtLeast)) +
    ": the input's cell connectivity is broken (repair or re-export the file)";
}
} // namespace ElasticQuadCells

#endif
