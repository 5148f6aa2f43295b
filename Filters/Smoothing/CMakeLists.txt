# VTK classes: wrapped for Python and for ParaView's client-server layer.
set(classes
  vtkElasticQuadSmoother)

# Plain C++ helpers of the module (not VTK classes, never wrapped, not
# installed): add their .cxx to `private_sources` and .h to `private_headers`.
set(private_sources
  ControllerRankLink.cxx
  PieceExchange.cxx
  PieceInput.cxx
  PieceOutput.cxx
  RankAgreement.cxx
  SettingsCheck.cxx)
set(private_headers
  CellPointCount.h
  ControllerRankLink.h
  ElasticQuadSMPFor.h
  PieceExchange.h
  PieceInput.h
  PieceOutput.h
  RankAgreement.h
  SettingsCheck.h)

vtk_module_add_module(ElasticQuad::Smoothing
  CLASSES         ${classes}
  SOURCES         ${private_sources}
  PRIVATE_HEADERS ${private_headers})

# The smoothing core is an implementation detail: link it privately so users of
# the module see only VTK.
vtk_module_link(ElasticQuad::Smoothing PRIVATE ElasticQuadCore)
