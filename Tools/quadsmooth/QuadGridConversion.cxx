#include "QuadGridConversion.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkCellTypes.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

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
  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(numCells, 4 * numCells);
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < numCells; ++c)
  {
    const int type = grid->GetCellType(c);
    grid->GetCellPoints(c, ids);
    if ((type == VTK_QUAD || type == VTK_PIXEL) && ids->GetNumberOfIds() == 4)
    {
      vtkIdType quad[4] = { ids->GetId(0), ids->GetId(1), ids->GetId(2), ids->GetId(3) };
      if (type == VTK_PIXEL)
      {
        // Pixel corners are (0,0) (1,0) (0,1) (1,1); a quad walks its boundary.
        std::swap(quad[2], quad[3]);
      }
      polys->InsertNextCell(4, quad);
      continue;
    }
    const char* typeName = vtkCellTypes::GetClassNameFromTypeId(type);
    error = "cell " + std::to_string(c) + " is a " +
      (typeName && *typeName ? std::string(typeName) : "cell") + " (VTK cell type " +
      std::to_string(type) + "); only quads (vtkQuad) can be smoothed";
    return nullptr;
  }

  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(grid->GetPoints());
  poly->SetPolys(polys);
  poly->GetPointData()->ShallowCopy(grid->GetPointData());
  // Every cell became exactly one poly, in order, so cell data rows still line up.
  poly->GetCellData()->ShallowCopy(grid->GetCellData());
  poly->GetFieldData()->ShallowCopy(grid->GetFieldData());
  return poly;
}

} // namespace quadsmooth
