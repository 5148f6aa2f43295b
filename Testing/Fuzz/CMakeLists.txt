# libFuzzer targets (ELASTICQUAD_FUZZ=ON, clang), built by scripts/sanitize.sh. scripts/fuzz.sh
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
add_executable(ElasticQuadFuzzCore FuzzCore.cxx MeshBytes.cxx ${core_sources})
target_include_directories(ElasticQuadFuzzCore PRIVATE "${core_dir}")
target_link_libraries(ElasticQuadFuzzCore PRIVATE Eigen3::Eigen)
target_compile_options(ElasticQuadFuzzCore PRIVATE -fsanitize=fuzzer)
target_link_options(ElasticQuadFuzzCore PRIVATE -fsanitize=fuzzer)

# The filter through VTK (FuzzFilter.cxx): the filter's source and the core's compiled in
# with the same instrumentation, linked with VTK itself rather than the
# ElasticQuad::Smoothing library, so libFuzzer sees the coverage of the filter's code too.
# The module's sources: every .cxx of Filters/Smoothing (its VTK class and its private
# helpers), globbed so that a new helper cannot be left out of this target.
set(smoothing_dir "${PROJECT_SOURCE_DIR}/Filters/Smoothing")
file(GLOB smoothing_sources CONFIGURE_DEPENDS "${smoothing_dir}/*.cxx")
add_executable(ElasticQuadFuzzFilter FuzzFilter.cxx MeshBytes.cxx ${smoothing_sources}
  ${core_sources})
target_include_directories(ElasticQuadFuzzFilter PRIVATE "${core_dir}"
  "${PROJECT_SOURCE_DIR}/Filters/Smoothing"
  "${PROJECT_BINARY_DIR}/Filters/Smoothing") # ElasticQuadSmoothingModule.h, generated
target_link_libraries(ElasticQuadFuzzFilter PRIVATE
  Eigen3::Eigen VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
  VTK::ParallelCore)
target_compile_options(ElasticQuadFuzzFilter PRIVATE -fsanitize=fuzzer)
target_link_options(ElasticQuadFuzzFilter PRIVATE -fsanitize=fuzzer)
