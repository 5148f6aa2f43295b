#include "vtkGmshWriter.h"

#include "GmshSession.h"

#include "vtkAbstractArray.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkStringArray.h"

#include <gmsh.h>

#include <cstdio>
#include <stdexcept>
#include <unistd.h>
#include <unordered_set>

vtkStandardNewMacro(vtkGmshWriter);

vtkGmshWriter::vtkGmshWriter() = default;
vtkGmshWriter::~vtkGmshWriter() = default;

int vtkGmshWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  return 1;
}

namespace
{
// The template named by the input's field array, as vtkGmshReader leaves it.
std::string TemplateOf(vtkPointSet* input)
{
  auto* names =
    vtkStringArray::SafeDownCast(input->GetFieldData()->GetAbstractArray("GmshFileName"));
  return names && names->GetNumberOfValues() > 0 ? names->GetValue(0) : std::string();
}

// A temporary name beside `path`, ending in .msh (gmsh picks the format by extension).
std::string TemporaryBeside(const std::string& path)
{
  const std::size_t slash = path.find_last_of('/');
  const std::string folder = slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  return folder + "." + name + ".partial-" + std::to_string(::getpid()) + ".msh";
}
} // namespace

void vtkGmshWriter::WriteData()
{
  vtkPointSet* input = vtkPointSet::SafeDownCast(this->GetInput());
  const std::string templateFile =
    !this->TemplateFileName.empty() ? this->TemplateFileName : (input ? TemplateOf(input) : "");
  auto fail = [this](const std::string& message) {
    vtkErrorMacro(<< message);
    this->SetErrorCode(1);
  };
  if (!input)
  {
    return fail("no input");
  }
  if (this->FileName.empty())
  {
    return fail("no file name set");
  }
  if (templateFile.empty())
  {
    return fail("no template .msh: set TemplateFileName, or write data read by vtkGmshReader "
                "(field array GmshFileName)");
  }
  vtkDataArray* tags = input->GetPointData()->GetArray("GmshNodeTag");
  if (!tags || tags->GetNumberOfComponents() != 1 ||
    tags->GetNumberOfTuples() != input->GetNumberOfPoints())
  {
    return fail("the input has no point array GmshNodeTag with one value per point (the node "
                "tags vtkGmshReader writes)");
  }
  const bool binary = this->Encoding == BINARY ||
    (this->Encoding == LIKE_TEMPLATE && ElasticQuadGmsh::IsBinaryMsh(templateFile));
  if (const std::string why = ElasticQuadGmsh::WhyUnreadable(templateFile); !why.empty())
  {
    return fail("cannot read the template '" + templateFile + "': " + why +
      " (the .msh the mesh was read from, whose structure is written back)");
  }
  const std::string temporary = TemporaryBeside(this->FileName);
  std::string error = ElasticQuadGmsh::RunInSession([&]() {
    gmsh::open(templateFile);
    std::vector<std::size_t> fileTags;
    std::vector<double> coordinates, parametric;
    gmsh::model::mesh::getNodes(fileTags, coordinates, parametric, -1, -1, false, false);
    const std::unordered_set<std::size_t> known(fileTags.begin(), fileTags.end());
    if (static_cast<vtkIdType>(known.size()) != input->GetNumberOfPoints())
    {
      throw std::runtime_error("the template '" + templateFile + "' has " +
        std::to_string(known.size()) + " nodes, the input " +
        std::to_string(input->GetNumberOfPoints()) + " points");
    }
    std::vector<double> point(3);
    for (vtkIdType p = 0; p < input->GetNumberOfPoints(); ++p)
    {
      const double tag = tags->GetComponent(p, 0);
      if (!(tag >= 1) || known.count(static_cast<std::size_t>(tag)) == 0)
      {
        throw std::runtime_error("point " + std::to_string(p) + " has GmshNodeTag " +
          std::to_string(tag) + ", which the template '" + templateFile + "' does not have");
      }
      input->GetPoint(p, point.data());
      gmsh::model::mesh::setNode(static_cast<std::size_t>(tag), point, {});
    }
    gmsh::option::setNumber("Mesh.MshFileVersion", 4.1);
    gmsh::option::setNumber("Mesh.Binary", binary ? 1 : 0);
    // Every element of the template, also those in no physical group.
    gmsh::option::setNumber("Mesh.SaveAll", 1);
    gmsh::write(temporary);
  }, "gmsh could not write the file and gave no reason");
  if (error.empty() && std::rename(temporary.c_str(), this->FileName.c_str()) != 0)
  {
    error = "cannot rename the finished file to '" + this->FileName + "'";
  }
  if (!error.empty())
  {
    std::remove(temporary.c_str());
    return fail("cannot write '" + this->FileName + "': " + error);
  }
}

void vtkGmshWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "TemplateFileName: " << this->TemplateFileName << "\n";
  const char* const encodings[] = { "LikeTemplate", "ASCII", "Binary" };
  os << indent << "Encoding: " << encodings[this->Encoding] << "\n";
}
