#!/usr/bin/env bash
# quadsmooth must leave a previous OUTPUT and a previous --metrics file exactly as they were
# (byte for byte) when it cannot put its results in place: one error line, exit 1, no
# temporary file.
#
#   CommitFailureCase.sh QUADSMOOTH INPUT CASE_DIR [SWEEPS]
#
# SWEEPS (default 150) is the length of the runs that are still smoothing when a destination
# turns into a folder: a few seconds of run, whatever the build (an instrumented build runs
# each sweep over ten times slower, so its tests pass fewer).
# 1. OUTPUT under a regular file (fails before smoothing), metrics file present.
# 2. OUTPUT turns into a folder while the tool smooths (its final rename fails after the
#    metrics are ready), metrics file present.
# 3. The metrics path turns into a folder while the tool smooths (the output is already in
#    place when the metrics' rename fails), OUTPUT present: the output must be rolled back.
set -u
tool=$1
input=$2
dir=$3
sweeps=${4:-150}
fail() { echo "CommitFailureCase: $*" >&2; exit 1; }
rm -rf "$dir" && mkdir -p "$dir" || fail "cannot make $dir"

old_metrics='{"previous": "metrics, must survive"}'
old_mesh='previous output, must survive'

# expect_failure NAME CODE STDERR_FILE: exit 1, exactly one error line, no temporaries.
expect_failure() {
  local name=$1 code=$2 err=$3
  ((code == 1)) || fail "$name: exit $code, expected 1 (stderr: $(cat "$err"))"
  [[ $(wc -l < "$err") -eq 1 ]] && grep -q '^quadsmooth: error: ' "$err" ||
    fail "$name: stderr is not one error line: $(cat "$err")"
  local leftovers
  leftovers=$(find "$dir" -name '.*quadsmooth-*' | head -5)
  [[ -z "$leftovers" ]] || fail "$name: temporary files left: $leftovers"
}

# Waits until the tool (pid $1) has made its temporaries in $2, i.e. is smoothing.
wait_for_temporaries() {
  local pid=$1 folder=$2 i
  for ((i = 0; i < 1200; ++i)); do
    compgen -G "$folder/.*quadsmooth-*" >/dev/null && return 0
    kill -0 "$pid" 2>/dev/null || fail "quadsmooth ended before its temporaries appeared"
    sleep 0.05
  done
  fail "no temporary file appeared"
}

# A run long enough (a few seconds) to turn a destination into a folder while it smooths.
long_run=(--quiet --threads 1 --tolerance 0 --quality-patience 0 --max-sweeps "$sweeps")

# --- 1. OUTPUT's parent is a regular file
case1=$dir/parent_is_file
mkdir -p "$case1" && printf '%s' "$old_metrics" > "$case1/m.json" && : > "$case1/plain"
"$tool" --quiet "$input" "$case1/plain/out.vtp" --metrics "$case1/m.json" 2> "$case1/stderr"
expect_failure parent_is_file $? "$case1/stderr"
grep -q "plain/out[.]vtp" "$case1/stderr" || fail "parent_is_file: error does not name OUTPUT"
[[ $(cat "$case1/m.json") == "$old_metrics" ]] || fail "parent_is_file: metrics file changed"
echo "CommitFailureCase: parent_is_file -> exit 1, metrics untouched"

# --- 2. OUTPUT becomes a folder during the run: the metrics file must not change
case2=$dir/output_commit_fails
mkdir -p "$case2" && printf '%s' "$old_metrics" > "$case2/m.json"
"$tool" "${long_run[@]}" "$input" "$case2/out.vtp" --metrics "$case2/m.json" 2> "$case2/stderr" &
pid=$!
wait_for_temporaries "$pid" "$case2"
mkdir "$case2/out.vtp" && : > "$case2/out.vtp/keep"
wait "$pid"
expect_failure output_commit_fails $? "$case2/stderr"
grep -q "out[.]vtp" "$case2/stderr" || fail "output_commit_fails: error does not name OUTPUT"
[[ $(cat "$case2/m.json") == "$old_metrics" ]] ||
  fail "output_commit_fails: the previous metrics file changed or vanished"
[[ -f "$case2/out.vtp/keep" ]] || fail "output_commit_fails: the folder in OUTPUT's place changed"
echo "CommitFailureCase: output_commit_fails -> exit 1, metrics untouched"

# --- 3. the metrics path becomes a folder during the run: OUTPUT must be rolled back
case3=$dir/metrics_commit_fails
mkdir -p "$case3" && printf '%s' "$old_mesh" > "$case3/out.vtp"
"$tool" "${long_run[@]}" "$input" "$case3/out.vtp" --metrics "$case3/m.json" 2> "$case3/stderr" &
pid=$!
wait_for_temporaries "$pid" "$case3"
mkdir "$case3/m.json" && : > "$case3/m.json/keep"
wait "$pid"
expect_failure metrics_commit_fails $? "$case3/stderr"
grep -q -- "--metrics: .*m[.]json" "$case3/stderr" ||
  fail "metrics_commit_fails: error does not name the metrics file"
[[ $(cat "$case3/out.vtp") == "$old_mesh" ]] ||
  fail "metrics_commit_fails: the previous output changed or vanished"
echo "CommitFailureCase: metrics_commit_fails -> exit 1, output rolled back"
