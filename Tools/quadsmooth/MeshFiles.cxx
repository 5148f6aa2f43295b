#include "MeshFiles.h"

#include "AtomicFile.h"
#include "ErrorCapture.h"
#include "FileFormats.h"
#include "QuadGridConversion.h"

#include "vtkGmshReader.h"
#include "vtkGmshWriter.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataReader.h"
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
    std::string why = Explain(capture, unobserved, "the reader failed without a message");
    // A reader that names the file itself (vtkGmshReader) is not repeated.
    const std::string named = "cannot read " + Quoted(path) + ": ";
    if (why.rfind(named, 0) == 0)
    {
      why.erase(0, named.size());
    }
    error = "cannot read input " + Quoted(path) + ": " + why;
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

// The legacy format names its data set type in its header ("DATASET POLYDATA"); asking
// vtkDataReader which one it is lets a structured grid or garbage get a precise message
// instead of an empty mesh.
enum class LegacyKind
{
  PolyData,
  UnstructuredGrid,
  Other // error says what the file is
};

LegacyKind LegacyDataSetKind(const std::string& path, std::string& error)
{
  vtkNew<vtkDataReader> header;
  vtkNew<ErrorCapture> capture; // a file that is not legacy VTK makes ReadHeader complain
  capture->Observe(header);
  header->SetFileName(path.c_str());
  if (header->IsFilePolyData())
  {
    return LegacyKind::PolyData;
  }
  if (header->IsFileUnstructuredGrid())
  {
    return LegacyKind::UnstructuredGrid;
  }
  if (capture->HasError())
  {
    // Not VTK's own message: it quotes the offending line, which for garbage is binary.
    error = "input " + Quoted(path) + " is not a legacy VTK file (no valid '# vtk DataFile' header)";
    return LegacyKind::Other;
  }
  const std::pair<const char*, bool> others[] = {
    { "STRUCTURED_POINTS", header->IsFileStructuredPoints() != 0 },
    { "STRUCTURED_GRID", header->IsFileStructuredGrid() != 0 },
    { "RECTILINEAR_GRID", header->IsFileRectilinearGrid() != 0 },
  };
  for (const auto& [type, matches] : others)
  {
    if (matches)
    {
      error = "input " + Quoted(path) + " is a legacy VTK " + type +
        " data set; expected POLYDATA or UNSTRUCTURED_GRID of quads";
      return LegacyKind::Other;
    }
  }
  error = "input " + Quoted(path) +
    " holds no legacy VTK data set of a known type (expected POLYDATA or UNSTRUCTURED_GRID of "
    "quads)";
  return LegacyKind::Other;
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
      switch (LegacyDataSetKind(path, error))
      {
        case LegacyKind::PolyData:
          mesh = ReadLegacy<vtkPolyDataReader>(path, unobserved, error);
          break;
        case LegacyKind::UnstructuredGrid:
          mesh = Convert(ReadLegacy<vtkUnstructuredGridReader>(path, unobserved, error), path, error);
          break;
        case LegacyKind::Other:
          return nullptr;
      }
      break;
    }
    case MeshFormat::GmshMsh:
    {
      vtkNew<vtkGmshReader> reader;
      vtkNew<ErrorCapture> capture;
      capture->Observe(reader);
      reader->SetFileName(path.c_str());
      mesh = RunReader(reader.Get(), capture.Get(), unobserved, path, error);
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
    case MeshFormat::GmshMsh:
    {
      // The input .msh (the reader's field array GmshFileName) is the template: its nodes
      // get the smoothed coordinates, everything else is kept.
      vtkNew<vtkGmshWriter> writer;
      capture->Observe(writer);
      writer->SetFileName(tempPath.c_str());
      writer->SetInputData(mesh);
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

std::string DescribePolys(vtkPolyData* mesh)
{
  vtkIdType quads = 0;
  vtkIdType triangles = 0;
  auto iterator = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  for (iterator->GoToFirstCell(); !iterator->IsDoneWithTraversal(); iterator->GoToNextCell())
  {
    vtkIdType size;
    const vtkIdType* ids;
    iterator->GetCurrentCell(size, ids);
    quads += size == 4 ? 1 : 0;
    triangles += size == 3 ? 1 : 0;
  }
  return std::to_string(quads) + " quads" +
    (triangles > 0 ? ", " + std::to_string(triangles) + " triangles" : std::string());
}

} // namespace quadsmooth
