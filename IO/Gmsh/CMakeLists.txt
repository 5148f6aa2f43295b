# gmsh's .msh files through gmsh's own API (Debian's libgmsh-dev), not a hand-written
# parser: every version and encoding gmsh reads is read, and a written file keeps the input's
# entities, physical groups and element tags because the writer changes nothing but the
# node coordinates of the file it was read from.
find_library(GMSH_LIBRARY NAMES gmsh REQUIRED)
find_path(GMSH_INCLUDE_DIR NAMES gmsh.h REQUIRED)

set(classes
  vtkGmshReader
  vtkGmshWriter)
set(private_sources GmshSession.cxx)
set(private_headers GmshSession.h)

vtk_module_add_module(ElasticQuad::IOGmsh
  CLASSES         ${classes}
  SOURCES         ${private_sources}
  PRIVATE_HEADERS ${private_headers})
vtk_module_include(ElasticQuad::IOGmsh PRIVATE "${GMSH_INCLUDE_DIR}")
vtk_module_link(ElasticQuad::IOGmsh PRIVATE "${GMSH_LIBRARY}")
