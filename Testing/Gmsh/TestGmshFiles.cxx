// gmsh .msh in and out on gmsh's own output (MakeMeshes.cmake), ASCII and binary: the reader
// against gmsh's API, and read -> smooth -> write checked against the original file through
// gmsh's API again: every node and element with its tag, every entity and physical group
// kept, the boundary bit for bit, the interior moved, nothing inverted.
#include "vtkElasticQuadSmoother.h"
#include "vtkGmshReader.h"
#include "vtkGmshWriter.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <gmsh.h>
#include <gtest/gtest.h>

#include <set>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iterator>
#include <limits>
#include <fstream>
#include <map>
#include <sstream>
#include <tuple>

namespace
{
std::string MeshPath(const std::string& name)
{
  return std::string(ELASTICQUAD_GMSH_DIR) + "/" + name + ".msh";
}

// Everything a solver reads from a .msh, as gmsh's API gives it.
struct GmshModel
{
  std::map<std::size_t, std::array<double, 3>> Nodes; // tag -> coordinates
  /// (dim, entity tag) -> (element type, element tags, node tags)
  std::map<std::pair<int, int>, std::vector<std::tuple<int, std::vector<std::size_t>,
                                  std::vector<std::size_t>>>> Elements;
  /// (dim, entity tag) -> its physical groups
  std::map<std::pair<int, int>, std::vector<int>> Physicals;
  /// (dim, physical tag) -> name
  std::map<std::pair<int, int>, std::string> PhysicalNames;
  /// node tags on curves and points (classified on entities of dimension < 2)
  std::vector<std::size_t> BoundaryNodes;
  /// node tags on points (entities of dimension 0: where curves end)
  std::vector<std::size_t> PointNodes;
};

GmshModel OpenWithGmsh(const std::string& path)
{
  GmshModel model;
  gmsh::initialize(0, nullptr, false);
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::open(path);
  std::vector<std::size_t> tags;
  std::vector<double> coordinates, parametric;
  gmsh::model::mesh::getNodes(tags, coordinates, parametric, -1, -1, false, false);
  for (std::size_t i = 0; i < tags.size(); ++i)
  {
    model.Nodes[tags[i]] = { coordinates[3 * i], coordinates[3 * i + 1], coordinates[3 * i + 2] };
  }
  gmsh::vectorpair entities;
  gmsh::model::getEntities(entities);
  for (const auto& [dim, tag] : entities)
  {
    std::vector<int> types;
    std::vector<std::vector<std::size_t>> elementTags, nodeTags;
    gmsh::model::mesh::getElements(types, elementTags, nodeTags, dim, tag);
    for (std::size_t t = 0; t < types.size(); ++t)
    {
      model.Elements[{ dim, tag }].emplace_back(types[t], elementTags[t], nodeTags[t]);
    }
    gmsh::model::getPhysicalGroupsForEntity(dim, tag, model.Physicals[{ dim, tag }]);
    if (dim < 2)
    {
      std::vector<std::size_t> onEntity;
      gmsh::model::mesh::getNodes(onEntity, coordinates, parametric, dim, tag, false, false);
      model.BoundaryNodes.insert(model.BoundaryNodes.end(), onEntity.begin(), onEntity.end());
      if (dim == 0)
      {
        model.PointNodes.insert(model.PointNodes.end(), onEntity.begin(), onEntity.end());
      }
    }
  }
  gmsh::vectorpair groups;
  gmsh::model::getPhysicalGroups(groups);
  for (const auto& [dim, tag] : groups)
  {
    gmsh::model::getPhysicalName(dim, tag, model.PhysicalNames[{ dim, tag }]);
  }
  gmsh::finalize();
  return model;
}

bool IsBinary(const std::string& path)
{
  std::ifstream file(path, std::ios::binary);
  std::string line;
  std::getline(file, line); // $MeshFormat
  std::getline(file, line);
  std::string version;
  int fileType = -1;
  std::istringstream(line) >> version >> fileType;
  return fileType == 1;
}

vtkSmartPointer<vtkPolyData> Read(const std::string& path)
{
  vtkNew<vtkGmshReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->DeepCopy(reader->GetOutput());
  return mesh;
}

int CountInvertedQuads(vtkPolyData* mesh)
{
  int inverted = 0;
  vtkIdType size;
  const vtkIdType* ids;
  vtkCellArray* polys = mesh->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(size, ids);)
  {
    bool bad = false;
    for (vtkIdType i = 0; i < size; ++i)
    {
      double a[3], b[3], c[3];
      mesh->GetPoint(ids[i], a);
      mesh->GetPoint(ids[(i + 1) % size], b);
      mesh->GetPoint(ids[(i + size - 1) % size], c);
      bad = bad || (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]) <= 0.0;
    }
    inverted += bad;
  }
  return inverted;
}

// gmsh file -> reader -> smoother (defaults: no size array in a .msh, so the mesh's own
// size; with `slide`, boundary sliding with the reader's GmshGeometricPoint as the Fixed
// Points mask) -> writer into `written`; the output's QualitySummary, or null if the write
// failed.
vtkSmartPointer<vtkDoubleArray> SmoothIntoMsh(const std::string& path,
  const std::string& written, bool slide = false, bool predictor = true)
{
  vtkNew<vtkGmshReader> reader;
  reader->SetFileName(path.c_str());
  vtkNew<vtkElasticQuadSmoother> smoother;
  smoother->SetInputConnection(reader->GetOutputPort());
  smoother->SetGlobalPredictor(predictor);
  if (slide)
  {
    smoother->BoundarySlidingOn();
    smoother->SetInputArrayToProcess(
      1, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "GmshGeometricPoint");
  }
  vtkNew<vtkGmshWriter> writer;
  writer->SetInputConnection(smoother->GetOutputPort());
  writer->SetFileName(written.c_str());
  if (writer->Write() != 1)
  {
    return nullptr;
  }
  return vtkDoubleArray::SafeDownCast(
    smoother->GetOutput()->GetFieldData()->GetArray("QualitySummary"));
}

class GmshFiles : public ::testing::TestWithParam<std::string>
{
};
} // namespace

TEST_P(GmshFiles, ReaderGivesEveryNodeAndElementOfTheFile)
{
  const std::string path = MeshPath(GetParam());
  const GmshModel model = OpenWithGmsh(path);
  vtkSmartPointer<vtkPolyData> mesh = Read(path);
  ASSERT_EQ(mesh->GetNumberOfPoints(), static_cast<vtkIdType>(model.Nodes.size()));
  std::size_t points = 0, lines = 0, faces = 0;
  for (const auto& [entity, blocks] : model.Elements)
  {
    for (const auto& [type, tags, nodes] : blocks)
    {
      (type == 15 ? points : type == 1 ? lines : faces) += tags.size();
    }
  }
  EXPECT_EQ(mesh->GetNumberOfVerts(), static_cast<vtkIdType>(points));
  EXPECT_EQ(mesh->GetNumberOfLines(), static_cast<vtkIdType>(lines));
  EXPECT_EQ(mesh->GetNumberOfPolys(), static_cast<vtkIdType>(faces));
  EXPECT_GT(faces, 1000u);
  // Each point is its node: the tag array and the coordinates agree with gmsh.
  vtkDataArray* tags = mesh->GetPointData()->GetArray("GmshNodeTag");
  ASSERT_NE(tags, nullptr);
  // The node tags are the global point ids, which a distributed run joins its pieces by.
  EXPECT_EQ(mesh->GetPointData()->GetGlobalIds(), tags);
  for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
  {
    const auto& expected = model.Nodes.at(static_cast<std::size_t>(tags->GetComponent(p, 0)));
    double x[3];
    mesh->GetPoint(p, x);
    ASSERT_EQ(x[0], expected[0]);
    ASSERT_EQ(x[1], expected[1]);
  }
  for (const char* name : { "GmshElementTag", "GmshEntityDimension", "GmshEntityTag",
         "GmshPhysicalTag" })
  {
    ASSERT_NE(mesh->GetCellData()->GetArray(name), nullptr) << name;
    EXPECT_EQ(mesh->GetCellData()->GetArray(name)->GetNumberOfTuples(), mesh->GetNumberOfCells());
  }
}

TEST_P(GmshFiles, SmoothedAndWrittenBackKeepsTheFileAndImprovesIt)
{
  const std::string path = MeshPath(GetParam());
  const std::string written = testing::TempDir() + "/smoothed-" + GetParam() + ".msh";
  vtkSmartPointer<vtkDoubleArray> summary = SmoothIntoMsh(path, written);
  ASSERT_NE(summary, nullptr);
  EXPECT_LT(summary->GetComponent(1, 1), summary->GetComponent(0, 1)) << "p99 Oddy must improve";
  EXPECT_EQ(summary->GetComponent(1, 6), 0.0) << "inverted cells";

  const GmshModel before = OpenWithGmsh(path);
  const GmshModel after = OpenWithGmsh(written);
  EXPECT_EQ(IsBinary(written), IsBinary(path)) << "the encoding is the template's";
  EXPECT_EQ(after.Elements, before.Elements) << "elements, their tags, types and nodes";
  EXPECT_EQ(after.Physicals, before.Physicals);
  EXPECT_EQ(after.PhysicalNames, before.PhysicalNames);
  ASSERT_EQ(after.Nodes.size(), before.Nodes.size());
  for (const std::size_t tag : before.BoundaryNodes)
  {
    EXPECT_EQ(after.Nodes.at(tag), before.Nodes.at(tag)) << "boundary node " << tag;
  }
  std::size_t moved = 0;
  for (const auto& [tag, x] : before.Nodes)
  {
    moved += after.Nodes.at(tag) != x;
  }
  EXPECT_GT(moved, before.Nodes.size() / 2) << "the interior nodes must have moved";
  EXPECT_EQ(CountInvertedQuads(Read(written)), 0);
  std::remove(written.c_str());
}

INSTANTIATE_TEST_SUITE_P(Meshes, GmshFiles,
  ::testing::Values("l_shape-ascii", "l_shape-binary", "channel_with_groups-ascii",
    "channel_with_groups-binary"));

// A quad-dominant mesh (gmsh's simple recombination leaves 628 triangles among 2,028 quads):
// the elastic default moves the nodes of the triangles too (their shape springs), inverts
// nothing, improves every quality figure, and the file goes back to gmsh whole.
TEST(GmshQuadDominant, TrianglesAndQuadsAreSmoothedTogether)
{
  const std::string path = MeshPath("quad_dominant-ascii");
  const std::string written = testing::TempDir() + "/smoothed-quad_dominant.msh";
  vtkSmartPointer<vtkDoubleArray> summary = SmoothIntoMsh(path, written);
  ASSERT_NE(summary, nullptr);
  EXPECT_LT(summary->GetComponent(1, 1), summary->GetComponent(0, 1)) << "p99 Oddy distortion";
  EXPECT_LT(summary->GetComponent(1, 2), summary->GetComponent(0, 2)) << "mean side size error";
  EXPECT_LT(summary->GetComponent(1, 5), summary->GetComponent(0, 5)) << "mean growth error";
  EXPECT_EQ(summary->GetComponent(1, 6), 0.0) << "inverted cells";

  const GmshModel before = OpenWithGmsh(path);
  const GmshModel after = OpenWithGmsh(written);
  EXPECT_EQ(after.Elements, before.Elements);
  EXPECT_EQ(after.Physicals, before.Physicals);
  EXPECT_EQ(after.PhysicalNames, before.PhysicalNames);
  std::set<std::size_t> boundary(before.BoundaryNodes.begin(), before.BoundaryNodes.end());
  std::size_t triangles = 0, quads = 0, moved = 0, triangleNodes = 0, triangleNodesMoved = 0;
  std::set<std::size_t> seen;
  for (const auto& [entity, blocks] : before.Elements)
  {
    for (const auto& [type, tags, nodes] : blocks)
    {
      if (type == 2) // 3-node triangle
      {
        triangles += tags.size();
        for (const std::size_t node : nodes)
        {
          if (!boundary.count(node) && seen.insert(node).second)
          {
            ++triangleNodes;
            triangleNodesMoved += after.Nodes.at(node) != before.Nodes.at(node) ? 1 : 0;
          }
        }
      }
      quads += type == 3 ? tags.size() : 0;
    }
  }
  EXPECT_GT(triangles, 100u);
  EXPECT_GT(quads, 1000u);
  EXPECT_GT(triangleNodesMoved, triangleNodes / 2) << "the triangles' interior nodes must move";
  for (const std::size_t tag : before.BoundaryNodes)
  {
    EXPECT_EQ(after.Nodes.at(tag), before.Nodes.at(tag)) << "boundary node " << tag;
  }
  for (const auto& [tag, x] : before.Nodes)
  {
    moved += after.Nodes.at(tag) != x;
  }
  EXPECT_GT(moved, before.Nodes.size() / 2) << "the interior nodes must have moved";
  EXPECT_EQ(CountInvertedQuads(Read(written)), 0) << "no quad or triangle inverted";
  std::remove(written.c_str());
}

// The sample surfaces of Data/surfaces (gmsh 4.8, OpenCASCADE): a mesh that is not planar is
// smoothed on its surface, every element and group is kept, nothing is inverted, and the
// pipe's rims and the block's curves (its sharp edges and the hole's seam, saved as line
// elements) keep their bits. The pipe's file has a physical surface only, so its seam (a
// curve of the CAD model but smooth on the surface) is no line element and its nodes move.
TEST(GmshSurfaces, SampleSurfacesAreSmoothedOnTheirSurfaceWithTheirCurvesKept)
{
  for (const char* name : { "open_pipe", "drilled_block" })
  {
    SCOPED_TRACE(name);
    const std::string path = std::string(ELASTICQUAD_DATA_DIR) + "/surfaces/" + name + ".msh";
    const std::string written = testing::TempDir() + "/smoothed-" + name + ".msh";
    vtkSmartPointer<vtkDoubleArray> summary = SmoothIntoMsh(path, written);
    ASSERT_NE(summary, nullptr);
    EXPECT_LT(summary->GetComponent(1, 1), 0.8 * summary->GetComponent(0, 1)) << "p99 Oddy";
    EXPECT_EQ(summary->GetComponent(1, 6), 0.0) << "inverted cells";
    const GmshModel before = OpenWithGmsh(path);
    const GmshModel after = OpenWithGmsh(written);
    EXPECT_EQ(after.Elements, before.Elements);
    EXPECT_EQ(after.Physicals, before.Physicals);
    const bool pipe = std::string(name) == "open_pipe";
    for (const std::size_t tag : before.BoundaryNodes)
    {
      const double z = before.Nodes.at(tag)[2];
      if (!pipe || z == 0.0 || z == 2.0)
      {
        EXPECT_EQ(after.Nodes.at(tag), before.Nodes.at(tag)) << "curve node " << tag;
      }
    }
    std::size_t moved = 0, offPlane = 0;
    for (const auto& [tag, x] : before.Nodes)
    {
      moved += after.Nodes.at(tag) != x;
      offPlane += x[2] != before.Nodes.begin()->second[2];
    }
    EXPECT_GT(moved, before.Nodes.size() / 2);
    EXPECT_GT(offPlane, before.Nodes.size() / 2) << "a surface in space, not a plane";
    std::remove(written.c_str());
  }
}

// Boundary sliding on the channel (straight walls, a spline bump, physical curves, no point
// elements): the nodes on gmsh's curves move along the input's boundary polyline, the nodes
// on its geometric points (the curves' ends, GmshGeometricPoint) stay bit for bit, the file
// keeps its elements and groups, and the cells come out better than with the boundary fixed.
TEST(GmshBoundarySliding, CurveNodesSlideAlongTheBoundaryAndTheCurveEndsStay)
{
  const std::string path = MeshPath("channel_with_groups-ascii");
  const std::string fixedOut = testing::TempDir() + "/fixed-boundary.msh";
  const std::string slidOut = testing::TempDir() + "/slid-boundary.msh";
  // Without the global predictor in both runs: it holds the sliding nodes where they are, and
  // with it the fixed-boundary run's mean side error came out below the sliding run's here
  // (0.0665 against 0.0671); this test is about what sliding itself does.
  vtkSmartPointer<vtkDoubleArray> fixed = SmoothIntoMsh(path, fixedOut, false, false);
  vtkSmartPointer<vtkDoubleArray> slid = SmoothIntoMsh(path, slidOut, true, false);
  ASSERT_NE(fixed, nullptr);
  ASSERT_NE(slid, nullptr);
  EXPECT_EQ(slid->GetComponent(1, 6), 0.0) << "inverted cells";
  EXPECT_LT(slid->GetComponent(1, 1), slid->GetComponent(0, 1)) << "p99 Oddy must improve";
  EXPECT_LT(slid->GetComponent(1, 0), fixed->GetComponent(1, 0)) << "mean Oddy, against fixed";
  EXPECT_LT(slid->GetComponent(1, 2), fixed->GetComponent(1, 2))
    << "mean side error, against fixed";

  const GmshModel before = OpenWithGmsh(path);
  const GmshModel after = OpenWithGmsh(slidOut);
  EXPECT_EQ(after.Elements, before.Elements);
  EXPECT_EQ(after.Physicals, before.Physicals);
  ASSERT_GE(before.PointNodes.size(), 6u);
  for (const std::size_t tag : before.PointNodes)
  {
    EXPECT_EQ(after.Nodes.at(tag), before.Nodes.at(tag))
      << "node " << tag << " on a geometric point";
  }
  // The input's boundary: every line element's segment, as gmsh wrote it.
  std::vector<std::pair<std::array<double, 3>, std::array<double, 3>>> segments;
  for (const auto& [entity, blocks] : before.Elements)
  {
    for (const auto& [type, tags, nodes] : blocks)
    {
      for (std::size_t i = 0; type == 1 && i + 1 < nodes.size(); i += 2)
      {
        segments.emplace_back(before.Nodes.at(nodes[i]), before.Nodes.at(nodes[i + 1]));
      }
    }
  }
  std::size_t moved = 0;
  for (const std::size_t tag : before.BoundaryNodes)
  {
    const auto& p = after.Nodes.at(tag);
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& [a, b] : segments)
    {
      const double ab[2] = { b[0] - a[0], b[1] - a[1] };
      const double t = std::clamp(((p[0] - a[0]) * ab[0] + (p[1] - a[1]) * ab[1]) /
          (ab[0] * ab[0] + ab[1] * ab[1]), 0.0, 1.0);
      nearest = std::min(nearest, std::hypot(a[0] + t * ab[0] - p[0], a[1] + t * ab[1] - p[1]));
    }
    EXPECT_LE(nearest, 1e-13) << "boundary node " << tag << " left the boundary";
    moved += p != before.Nodes.at(tag);
  }
  EXPECT_GT(moved, before.BoundaryNodes.size() / 3) << "of " << before.BoundaryNodes.size();
  EXPECT_EQ(CountInvertedQuads(Read(slidOut)), 0);
  std::remove(fixedOut.c_str());
  std::remove(slidOut.c_str());
}

TEST(GmshWriter, AFailedWriteLeavesAnExistingFileUntouched)
{
  const std::string target = testing::TempDir() + "/keep-me.msh";
  {
    std::ofstream(target) << "the user's file\n";
  }
  vtkNew<vtkPolyData> notFromGmsh; // no GmshNodeTag, no template
  vtkNew<vtkGmshWriter> writer;
  writer->SetInputData(notFromGmsh);
  writer->SetFileName(target.c_str());
  writer->SetTemplateFileName(MeshPath("l_shape-ascii").c_str());
  writer->GlobalWarningDisplayOff();
  EXPECT_EQ(writer->Write(), 0);
  std::ifstream file(target);
  std::string content;
  std::getline(file, content);
  EXPECT_EQ(content, "the user's file");
  std::remove(target.c_str());
}

namespace
{
// The error messages `algorithm` reports while `run` runs.
std::vector<std::string> ErrorsOf(vtkAlgorithm* algorithm, const std::function<void()>& run)
{
  std::vector<std::string> errors;
  vtkNew<vtkCallbackCommand> observer;
  observer->SetClientData(&errors);
  observer->SetCallback([](vtkObject*, unsigned long, void* clientData, void* callData) {
    static_cast<std::vector<std::string>*>(clientData)->push_back(
      callData ? static_cast<const char*>(callData) : "");
  });
  algorithm->AddObserver(vtkCommand::ErrorEvent, observer);
  run();
  algorithm->RemoveObserver(observer);
  return errors;
}

// `from` cut off in the middle of its $Nodes section, written to `to`.
void WriteTruncated(const std::string& from, const std::string& to)
{
  std::ifstream in(from, std::ios::binary);
  const std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t nodes = all.find("$Nodes");
  ASSERT_NE(nodes, std::string::npos) << from;
  std::ofstream(to, std::ios::binary) << all.substr(0, nodes + 300);
}

// What gmsh itself says when it opens `path`: the message it throws ("" when it opens it).
std::string WhatGmshSays(const std::string& path)
{
  gmsh::initialize(0, nullptr, false);
  gmsh::option::setNumber("General.Terminal", 0);
  std::string said;
  try
  {
    gmsh::open(path);
  }
  catch (const std::string& message)
  {
    said = message;
  }
  gmsh::finalize();
  return said;
}
} // namespace

TEST(GmshReader, ACorruptFileGivesGmshsOwnMessage)
{
  for (const char* encoding : { "ascii", "binary" })
  {
    SCOPED_TRACE(encoding);
    const std::string path = testing::TempDir() + "/truncated-" + encoding + ".msh";
    WriteTruncated(MeshPath(std::string("l_shape-") + encoding), path);
    const std::string said = WhatGmshSays(path);
    ASSERT_FALSE(said.empty()) << "gmsh opened the truncated file without an error";
    vtkNew<vtkGmshReader> reader;
    reader->SetFileName(path.c_str());
    const std::vector<std::string> errors = ErrorsOf(reader, [&]() { reader->Update(); });
    ASSERT_EQ(errors.size(), 1u);
    // gmsh's words, read before its session ends (after finalize its last error is gone and
    // the reader said only "gmsh could not read the file"), and what to do.
    EXPECT_NE(errors[0].find("cannot read '" + path + "': gmsh: " + said +
                " (the file is damaged or not a mesh gmsh can read: 'gmsh -check " + path +
                "' says more; export the mesh from gmsh again)"),
      std::string::npos)
      << errors[0];
    EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0);
    std::remove(path.c_str());
  }
}

TEST(GmshReader, AMissingFileOrAFolderIsNamedSo)
{
  const std::string missing = testing::TempDir() + "/no-such-mesh.msh";
  vtkNew<vtkGmshReader> reader;
  reader->SetFileName(missing.c_str());
  std::vector<std::string> errors = ErrorsOf(reader, [&]() { reader->Update(); });
  ASSERT_EQ(errors.size(), 1u);
  // It was "is not a gmsh .msh file (no $MeshFormat at its start)".
  EXPECT_NE(errors[0].find("cannot read '" + missing + "': No such file or directory"),
    std::string::npos)
    << errors[0];
  reader->SetFileName(testing::TempDir().c_str());
  errors = ErrorsOf(reader, [&]() { reader->Update(); });
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("': it is a folder"), std::string::npos) << errors[0];
}

TEST(GmshWriter, AMissingOrCorruptTemplateIsNamedWithGmshsMessage)
{
  vtkSmartPointer<vtkPolyData> mesh = Read(MeshPath("l_shape-ascii"));
  ASSERT_GT(mesh->GetNumberOfPoints(), 0);
  const std::string target = testing::TempDir() + "/from-a-bad-template.msh";
  const std::string missing = testing::TempDir() + "/no-such-template.msh";
  vtkNew<vtkGmshWriter> writer;
  writer->SetInputData(mesh);
  writer->SetFileName(target.c_str());
  writer->SetTemplateFileName(missing.c_str());
  std::vector<std::string> errors = ErrorsOf(writer, [&]() { writer->Write(); });
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("cannot read the template '" + missing + "': No such file or directory"),
    std::string::npos)
    << errors[0];
  const std::string corrupt = testing::TempDir() + "/truncated-template.msh";
  WriteTruncated(MeshPath("l_shape-ascii"), corrupt);
  writer->SetTemplateFileName(corrupt.c_str());
  errors = ErrorsOf(writer, [&]() { writer->Write(); });
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("cannot write '" + target + "': gmsh: " + WhatGmshSays(corrupt)),
    std::string::npos)
    << errors[0];
  std::ifstream written(target);
  EXPECT_FALSE(written.good()) << "a file was written from a bad template";
  std::remove(corrupt.c_str());
}

TEST(GmshReader, ANonGmshFileIsAClearError)
{
  const std::string path = testing::TempDir() + "/not-a-mesh.msh";
  {
    std::ofstream(path) << "hello\n";
  }
  vtkNew<vtkGmshReader> reader;
  reader->SetFileName(path.c_str());
  reader->GlobalWarningDisplayOff();
  reader->Update();
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0);
  std::remove(path.c_str());
}
