// vtkUnstructuredGrid of quads -> vtkPolyData, because the smoother only accepts poly data.
#ifndef quadsmooth_QuadGridConversion_h
#define quadsmooth_QuadGridConversion_h

#include "vtkSmartPointer.h"

#include <string>

class vtkPolyData;
class vtkUnstructuredGrid;

namespace quadsmooth
{

/**
 * Points, point data, cell data and field data are passed through unchanged (cell order is
 * kept, so cell data stays aligned). Each VTK_QUAD becomes one poly; a VTK_PIXEL (a quad with
 * VTK's raster point order) becomes a poly with the corners reordered counter-clockwise.
 * Any other cell type is refused here with a message naming the type and the cell, instead
 * of being silently dropped: the conversion would otherwise change the mesh being smoothed.
 * Returns null and sets error on failure.
 */
vtkSmartPointer<vtkPolyData> QuadGridToPolyData(vtkUnstructuredGrid* grid, std::string& error);

} // namespace quadsmooth

#endif
