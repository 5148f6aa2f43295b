# The module itself is built at the top level (the tool and the Python package
# use it too); here it only gets client-server wrapping and the proxy XML.
paraview_add_plugin(ElasticQuadSmoothing
  VERSION            "${PROJECT_VERSION}"
  REQUIRED_ON_SERVER
  MODULES            ElasticQuad::Smoothing
  SERVER_MANAGER_XML ElasticQuadSmoother.xml
  XML_DOCUMENTATION  OFF)
