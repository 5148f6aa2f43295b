# libFuzzer targets (ELASTICQUAD_FUZZ=ON, clang), built by scripts/sanitize.sh. scripts/checks/fuzz.sh
# runs them for a bounded time from their seed corpora, corpus/ (ElasticQuadFuzzCore) and
# corpus-filter/ (ElasticQuadFuzzFilter).
#
# The fuzz target compiles the core's sources itself, with libFuzzer's coverage
# instrumentation: the ElasticQuadCore library that the unit tests link stays without it,
# so the sanitizer test run is not slowed down by coverage counters it does not need.
# The core's sources are those of its rooms' libraries (Filters/Core/CMakeLists.txt).
set(core_sources "")
foreach (room IN LISTS ELASTICQUAD_CORE_ROOMS)
  get_target_property(room_sources ElasticQuad${room} SOURCES)
  list(FILTER room_sources INCLUDE REGEX "\\.cxx$")
  list(APPEND core_sources ${room_sources})
endforeach ()
set(core_dir "${PROJECT_SOURCE_DIR}/Filters/Core")
# The core and the shared input decoder compiled once with the coverage instrumentation
# (fuzzer-no-link: libFuzzer's main is linked into the targets only), for both targets: linking
# the object library adds its objects and its instrumentation flag to each of them.
add_library(ElasticQuadFuzzCoreObjects OBJECT MeshBytes.cxx ${core_sources})
target_include_directories(ElasticQuadFuzzCoreObjects PUBLIC "${core_dir}")
target_link_libraries(ElasticQuadFuzzCoreObjects PUBLIC Eigen3::Eigen)
target_compile_options(ElasticQuadFuzzCoreObjects PUBLIC -fsanitize=fuzzer-no-link)

add_executable(ElasticQuadFuzzCore FuzzCore.cxx)
target_link_libraries(ElasticQuadFuzzCore PRIVATE ElasticQuadFuzzCoreObjects)
target_link_options(ElasticQuadFuzzCore PRIVATE -fsanitize=fuzzer)

# The filter through VTK (FuzzFilter.cxx): the filter's source and the core's compiled in
# with the same instrumentation, linked with VTK itself rather than the
# ElasticQuad::Smoothing library, so libFuzzer sees the coverage of the filter's code too.
# The module's sources: every .cxx of Filters/Smoothing (its VTK class and its private
# helpers), globbed so that a new helper cannot be left out of this target.
set(smoothing_dir "${PROJECT_SOURCE_DIR}/Filters/Smoothing")
file(GLOB smoothing_sources CONFIGURE_DEPENDS "${smoothing_dir}/*.cxx")
add_executable(ElasticQuadFuzzFilter FuzzFilter.cxx ${smoothing_sources})
target_include_directories(ElasticQuadFuzzFilter PRIVATE
  "${PROJECT_SOURCE_DIR}/Filters/Smoothing"
  "${PROJECT_BINARY_DIR}/Filters/Smoothing") # ElasticQuadSmoothingModule.h, generated
target_link_libraries(ElasticQuadFuzzFilter PRIVATE ElasticQuadFuzzCoreObjects
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::ParallelCore)
target_link_options(ElasticQuadFuzzFilter PRIVATE -fsanitize=fuzzer)
