// vtkUnstructuredGrid of quads -> vtkPolyData, the form the tool's writers and checks take.
#ifndef quadsmooth_QuadGridConversion_h
#define quadsmooth_QuadGridConversion_h

#include "vtkSmartPointer.h"

#include <string>

class vtkPolyData;
class vtkUnstructuredGrid;

namespace quadsmooth
{

/**
 * Points, point data and field data are passed through unchanged. Each VTK_QUAD becomes one
 * poly; a VTK_PIXEL (a quad with VTK's raster point order) becomes a poly with the corners
 * reordered counter-clockwise; a VTK_TRIANGLE becomes a poly of 3 points; VTK_VERTEX and VTK_LINE cells (gmsh's point and boundary
 * elements) become verts and lines. Cell data follows its cells: in the grid's order when
 * all are quads, else in vtkPolyData's order (verts, lines, polys; each in the grid's order).
 * Any other cell type is refused here with a message naming the type and the cell, instead
 * of being silently dropped: the conversion would otherwise change the mesh being smoothed.
 * A cell whose point count does not fit its type (a VTK_QUAD of 3 ids) is refused as a broken
 * file, in the filter's words (Filters/Smoothing/CellPointCount.h).
 * Returns null and sets error on failure.
 */
vtkSmartPointer<vtkPolyData> QuadGridToPolyData(vtkUnstructuredGrid* grid, std::string& error);

} // namespace quadsmooth

#endif
