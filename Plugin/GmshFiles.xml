<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="GmshMeshReader"
                 class="vtkGmshReader"
                 label="gmsh Mesh Reader">
      <Documentation
        short_help="Read a gmsh .msh file."
        long_help="Reads a gmsh .msh file (any version and encoding gmsh reads) through gmsh's own API.">
        Reads the 2D mesh of a gmsh .msh file: every node as a point, point elements as
        vertex cells, 2-node lines as line cells, 3-node triangles and 4-node quadrangles as
        polygons. The point array GmshNodeTag holds each node's tag (also the points' global ids,
        by which a distributed smoothing run joins the pieces of a cut mesh) and GmshGeometricPoint
        is 1 on the nodes gmsh classifies on a geometric point (where its curves end; the
        Elastic Quad Smoother takes it as its default Fixed Points Array); the cell arrays
        GmshElementTag, GmshEntityDimension, GmshEntityTag and GmshPhysicalTag say which
        element each cell is and which geometric entity and physical group it belongs to; the
        field array GmshFileName names the file read, which the gmsh mesh writer uses as its
        template. Higher-order and volume elements are an error.
      </Documentation>
      <StringVectorProperty name="FileName"
                            animateable="0"
                            command="SetFileName"
                            number_of_elements="1"
                            panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>The .msh file to read.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="msh" file_description="gmsh Mesh Files" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="writers">
    <WriterProxy name="GmshMeshWriter"
                 class="vtkGmshWriter"
                 label="gmsh Mesh Writer">
      <Documentation short_help="Write the points back into a gmsh .msh file.">
        Writes a mesh read by the gmsh mesh reader (it needs the point array GmshNodeTag)
        back as a gmsh MSH 4.1 file: the original file's nodes get the points' coordinates,
        and everything else (node and element tags, geometric entities, physical groups) is
        kept from the original, so a smoothed mesh goes straight back to the solver. The file
        is written to a temporary file and renamed when complete.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet" />
        </DataTypeDomain>
        <Documentation>A mesh that came from the gmsh mesh reader.</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName"
                            command="SetFileName"
                            number_of_elements="1"
                            panel_visibility="never">
        <Documentation>The .msh file to write.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="TemplateFileName"
                            command="SetTemplateFileName"
                            number_of_elements="1"
                            default_values="">
        <Documentation>The .msh file whose nodes get the input's coordinates. Empty (the
        default): the file the input was read from (its field array
        GmshFileName).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Encoding"
                         command="SetEncoding"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Like the template" />
          <Entry value="1" text="ASCII" />
          <Entry value="2" text="Binary" />
        </EnumerationDomain>
        <Documentation>Encoding of the file written: like the template (default), ASCII or
        binary.</Documentation>
      </IntVectorProperty>
      <Hints>
        <WriterFactory extensions="msh" file_description="gmsh Mesh Files" />
      </Hints>
    </WriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
