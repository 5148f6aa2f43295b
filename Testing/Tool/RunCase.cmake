# One end-to-end run of quadsmooth, checked from the outside (cmake -P, so no shell needed).
#
# -DQUADSMOOTH=<binary>     -DARGS=<arguments separated by '|'>
# -DEXPECT=success|usage|failure      (exit code 0, 2 or 1)
# -DCASE_DIR=<folder>       emptied first; outputs go there
# -DOUTPUT=<path>           success: must exist and pass CHECKER; otherwise: must not exist
# -DMETRICS=<path>          optional; success: valid JSON with the documented keys;
#                           otherwise: must not exist
# -DCHECKER=<QuadsmoothCheckMesh> -DPOINTS=<n> -DQUADS=<n>   verify OUTPUT
# -DREFERENCE=<input>       with CHECKER: boundary points of OUTPUT must equal the input's
# -DPINNED=<array>          with REFERENCE: so must the points pinned by this array
# -DPYTHON=<python3>        parses the JSON
# -DERROR_MATCH=<regex>     failure: the error line must match (it must name the problem)
# -DSTDOUT_MATCH=<regex>    must match stdout
# -DTABLE_ROWS=<regexes separated by '|'>   success: each must match a whole stdout line
# -DSTDERR_MATCH=<regex>    success: must match stderr (e.g. a warning)
# -DQUIET=1                 success: stderr must be empty
# -DJSON_CHECK=<python expr on d>   success: must be true for the parsed metrics
# -DMOVED=1                 success, with REFERENCE: OUTPUT's points must differ from the
#                           input's (a smoother that passes its input through fails)
# -DCOMPARE=same|differ -DCOMPARE_ARGS=<arguments separated by '|'>   success: a second run
#                           with these arguments, which must write ${CASE_DIR}/reference.vtp
#                           and succeed; OUTPUT's points must then be the same bit for bit
#                           (same) or not (differ): the effect of an option, or its absence

function(fail message)
  message(FATAL_ERROR "${message}\n--- command: ${QUADSMOOTH} ${ARGS}\n--- exit: ${code}\n"
    "--- stdout:\n${out}\n--- stderr:\n${err}")
endfunction()

# CheckMesh --same / --differ of the points of meshes a and b; a failure says `what` first.
function(compare_points mode a b what)
  execute_process(COMMAND "${CHECKER}" --${mode} "${a}" "${b}"
    RESULT_VARIABLE points_code OUTPUT_VARIABLE points_out ERROR_VARIABLE points_err)
  if (NOT points_code EQUAL 0)
    fail("${what}: ${points_out}${points_err}")
  endif ()
endfunction()

foreach (required QUADSMOOTH EXPECT CASE_DIR)
  if (NOT DEFINED ${required})
    message(FATAL_ERROR "RunCase.cmake: -D${required}=... is required")
  endif ()
endforeach ()

file(REMOVE_RECURSE "${CASE_DIR}")
file(MAKE_DIRECTORY "${CASE_DIR}")

string(REPLACE "|" ";" arg_list "${ARGS}")
execute_process(
  COMMAND "${QUADSMOOTH}" ${arg_list}
  WORKING_DIRECTORY "${CASE_DIR}"
  RESULT_VARIABLE code
  OUTPUT_VARIABLE out
  ERROR_VARIABLE err)

# A temporary file that survived means the atomic-write cleanup failed.
set(scan_dirs "${CASE_DIR}")
foreach (file IN ITEMS "${OUTPUT}" "${METRICS}")
  if (file)
    get_filename_component(file_dir "${file}" DIRECTORY)
    list(APPEND scan_dirs "${file_dir}")
  endif ()
endforeach ()
set(leftovers)
foreach (dir IN LISTS scan_dirs)
  if (dir AND IS_DIRECTORY "${dir}")
    file(GLOB found LIST_DIRECTORIES false "${dir}/.*.quadsmooth-*")
    list(APPEND leftovers ${found})
  endif ()
endforeach ()
if (leftovers)
  fail("temporary files left behind: ${leftovers}")
endif ()

if (EXPECT STREQUAL "success")
  if (NOT code EQUAL 0)
    fail("expected exit code 0")
  endif ()
  if (STDOUT_MATCH AND NOT out MATCHES "${STDOUT_MATCH}")
    fail("stdout does not match '${STDOUT_MATCH}'")
  endif ()
  if (TABLE_ROWS)
    string(REPLACE "|" ";" rows "${TABLE_ROWS}")
    foreach (row IN LISTS rows)
      if (NOT out MATCHES "(^|\n)${row}(\n|$)")
        fail("no stdout line matches '${row}'")
      endif ()
    endforeach ()
  endif ()
  if (err MATCHES "quadsmooth: error: ")
    fail("an error line was printed on success")
  endif ()
  if (QUIET)
    if (NOT err STREQUAL "")
      fail("--quiet run printed on stderr")
    endif ()
  endif ()
  if (STDERR_MATCH AND NOT err MATCHES "${STDERR_MATCH}")
    fail("stderr does not match '${STDERR_MATCH}'")
  endif ()
  if (OUTPUT)
    if (NOT EXISTS "${OUTPUT}")
      fail("output ${OUTPUT} was not written")
    endif ()
    if (CHECKER)
      set(reference_args)
      if (REFERENCE)
        list(APPEND reference_args "${REFERENCE}")
        if (PINNED)
          list(APPEND reference_args "${PINNED}")
        endif ()
      endif ()
      execute_process(COMMAND "${CHECKER}" "${OUTPUT}" "${POINTS}" "${QUADS}" ${reference_args}
        RESULT_VARIABLE check_code OUTPUT_VARIABLE check_out ERROR_VARIABLE check_err)
      if (NOT check_code EQUAL 0)
        fail("output check failed: ${check_out}${check_err}")
      endif ()
    endif ()
  endif ()
  if (MOVED)
    compare_points(differ "${REFERENCE}" "${OUTPUT}" "the output did not move")
  endif ()
  if (COMPARE)
    string(REPLACE "|" ";" compare_list "${COMPARE_ARGS}")
    execute_process(
      COMMAND "${QUADSMOOTH}" ${compare_list}
      WORKING_DIRECTORY "${CASE_DIR}"
      RESULT_VARIABLE compare_code OUTPUT_VARIABLE compare_out ERROR_VARIABLE compare_err)
    if (NOT compare_code EQUAL 0 OR NOT EXISTS "${CASE_DIR}/reference.vtp")
      fail("the comparison run (${COMPARE_ARGS}) failed with ${compare_code}:\n${compare_err}")
    endif ()
    compare_points(${COMPARE} "${OUTPUT}" "${CASE_DIR}/reference.vtp"
      "against the run with ${COMPARE_ARGS}")
  endif ()
  if (METRICS)
    if (NOT EXISTS "${METRICS}")
      fail("metrics ${METRICS} was not written")
    endif ()
    # Exactly the user's acceptance check first, then the documented keys.
    execute_process(
      COMMAND "${PYTHON}" -c "import json,sys; json.load(open(sys.argv[1]))" "${METRICS}"
      RESULT_VARIABLE json_code ERROR_VARIABLE json_err)
    if (NOT json_code EQUAL 0)
      file(READ "${METRICS}" json_text)
      fail("metrics is not valid JSON: ${json_err}\n${json_text}")
    endif ()
    if (NOT JSON_CHECK)
      set(JSON_CHECK "True")
    endif ()
    set(py [=[
import json, sys
d = json.load(open(sys.argv[1]))
for k in ("input", "output", "sweeps", "converged", "seconds", "settings"):
    assert k in d, "missing key " + k
assert isinstance(d["settings"], dict) and d["settings"], "empty settings"
# The filter always reports its QualitySummary, so both meshes' figures must be there (null
# is only for a filter without one, which the tool then warns about).
assert isinstance(d["input"], dict) and d["input"], "input quality missing"
assert isinstance(d["output"], dict) and d["output"], "output quality missing"
assert isinstance(d["sweeps"], int) and d["sweeps"] >= 0, "sweeps"
assert isinstance(d["converged"], bool), "converged"
assert set(d["input"]) == set(d["output"]), "input/output keys differ"
assert isinstance(d["seconds"], (int, float)) and d["seconds"] >= 0, "seconds"
assert eval(sys.argv[2]), "JSON_CHECK failed: " + sys.argv[2]
]=])
    execute_process(COMMAND "${PYTHON}" -c "${py}" "${METRICS}" "${JSON_CHECK}"
      RESULT_VARIABLE keys_code ERROR_VARIABLE keys_err)
    if (NOT keys_code EQUAL 0)
      file(READ "${METRICS}" json_text)
      fail("metrics content check failed: ${keys_err}\n${json_text}")
    endif ()
  endif ()
  return ()
endif ()

# --- failures
if (EXPECT STREQUAL "usage")
  set(expected_code 2)
elseif (EXPECT STREQUAL "failure")
  set(expected_code 1)
else ()
  message(FATAL_ERROR "RunCase.cmake: EXPECT must be success, usage or failure")
endif ()
if (NOT code EQUAL expected_code)
  fail("expected exit code ${expected_code}")
endif ()
# Exactly one line, "quadsmooth: error: <something>", and nothing else (no VTK noise, no
# progress residue).
if (NOT err MATCHES "^quadsmooth: error: [^\n\r]+\n$")
  fail("stderr is not exactly one 'quadsmooth: error: ...' line")
endif ()
if (ERROR_MATCH AND NOT err MATCHES "${ERROR_MATCH}")
  fail("the error line does not match '${ERROR_MATCH}'")
endif ()
if (NOT out STREQUAL "")
  fail("a failed run printed on stdout")
endif ()
if (OUTPUT AND EXISTS "${OUTPUT}")
  fail("a failed run left the output ${OUTPUT}")
endif ()
if (METRICS AND EXISTS "${METRICS}")
  fail("a failed run left the metrics file ${METRICS}")
endif ()
