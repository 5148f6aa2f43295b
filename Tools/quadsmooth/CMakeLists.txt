# quadsmooth: command-line driver of vtkElasticQuadSmoother.
#
# Expects the including project to have found ParaView/VTK and defined the VTK module target
# ElasticQuad::Smoothing before add_subdirectory(Tools/quadsmooth).

if (NOT TARGET ElasticQuad::Smoothing)
  message(FATAL_ERROR
    "Tools/quadsmooth needs the ElasticQuad::Smoothing target: add_subdirectory(Tools/quadsmooth) "
    "after the smoothing module is built.")
endif ()

# ParaView's config imports every VTK target but only resolves the third-party dependencies
# (expat for IOXML, ...) of the components the top level asked for. Asking VTK again for the
# modules used here is cheap (VTK_DIR is already known) and makes this folder independent of
# the exact ParaView COMPONENTS list.
find_package(VTK 9.2 REQUIRED
  COMPONENTS CommonCore CommonDataModel CommonExecutionModel CommonMisc IOLegacy IOXML
             nlohmannjson vtksys)

if (PROJECT_VERSION)
  set(quadsmooth_version "${PROJECT_VERSION}")
else ()
  set(quadsmooth_version "0.1.0")
endif ()

# Command-line parsing, report formatting and the wording of the filter's errors (no file, no
# pipeline). A separate library so the unit tests in Testing/Tool can link it without the rest
# of the tool.
add_library(QuadsmoothCommon STATIC
  CommandLine.cxx
  CompareReport.cxx
  ComparedMethods.cxx
  FilterErrors.cxx
  QualityReport.cxx
)
target_include_directories(QuadsmoothCommon PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
# The filter's public API names the methods and sweep modes (vtkElasticQuadSmoother).
target_link_libraries(QuadsmoothCommon PUBLIC ElasticQuad::Smoothing ElasticQuad::IOGmsh)
# The metrics and compare JSON: ParaView's vendored nlohmann json (header only).
# vtksys::SystemTools: the file name parts (FileFormats.h, which the unit tests include too).
target_link_libraries(QuadsmoothCommon PUBLIC VTK::nlohmannjson VTK::vtksys)
target_compile_features(QuadsmoothCommon PUBLIC cxx_std_17)

add_executable(quadsmooth
  main.cxx
  Application.cxx
  AtomicFile.cxx
  Compare.cxx
  ErrorCapture.cxx
  FigureRunner.cxx
  MeshFiles.cxx
  ProgressLine.cxx
  QuadGridConversion.cxx
  Smoothing.cxx
)
target_link_libraries(quadsmooth
  PRIVATE
    QuadsmoothCommon
    ElasticQuad::Smoothing
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::CommonExecutionModel
    VTK::CommonMisc
    VTK::IOLegacy
    VTK::IOXML
    VTK::vtksys
)
target_compile_definitions(quadsmooth PRIVATE "QUADSMOOTH_VERSION=\"${quadsmooth_version}\"")
# CellPointCount.h: the point count of each cell type, checked in the filter's own words.
target_include_directories(quadsmooth PRIVATE "${PROJECT_SOURCE_DIR}/Filters/Smoothing")
include(GNUInstallDirs)

# compare's figures: the runner compare_figures.sh (pvpython directly or under xvfb-run) and
# the pvpython scripts, copied to share/quadsmooth beside bin/ (the tool looks there first,
# so an installed tool finds its installed copy), and pvpython's path as found now (passed
# to the runner as QUADSMOOTH_PVPYTHON unless the user set that; the runner falls back to
# PATH).
set(quadsmooth_figure_runner "${PROJECT_SOURCE_DIR}/scripts/figures/compare_figures.sh")
set(quadsmooth_figure_scripts
  "${quadsmooth_figure_runner}"
  "${PROJECT_SOURCE_DIR}/scripts/figures/compare_figures.py"
  "${PROJECT_SOURCE_DIR}/scripts/figures/render_figure.py"
  "${PROJECT_SOURCE_DIR}/scripts/figures/plot_tradeoff.py")
set(quadsmooth_script_dir "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_DATADIR}/quadsmooth")
set(quadsmooth_script_copies)
foreach (script IN LISTS quadsmooth_figure_scripts)
  get_filename_component(script_name "${script}" NAME)
  add_custom_command(OUTPUT "${quadsmooth_script_dir}/${script_name}"
    COMMAND "${CMAKE_COMMAND}" -E copy_if_different "${script}" "${quadsmooth_script_dir}/${script_name}"
    DEPENDS "${script}"
    COMMENT "Copying ${script_name} for quadsmooth compare")
  list(APPEND quadsmooth_script_copies "${quadsmooth_script_dir}/${script_name}")
endforeach ()
add_custom_target(quadsmooth_figure_scripts ALL DEPENDS ${quadsmooth_script_copies})
add_dependencies(quadsmooth quadsmooth_figure_scripts)
find_program(QUADSMOOTH_PVPYTHON_EXECUTABLE pvpython)
if (NOT QUADSMOOTH_PVPYTHON_EXECUTABLE)
  set(QUADSMOOTH_PVPYTHON_EXECUTABLE "")
endif ()
target_compile_definitions(quadsmooth PRIVATE
  "QUADSMOOTH_FIGURE_SCRIPT_DIR=\"${quadsmooth_script_dir}\""
  "QUADSMOOTH_PVPYTHON=\"${QUADSMOOTH_PVPYTHON_EXECUTABLE}\"")
set(quadsmooth_figure_python ${quadsmooth_figure_scripts})
list(REMOVE_ITEM quadsmooth_figure_python "${quadsmooth_figure_runner}")
install(FILES ${quadsmooth_figure_python} DESTINATION "${CMAKE_INSTALL_DATADIR}/quadsmooth")
install(PROGRAMS "${quadsmooth_figure_runner}" DESTINATION "${CMAKE_INSTALL_DATADIR}/quadsmooth")
set_target_properties(quadsmooth PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin"
  # Installed next to the project's libraries (bin/ and lib/ of one prefix): find
  # libElasticQuadSmoothing.so relative to the executable instead of relying on ldconfig.
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

if (CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(QuadsmoothCommon PRIVATE -Wall -Wextra)
  target_compile_options(quadsmooth PRIVATE -Wall -Wextra)
endif ()

# Registers object-factory overrides of the linked modules (none of these need one today, but
# a module that gains one, e.g. an SMP backend, would otherwise silently fall back).
vtk_module_autoinit(
  TARGETS quadsmooth
  MODULES
    ElasticQuad::Smoothing
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::CommonExecutionModel
    VTK::IOLegacy
    VTK::IOXML
)

install(TARGETS quadsmooth RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
