#include "QuadGridConversion.h"

#include "CellPointCount.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

#include <vector>

namespace quadsmooth
{

vtkSmartPointer<vtkPolyData> QuadGridToPolyData(vtkUnstructuredGrid* grid, std::string& error)
{
  if (!grid)
  {
    error = "no unstructured grid to convert";
    return nullptr;
  }
  const vtkIdType numCells = grid->GetNumberOfCells();
  // A vtkPolyData keeps its cells in the order verts, lines, polys: `order` lists the grid's
  // cells in that order, so the cell data can follow them.
  vtkNew<vtkCellArray> verts, lines, polys;
  polys->AllocateExact(numCells, 4 * numCells);
  std::vector<vtkIdType> vertCells, lineCells, polyCells;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < numCells; ++c)
  {
    const int type = grid->GetCellType(c);
    grid->GetCellPoints(c, ids);
    // A quad with 3 ids or a triangle with 4 is a broken file, not a cell of another type.
    error = ElasticQuadCells::CheckPointCount(c, type, ids->GetNumberOfIds());
    if (!error.empty())
    {
      return nullptr;
    }
    if (type == VTK_QUAD || type == VTK_PIXEL)
    {
      vtkIdType quad[4] = { ids->GetId(0), ids->GetId(1), ids->GetId(2), ids->GetId(3) };
      if (type == VTK_PIXEL)
      {
        // Pixel corners are (0,0) (1,0) (0,1) (1,1); a quad walks its boundary.
        std::swap(quad[2], quad[3]);
      }
      polys->InsertNextCell(4, quad);
      polyCells.push_back(c);
      continue;
    }
    if (type == VTK_TRIANGLE)
    {
      polys->InsertNextCell(ids); // a quad-dominant mesh's triangle, smoothed with the quads
      polyCells.push_back(c);
      continue;
    }
    // gmsh writes its point and boundary line elements with the mesh: they pass through
    // (the smoother keeps their points where they are).
    if (type == VTK_VERTEX)
    {
      verts->InsertNextCell(ids);
      vertCells.push_back(c);
      continue;
    }
    if (type == VTK_LINE)
    {
      lines->InsertNextCell(ids);
      lineCells.push_back(c);
      continue;
    }
    error = "cell " + std::to_string(c) + " is a " + ElasticQuadCells::CellTypeName(type) +
      " (VTK cell type " + std::to_string(type) +
      "); only quads (vtkQuad, vtkPixel), with triangle, vertex and line cells, can be smoothed" +
      (type == VTK_POLYGON && (ids->GetNumberOfIds() == 4 || ids->GetNumberOfIds() == 3)
          ? std::string(": give it the cell type ") +
            (ids->GetNumberOfIds() == 4 ? "VTK_QUAD (9)" : "VTK_TRIANGLE (5)")
          : std::string());
    return nullptr;
  }

  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(grid->GetPoints());
  poly->SetVerts(verts);
  poly->SetLines(lines);
  poly->SetPolys(polys);
  poly->GetPointData()->ShallowCopy(grid->GetPointData());
  if (vertCells.empty() && lineCells.empty())
  {
    // Every cell became exactly one poly, in order, so cell data rows still line up.
    poly->GetCellData()->ShallowCopy(grid->GetCellData());
  }
  else
  {
    vtkCellData* in = grid->GetCellData();
    vtkCellData* out = poly->GetCellData();
    out->CopyAllocate(in, numCells);
    vtkIdType next = 0;
    for (const std::vector<vtkIdType>* cells : { &vertCells, &lineCells, &polyCells })
    {
      for (const vtkIdType c : *cells)
      {
        out->CopyData(in, c, next++);
      }
    }
  }
  poly->GetFieldData()->ShallowCopy(grid->GetFieldData());
  return poly;
}

} // namespace quadsmooth
