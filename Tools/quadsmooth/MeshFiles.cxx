#include "MeshFiles.h"

#include "AtomicFile.h"
#include "ErrorCapture.h"
#include "FileFormats.h"
#include "QuadGridConversion.h"

#include "vtkErrorCode.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkPolyDataReader.h"
#include "vtkPolyDataWriter.h"
#include "vtkUnstructuredGrid.h"
#include "vtkUnstructuredGridReader.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"
#include "vtkXMLUnstructuredGridReader.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <type_traits>
#include <utility>

#include <sys/stat.h>

namespace quadsmooth
{
namespace
{

std::string Quoted(const std::string& path)
{
  return "'" + path + "'";
}

// The data set type a reader produces (vtkPolyData for vtkXMLPolyDataReader, ...).
template <typename Reader>
using OutputOf = std::remove_pointer_t<decltype(std::declval<Reader&>().GetOutput())>;

// Checks that make "file missing / is a folder / empty" clear before a VTK reader turns them
// into vaguer messages.
bool CheckReadable(const std::string& path, std::string& error)
{
  struct stat st;
  if (::stat(path.c_str(), &st) != 0)
  {
    error = "cannot read input " + Quoted(path) + ": " + std::strerror(errno);
    return false;
  }
  if (S_ISDIR(st.st_mode))
  {
    error = "input " + Quoted(path) + " is a folder, not a mesh file";
    return false;
  }
  std::ifstream probe(path, std::ios::binary);
  if (!probe)
  {
    error = "cannot read input " + Quoted(path) + ": " + std::strerror(errno);
    return false;
  }
  if (S_ISREG(st.st_mode) && st.st_size == 0)
  {
    error = "input " + Quoted(path) + " is empty (0 bytes)";
    return false;
  }
  return true;
}

// The first error from the objects we observe, else one from unobserved VTK objects.
std::string Explain(ErrorCapture* observed, ErrorCapture* unobserved, const char* fallback)
{
  if (observed && observed->HasError())
  {
    return observed->FirstError();
  }
  if (unobserved && unobserved->HasError())
  {
    return unobserved->FirstError();
  }
  return fallback;
}

// Runs a configured reader; its output, or nullptr with `error` set when the reader, its
// parser or any other VTK object reported an error.
template <typename Reader>
vtkSmartPointer<OutputOf<Reader>> RunReader(Reader* reader, ErrorCapture* capture,
  ErrorCapture* unobserved, const std::string& path, std::string& error)
{
  reader->Update();
  auto* output = reader->GetOutput();
  if (capture->HasError() || (unobserved && unobserved->HasError()) ||
    reader->GetErrorCode() != vtkErrorCode::NoError || !output)
  {
    error = "cannot read input " + Quoted(path) + ": " +
      Explain(capture, unobserved, "the reader failed without a message");
    return nullptr;
  }
  return output;
}

// Runs an XML reader with its own errors and its XML parser's errors captured.
template <typename Reader>
vtkSmartPointer<OutputOf<Reader>> ReadXML(const std::string& path,
  const char* kind, ErrorCapture* unobserved, std::string& error)
{
  vtkNew<Reader> reader;
  // CanReadFile looks at the root element: garbage, a different XML data set type or a
  // legacy file with the wrong extension are refused here with a clear message.
  if (!reader->CanReadFile(path.c_str()))
  {
    error = "input " + Quoted(path) + " is not a " + kind + " file";
    return nullptr;
  }
  vtkNew<ErrorCapture> capture;
  capture->Observe(reader);
  reader->SetParserErrorObserver(capture);
  reader->SetReaderErrorObserver(capture);
  reader->SetFileName(path.c_str());
  return RunReader(reader.GetPointer(), capture, unobserved, path, error);
}

template <typename Reader>
vtkSmartPointer<OutputOf<Reader>> ReadLegacy(
  const std::string& path, ErrorCapture* unobserved, std::string& error)
{
  vtkNew<Reader> reader;
  vtkNew<ErrorCapture> capture;
  capture->Observe(reader);
  reader->SetFileName(path.c_str());
  reader->ReadAllScalarsOn(); // keep every point/cell array, not only the "active" ones
  reader->ReadAllVectorsOn();
  reader->ReadAllNormalsOn();
  reader->ReadAllTensorsOn();
  reader->ReadAllColorScalarsOn();
  reader->ReadAllTCoordsOn();
  reader->ReadAllFieldsOn();
  return RunReader(reader.GetPointer(), capture, unobserved, path, error);
}

// The legacy format names its data set type in the header ("DATASET POLYDATA"); reading it
// ourselves lets a structured grid or garbage get a precise message instead of an empty mesh.
bool LegacyDataSetType(const std::string& path, std::string& type, std::string& error)
{
  std::ifstream in(path, std::ios::binary);
  std::string line;
  if (!std::getline(in, line) || line.compare(0, 14, "# vtk DataFile") != 0)
  {
    error = "input " + Quoted(path) + " is not a legacy VTK file (no '# vtk DataFile' header)";
    return false;
  }
  std::string title;
  std::string encoding;
  std::getline(in, title);
  in >> encoding;
  std::transform(encoding.begin(), encoding.end(), encoding.begin(),
    [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  if (encoding != "ASCII" && encoding != "BINARY")
  {
    error = "input " + Quoted(path) + " is not a valid legacy VTK file (expected ASCII or " +
      "BINARY on line 3)";
    return false;
  }
  std::string keyword;
  in >> keyword >> type;
  std::transform(keyword.begin(), keyword.end(), keyword.begin(),
    [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  std::transform(type.begin(), type.end(), type.begin(),
    [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  if (keyword != "DATASET")
  {
    error = "input " + Quoted(path) + " holds no data set (legacy VTK keyword '" + keyword +
      "' instead of DATASET)";
    return false;
  }
  return true;
}

vtkSmartPointer<vtkPolyData> Convert(
  vtkUnstructuredGrid* grid, const std::string& path, std::string& error)
{
  if (!grid)
  {
    return nullptr;
  }
  std::string why;
  auto poly = QuadGridToPolyData(grid, why);
  if (!poly)
  {
    error = "input " + Quoted(path) + ": " + why;
  }
  return poly;
}

std::string Replace(std::string text, const std::string& from, const std::string& to)
{
  for (std::size_t at = text.find(from); !from.empty() && at != std::string::npos;
       at = text.find(from, at + to.size()))
  {
    text.replace(at, from.size(), to);
  }
  return text;
}

} // namespace

vtkSmartPointer<vtkPolyData> ReadMesh(
  const std::string& path, ErrorCapture* unobserved, std::string& error)
{
  if (!CheckReadable(path, error))
  {
    return nullptr;
  }
  if (unobserved)
  {
    unobserved->Clear(); // only messages raised by this read count against it
  }
  vtkSmartPointer<vtkPolyData> mesh;
  switch (FormatFromExtension(FileExtension(path)))
  {
    case MeshFormat::XMLPolyData:
      mesh = ReadXML<vtkXMLPolyDataReader>(path, "VTK XML PolyData (.vtp)", unobserved, error);
      break;
    case MeshFormat::XMLUnstructuredGrid:
    {
      auto grid = ReadXML<vtkXMLUnstructuredGridReader>(
        path, "VTK XML UnstructuredGrid (.vtu)", unobserved, error);
      mesh = Convert(grid, path, error);
      break;
    }
    case MeshFormat::LegacyVTK:
    {
      std::string type;
      if (!LegacyDataSetType(path, type, error))
      {
        return nullptr;
      }
      if (type == "POLYDATA")
      {
        mesh = ReadLegacy<vtkPolyDataReader>(path, unobserved, error);
      }
      else if (type == "UNSTRUCTURED_GRID")
      {
        auto grid = ReadLegacy<vtkUnstructuredGridReader>(path, unobserved, error);
        mesh = Convert(grid, path, error);
      }
      else
      {
        error = "input " + Quoted(path) + " is a legacy VTK " + type +
          " data set; expected POLYDATA or UNSTRUCTURED_GRID of quads";
        return nullptr;
      }
      break;
    }
    case MeshFormat::Unknown:
    default:
      error = "input " + Quoted(path) + " has an unsupported extension (readable: " +
        ReadableExtensions + ")";
      return nullptr;
  }
  if (!mesh)
  {
    return nullptr;
  }
  // A reader that met a problem it did not report still tends to leave an empty data set.
  if (mesh->GetNumberOfPoints() == 0)
  {
    error = "input " + Quoted(path) + " contains no points";
    return nullptr;
  }
  if (mesh->GetNumberOfPolys() == 0)
  {
    error = "input " + Quoted(path) + " contains no polygons (no quads to smooth)";
    return nullptr;
  }
  return mesh;
}

bool WriteMesh(vtkPolyData* mesh, const AtomicFile& target, std::string& error)
{
  const std::string& finalPath = target.FinalPath();
  const std::string& tempPath = target.TempPath();
  vtkNew<ErrorCapture> capture;
  int ok = 0;
  unsigned long code = vtkErrorCode::NoError;
  switch (FormatFromExtension(FileExtension(finalPath)))
  {
    case MeshFormat::XMLPolyData:
    {
      vtkNew<vtkXMLPolyDataWriter> writer;
      capture->Observe(writer);
      writer->SetFileName(tempPath.c_str());
      writer->SetInputData(mesh);
      // Raw appended binary: exact coordinates, compact, and what ParaView itself writes.
      writer->SetDataModeToAppended();
      writer->EncodeAppendedDataOff();
      ok = writer->Write();
      code = writer->GetErrorCode();
      break;
    }
    case MeshFormat::LegacyVTK:
    {
      vtkNew<vtkPolyDataWriter> writer;
      capture->Observe(writer);
      writer->SetFileName(tempPath.c_str());
      writer->SetInputData(mesh);
      // Binary, because ASCII legacy output rounds coordinates; boundary points must stay
      // bit-identical to the input.
      writer->SetFileTypeToBinary();
      ok = writer->Write();
      code = writer->GetErrorCode();
      break;
    }
    default:
      error = "output " + Quoted(finalPath) + " has an unsupported extension (writable: " +
        WritableExtensions + ")";
      return false;
  }
  if (!ok || code != vtkErrorCode::NoError || capture->HasError())
  {
    std::string why = capture->HasError() ? capture->FirstError()
                                          : std::string(vtkErrorCode::GetStringFromErrorCode(code));
    if (why.empty())
    {
      why = "the writer failed without a message";
    }
    // Name the file the user asked for, not our temporary.
    error = "cannot write " + Quoted(finalPath) + ": " + Replace(why, tempPath, finalPath);
    return false;
  }
  return true;
}

} // namespace quadsmooth
