// Which file extensions quadsmooth reads and writes.
//
// Kept apart from MeshFiles (which reads and writes) so the command-line parser can reject an
// unsupported extension up front, before any file is opened, and stay testable on its own.
#ifndef quadsmooth_FileFormats_h
#define quadsmooth_FileFormats_h

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cctype>
#include <string>

namespace quadsmooth
{

/** Lower-cased extension including the dot ("mesh.VTP" -> ".vtp"), "" if none. */
inline std::string FileExtension(const std::string& path)
{
  const std::string name = vtksys::SystemTools::GetFilenameName(path);
  const std::size_t dot = name.find_last_of('.');
  // A dot in a folder name (not in `name`) or a leading dot (".vtp", a hidden file) is not an
  // extension.
  if (dot == std::string::npos || dot == 0)
  {
    return {};
  }
  std::string ext = name.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

enum class MeshFormat
{
  Unknown,
  XMLPolyData,         // .vtp
  LegacyVTK,           // .vtk (poly data, or an unstructured grid of quads on input)
  XMLUnstructuredGrid, // .vtu (input only: converted to poly data)
  GmshMsh              // .msh (gmsh's API; written back into the input .msh's structure)
};

/** Format from a lower-cased extension with its dot (see FileExtension()). */
inline MeshFormat FormatFromExtension(const std::string& ext)
{
  if (ext == ".vtp")
  {
    return MeshFormat::XMLPolyData;
  }
  if (ext == ".vtk")
  {
    return MeshFormat::LegacyVTK;
  }
  if (ext == ".vtu")
  {
    return MeshFormat::XMLUnstructuredGrid;
  }
  if (ext == ".msh")
  {
    return MeshFormat::GmshMsh;
  }
  return MeshFormat::Unknown;
}

inline bool CanReadFormat(MeshFormat f)
{
  return f != MeshFormat::Unknown;
}

/** The smoother outputs vtkPolyData; writing a .vtu would only re-wrap it, so it is not offered. */
inline bool CanWriteFormat(MeshFormat f)
{
  return f == MeshFormat::XMLPolyData || f == MeshFormat::LegacyVTK || f == MeshFormat::GmshMsh;
}

constexpr const char* ReadableExtensions = ".vtp, .vtk, .vtu or .msh";
constexpr const char* WritableExtensions = ".vtp, .vtk or .msh (from a .msh input)";

} // namespace quadsmooth

#endif
