/**
 * @class   vtkGmshReader
 * @brief   read a gmsh .msh file (any version and encoding gmsh reads) into vtkPolyData
 *
 * vtkGmshReader opens the file with gmsh's own API and outputs its 2D mesh: every node as a
 * point (in gmsh's node order), point elements as vertex cells, 2-node lines as line cells,
 * 3-node triangles and 4-node quads as polygons. What a solver needs to find its way back is
 * kept as arrays:
 * - point array "GmshNodeTag": the node's tag, also the point data's global ids (how a
 *   distributed smoothing run joins the pieces a partition cut the mesh into);
 * - point array "GmshGeometricPoint": 1 for a node on a geometric point (an entity of
 *   dimension 0, where gmsh's curves end), else 0; the Fixed Points mask that keeps those
 *   nodes in place when the smoother's boundary points slide;
 * - cell arrays "GmshElementTag", "GmshEntityDimension", "GmshEntityTag" (the geometric
 *   entity the element is classified on) and "GmshPhysicalTag" (the entity's first physical
 *   group, 0 for none);
 * - field array "GmshFileName": the file read, which vtkGmshWriter uses as its template.
 *
 * @warning Higher-order elements and volume elements are an error (this is a reader for the
 * 2D linear meshes the smoother works on). gmsh's API holds one global model, so reads and
 * writes are serialised.
 *
 * @sa vtkGmshWriter vtkElasticQuadSmoother
 */
#ifndef vtkGmshReader_h
#define vtkGmshReader_h

#include "ElasticQuadIOGmshModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // for FileName

class ELASTICQUADIOGMSH_EXPORT vtkGmshReader : public vtkPolyDataAlgorithm
{
public:
  static vtkGmshReader* New();
  vtkTypeMacro(vtkGmshReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The .msh file to read. */
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  /** True when the file starts like a gmsh .msh file ($MeshFormat). */
  static bool CanReadFile(const char* fileName);

protected:
  vtkGmshReader();
  ~vtkGmshReader() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string FileName;

private:
  vtkGmshReader(const vtkGmshReader&) = delete;
  void operator=(const vtkGmshReader&) = delete;
};

#endif
