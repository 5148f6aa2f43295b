// Reading and writing meshes by file extension, with every failure turned into one message.
//
// VTK readers frequently "fail" by printing to the output window and returning an empty or
// partial data set. Here a read counts as successful only if: the file can be opened, the
// reader accepts its header, no ErrorEvent was raised by the reader or its XML parser, the
// reader's error code is clear, and the result has points and cells.
#ifndef quadsmooth_MeshFiles_h
#define quadsmooth_MeshFiles_h

#include "vtkSmartPointer.h"

#include <string>

class vtkPolyData;

namespace quadsmooth
{

class AtomicFile;
class ErrorCapture;

/**
 * Reads .vtp (XML poly data), .vtk (legacy poly data or unstructured grid) or .vtu (XML
 * unstructured grid); grids are converted to poly data (quads only). unobserved collects
 * messages of VTK objects nobody observes (the silent output window), used to explain a
 * failure; may be null. Returns null and sets error on failure.
 */
vtkSmartPointer<vtkPolyData> ReadMesh(
  const std::string& path, ErrorCapture* unobserved, std::string& error);

/**
 * Writes mesh into target's temporary file in the format of target's final extension (.vtp
 * or .vtk, binary so coordinates are stored exactly). Does not commit. Returns false and sets
 * error on failure.
 */
bool WriteMesh(vtkPolyData* mesh, const AtomicFile& target, std::string& error);

/// "N quads" or "N quads, M triangles": what the tool says it smoothed.
std::string DescribePolys(vtkPolyData* mesh);

} // namespace quadsmooth

#endif
