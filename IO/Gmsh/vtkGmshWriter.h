/**
 * @class   vtkGmshWriter
 * @brief   write a mesh's point coordinates back into a gmsh .msh file
 *
 * vtkGmshWriter takes a vtkPointSet that came from vtkGmshReader (so it has the point array
 * "GmshNodeTag"), opens the template .msh (TemplateFileName, or the input's field array
 * "GmshFileName") with gmsh's API, gives every node the coordinates of its point, and writes
 * the result as MSH 4.1. Everything else comes from the template unchanged: nodes and their
 * tags, elements and their tags, geometric entities and physical groups (gmsh recomputes the
 * entities' bounding boxes from the moved nodes). So a smoothed mesh goes straight back to
 * the solver that read the original.
 *
 * The file is written to a temporary file beside FileName and renamed over it only when
 * complete: a failure leaves an existing FileName untouched.
 *
 * @sa vtkGmshReader
 */
#ifndef vtkGmshWriter_h
#define vtkGmshWriter_h

#include "ElasticQuadIOGmshModule.h" // for export macro
#include "vtkWriter.h"

#include <string>

class ELASTICQUADIOGMSH_EXPORT vtkGmshWriter : public vtkWriter
{
public:
  static vtkGmshWriter* New();
  vtkTypeMacro(vtkGmshWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The .msh file to write. */
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  ///@{
  /** The .msh file whose nodes get the input's coordinates; empty (default): the input's
   * field array "GmshFileName". */
  vtkSetStdStringFromCharMacro(TemplateFileName);
  vtkGetCharFromStdStringMacro(TemplateFileName);
  ///@}

  /** Encoding of the file written. */
  enum Encodings
  {
    /** Binary if the template is binary, else ASCII (default). */
    LIKE_TEMPLATE = 0,
    ASCII = 1,
    BINARY = 2
  };
  ///@{
  vtkSetClampMacro(Encoding, int, LIKE_TEMPLATE, BINARY);
  vtkGetMacro(Encoding, int);
  ///@}

protected:
  vtkGmshWriter();
  ~vtkGmshWriter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

  std::string FileName;
  std::string TemplateFileName;
  int Encoding = LIKE_TEMPLATE;

private:
  vtkGmshWriter(const vtkGmshWriter&) = delete;
  void operator=(const vtkGmshWriter&) = delete;
};

#endif
