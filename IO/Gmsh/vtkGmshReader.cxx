#include "vtkGmshReader.h"

#include "GmshSession.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <gmsh.h>

#include <fstream>
#include <stdexcept>
#include <unordered_map>

vtkStandardNewMacro(vtkGmshReader);

namespace
{
// gmsh's element types that the reader takes (the MSH type numbers).
constexpr int PointElement = 15;
constexpr int LineElement = 1;
constexpr int TriangleElement = 2;
constexpr int QuadElement = 3;

// One kind of output cell (verts, lines or polys) with its per-cell arrays, so that the
// cell data can be laid out in vtkPolyData's order (verts, lines, polys) at the end.
struct CellsOfOneKind
{
  vtkNew<vtkCellArray> Cells;
  std::vector<vtkIdType> ElementTags;
  std::vector<int> EntityDimensions;
  std::vector<int> EntityTags;
  std::vector<int> PhysicalTags;
};

std::string ElementName(int type)
{
  std::string name;
  int dim, order, numNodes, numPrimaryNodes;
  std::vector<double> local;
  gmsh::model::mesh::getElementProperties(type, name, dim, order, numNodes, local, numPrimaryNodes);
  return name;
}
} // namespace

vtkGmshReader::vtkGmshReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkGmshReader::~vtkGmshReader() = default;

bool vtkGmshReader::CanReadFile(const char* fileName)
{
  std::ifstream file(fileName ? fileName : "", std::ios::binary);
  std::string first;
  return file && std::getline(file, first) && first.rfind("$MeshFormat", 0) == 0;
}

int vtkGmshReader::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  if (this->FileName.empty())
  {
    vtkErrorMacro(<< "no file name set");
    return 0;
  }
  if (const std::string why = ElasticQuadGmsh::WhyUnreadable(this->FileName); !why.empty())
  {
    vtkErrorMacro(<< "cannot read '" << this->FileName << "': " << why);
    return 0;
  }
  if (!CanReadFile(this->FileName.c_str()))
  {
    vtkErrorMacro(<< "'" << this->FileName << "' is not a gmsh .msh file (no $MeshFormat at its start)");
    return 0;
  }
  vtkNew<vtkPoints> points;
  points->SetDataType(VTK_DOUBLE);
  vtkNew<vtkIdTypeArray> nodeTags;
  nodeTags->SetName("GmshNodeTag");
  // 1 for the nodes gmsh classifies on a geometric point (an entity of dimension 0): the
  // ends of its curves, which a boundary-sliding run must keep (Fixed Points).
  vtkNew<vtkUnsignedCharArray> onPoint;
  onPoint->SetName("GmshGeometricPoint");
  CellsOfOneKind verts, lines, polys;
  const std::string error = ElasticQuadGmsh::RunInSession([&]() {
    gmsh::open(this->FileName);
    std::vector<std::size_t> tags;
    std::vector<double> coordinates, parametric;
    gmsh::model::mesh::getNodes(tags, coordinates, parametric, -1, -1, false, false);
    std::unordered_map<std::size_t, vtkIdType> pointOfTag;
    points->SetNumberOfPoints(static_cast<vtkIdType>(tags.size()));
    nodeTags->SetNumberOfTuples(static_cast<vtkIdType>(tags.size()));
    for (std::size_t i = 0; i < tags.size(); ++i)
    {
      points->SetPoint(static_cast<vtkIdType>(i), &coordinates[3 * i]);
      nodeTags->SetValue(static_cast<vtkIdType>(i), static_cast<vtkIdType>(tags[i]));
      pointOfTag[tags[i]] = static_cast<vtkIdType>(i);
    }
    onPoint->SetNumberOfTuples(static_cast<vtkIdType>(tags.size()));
    onPoint->FillValue(0);
    gmsh::vectorpair geometricPoints;
    gmsh::model::getEntities(geometricPoints, 0);
    for (const auto& [dim, tag] : geometricPoints)
    {
      std::vector<std::size_t> onEntity;
      gmsh::model::mesh::getNodes(onEntity, coordinates, parametric, dim, tag, false, false);
      for (const std::size_t node : onEntity)
      {
        onPoint->SetValue(pointOfTag.at(node), 1);
      }
    }
    gmsh::vectorpair entities;
    gmsh::model::getEntities(entities);
    for (const auto& [dim, tag] : entities)
    {
      std::vector<int> physical;
      gmsh::model::getPhysicalGroupsForEntity(dim, tag, physical);
      std::vector<int> types;
      std::vector<std::vector<std::size_t>> elementTags, elementNodes;
      gmsh::model::mesh::getElements(types, elementTags, elementNodes, dim, tag);
      for (std::size_t t = 0; t < types.size(); ++t)
      {
        CellsOfOneKind* kind = nullptr;
        std::size_t nodesPerElement = 0;
        switch (types[t])
        {
          case PointElement:
            kind = &verts, nodesPerElement = 1;
            break;
          case LineElement:
            kind = &lines, nodesPerElement = 2;
            break;
          case TriangleElement:
            kind = &polys, nodesPerElement = 3;
            break;
          case QuadElement:
            kind = &polys, nodesPerElement = 4;
            break;
          default:
            throw std::runtime_error("the mesh has elements of type '" + ElementName(types[t]) +
              "' (MSH type " + std::to_string(types[t]) +
              "); only points, 2-node lines, 3-node triangles and 4-node quadrangles are read");
        }
        const std::vector<std::size_t>& nodes = elementNodes[t];
        for (std::size_t e = 0; e < elementTags[t].size(); ++e)
        {
          vtkIdType ids[4];
          for (std::size_t n = 0; n < nodesPerElement; ++n)
          {
            const auto found = pointOfTag.find(nodes[e * nodesPerElement + n]);
            if (found == pointOfTag.end())
            {
              throw std::runtime_error("element " + std::to_string(elementTags[t][e]) +
                " names node " + std::to_string(nodes[e * nodesPerElement + n]) +
                ", which the file does not have");
            }
            ids[n] = found->second;
          }
          kind->Cells->InsertNextCell(static_cast<vtkIdType>(nodesPerElement), ids);
          kind->ElementTags.push_back(static_cast<vtkIdType>(elementTags[t][e]));
          kind->EntityDimensions.push_back(dim);
          kind->EntityTags.push_back(tag);
          kind->PhysicalTags.push_back(physical.empty() ? 0 : physical.front());
        }
      }
    }
  }, "gmsh could not read the file and gave no reason");
  if (!error.empty())
  {
    // gmsh's own words name what it could not parse; the file itself must be mended.
    const bool fromGmsh = error.rfind("gmsh: ", 0) == 0;
    vtkErrorMacro(<< "cannot read '" << this->FileName << "': " << error
                  << (fromGmsh ? " (the file is damaged or not a mesh gmsh can read: 'gmsh -check "
                          + this->FileName + "' says more; export the mesh from gmsh again)"
                               : std::string()));
    return 0;
  }

  output->SetPoints(points);
  // The node tags are the points' global ids: a distributed run joins its pieces by them.
  output->GetPointData()->SetGlobalIds(nodeTags);
  output->GetPointData()->AddArray(onPoint);
  output->SetVerts(verts.Cells);
  output->SetLines(lines.Cells);
  output->SetPolys(polys.Cells);
  vtkNew<vtkIdTypeArray> elementTag;
  elementTag->SetName("GmshElementTag");
  vtkNew<vtkIntArray> entityDimension;
  entityDimension->SetName("GmshEntityDimension");
  vtkNew<vtkIntArray> entityTag;
  entityTag->SetName("GmshEntityTag");
  vtkNew<vtkIntArray> physicalTag;
  physicalTag->SetName("GmshPhysicalTag");
  for (const CellsOfOneKind* kind : { &verts, &lines, &polys }) // vtkPolyData's cell order
  {
    for (std::size_t c = 0; c < kind->ElementTags.size(); ++c)
    {
      elementTag->InsertNextValue(kind->ElementTags[c]);
      entityDimension->InsertNextValue(kind->EntityDimensions[c]);
      entityTag->InsertNextValue(kind->EntityTags[c]);
      physicalTag->InsertNextValue(kind->PhysicalTags[c]);
    }
  }
  output->GetCellData()->AddArray(elementTag);
  output->GetCellData()->AddArray(entityDimension);
  output->GetCellData()->AddArray(entityTag);
  output->GetCellData()->AddArray(physicalTag);
  vtkNew<vtkStringArray> source;
  source->SetName("GmshFileName");
  source->InsertNextValue(this->FileName);
  output->GetFieldData()->AddArray(source);
  return 1;
}

void vtkGmshReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
}
