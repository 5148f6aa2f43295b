# The fuzz targets compile the core's and the filter's sources themselves: instrumented like
# everything else in a sanitizer build, so they come before the harness options below.
if (ELASTICQUAD_FUZZ)
  add_subdirectory(Fuzz)
endif ()
# In a sanitizer build (ELASTICQUAD_SANITIZE) the test harness itself is not instrumented: the
# code under test (the core, the filter, the gmsh IO and quadsmooth's libraries) is, and its
# checks stop a test wherever they fire; the harness's own code (GoogleTest cases, the reference
# computations and brute-force scans, fixture makers) compiles faster uninstrumented and runs
# at full speed (docs/results.md, "Test suite and CI run times"). The sanitizer runtime is
# still linked into every test program.
if (ELASTICQUAD_SANITIZE)
  add_compile_options(-fno-sanitize=${ELASTICQUAD_SANITIZE})
  # The compiler no longer says so to the harness (__has_feature(address_sanitizer)), but its
  # programs run on AddressSanitizer's allocator, which a test of running out of memory must
  # know.
  if (ELASTICQUAD_SANITIZE MATCHES "address")
    add_compile_definitions(ELASTICQUAD_TEST_ASAN_RUNTIME=1)
  endif ()
endif ()
add_subdirectory(Core)
add_subdirectory(Filter)
add_subdirectory(Tool)
add_subdirectory(Python)
add_subdirectory(Gmsh)
