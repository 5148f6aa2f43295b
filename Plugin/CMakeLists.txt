# The module itself is built at the top level (the tool and the Python package
# use it too); here it only gets client-server wrapping and the proxy XML.

# Help pages: the filter's page in the GUI's help (the "?" button of the Properties panel),
# made from the XML's <Documentation> by paraview_add_plugin's XML_DOCUMENTATION. ParaView's
# CMake (ParaViewClient.cmake, 5.11) runs Qt's xmlpatterns on the XML and qhelpgenerator
# (found through find_package(Qt5 COMPONENTS Help)) on the pages, and embeds the .qch in the
# plugin. Those are build tools only: the plugin links no Qt library, and
# find_package(ParaView) keeps its server-side component list. Debian 12: qtxmlpatterns5-dev-tools
# (xmlpatterns), qttools5-dev (Qt5HelpConfig.cmake; it brings qtbase5-dev) and
# qttools5-dev-tools (qhelpgenerator), all in scripts/install-deps.sh.
option(ELASTICQUAD_PLUGIN_HELP
  "Build the plugin's GUI help pages (needs Qt's xmlpatterns and Qt5Help's CMake files)" ON)
if (ELASTICQUAD_PLUGIN_HELP)
  # The same lookups ParaView's functions make, done first so a missing tool is one clear
  # message instead of an error from inside ParaView's CMake.
  find_program(qt_xmlpatterns_executable
    NAMES xmlpatterns-qt5 xmlpatterns
    HINTS "${Qt5_DIR}/../../../bin" "${Qt5_DIR}/../../../libexec/qt5/bin"
    DOC   "Path to xmlpatterns")
  mark_as_advanced(qt_xmlpatterns_executable)
  find_package(Qt5 QUIET COMPONENTS Help)
  if (NOT qt_xmlpatterns_executable OR NOT Qt5Help_FOUND OR NOT TARGET Qt5::qhelpgenerator)
    message(FATAL_ERROR
      "The plugin's help pages need Qt's xmlpatterns and qhelpgenerator and Qt5Help's CMake "
      "files (Debian: qtxmlpatterns5-dev-tools qttools5-dev qttools5-dev-tools; "
      "scripts/install-deps.sh installs them). Or configure with -DELASTICQUAD_PLUGIN_HELP=OFF "
      "to build the plugin without them (the panel's tooltips stay complete).")
  endif ()
  set(elasticquad_plugin_help ON)
else ()
  set(elasticquad_plugin_help OFF)
endif ()

paraview_add_plugin(ElasticQuadSmoothing
  VERSION            "${PROJECT_VERSION}"
  REQUIRED_ON_SERVER
  MODULES            ElasticQuad::Smoothing ElasticQuad::IOGmsh
  SERVER_MANAGER_XML ElasticQuadSmoother.xml GmshFiles.xml
  XML_DOCUMENTATION  ${elasticquad_plugin_help})

if (elasticquad_plugin_help)
  # ParaView 5.11's paraview_client_documentation() lists the XML files among its DEPENDS
  # through a variable it never sets, and the .qch depends on that step only by target, so an
  # edited XML left the help pages (and the .qch embedded in the plugin) as they were first
  # made: an incremental build tested and shipped stale help. Add the file-level
  # dependencies to the same custom commands (APPEND works on outputs of this directory).
  set(elasticquad_help_dir "${CMAKE_CURRENT_BINARY_DIR}/paraview_help")
  add_custom_command(
    OUTPUT "${elasticquad_help_dir}/ElasticQuadSmoothing_doc.xslt"
    APPEND
    DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/ElasticQuadSmoother.xml"
            "${CMAKE_CURRENT_SOURCE_DIR}/GmshFiles.xml")
  add_custom_command(
    OUTPUT "${elasticquad_help_dir}/ElasticQuadSmoothing.qch"
    APPEND
    DEPENDS "${elasticquad_help_dir}/ElasticQuadSmoothing_doc.xslt")
endif ()
