// Writes the input files of the quadsmooth end-to-end tests into a folder (run at test time
// as the setup fixture, so nothing binary is kept in the source tree).
//
//   QuadsmoothMakeFixtures DIR
//
// Good inputs: a 6x6-quad grid (7x7 points, unit spacing, interior points perturbed, point
// arrays "size" and "fixed", cell array "cellid") as grid.vtp, grid.vtk and grid.vtu, the
// same as a legacy unstructured grid and as a .vtu of pixels, and a clockwise copy. Bad inputs: files that are not meshes, and meshes the tool or the filter
// must reject (see the list in main()).
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataWriter.h"
#include "vtkSmartPointer.h"
#include "vtkStructuredPointsWriter.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkUnstructuredGridWriter.h"
#include "vtkXMLPolyDataWriter.h"
#include "vtkXMLUnstructuredGridWriter.h"

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

namespace
{
constexpr int N = 6; // quads per side

vtkIdType PointId(int i, int j)
{
  return static_cast<vtkIdType>(j) * (N + 1) + i;
}

// Deterministic jitter in [-0.25, 0.25] (a fixed LCG: the same files on every machine).
double Jitter(std::uint32_t& state)
{
  state = state * 1664525u + 1013904223u;
  return (static_cast<double>(state >> 8) / static_cast<double>(1u << 24) - 0.5) * 0.5;
}

// An n x n grid of jittered unit quads (default the fixtures' 6 x 6).
vtkSmartPointer<vtkPolyData> MakeGrid(int n = N)
{
  const auto pointId = [n](int i, int j) { return static_cast<vtkIdType>(j) * (n + 1) + i; };
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> size;
  size->SetName("size");
  vtkNew<vtkIntArray> fixed;
  fixed->SetName("fixed");
  std::uint32_t state = 12345u;
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      const bool interior = i > 0 && i < n && j > 0 && j < n;
      const double x = i + (interior ? Jitter(state) : 0.0);
      const double y = j + (interior ? Jitter(state) : 0.0);
      points->InsertNextPoint(x, y, 0.0);
      size->InsertNextValue(1.0); // unit spacing: the smoother should even out the jitter
      fixed->InsertNextValue(i == 3 && j == 3 ? 1 : 0);
    }
  }
  vtkNew<vtkCellArray> quads;
  vtkNew<vtkIntArray> cellId;
  cellId->SetName("cellid");
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const vtkIdType q[4] = { pointId(i, j), pointId(i + 1, j), pointId(i + 1, j + 1),
        pointId(i, j + 1) }; // counter-clockwise
      quads->InsertNextCell(4, q);
      cellId->InsertNextValue(j * n + i);
    }
  }
  auto grid = vtkSmartPointer<vtkPolyData>::New();
  grid->SetPoints(points);
  grid->SetPolys(quads);
  grid->GetPointData()->AddArray(size);
  grid->GetPointData()->AddArray(fixed);
  grid->GetCellData()->AddArray(cellId);
  return grid;
}

vtkSmartPointer<vtkPolyData> Copy(vtkPolyData* mesh)
{
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->DeepCopy(mesh);
  return copy;
}

// lastAsTriangle: the last quad becomes a triangle (a quad-dominant grid: it passes through);
// asPixels: every quad is stored as a VTK_PIXEL (raster corner order), which the tool converts.
vtkSmartPointer<vtkUnstructuredGrid> ToGrid(
  vtkPolyData* mesh, bool lastAsTriangle, bool asPixels = false)
{
  auto ug = vtkSmartPointer<vtkUnstructuredGrid>::New();
  ug->SetPoints(mesh->GetPoints());
  ug->GetPointData()->ShallowCopy(mesh->GetPointData());
  ug->GetCellData()->ShallowCopy(mesh->GetCellData());
  ug->Allocate(mesh->GetNumberOfPolys());
  const vtkIdType n = mesh->GetNumberOfPolys();
  vtkIdType c = 0;
  const vtkIdType* ids = nullptr;
  vtkIdType npts = 0;
  auto polys = mesh->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(npts, ids); ++c)
  {
    if (lastAsTriangle && c == n - 1)
    {
      ug->InsertNextCell(VTK_TRIANGLE, 3, ids);
    }
    else if (asPixels)
    {
      const vtkIdType pixel[4] = { ids[0], ids[1], ids[3], ids[2] };
      ug->InsertNextCell(VTK_PIXEL, 4, pixel);
    }
    else
    {
      ug->InsertNextCell(VTK_QUAD, npts, ids);
    }
  }
  return ug;
}

// The grid of `mesh` with its last cell stored as `type` with that quad's first `count` ids: a
// point count that does not fit the type (a quad with 3, a triangle with 4) is a broken file,
// a polygon of 4 is a cell of another type.
vtkSmartPointer<vtkUnstructuredGrid> WithLastCellAs(vtkPolyData* mesh, int type, vtkIdType count)
{
  vtkSmartPointer<vtkUnstructuredGrid> ug = ToGrid(mesh, false);
  vtkNew<vtkIdList> quad;
  ug->GetCellPoints(ug->GetNumberOfCells() - 1, quad);
  vtkNew<vtkCellArray> cells;
  vtkNew<vtkIdList> ids;
  std::vector<int> types;
  for (vtkIdType c = 0; c + 1 < ug->GetNumberOfCells(); ++c)
  {
    ug->GetCellPoints(c, ids);
    cells->InsertNextCell(ids);
    types.push_back(ug->GetCellType(c));
  }
  cells->InsertNextCell(static_cast<int>(count), quad->GetPointer(0));
  types.push_back(type);
  ug->SetCells(types.data(), cells);
  return ug;
}

bool WriteVtp(vtkPolyData* mesh, const std::string& path)
{
  vtkNew<vtkXMLPolyDataWriter> w;
  w->SetInputData(mesh);
  w->SetFileName(path.c_str());
  return w->Write() == 1;
}

bool WriteVtk(vtkPolyData* mesh, const std::string& path)
{
  vtkNew<vtkPolyDataWriter> w;
  w->SetInputData(mesh);
  w->SetFileName(path.c_str());
  return w->Write() == 1;
}

bool WriteVtu(vtkUnstructuredGrid* grid, const std::string& path)
{
  vtkNew<vtkXMLUnstructuredGridWriter> w;
  w->SetInputData(grid);
  w->SetFileName(path.c_str());
  return w->Write() == 1;
}

bool WriteBytes(const std::string& path, const std::string& bytes)
{
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << bytes;
  return static_cast<bool>(out);
}

std::string Garbage(std::size_t n)
{
  std::string bytes;
  std::uint32_t state = 99u;
  for (std::size_t i = 0; i < n; ++i)
  {
    state = state * 1103515245u + 12345u;
    bytes.push_back(static_cast<char>((state >> 16) & 0xff));
  }
  return bytes;
}

void SetSize(vtkPolyData* mesh, vtkIdType point, double value)
{
  vtkDoubleArray::SafeDownCast(mesh->GetPointData()->GetArray("size"))->SetValue(point, value);
}

} // namespace

int main(int argc, char* argv[])
{
  // One large grid alone, for the out-of-memory case (OutOfMemoryCase.sh): too large to be
  // written with every fixture run.
  if (argc == 4 && std::string(argv[1]) == "--large-grid")
  {
    return WriteVtp(MakeGrid(std::stoi(argv[2])), argv[3]) ? 0 : 1;
  }
  if (argc != 2)
  {
    std::cerr << "usage: QuadsmoothMakeFixtures DIR | --large-grid N FILE.vtp\n";
    return 2;
  }
  std::error_code ec;
  std::filesystem::create_directories(argv[1], ec); // the build tree may be fresh
  const std::string dir = std::string(argv[1]) + "/";
  bool ok = true;
  const auto grid = MakeGrid();
  const vtkIdType center = PointId(3, 3);

  // --- good inputs
  ok &= WriteVtp(grid, dir + "grid.vtp");
  ok &= WriteVtk(grid, dir + "grid.vtk");
  ok &= WriteVtu(ToGrid(grid, false), dir + "grid.vtu");
  ok &= WriteVtu(ToGrid(grid, false, true), dir + "pixels.vtu");
  {
    vtkNew<vtkUnstructuredGridWriter> w; // legacy .vtk holding an unstructured grid
    w->SetInputData(ToGrid(grid, false));
    w->SetFileName((dir + "grid_unstructured.vtk").c_str());
    ok &= w->Write() == 1;
  }
  {
    // Every quad clockwise: accepted, re-oriented with a warning.
    auto cw = Copy(grid);
    vtkNew<vtkCellArray> polys;
    const vtkIdType* ids = nullptr;
    vtkIdType npts = 0;
    for (grid->GetPolys()->InitTraversal(); grid->GetPolys()->GetNextCell(npts, ids);)
    {
      const vtkIdType r[4] = { ids[0], ids[3], ids[2], ids[1] };
      polys->InsertNextCell(4, r);
    }
    cw->SetPolys(polys);
    ok &= WriteVtp(cw, dir + "clockwise.vtp");
  }

  // --- not meshes / unusable files (rejected by the tool's readers)
  ok &= WriteBytes(dir + "garbage.vtp", Garbage(3000));
  ok &= WriteBytes(dir + "garbage.vtk", Garbage(3000));
  ok &= WriteBytes(dir + "garbage.vtu", Garbage(3000));
  ok &= WriteBytes(dir + "grid.obj", "v 0 0 0\n");
  std::filesystem::create_directories(dir + "folder.vtp", ec); // a folder with a mesh's name
  {
    std::ifstream in(dir + "grid.vtp", std::ios::binary);
    const std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ok &= WriteBytes(dir + "truncated.vtp", all.substr(0, all.size() * 6 / 10));
  }
  {
    vtkNew<vtkPolyData> empty;
    ok &= WriteVtp(empty, dir + "empty.vtp");
  }
  {
    auto noSize = Copy(grid);
    noSize->GetPointData()->RemoveArray("size");
    ok &= WriteVtp(noSize, dir + "nosize.vtp");
  }
  ok &= WriteVtu(ToGrid(grid, true), dir + "triangle.vtu");
  ok &= WriteVtu(WithLastCellAs(grid, VTK_QUAD, 3), dir + "quad_of_3.vtu");
  ok &= WriteVtu(WithLastCellAs(grid, VTK_TRIANGLE, 4), dir + "triangle_of_4.vtu");
  ok &= WriteVtu(WithLastCellAs(grid, VTK_POLYGON, 4), dir + "polygon_of_4.vtu");
  {
    vtkNew<vtkImageData> image;
    image->SetDimensions(3, 3, 1);
    vtkNew<vtkStructuredPointsWriter> w;
    w->SetInputData(image);
    w->SetFileName((dir + "image.vtk").c_str());
    ok &= w->Write() == 1;
  }

  // --- meshes the filter must reject
  {
    // The last quad split into two triangles.
    auto tri = Copy(grid);
    vtkNew<vtkCellArray> polys;
    const vtkIdType* ids = nullptr;
    vtkIdType npts = 0;
    const vtkIdType last = grid->GetNumberOfPolys() - 1;
    vtkIdType c = 0;
    for (grid->GetPolys()->InitTraversal(); grid->GetPolys()->GetNextCell(npts, ids); ++c)
    {
      if (c == last)
      {
        const vtkIdType t1[3] = { ids[0], ids[1], ids[2] };
        const vtkIdType t2[3] = { ids[0], ids[2], ids[3] };
        polys->InsertNextCell(3, t1);
        polys->InsertNextCell(3, t2);
      }
      else
      {
        polys->InsertNextCell(npts, ids);
      }
    }
    tri->SetPolys(polys);
    tri->GetCellData()->Initialize(); // the cell count changed
    ok &= WriteVtp(tri, dir + "triangle.vtp");
  }
  {
    auto m = Copy(grid);
    SetSize(m, center, 0.0);
    ok &= WriteVtp(m, dir + "zerosize.vtp");
  }
  {
    auto m = Copy(grid);
    SetSize(m, center, -1.0);
    ok &= WriteVtp(m, dir + "negsize.vtp");
  }
  {
    auto m = Copy(grid);
    SetSize(m, center, std::numeric_limits<double>::quiet_NaN());
    ok &= WriteVtp(m, dir + "nansize.vtp");
  }
  {
    auto m = Copy(grid);
    double p[3];
    m->GetPoint(center, p);
    p[0] = std::numeric_limits<double>::quiet_NaN();
    m->GetPoints()->SetPoint(center, p);
    ok &= WriteVtp(m, dir + "nancoords.vtp");
  }
  {
    auto m = Copy(grid);
    double p[3];
    m->GetPoint(center, p);
    p[2] = 0.5; // out of the z = 0 plane
    m->GetPoints()->SetPoint(center, p);
    ok &= WriteVtp(m, dir + "nonplanar.vtp");
  }
  {
    // A third quad on the interior edge (2,3)-(3,3), lying in the plane.
    auto m = Copy(grid);
    const vtkIdType a = PointId(2, 3);
    const vtkIdType b = PointId(3, 3);
    double pa[3];
    double pb[3];
    m->GetPoint(a, pa);
    m->GetPoint(b, pb);
    const vtkIdType c = m->GetPoints()->InsertNextPoint(pb[0], pb[1] + 0.5, 0.0);
    const vtkIdType d = m->GetPoints()->InsertNextPoint(pa[0], pa[1] + 0.5, 0.0);
    m->GetPointData()->GetArray("size")->InsertNextTuple1(1.0);
    m->GetPointData()->GetArray("size")->InsertNextTuple1(1.0);
    m->GetPointData()->GetArray("fixed")->InsertNextTuple1(0);
    m->GetPointData()->GetArray("fixed")->InsertNextTuple1(0);
    const vtkIdType q[4] = { a, b, c, d };
    m->GetPolys()->InsertNextCell(4, q);
    m->GetCellData()->GetArray("cellid")->InsertNextTuple1(N * N);
    ok &= WriteVtp(m, dir + "threequads.vtp");
  }

  {
    auto m = Copy(grid);
    double p[3];
    m->GetPoint(center, p);
    p[1] = std::numeric_limits<double>::infinity();
    m->GetPoints()->SetPoint(center, p);
    ok &= WriteVtp(m, dir + "infcoords.vtp");
  }
  {
    auto m = Copy(grid);
    SetSize(m, center, std::numeric_limits<double>::infinity());
    ok &= WriteVtp(m, dir + "infsize.vtp");
  }
  {
    auto m = Copy(grid);
    vtkNew<vtkCellArray> lines;
    const vtkIdType line[2] = { 0, 1 };
    lines->InsertNextCell(2, line);
    m->SetLines(lines);
    m->GetCellData()->Initialize(); // the cell count changed
    ok &= WriteVtp(m, dir + "lines.vtp");
    vtkNew<vtkCellArray> verts;
    const vtkIdType vertex[1] = { 3 };
    verts->InsertNextCell(1, vertex);
    m->SetLines(nullptr);
    m->SetVerts(verts);
    ok &= WriteVtp(m, dir + "verts.vtp");
  }
  {
    auto m = Copy(grid);
    vtkNew<vtkDoubleArray> size;
    size->SetName("size");
    size->SetNumberOfComponents(3);
    size->SetNumberOfTuples(m->GetNumberOfPoints());
    size->Fill(1.0);
    m->GetPointData()->AddArray(size);
    ok &= WriteVtp(m, dir + "vectorsize.vtp");
  }
  {
    // A legacy file whose size array is one value short of the point count.
    auto m = Copy(grid);
    m->GetPointData()->RemoveArray("fixed");
    m->GetCellData()->Initialize();
    ok &= WriteVtk(m, dir + "shortsize.vtk");
    std::ifstream in(dir + "shortsize.vtk", std::ios::binary);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string header = "POINT_DATA " + std::to_string(m->GetNumberOfPoints());
    const std::size_t at = text.find(header);
    ok &= at != std::string::npos;
    if (at != std::string::npos)
    {
      text.replace(at, header.size(), "POINT_DATA " + std::to_string(m->GetNumberOfPoints() - 1));
      ok &= WriteBytes(dir + "shortsize.vtk", text);
    }
  }

  // --- unusual meshes with a defined answer
  {
    // Two points no quad uses, one of them NaN with a negative size: passed through.
    auto m = Copy(grid);
    m->GetPoints()->InsertNextPoint(20.0, 20.0, 0.0);
    m->GetPoints()->InsertNextPoint(std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0);
    m->GetPointData()->GetArray("size")->InsertNextTuple1(1.0);
    m->GetPointData()->GetArray("size")->InsertNextTuple1(-1.0);
    m->GetPointData()->GetArray("fixed")->InsertNextTuple1(0);
    m->GetPointData()->GetArray("fixed")->InsertNextTuple1(0);
    ok &= WriteVtp(m, dir + "unused.vtp");
  }
  {
    vtkNew<vtkPolyData> m;
    vtkNew<vtkPoints> points;
    points->InsertNextPoint(0.0, 0.0, 0.0);
    points->InsertNextPoint(1.0, 0.0, 0.0);
    points->InsertNextPoint(1.7, 1.6, 0.0);
    points->InsertNextPoint(0.0, 1.0, 0.0);
    vtkNew<vtkCellArray> polys;
    const vtkIdType q[4] = { 0, 1, 2, 3 };
    polys->InsertNextCell(4, q);
    vtkNew<vtkDoubleArray> size;
    size->SetName("size");
    size->SetNumberOfTuples(4);
    size->Fill(1.0);
    m->SetPoints(points);
    m->SetPolys(polys);
    m->GetPointData()->AddArray(size);
    ok &= WriteVtp(m, dir + "singlequad.vtp");
  }
  {
    // Interior point (2,2) on top of (3,2): two quads with a zero-length side (inverted).
    auto m = Copy(grid);
    double p[3];
    m->GetPoint(PointId(3, 2), p);
    m->GetPoints()->SetPoint(PointId(2, 2), p);
    ok &= WriteVtp(m, dir + "coincident.vtp");
  }
  {
    // Three interior points thrown across their neighbours: a tangled mesh.
    auto m = Copy(grid);
    const int thrown[3][2] = { { 1, 1 }, { 4, 2 }, { 2, 4 } };
    for (const auto& ij : thrown)
    {
      double p[3];
      m->GetPoint(PointId(ij[0], ij[1]), p);
      m->GetPoints()->SetPoint(PointId(ij[0], ij[1]), p[0] + 1.3, p[1] + 0.9, 0.0);
    }
    ok &= WriteVtp(m, dir + "tangled.vtp");
  }
  for (const double scale : { 1e12, 1e-12 })
  {
    auto m = Copy(grid);
    for (vtkIdType v = 0; v < m->GetNumberOfPoints(); ++v)
    {
      double p[3];
      m->GetPoint(v, p);
      m->GetPoints()->SetPoint(v, scale * p[0], scale * p[1], 0.0);
      SetSize(m, v, scale);
    }
    ok &= WriteVtp(m, dir + (scale > 1.0 ? "huge.vtp" : "tiny.vtp"));
  }

  if (!ok)
  {
    std::cerr << "QuadsmoothMakeFixtures: could not write every file into " << dir << "\n";
    return 1;
  }
  return 0;
}
