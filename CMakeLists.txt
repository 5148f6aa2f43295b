cmake_minimum_required(VERSION 3.16)
project(ElasticQuad VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()
# VTK modules must be shared so the plugin, the Python module and the tool all
# use one copy of vtkElasticQuadSmoother (one object factory, one class).
set(BUILD_SHARED_LIBS ON)

include(GNUInstallDirs)

# ParaView/VTK were built against Debian's Python. A pyenv/conda python3 that is
# first on PATH would otherwise be picked by FindPython3 and give a wrapped
# module linked against the wrong libpython.
if (NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python that ParaView uses")
endif ()

# A component list keeps ParaView's config from pulling in the Qt-based GUI
# modules (and their Qt dev packages): a server-side plugin needs only these.
find_package(ParaView 5.11 REQUIRED
  COMPONENTS RemotingCore RemotingServerManager RemotingClientServerStream
             WrapClientServer ProcessXML)
# VTK is already found by ParaView; asking again adds the modules the filter,
# the tool, the tests and the Python wrapping need (and runs their find_package
# calls, e.g. Python3 for VTK::Python).
find_package(VTK REQUIRED
  COMPONENTS CommonCore CommonDataModel CommonExecutionModel CommonSystem
             FiltersCore FiltersGeometry FiltersVerdict IOXML IOLegacy
             Python WrappingPythonCore)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(GTest REQUIRED)

enable_testing()

# Predictable build-tree layout: build/bin (tools), build/lib (libraries),
# build/lib/paraview-5.11/plugins/<Plugin>/ (plugins, set by paraview_plugin_build),
# build/lib/python3/dist-packages (the `elasticquad` Python package).
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(ELASTICQUAD_PYTHON_DESTINATION "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages")

# Sanitizer and fuzzing builds (scripts/checks/sanitize.sh, scripts/checks/fuzz.sh), in their own build
# folder: ELASTICQUAD_SANITIZE=address,undefined instruments everything built here (ParaView
# and VTK stay uninstrumented); ELASTICQUAD_FUZZ=ON adds the libFuzzer targets (clang only).
set(ELASTICQUAD_SANITIZE "" CACHE STRING "-fsanitize= list for a sanitizer build, e.g. address,undefined")
option(ELASTICQUAD_FUZZ "Build the libFuzzer targets of Testing/Fuzz (needs clang)" OFF)
if (ELASTICQUAD_SANITIZE)
  # Every undefined-behaviour report stops the program, so a test cannot pass over one. Line
  # tables are all a report's stack needs (file and line of every frame), and they compile and
  # link much faster than full debug information.
  add_compile_options(-fsanitize=${ELASTICQUAD_SANITIZE} -fno-sanitize-recover=all
    -fno-omit-frame-pointer $<IF:$<CXX_COMPILER_ID:Clang>,-gline-tables-only,-g1>)
  add_link_options(-fsanitize=${ELASTICQUAD_SANITIZE})
endif ()
if (ELASTICQUAD_FUZZ AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "ELASTICQUAD_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif ()

# Plain C++ core (no VTK); the VTK module links it privately.
add_subdirectory(Filters/Core)

# The VTK module is built here rather than inside the plugin (MODULE_FILES):
# the tool, the tests and the Python package need it even if the plugin is off.
vtk_module_scan(
  MODULE_FILES     "${CMAKE_CURRENT_SOURCE_DIR}/Filters/Smoothing/vtk.module"
                   "${CMAKE_CURRENT_SOURCE_DIR}/IO/Gmsh/vtk.module"
  REQUEST_MODULES  ElasticQuad::Smoothing ElasticQuad::IOGmsh
  PROVIDES_MODULES elasticquad_modules
  HIDE_MODULES_FROM_CACHE ON)
vtk_module_build(
  MODULES             ${elasticquad_modules}
  PACKAGE             ElasticQuad
  INSTALL_HEADERS     OFF
  TEST_DIRECTORY_NAME NONE)

# Python: `from elasticquad import vtkElasticQuadSmoother, vtkGmshReader, vtkGmshWriter`.
vtk_module_wrap_python(
  MODULES             ${elasticquad_modules}
  TARGET              ElasticQuad::Python
  PYTHON_PACKAGE      elasticquad
  MODULE_DESTINATION  "${ELASTICQUAD_PYTHON_DESTINATION}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  BUILD_STATIC        OFF
  INSTALL_HEADERS     OFF)
# The wrapper makes elasticquad/ElasticQuadSmoothing*.so and ElasticQuadIOGmsh*.so; the package needs an
# __init__ that re-exports it so users import from `elasticquad` directly.
file(WRITE "${CMAKE_BINARY_DIR}/${ELASTICQUAD_PYTHON_DESTINATION}/elasticquad/__init__.py"
  "\"\"\"ElasticQuad VTK filters (Python wrapping of ElasticQuad::Smoothing).\"\"\"\n"
  "from .ElasticQuadSmoothing import *  # noqa: F401,F403\n"
  "from .ElasticQuadIOGmsh import *  # noqa: F401,F403\n")
install(FILES "${CMAKE_BINARY_DIR}/${ELASTICQUAD_PYTHON_DESTINATION}/elasticquad/__init__.py"
  DESTINATION "${ELASTICQUAD_PYTHON_DESTINATION}/elasticquad" COMPONENT python)

# ParaView plugin. The user wants paraview.plugin at the top level, but
# paraview_plugin_build() add_subdirectory()s the folder holding that file
# (here: the top-level folder itself, which CMake refuses). So ParaView scans
# the top-level file (the single source of truth), and we then point the
# plugin's recorded location at Plugin/, whose CMakeLists.txt is what gets
# added. See BUILDING.md.
paraview_plugin_scan(
  PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/paraview.plugin"
  PROVIDES_PLUGINS  elasticquad_plugins
  ENABLE_BY_DEFAULT ON
  HIDE_PLUGINS_FROM_CACHE ON)
foreach (plugin IN LISTS elasticquad_plugins)
  # `_paraview_plugin_<name>_file` is ParaView 5.11's (private) record of where
  # the plugin lives; fail loudly if a later ParaView renames it.
  get_property(plugin_file GLOBAL PROPERTY "_paraview_plugin_${plugin}_file")
  if (NOT plugin_file STREQUAL "${CMAKE_CURRENT_SOURCE_DIR}/paraview.plugin")
    message(FATAL_ERROR "ParaView's plugin bookkeeping changed; keep paraview.plugin in Plugin/ instead.")
  endif ()
  set_property(GLOBAL PROPERTY "_paraview_plugin_${plugin}_file"
    "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin")
endforeach ()
paraview_plugin_build(
  RUNTIME_DESTINATION  "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION  "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "${PARAVIEW_PLUGIN_SUBDIR}"
  PLUGINS              ${elasticquad_plugins})

# Consumers of ElasticQuad::Smoothing / ElasticQuadCore come last.
add_subdirectory(Tools/quadsmooth)
# The graded meshes the tests and the benchmarks share (no VTK, no GoogleTest needed).
add_subdirectory(Testing/Meshes)
add_subdirectory(Benchmarks)
add_subdirectory(Testing)
