# Tests of the quadsmooth command-line tool. All test names start with "quadsmooth." so
# `ctest -R quadsmooth` runs exactly these.
#
# - quadsmooth.unit.*   GoogleTest: command-line parsing and table/JSON formatting (no file, no pipeline)
# - quadsmooth.fixtures writes the input meshes into the build tree (setup fixture)
# - quadsmooth.<case>   runs the binary on one input and checks exit code, stderr, outputs
#
# Cases labelled "quadsmooth-filter-validation" depend on vtkElasticQuadSmoother itself:
# rejecting a mesh the tool passes on, warning, or producing its QualitySummary.

if (NOT TARGET quadsmooth OR NOT TARGET QuadsmoothCommon)
  message(FATAL_ERROR "Testing/Tool needs the quadsmooth targets: add Tools/quadsmooth first.")
endif ()
if (NOT TARGET GTest::gtest_main)
  find_package(GTest REQUIRED)
endif ()
include(GoogleTest)

# --- unit tests (no file read, no pipeline run)
add_executable(QuadsmoothUnitTests
  TestCommandLine.cxx
  TestCompareReport.cxx
  TestFilterErrors.cxx
  TestQualityReport.cxx)
target_link_libraries(QuadsmoothUnitTests PRIVATE QuadsmoothCommon GTest::gtest_main)
gtest_discover_tests(QuadsmoothUnitTests TEST_PREFIX "quadsmooth.unit." DISCOVERY_TIMEOUT 60)

# --- helpers of the end-to-end tests
add_executable(QuadsmoothMakeFixtures MakeFixtures.cxx)
target_link_libraries(QuadsmoothMakeFixtures PRIVATE
  VTK::CommonCore VTK::CommonDataModel VTK::IOLegacy VTK::IOXML)
add_executable(QuadsmoothCheckMesh CheckMesh.cxx)
target_link_libraries(QuadsmoothCheckMesh PRIVATE
  VTK::CommonCore VTK::CommonDataModel VTK::IOLegacy VTK::IOXML)
vtk_module_autoinit(TARGETS QuadsmoothMakeFixtures QuadsmoothCheckMesh
  MODULES VTK::CommonCore VTK::CommonDataModel VTK::IOLegacy VTK::IOXML)

# The JSON is checked with Debian's Python: a python3 earlier on PATH may be a different one.
if (EXISTS /usr/bin/python3)
  set(quadsmooth_test_python /usr/bin/python3)
elseif (Python3_EXECUTABLE)
  set(quadsmooth_test_python "${Python3_EXECUTABLE}")
else ()
  find_program(quadsmooth_test_python NAMES python3 REQUIRED)
endif ()

set(quadsmooth_fixture_dir "${CMAKE_CURRENT_BINARY_DIR}/fixtures")
set(quadsmooth_case_root "${CMAKE_CURRENT_BINARY_DIR}/cases")
# 6x6 quads on 7x7 points (see MakeFixtures.cxx).
set(quadsmooth_grid_points 49)
set(quadsmooth_grid_quads 36)

add_test(NAME quadsmooth.fixtures
  COMMAND QuadsmoothMakeFixtures "${quadsmooth_fixture_dir}")
set_tests_properties(quadsmooth.fixtures PROPERTIES
  FIXTURES_SETUP quadsmooth_inputs LABELS "quadsmooth")

# quadsmooth_case(NAME EXPECT success|usage|failure ARGS ... [OUTPUT p] [METRICS p]
#   [REFERENCE input [PINNED array]] [POINTS n QUADS n (of the output; default the grid's)]
#   [ERROR_MATCH re] [STDOUT_MATCH re] [STDERR_MATCH re] [TABLE_ROWS re...] [JSON_CHECK expr] [QUIET]
#   [FILTER_VALIDATION] [MOVED] [COMPARE same|differ COMPARE_ARGS ...])
# MOVED: the output's points differ from REFERENCE's. COMPARE: a second run with COMPARE_ARGS
# writes @CASE@/reference.vtp; the output's points must be the same as its bit for bit, or
# differ (RunCase.cmake).
# In ARGS/OUTPUT/METRICS/REFERENCE/COMPARE_ARGS, @FIX@ is the fixture folder and @CASE@ the
# case's own folder.
# Regexes are CMake regexes; avoid ';' and backslashes (write [.] for a literal dot).
function(quadsmooth_case name)
  cmake_parse_arguments(PARSE_ARGV 1 qs "QUIET;FILTER_VALIDATION;MOVED"
    "EXPECT;OUTPUT;METRICS;REFERENCE;PINNED;POINTS;QUADS;ERROR_MATCH;STDOUT_MATCH;STDERR_MATCH;JSON_CHECK;COMPARE"
    "ARGS;TABLE_ROWS;COMPARE_ARGS")
  set(case_dir "${quadsmooth_case_root}/${name}")
  # '|' separates the arguments: a ';' would be split by add_test itself.
  foreach (list ARGS COMPARE_ARGS)
    set(substituted)
    foreach (arg IN LISTS qs_${list})
      string(REPLACE "@FIX@" "${quadsmooth_fixture_dir}" arg "${arg}")
      string(REPLACE "@CASE@" "${case_dir}" arg "${arg}")
      list(APPEND substituted "${arg}")
    endforeach ()
    string(REPLACE ";" "|" joined_${list} "${substituted}")
  endforeach ()
  set(joined "${joined_ARGS}")
  string(REPLACE ";" "|" rows "${qs_TABLE_ROWS}")
  foreach (var OUTPUT METRICS REFERENCE)
    string(REPLACE "@FIX@" "${quadsmooth_fixture_dir}" qs_${var} "${qs_${var}}")
    string(REPLACE "@CASE@" "${case_dir}" qs_${var} "${qs_${var}}")
  endforeach ()
  if (NOT qs_POINTS)
    set(qs_POINTS ${quadsmooth_grid_points})
  endif ()
  if (NOT qs_QUADS)
    set(qs_QUADS ${quadsmooth_grid_quads})
  endif ()
  set(labels "quadsmooth")
  if (qs_FILTER_VALIDATION)
    list(APPEND labels "quadsmooth-filter-validation")
  endif ()
  add_test(NAME "quadsmooth.${name}"
    COMMAND "${CMAKE_COMMAND}"
      "-DQUADSMOOTH=$<TARGET_FILE:quadsmooth>"
      "-DARGS=${joined}"
      "-DEXPECT=${qs_EXPECT}"
      "-DCASE_DIR=${case_dir}"
      "-DOUTPUT=${qs_OUTPUT}"
      "-DMETRICS=${qs_METRICS}"
      "-DCHECKER=$<TARGET_FILE:QuadsmoothCheckMesh>"
      "-DPOINTS=${qs_POINTS}"
      "-DQUADS=${qs_QUADS}"
      "-DREFERENCE=${qs_REFERENCE}"
      "-DPINNED=${qs_PINNED}"
      "-DPYTHON=${quadsmooth_test_python}"
      "-DERROR_MATCH=${qs_ERROR_MATCH}"
      "-DSTDOUT_MATCH=${qs_STDOUT_MATCH}"
      "-DSTDERR_MATCH=${qs_STDERR_MATCH}"
      "-DTABLE_ROWS=${rows}"
      "-DJSON_CHECK=${qs_JSON_CHECK}"
      "-DQUIET=${qs_QUIET}"
      "-DMOVED=${qs_MOVED}"
      "-DCOMPARE=${qs_COMPARE}"
      "-DCOMPARE_ARGS=${joined_COMPARE_ARGS}"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/RunCase.cmake")
  set_tests_properties("quadsmooth.${name}" PROPERTIES
    FIXTURES_REQUIRED quadsmooth_inputs
    LABELS "${labels}"
    TIMEOUT 120)
endfunction()

# Every successful run prints the table header; the progress line ends at 100%.
set(table "Quality +input +output")
set(progress "quadsmooth: smoothing 100%")

# --- good inputs: every reader, both writers, options anywhere on the line
quadsmooth_case(vtp_to_vtp EXPECT success
  REFERENCE @FIX@/grid.vtp
  ARGS @FIX@/grid.vtp @CASE@/out.vtp --metrics @CASE@/metrics.json
  OUTPUT @CASE@/out.vtp METRICS @CASE@/metrics.json
  STDOUT_MATCH "${table}" STDERR_MATCH "${progress}")
quadsmooth_case(vtk_to_vtk EXPECT success
  REFERENCE @FIX@/grid.vtk
  ARGS @FIX@/grid.vtk @CASE@/out.vtk
  OUTPUT @CASE@/out.vtk STDOUT_MATCH "${table}")
quadsmooth_case(vtu_to_vtp EXPECT success
  REFERENCE @FIX@/grid.vtu
  ARGS @FIX@/grid.vtu @CASE@/out.vtp --metrics @CASE@/metrics.json
  OUTPUT @CASE@/out.vtp METRICS @CASE@/metrics.json STDOUT_MATCH "${table}")
quadsmooth_case(vtp_to_vtk EXPECT success
  REFERENCE @FIX@/grid.vtp
  ARGS @FIX@/grid.vtp @CASE@/out.vtk
  OUTPUT @CASE@/out.vtk STDOUT_MATCH "${table}")
quadsmooth_case(vtu_to_vtk EXPECT success
  REFERENCE @FIX@/grid.vtu
  ARGS @FIX@/grid.vtu @CASE@/out.vtk
  OUTPUT @CASE@/out.vtk STDOUT_MATCH "${table}")
quadsmooth_case(legacy_unstructured_to_vtp EXPECT success
  REFERENCE @FIX@/grid_unstructured.vtk
  ARGS @FIX@/grid_unstructured.vtk @CASE@/out.vtp
  OUTPUT @CASE@/out.vtp STDOUT_MATCH "${table}")
quadsmooth_case(vtu_pixels_to_vtp EXPECT success
  REFERENCE @FIX@/pixels.vtu
  ARGS @FIX@/pixels.vtu @CASE@/out.vtp --metrics @CASE@/metrics.json
  OUTPUT @CASE@/out.vtp METRICS @CASE@/metrics.json STDOUT_MATCH "${table}"
  JSON_CHECK "d['input']['InvertedCells'] == 0 and d['output']['InvertedCells'] == 0")
# (The options_* cases check the settings the metrics report and that the options changed
# the points: against the input, and against a run without them.)
quadsmooth_case(options_before_paths EXPECT success
  ARGS --sweep gauss-seidel --max-sweeps 200 --tolerance 1e-3 --threads 1
       --metrics @CASE@/metrics.json @FIX@/grid.vtp @CASE@/out.vtp
  OUTPUT @CASE@/out.vtp METRICS @CASE@/metrics.json STDOUT_MATCH "${table}"
  REFERENCE @FIX@/grid.vtp MOVED
  COMPARE differ COMPARE_ARGS -q @FIX@/grid.vtp @CASE@/reference.vtp
  JSON_CHECK "d['settings']['oscillation_damping'] is True and d['settings']['sweep'] == 'gauss-seidel' and d['settings']['max_sweeps'] == 200 and d['settings']['tolerance'] == 0.001 and d['settings']['threads'] == 1")
quadsmooth_case(options_after_paths EXPECT success
  ARGS @FIX@/grid.vtp @CASE@/out.vtp --sweep jacobi --relaxation 0.7 --diagonal-weight 0.25
       --no-diagonal-rescaling --no-oscillation-damping --threads=2 --metrics=@CASE@/metrics.json
  OUTPUT @CASE@/out.vtp METRICS @CASE@/metrics.json STDOUT_MATCH "${table}"
  REFERENCE @FIX@/grid.vtp MOVED
  COMPARE differ COMPARE_ARGS -q @FIX@/grid.vtp @CASE@/reference.vtp
  JSON_CHECK "d['settings']['relaxation'] == 0.7 and d['settings']['diagonal_weight'] == 0.25 and d['settings']['diagonal_rescaling'] is False and d['settings']['oscillation_damping'] is False and d['settings']['threads'] == 2")
# --preset paper: exactly the additions off (guard, damping, quality stop, untangling, shape
# term), whatever the other options say; every other setting as given or the filter's default.
quadsmooth_case(preset_paper EXPECT success
  ARGS @FIX@/grid.vtp @CASE@/out.vtp --preset paper --metrics @CASE@/metrics.json
  OUTPUT @CASE@/out.vtp METRICS @CASE@/metrics.json STDOUT_MATCH "${table}"
  JSON_CHECK "(lambda s: s['preset'] == 'paper' and s['distortion_bound'] >= 1e299 and s['oscillation_damping'] is False and s['quality_patience'] == 0 and s['untangling'] is False and s['shape_weight'] == 0 and s['shape_phase'] == 0 and s['diagonal_weight'] == 0.5 and s['diagonal_rescaling'] is True and s['sweep'] == 'colored-gauss-seidel' and s['max_sweeps'] == 5000 and s['tolerance'] == 0.0001 and s['diagonal_jacobian'] == 'active-corner')(d['settings'])")
quadsmooth_case(preset_paper_overrides EXPECT success
  ARGS @FIX@/grid.vtp @CASE@/out.vtp --quality-patience 5 --distortion-bound 3 --shape-weight 0.3 --shape-phase 4
       --diagonal-weight 0.8 --max-sweeps 300 --preset=paper --metrics @CASE@/metrics.json
  OUTPUT @CASE@/out.vtp METRICS @CASE@/metrics.json
  JSON_CHECK "(lambda s: s['preset'] == 'paper' and s['quality_patience'] == 0 and s['distortion_bound'] >= 1e299 and s['shape_weight'] == 0 and s['shape_phase'] == 0 and s['diagonal_weight'] == 0.8 and s['max_sweeps'] == 300)(d['settings'])")
quadsmooth_case(no_preset_settings EXPECT success
  ARGS @FIX@/grid.vtp @CASE@/out.vtp --shape-weight 0.3 --shape-exponent 3 --shape-phase 4 --shape-phase-threshold 0.8 --metrics @CASE@/metrics.json
  OUTPUT @CASE@/out.vtp METRICS @CASE@/metrics.json
  JSON_CHECK "(lambda s: s['preset'] is None and s['quality_patience'] == 10 and s['distortion_bound'] == 2 and s['oscillation_damping'] is True and s['untangling'] is True and s['shape_weight'] == 0.3 and s['shape_exponent'] == 3 and s['shape_phase'] == 4 and s['shape_phase_threshold'] == 0.8)(d['settings'])")
quadsmooth_case(no_untangling EXPECT success
  ARGS @FIX@/grid.vtp @CASE@/out.vtp --no-untangling --metrics @CASE@/metrics.json
  OUTPUT @CASE@/out.vtp METRICS @CASE@/metrics.json
  JSON_CHECK "d['settings']['untangling'] is False and d['settings']['preset'] is None")
# The size array the default takes and a cap the quality stop comes before: the default run's
# points, moved.
quadsmooth_case(options_between_paths EXPECT success
  ARGS @FIX@/grid.vtp --size-array size @CASE@/out.vtp --max-sweeps 50
  OUTPUT @CASE@/out.vtp STDOUT_MATCH "${table}" REFERENCE @FIX@/grid.vtp MOVED
  COMPARE same COMPARE_ARGS -q @FIX@/grid.vtp @CASE@/reference.vtp)
quadsmooth_case(fixed_array EXPECT success
  REFERENCE @FIX@/grid.vtp PINNED fixed
  ARGS --fixed-array fixed @FIX@/grid.vtp @CASE@/out.vtp --metrics @CASE@/metrics.json
  OUTPUT @CASE@/out.vtp METRICS @CASE@/metrics.json
  JSON_CHECK "d['settings']['fixed_array'] == 'fixed'")
quadsmooth_case(quiet EXPECT success QUIET
  ARGS --quiet @FIX@/grid.vtp @CASE@/out.vtp
  OUTPUT @CASE@/out.vtp STDOUT_MATCH "${table}")
quadsmooth_case(zero_sweeps EXPECT success
  ARGS --max-sweeps 0 @FIX@/grid.vtp @CASE@/out.vtp --metrics @CASE@/metrics.json
  OUTPUT @CASE@/out.vtp METRICS @CASE@/metrics.json
  JSON_CHECK "d['sweeps'] == 0")
quadsmooth_case(clockwise_warns EXPECT success FILTER_VALIDATION
  ARGS @FIX@/clockwise.vtp @CASE@/out.vtp
  OUTPUT @CASE@/out.vtp STDERR_MATCH "quadsmooth: warning: [^\n]*clockwise")
# The full table and metrics of a real run (needs the smoother's QualitySummary): every
# component, percentages for the fractions, degrees for the growth errors.
quadsmooth_case(table_and_metrics EXPECT success FILTER_VALIDATION
  ARGS @FIX@/grid.vtp @CASE@/out.vtp --metrics @CASE@/metrics.json
  OUTPUT @CASE@/out.vtp METRICS @CASE@/metrics.json
  TABLE_ROWS
    "Quality +input +output"
    "MeanOddyDistortion +[0-9.e+-]+ +[0-9.e+-]+"
    "P99OddyDistortion +[0-9.e+-]+ +[0-9.e+-]+"
    "MeanSideSizeError +[0-9.]+% +[0-9.]+%"
    "SidesWithin10Percent +[0-9.]+% +[0-9.]+%"
    "MaxGrowthError +[0-9.]+ deg +[0-9.]+ deg"
    "MeanAbsGrowthError +[0-9.]+ deg +[0-9.]+ deg"
    "InvertedCells +0 +0"
    "Sweeps +- +[0-9]+"
    "Converged +- +yes"
    "SmoothingSeconds +- +[0-9.]+ s"
    "MaxGrowthErrorStructured +[0-9.]+ deg +[0-9.]+ deg"
    "MeanAbsGrowthErrorStructured +[0-9.]+ deg +[0-9.]+ deg"
  JSON_CHECK "sorted(d['input']) == sorted(['MeanOddyDistortion', 'P99OddyDistortion', 'MeanSideSizeError', 'SidesWithin10Percent', 'MaxGrowthError', 'MeanAbsGrowthError', 'InvertedCells', 'MaxGrowthErrorStructured', 'MeanAbsGrowthErrorStructured']) and d['converged'] is True and d['sweeps'] > 0 and d['output']['MeanOddyDistortion'] < d['input']['MeanOddyDistortion']")
quadsmooth_case(help EXPECT success ARGS --help STDOUT_MATCH "Usage: quadsmooth")
quadsmooth_case(version EXPECT success ARGS --version STDOUT_MATCH "^quadsmooth [0-9]")

# --- every method end to end: the metrics name the method that ran, it lowered the mean
# distortion, the points moved, and they differ from the next method's (a pass-through, or
# one method silently running another's rule, fails)
set(quadsmooth_methods elastic laplacian giuliani giuliani-sarrate-huerta product)
list(LENGTH quadsmooth_methods quadsmooth_method_count)
foreach (method IN LISTS quadsmooth_methods)
  list(FIND quadsmooth_methods ${method} index)
  math(EXPR next "(${index} + 1) % ${quadsmooth_method_count}")
  list(GET quadsmooth_methods ${next} other)
  quadsmooth_case(method_${method} EXPECT success
    ARGS --method ${method} @FIX@/grid.vtp @CASE@/out.vtp --metrics @CASE@/metrics.json
    OUTPUT @CASE@/out.vtp METRICS @CASE@/metrics.json STDOUT_MATCH "${table}"
    REFERENCE @FIX@/grid.vtp MOVED
    COMPARE differ COMPARE_ARGS -q --method ${other} @FIX@/grid.vtp @CASE@/reference.vtp
    JSON_CHECK "d['settings']['method'] == '${method}' and d['converged'] is True and d['output']['MeanOddyDistortion'] < d['input']['MeanOddyDistortion']")
endforeach ()
quadsmooth_case(method_default_is_elastic EXPECT success
  ARGS @FIX@/grid.vtp @CASE@/out.vtp --metrics @CASE@/metrics.json
  OUTPUT @CASE@/out.vtp METRICS @CASE@/metrics.json REFERENCE @FIX@/grid.vtp MOVED
  COMPARE same COMPARE_ARGS -q --method elastic @FIX@/grid.vtp @CASE@/reference.vtp
  JSON_CHECK "d['settings']['method'] == 'elastic'")

# --- each option's effect: the run with it against the run without (or with another value):
# NAME | INPUT (in @FIX@) | ARGS of the run | ARGS of the comparison run | same or differ.
# Arguments inside a field are separated by spaces; the boundary-sliding runs move boundary
# points, so only the others are checked against the input's boundary.
set(quadsmooth_effects
  "sweep_jacobi|grid.vtp|--sweep jacobi||differ"
  "relaxation|grid.vtp|--sweep jacobi --relaxation 0.9|--sweep jacobi|differ"
  "max_sweeps|grid.vtp|--max-sweeps 2||differ"
  "tolerance|grid.vtp|--quality-patience 0 --tolerance 0.05|--quality-patience 0|differ"
  "quality_patience|grid.vtp|--quality-patience 0||differ"
  "threads|grid.vtp|--threads 1|--threads 2|same"
  "diagonal_weight|grid.vtp|--diagonal-weight 4||differ"
  "side_stiffness_c|grid.vtp|--side-stiffness-c 10||differ"
  "side_stiffness_d|grid.vtp|--side-stiffness-d 0.5||differ"
  "distortion_bound|grid.vtp|--distortion-bound 0||differ"
  "shape_weight|grid.vtp|--shape-weight 1||differ"
  "shape_exponent|grid.vtp|--shape-weight 1 --shape-exponent 4|--shape-weight 1|differ"
  "shape_phase|grid.vtp|--max-sweeps 2 --shape-phase 5 --shape-phase-threshold 0|--max-sweeps 2|differ"
  "shape_emphasis|grid.vtp|--shape-emphasis 1||differ"
  "shape_emphasis_given_knobs|grid.vtp|--shape-emphasis 0 --shape-exponent 2 --shape-phase 20|--shape-emphasis 0.5|same"
  "shape_phase_threshold|grid.vtp|--max-sweeps 2 --shape-phase 5 --shape-phase-threshold 0|--max-sweeps 2 --shape-phase 5 --shape-phase-threshold 1e300|differ"
  "no_diagonal_rescaling|grid.vtp|--no-diagonal-rescaling||differ"
  "no_oscillation_damping|grid.vtp|--no-oscillation-damping||differ"
  "no_untangling|tangled.vtp|--no-untangling||differ"
  "preset_paper|grid.vtp|--preset paper||differ"
  "fixed_array|grid.vtp|--fixed-array fixed||differ"
  "slide_boundary|grid.vtp|--slide-boundary||differ"
  "feature_angle|grid.vtp|--slide-boundary --feature-angle 100|--slide-boundary|differ")
foreach (row IN LISTS quadsmooth_effects)
  string(REPLACE "|" ";" fields "${row}")
  list(GET fields 0 name)
  list(GET fields 1 input)
  list(GET fields 2 with)
  list(GET fields 3 without)
  list(GET fields 4 expect)
  separate_arguments(with UNIX_COMMAND "${with}")
  separate_arguments(without UNIX_COMMAND "${without}")
  set(reference REFERENCE @FIX@/${input} MOVED)
  if (with MATCHES "slide-boundary")
    set(reference)
  endif ()
  quadsmooth_case(options_effect_${name} EXPECT success
    ARGS ${with} -q @FIX@/${input} @CASE@/out.vtp OUTPUT @CASE@/out.vtp ${reference}
    COMPARE ${expect} COMPARE_ARGS ${without} -q @FIX@/${input} @CASE@/reference.vtp)
endforeach ()

# --- every numeric option at absurd values (ROBUSTNESS.md, "Setting ranges"): outside the
# option's documented range a usage error naming the option, inside it a finite, valid
# mesh (CheckMesh: finite points, boundary bit for bit; no inverted cell, finite figures).
# A row: the option, then per value of quadsmooth_absurd_values u (usage error) or s (success).
set(quadsmooth_absurd_values 1e300 -1e300 0 -1 nan inf 2147483647 99999999999999999999)
set(quadsmooth_absurd_table
  "--max-sweeps            u u s u u u s u"
  "--quality-patience      u u s u u u s u"
  "--shape-phase           u u s u u u u u"
  "--threads               u u s u u u u u"
  "--tolerance             s u s u u u s s"
  "--distortion-bound      s u s u u u s s"
  "--shape-phase-threshold s u s u u u s s"
  "--relaxation            u u u u u u u u"
  "--feature-angle         u u s u u u u u"
  "--diagonal-weight       u u s u u u u u"
  "--shape-weight          u u s u u u u u"
  "--shape-exponent        u u u u u u u u"
  "--side-stiffness-c      u u s u u u u u"
  "--side-stiffness-d      u u s u u u u u")
# The ends of the bounded ranges, and just past them.
set(quadsmooth_range_ends
  "--diagonal-weight 1e6 s" "--diagonal-weight 1.000001e6 u"
  "--shape-weight 1e6 s" "--shape-weight 1.000001e6 u"
  "--side-stiffness-c 100 s" "--side-stiffness-c 100.0001 u"
  "--side-stiffness-d 10 s" "--side-stiffness-d 10.0001 u"
  "--relaxation 0.01 s" "--relaxation 0.0099 u"
  "--shape-exponent 4 s" "--shape-exponent 4.0001 u" "--shape-exponent 0.9999 u"
  "--shape-emphasis 0 s" "--shape-emphasis 1 s" "--shape-emphasis 1.0001 u" "--shape-emphasis -0.0001 u"
  "--feature-angle 180 s" "--feature-angle 180.0001 u" "--threads 1024 s" "--threads 1025 u"
  "--shape-phase 1000 s" "--shape-phase 1001 u")
set(quadsmooth_absurd_cases ${quadsmooth_range_ends})
foreach (row IN LISTS quadsmooth_absurd_table)
  string(REGEX REPLACE " +" ";" fields "${row}")
  list(POP_FRONT fields option)
  foreach (value expect IN ZIP_LISTS quadsmooth_absurd_values fields)
    list(APPEND quadsmooth_absurd_cases "${option} ${value} ${expect}")
  endforeach ()
endforeach ()
set(finite_figures "d['output']['InvertedCells'] == 0 and all(isinstance(v, (int, float)) and abs(v) < 1e300 for v in d['output'].values())")
foreach (case IN LISTS quadsmooth_absurd_cases)
  string(REPLACE " " ";" fields "${case}")
  list(GET fields 0 option)
  list(GET fields 1 value)
  list(GET fields 2 expect)
  string(REGEX REPLACE "^--" "" name "${option}")
  if (expect STREQUAL "s")
    quadsmooth_case(absurd.${name}.${value} EXPECT success
      ARGS ${option} ${value} -q @FIX@/grid.vtp @CASE@/out.vtp --metrics @CASE@/metrics.json
      OUTPUT @CASE@/out.vtp METRICS @CASE@/metrics.json REFERENCE @FIX@/grid.vtp
      JSON_CHECK "${finite_figures}")
  else ()
    string(REPLACE "." "[.]" value_pattern "${value}")
    quadsmooth_case(absurd.${name}.${value} EXPECT usage
      ARGS ${option} ${value} @FIX@/grid.vtp @CASE@/out.vtp OUTPUT @CASE@/out.vtp
      ERROR_MATCH "invalid value '[+]?${value_pattern}' for ${option}: expected ")
  endif ()
endforeach ()

# --- usage errors (exit 2)
quadsmooth_case(unknown_option EXPECT usage
  ARGS --frobnicate @FIX@/grid.vtp @CASE@/out.vtp OUTPUT @CASE@/out.vtp
  ERROR_MATCH "unknown option '--frobnicate'")
quadsmooth_case(missing_value EXPECT usage
  ARGS @FIX@/grid.vtp @CASE@/out.vtp --max-sweeps OUTPUT @CASE@/out.vtp
  ERROR_MATCH "'--max-sweeps' needs a value")
quadsmooth_case(bad_number EXPECT usage
  ARGS --tolerance abc @FIX@/grid.vtp @CASE@/out.vtp OUTPUT @CASE@/out.vtp
  ERROR_MATCH "invalid value 'abc' for --tolerance")
quadsmooth_case(bad_preset EXPECT usage
  ARGS --preset fast @FIX@/grid.vtp @CASE@/out.vtp OUTPUT @CASE@/out.vtp
  ERROR_MATCH "invalid value 'fast' for --preset: expected paper")
quadsmooth_case(out_of_range EXPECT usage
  ARGS --relaxation 2 @FIX@/grid.vtp @CASE@/out.vtp OUTPUT @CASE@/out.vtp
  ERROR_MATCH "invalid value '2' for --relaxation: expected a number from 0[.]01 to 1")
quadsmooth_case(bad_method EXPECT usage
  ARGS --method spline @FIX@/grid.vtp @CASE@/out.vtp OUTPUT @CASE@/out.vtp
  ERROR_MATCH "invalid value 'spline' for --method: expected one of elastic, laplacian, giuliani, giuliani-sarrate-huerta, product")
quadsmooth_case(bad_sweep EXPECT usage
  ARGS --sweep fast @FIX@/grid.vtp @CASE@/out.vtp OUTPUT @CASE@/out.vtp
  ERROR_MATCH "invalid value 'fast' for --sweep: expected 'jacobi', 'gauss-seidel' or 'colored-gauss-seidel'")
quadsmooth_case(missing_paths EXPECT usage ARGS --quiet
  ERROR_MATCH "missing INPUT and OUTPUT")
quadsmooth_case(missing_output EXPECT usage ARGS @FIX@/grid.vtp
  ERROR_MATCH "missing OUTPUT")
quadsmooth_case(extra_path EXPECT usage
  ARGS @FIX@/grid.vtp @CASE@/out.vtp @CASE@/more.vtp OUTPUT @CASE@/out.vtp
  ERROR_MATCH "unexpected extra argument")
quadsmooth_case(unknown_input_extension EXPECT usage
  ARGS @FIX@/grid.obj @CASE@/out.vtp OUTPUT @CASE@/out.vtp
  ERROR_MATCH "unsupported extension '[.]obj'")
quadsmooth_case(unknown_output_extension EXPECT usage
  ARGS @FIX@/grid.vtp @CASE@/out.stl OUTPUT @CASE@/out.stl
  ERROR_MATCH "unsupported extension '[.]stl'")

# --- bad files and destinations (exit 1)
quadsmooth_case(nonexistent_input EXPECT failure
  ARGS @FIX@/does-not-exist.vtp @CASE@/out.vtp OUTPUT @CASE@/out.vtp
  ERROR_MATCH "does-not-exist[.]vtp.*No such file")
quadsmooth_case(input_is_folder EXPECT failure
  ARGS @FIX@/folder.vtp @CASE@/out.vtp OUTPUT @CASE@/out.vtp
  ERROR_MATCH "folder[.]vtp' is a folder")
quadsmooth_case(garbage_vtp EXPECT failure
  ARGS @FIX@/garbage.vtp @CASE@/out.vtp OUTPUT @CASE@/out.vtp
  ERROR_MATCH "garbage[.]vtp' is not a VTK XML PolyData")
quadsmooth_case(garbage_vtk EXPECT failure
  ARGS @FIX@/garbage.vtk @CASE@/out.vtp OUTPUT @CASE@/out.vtp
  ERROR_MATCH "garbage[.]vtk' is not a legacy VTK file [(]no valid '# vtk DataFile' header[)]")
quadsmooth_case(garbage_vtu EXPECT failure
  ARGS @FIX@/garbage.vtu @CASE@/out.vtp OUTPUT @CASE@/out.vtp
  ERROR_MATCH "not a VTK XML UnstructuredGrid")
quadsmooth_case(truncated_vtp EXPECT failure
  ARGS @FIX@/truncated.vtp @CASE@/out.vtp OUTPUT @CASE@/out.vtp
  ERROR_MATCH "cannot read input '[^']*truncated[.]vtp': Error parsing XML")
quadsmooth_case(empty_mesh EXPECT failure
  ARGS @FIX@/empty.vtp @CASE@/out.vtp OUTPUT @CASE@/out.vtp
  ERROR_MATCH "cannot read input '[^']*empty[.]vtp': No Points element")
quadsmooth_case(legacy_image EXPECT failure
  ARGS @FIX@/image.vtk @CASE@/out.vtp OUTPUT @CASE@/out.vtp
  ERROR_MATCH "image[.]vtk' is a legacy VTK STRUCTURED_POINTS data set. expected POLYDATA or UNSTRUCTURED_GRID of quads")
# A quad-dominant mesh: the elastic method moves the points of its triangles too, with no
# warning; a baseline leaves them fixed and says so (one warning line). (The output check tool
# counts quads only: the filter and gmsh tests check such meshes.)
quadsmooth_case(vtu_with_triangle EXPECT success
  ARGS @FIX@/triangle.vtu @CASE@/out.vtp --metrics @CASE@/m.json METRICS @CASE@/m.json
  STDOUT_MATCH "[(]49 points, 35 quads, 1 triangles[)]"
  JSON_CHECK "d['output']['InvertedCells'] == 0 and d['sweeps'] > 0 and d['output']['P99OddyDistortion'] < d['input']['P99OddyDistortion']")
# A cell whose point count does not fit its type is a broken file, named as such (not "a
# vtkQuad ...; only quads can be smoothed"); a 4-point polygon is not called a quad.
quadsmooth_case(quad_of_3_points EXPECT failure
  ARGS @FIX@/quad_of_3.vtu @CASE@/out.vtp OUTPUT @CASE@/out.vtp
  ERROR_MATCH "cell 35 is a vtkQuad with 3 points, but a vtkQuad has exactly 4: the input's cell connectivity is broken [(]repair or re-export the file[)]")
quadsmooth_case(triangle_of_4_points EXPECT failure
  ARGS @FIX@/triangle_of_4.vtu @CASE@/out.vtp OUTPUT @CASE@/out.vtp
  ERROR_MATCH "cell 35 is a vtkTriangle with 4 points, but a vtkTriangle has exactly 3: the input's cell connectivity is broken")
quadsmooth_case(polygon_of_4_points EXPECT failure
  ARGS @FIX@/polygon_of_4.vtu @CASE@/out.vtp OUTPUT @CASE@/out.vtp
  ERROR_MATCH "cell 35 is a vtkPolygon [(]VTK cell type 7[)][^\n]*: give it the cell type VTK_QUAD [(]9[)]")
# Without --size-array a mesh with no "size" array gets its own local size ...
quadsmooth_case(no_size_array_uses_the_mesh_size EXPECT success
  ARGS @FIX@/nosize.vtp @CASE@/out.vtp OUTPUT @CASE@/out.vtp STDOUT_MATCH "${table}")
# ... and with it the array is required.
quadsmooth_case(missing_size_array EXPECT failure
  ARGS --size-array size @FIX@/nosize.vtp @CASE@/out.vtp OUTPUT @CASE@/out.vtp
  ERROR_MATCH "no point array 'size'")
quadsmooth_case(wrong_size_array_name EXPECT failure
  ARGS --size-array spacing @FIX@/grid.vtp @CASE@/out.vtp OUTPUT @CASE@/out.vtp
  ERROR_MATCH "no point array 'spacing'.*'size'")
quadsmooth_case(missing_fixed_array EXPECT failure
  ARGS --fixed-array pinned @FIX@/grid.vtp @CASE@/out.vtp OUTPUT @CASE@/out.vtp
  ERROR_MATCH "no point array 'pinned'")
quadsmooth_case(unwritable_output EXPECT failure
  ARGS @FIX@/grid.vtp /proc/forbidden/out.vtp OUTPUT /proc/forbidden/out.vtp
  ERROR_MATCH "cannot create '/proc/forbidden/out[.]vtp': No such file or directory")
quadsmooth_case(output_is_folder EXPECT failure
  ARGS @FIX@/grid.vtp @FIX@/folder.vtp
  ERROR_MATCH "folder[.]vtp' is a folder")
quadsmooth_case(unwritable_metrics EXPECT failure
  ARGS @FIX@/grid.vtp @CASE@/out.vtp --metrics /proc/forbidden/m.json
  OUTPUT @CASE@/out.vtp METRICS /proc/forbidden/m.json
  ERROR_MATCH "--metrics: cannot create '/proc/forbidden/m[.]json': No such file or directory")

# --- meshes only the filter can reject (exit 1, filter's message)
quadsmooth_case(triangle EXPECT success
  ARGS @FIX@/triangle.vtp @CASE@/out.vtp --metrics @CASE@/m.json METRICS @CASE@/m.json
  JSON_CHECK "d['output']['InvertedCells'] == 0 and d['sweeps'] > 0 and d['output']['P99OddyDistortion'] < d['input']['P99OddyDistortion']")
quadsmooth_case(triangle_with_a_baseline EXPECT success
  ARGS --method laplacian @FIX@/triangle.vtp @CASE@/out.vtp --metrics @CASE@/m.json METRICS @CASE@/m.json
  STDERR_MATCH "warning: the points of the 2 triangles stay fixed: only the elastic method has springs for triangles, the laplacian method moves the other points"
  JSON_CHECK "d['output']['InvertedCells'] == 0 and d['sweeps'] > 0 and d['output']['P99OddyDistortion'] < d['input']['P99OddyDistortion']")
quadsmooth_case(zero_size EXPECT failure FILTER_VALIDATION
  ARGS @FIX@/zerosize.vtp @CASE@/out.vtp OUTPUT @CASE@/out.vtp
  ERROR_MATCH "the size array 'size' has the value 0 at point 24[^\n]*finite and positive")
quadsmooth_case(negative_size EXPECT failure FILTER_VALIDATION
  ARGS @FIX@/negsize.vtp @CASE@/out.vtp OUTPUT @CASE@/out.vtp
  ERROR_MATCH "the size array 'size' has the value -1 at point 24[^\n]*finite and positive")
quadsmooth_case(nan_size EXPECT failure FILTER_VALIDATION
  ARGS @FIX@/nansize.vtp @CASE@/out.vtp OUTPUT @CASE@/out.vtp
  ERROR_MATCH "the size array 'size' has the value nan at point 24[^\n]*finite and positive")
quadsmooth_case(nan_coordinates EXPECT failure FILTER_VALIDATION
  ARGS @FIX@/nancoords.vtp @CASE@/out.vtp OUTPUT @CASE@/out.vtp
  ERROR_MATCH "the smoother rejected the mesh: point 24 has a non-finite coordinate")
# A mesh out of its plane is smoothed on its surface (docs/surfaces.md), no longer refused.
quadsmooth_case(non_planar EXPECT success
  REFERENCE @FIX@/nonplanar.vtp
  ARGS @FIX@/nonplanar.vtp @CASE@/out.vtp OUTPUT @CASE@/out.vtp MOVED)
quadsmooth_case(edge_three_quads EXPECT failure FILTER_VALIDATION
  ARGS @FIX@/threequads.vtp @CASE@/out.vtp OUTPUT @CASE@/out.vtp
  ERROR_MATCH "the smoother rejected the mesh: the edge between points 23 and 24 is shared by 3 quads")
quadsmooth_case(inf_coordinates EXPECT failure FILTER_VALIDATION
  ARGS @FIX@/infcoords.vtp @CASE@/out.vtp OUTPUT @CASE@/out.vtp
  ERROR_MATCH "point 24 has a non-finite coordinate")
quadsmooth_case(inf_size EXPECT failure FILTER_VALIDATION
  ARGS @FIX@/infsize.vtp @CASE@/out.vtp OUTPUT @CASE@/out.vtp
  ERROR_MATCH "value inf at point 24[^\n]*finite and positive")
# Vertex and line cells (gmsh writes them with the mesh) pass through and pin their points.
quadsmooth_case(lines_mixed_in EXPECT success REFERENCE @FIX@/lines.vtp
  ARGS @FIX@/lines.vtp @CASE@/out.vtp OUTPUT @CASE@/out.vtp STDOUT_MATCH "${table}")
quadsmooth_case(vertices_mixed_in EXPECT success REFERENCE @FIX@/verts.vtp
  ARGS @FIX@/verts.vtp @CASE@/out.vtp OUTPUT @CASE@/out.vtp STDOUT_MATCH "${table}")
quadsmooth_case(vector_size_array EXPECT failure FILTER_VALIDATION
  ARGS @FIX@/vectorsize.vtp @CASE@/out.vtp OUTPUT @CASE@/out.vtp
  ERROR_MATCH "'size' has 3 components[^\n]*exactly 1")
# A size array one value short: VTK's legacy reader itself refuses the file.
quadsmooth_case(short_size_array EXPECT failure
  ARGS @FIX@/shortsize.vtk @CASE@/out.vtp OUTPUT @CASE@/out.vtp
  ERROR_MATCH "cannot read input[^\n]*shortsize[.]vtk[^\n]*match")

# --- unusual meshes with a defined answer (ROBUSTNESS.md)
quadsmooth_case(unused_points_pass_through EXPECT success
  ARGS @FIX@/unused.vtp @CASE@/out.vtp --metrics @CASE@/metrics.json
  OUTPUT @CASE@/out.vtp METRICS @CASE@/metrics.json POINTS 51 QUADS 36
  JSON_CHECK "d['output']['InvertedCells'] == 0")
quadsmooth_case(single_quad_unchanged EXPECT success
  REFERENCE @FIX@/singlequad.vtp
  ARGS @FIX@/singlequad.vtp @CASE@/out.vtp --metrics @CASE@/metrics.json
  OUTPUT @CASE@/out.vtp METRICS @CASE@/metrics.json POINTS 4 QUADS 1
  JSON_CHECK "d['sweeps'] == 0 and d['converged'] is True")
quadsmooth_case(coincident_points_pulled_apart EXPECT success FILTER_VALIDATION
  REFERENCE @FIX@/coincident.vtp
  ARGS @FIX@/coincident.vtp @CASE@/out.vtp --metrics @CASE@/metrics.json
  OUTPUT @CASE@/out.vtp METRICS @CASE@/metrics.json
  JSON_CHECK "d['input']['InvertedCells'] == 2 and d['output']['InvertedCells'] == 0")
quadsmooth_case(tangled_untangled EXPECT success FILTER_VALIDATION
  REFERENCE @FIX@/tangled.vtp
  ARGS @FIX@/tangled.vtp @CASE@/out.vtp --metrics @CASE@/metrics.json
  OUTPUT @CASE@/out.vtp METRICS @CASE@/metrics.json
  JSON_CHECK "d['output']['InvertedCells'] < d['input']['InvertedCells']")
quadsmooth_case(huge_coordinates EXPECT success FILTER_VALIDATION
  REFERENCE @FIX@/huge.vtp
  ARGS @FIX@/huge.vtp @CASE@/out.vtp --metrics @CASE@/metrics.json
  OUTPUT @CASE@/out.vtp METRICS @CASE@/metrics.json
  JSON_CHECK "d['converged'] is True and d['output']['MeanOddyDistortion'] < d['input']['MeanOddyDistortion']")
quadsmooth_case(tiny_coordinates EXPECT success FILTER_VALIDATION
  REFERENCE @FIX@/tiny.vtp
  ARGS @FIX@/tiny.vtp @CASE@/out.vtp --metrics @CASE@/metrics.json
  OUTPUT @CASE@/out.vtp METRICS @CASE@/metrics.json
  JSON_CHECK "d['converged'] is True and d['output']['MeanOddyDistortion'] < d['input']['MeanOddyDistortion']")

# --- interrupted mid-run (Ctrl-C, kill): non-zero exit, no output, no temporary file
add_test(NAME quadsmooth.interrupted_leaves_nothing
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/InterruptCase.sh" $<TARGET_FILE:quadsmooth>
    "${PROJECT_SOURCE_DIR}/Data/rectangle_circle.vtp" "${quadsmooth_case_root}/interrupted")
set_tests_properties(quadsmooth.interrupted_leaves_nothing PROPERTIES
  LABELS "quadsmooth" TIMEOUT 120)

# --- interrupted at every moment of putting OUTPUT and the metrics file in place (SIGINT just
# before or after each of its link/rename/unlink/fsync calls, raised by an LD_PRELOAD shim):
# both files as they were or both new, nothing left behind; and the durable order (fsync of
# each temporary before its rename, of the folder after the renames)
add_library(QuadsmoothInterruptAtCall MODULE InterruptAtCall.c)
target_link_libraries(QuadsmoothInterruptAtCall PRIVATE ${CMAKE_DL_LIBS})
add_test(NAME quadsmooth.interrupted_commit_keeps_both_or_neither
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/CommitInterruptCase.sh" $<TARGET_FILE:quadsmooth>
    $<TARGET_FILE:QuadsmoothInterruptAtCall> "${quadsmooth_fixture_dir}/grid.vtp"
    "${quadsmooth_case_root}/interrupted_commit")
set_tests_properties(quadsmooth.interrupted_commit_keeps_both_or_neither PROPERTIES
  FIXTURES_REQUIRED quadsmooth_inputs LABELS "quadsmooth" TIMEOUT 300)

# --- out of memory for real (a 10^6-point grid under prlimit --as limits, scanned upwards):
# "not enough memory: ... free memory or ...", exit 1, never "the smoother rejected the mesh"
add_test(NAME quadsmooth.out_of_memory_is_not_a_rejected_mesh
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/OutOfMemoryCase.sh" $<TARGET_FILE:quadsmooth>
    $<TARGET_FILE:QuadsmoothMakeFixtures> "${quadsmooth_case_root}/out_of_memory")
set_tests_properties(quadsmooth.out_of_memory_is_not_a_rejected_mesh PROPERTIES
  LABELS "quadsmooth" TIMEOUT 300)

# The sweeps of a run that must still be smoothing a few seconds after it started: instrumented
# code (ELASTICQUAD_SANITIZE) runs each sweep over ten times slower.
if (ELASTICQUAD_SANITIZE)
  set(quadsmooth_long_run_sweeps 15)
else ()
  set(quadsmooth_long_run_sweeps 150)
endif ()
# --- results that cannot be put in place (an OUTPUT under a regular file, OUTPUT or the
# metrics path turning into a folder mid-run): exit 1, and a previous OUTPUT and metrics file
# are left byte for byte as they were
add_test(NAME quadsmooth.commit_failure_keeps_previous_files
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/CommitFailureCase.sh" $<TARGET_FILE:quadsmooth>
    "${PROJECT_SOURCE_DIR}/Data/rectangle_circle.vtp" "${quadsmooth_case_root}/commit_failure"
    ${quadsmooth_long_run_sweeps})
set_tests_properties(quadsmooth.commit_failure_keeps_previous_files PROPERTIES
  LABELS "quadsmooth" TIMEOUT 300)

# --- quadsmooth compare, end to end on the smallest sample mesh (few sweeps, two m_d values):
# files, table, JSON, CSV, figures (pvpython under xvfb-run), and the missing-renderer errors.
set(quadsmooth_compare_methods "elastic,laplacian,giuliani,giuliani-sarrate-huerta,product")
# The instrumented build checks how quadsmooth starts the renderer and takes its result (one
# retried rendering); the figures themselves are pvpython's, checked PNG by PNG here.
if (ELASTICQUAD_SANITIZE)
  set(quadsmooth_compare_figures retry-only)
else ()
  set(quadsmooth_compare_figures all)
endif ()
add_test(NAME quadsmooth.compare.end_to_end
  COMMAND "${quadsmooth_test_python}" "${CMAKE_CURRENT_SOURCE_DIR}/TestCompare.py"
    "$<TARGET_FILE:quadsmooth>" "${PROJECT_SOURCE_DIR}/Data/holdout_channel.vtp"
    "${quadsmooth_case_root}/compare" "${quadsmooth_compare_methods}" ${quadsmooth_compare_figures})
# COST: the longest test of the tool's; ctest -j starts it first instead of last (in a fresh
# build there is no timing history to order by), so it runs beside the others.
set_tests_properties(quadsmooth.compare.end_to_end PROPERTIES
  LABELS "quadsmooth;quadsmooth-filter-validation" TIMEOUT 600 COST 1000)
