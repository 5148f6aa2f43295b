// ReadInputPiece (Filters/Smoothing/PieceInput.h), the reading of one rank's piece, called
// directly: what it hands the merge must not depend on which cells the piece happens to hold.
#include "PieceInput.h"

#include "FilterTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"

#include <gtest/gtest.h>

namespace
{
// MakeGrid(2, 2) with each quad split into two triangles, global point ids 100 + 3 v, and a
// fixed-point array "pins" that pins point 4 (the centre).
vtkSmartPointer<vtkPolyData> TrianglesOnly()
{
  vtkSmartPointer<vtkPolyData> mesh = MakeGrid(2, 2, 0.1);
  vtkNew<vtkCellArray> triangles;
  vtkIdType size;
  const vtkIdType* quad;
  vtkCellArray* quads = mesh->GetPolys();
  for (quads->InitTraversal(); quads->GetNextCell(size, quad);)
  {
    const vtkIdType first[3] = { quad[0], quad[1], quad[2] };
    const vtkIdType second[3] = { quad[0], quad[2], quad[3] };
    triangles->InsertNextCell(3, first);
    triangles->InsertNextCell(3, second);
  }
  mesh->SetPolys(triangles);
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName("GlobalIds");
  vtkNew<vtkIntArray> pins;
  pins->SetName("pins");
  for (vtkIdType v = 0; v < mesh->GetNumberOfPoints(); ++v)
  {
    ids->InsertNextValue(100 + 3 * v);
    pins->InsertNextValue(v == 4 ? 1 : 0);
  }
  mesh->GetPointData()->SetGlobalIds(ids);
  mesh->GetPointData()->AddArray(pins);
  return mesh;
}

ElasticQuadPiece::PieceOptions DistributedOptions(vtkPolyData* mesh)
{
  ElasticQuadPiece::PieceOptions options;
  options.Size.Name = "size";
  options.Size.Array = mesh->GetPointData()->GetArray("size");
  options.SizeFromArray = true;
  options.Fixed.Name = "pins";
  options.Fixed.Array = mesh->GetPointData()->GetArray("pins");
  options.GlobalIds = true;
  return options;
}
} // namespace

TEST(PieceInput, APieceOfTrianglesAloneGivesItsSizesPinsAndIds)
{
  // On one rank of a distributed run such a piece is a part of the merged mesh like any other:
  // without its sizes the merge fails ("has no sizes where the others have them"), without its
  // ids it cannot be joined, without its pins a fixed point moves.
  vtkSmartPointer<vtkPolyData> mesh = TrianglesOnly();
  ElasticQuadPiece::InputPiece piece;
  ASSERT_EQ(ElasticQuadPiece::ReadInputPiece(mesh, DistributedOptions(mesh), piece), "");
  const ElasticQuad::MeshPiece& read = piece.Mesh;
  ASSERT_TRUE(read.Quads.empty());
  ASSERT_EQ(read.Triangles.size(), 8u);
  const std::size_t n = static_cast<std::size_t>(mesh->GetNumberOfPoints());
  ASSERT_EQ(read.Size.size(), n);
  ASSERT_EQ(read.Pinned.size(), n);
  ASSERT_EQ(read.Identity.size(), n);
  for (std::size_t v = 0; v < n; ++v)
  {
    EXPECT_EQ(read.Size[v], 1.0) << v;
    EXPECT_EQ(read.Pinned[v] != 0, v == 4) << v;
    EXPECT_EQ(read.Identity[v], static_cast<std::int64_t>(100 + 3 * v)) << v;
  }
}

TEST(PieceInput, APieceOfTrianglesAloneHasItsArraysChecked)
{
  vtkSmartPointer<vtkPolyData> mesh = TrianglesOnly();
  vtkDataArray::SafeDownCast(mesh->GetPointData()->GetArray("size"))->SetTuple1(4, 0.0);
  ElasticQuadPiece::InputPiece piece;
  EXPECT_EQ(ElasticQuadPiece::ReadInputPiece(mesh, DistributedOptions(mesh), piece),
    "the size array 'size' has the value 0 at point 4; sizes must be finite and positive");
}

TEST(PieceInput, APieceWithoutQuadsOrTrianglesReadsNoArrays)
{
  // A rank with nothing to smooth (lines only): its arrays do not matter, even bad ones.
  vtkSmartPointer<vtkPolyData> mesh = TrianglesOnly();
  vtkNew<vtkCellArray> lines;
  const vtkIdType line[2] = { 0, 1 };
  lines->InsertNextCell(2, line);
  mesh->SetPolys(nullptr);
  mesh->SetLines(lines);
  vtkDataArray::SafeDownCast(mesh->GetPointData()->GetArray("size"))->SetTuple1(4, 0.0);
  ElasticQuadPiece::InputPiece piece;
  EXPECT_EQ(ElasticQuadPiece::ReadInputPiece(mesh, DistributedOptions(mesh), piece), "");
  EXPECT_TRUE(piece.Mesh.Size.empty());
  EXPECT_TRUE(piece.Mesh.Identity.empty());
}

TEST(PieceInput, GlobalIdsOfTheWrongShapeAreAnErrorNotAbsent)
{
  // Read as "no ids", the merge would report that the pieces have none.
  vtkSmartPointer<vtkPolyData> mesh = TrianglesOnly();
  vtkDataArray* ids = mesh->GetPointData()->GetGlobalIds();
  ids->SetNumberOfTuples(mesh->GetNumberOfPoints() - 1);
  ElasticQuadPiece::InputPiece piece;
  EXPECT_EQ(ElasticQuadPiece::ReadInputPiece(mesh, DistributedOptions(mesh), piece),
    "the point data's global ids 'GlobalIds' have 1 components and 8 values for 9 points; a "
    "distributed run joins the pieces by one global id per point");
  // A serial run reads no ids: their shape does not matter there.
  ElasticQuadPiece::PieceOptions serial = DistributedOptions(mesh);
  serial.GlobalIds = false;
  ElasticQuadPiece::InputPiece alone;
  EXPECT_EQ(ElasticQuadPiece::ReadInputPiece(mesh, serial, alone), "");
}
