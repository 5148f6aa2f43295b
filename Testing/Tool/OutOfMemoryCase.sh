#!/usr/bin/env bash
# quadsmooth out of memory for real: a 10^6-point grid smoothed under address-space limits
# (prlimit --as) from LOW_MB up in STEP_MB steps until the smoother itself runs out of memory
# (where that limit lies depends on the machine's libraries, hence the scan). No failing run
# may call it a rejected mesh, leave an output or a temporary; the smoother's must exit 1 with
# one line that says the memory ran out and what to do. A run that succeeds first is a failure.
#
#   OutOfMemoryCase.sh QUADSMOOTH MAKE_FIXTURES CASE_DIR
set -u
tool=$1
make_fixtures=$2
dir=$3
low=${LOW_MB:-150}
step=${STEP_MB:-25}
high=${HIGH_MB:-3000}
fail() { echo "OutOfMemoryCase: $*" >&2; exit 1; }
command -v prlimit >/dev/null || fail "prlimit (util-linux) not found"
rm -rf "$dir" && mkdir -p "$dir" || fail "cannot make $dir"
"$make_fixtures" --large-grid 1000 "$dir/large.vtp" || fail "cannot write the large grid"
in_smoother=
for ((mb = low; mb <= high; mb += step)); do
  prlimit --as=$((mb * 1024 * 1024)) "$tool" --quiet --threads 1 --max-sweeps 1 \
    "$dir/large.vtp" "$dir/out.vtp" > "$dir/stdout" 2> "$dir/stderr"
  code=$?
  ((code == 0)) && fail "succeeded at $mb MB before the smoother ran out of memory"
  err=$(cat "$dir/stderr")
  [[ -e "$dir/out.vtp" ]] && fail "$mb MB: exit $code, but the output was written"
  leftovers=$(compgen -G "$dir/.*quadsmooth-*" || true)
  [[ -z "$leftovers" ]] || fail "$mb MB: temporary files left: $leftovers"
  # Below what the libraries and the file reader need the process may die before it can say
  # anything (VTK's XML reader aborts when an allocation fails); only blaming the mesh is wrong.
  [[ "$err" == *"rejected the mesh"* ]] && fail "$mb MB: out of memory called a rejected mesh: $err"
  if [[ "$err" == "quadsmooth: error: not enough memory: the smoother ran out of memory while "* ]]; then
    ((code == 1)) || fail "$mb MB: exit $code, expected 1"
    [[ $(wc -l < "$dir/stderr") -eq 1 ]] || fail "$mb MB: more than one line: $err"
    [[ "$err" == *"free memory or run it on a machine with more" ]] ||
      fail "$mb MB: the message does not say what to do: $err"
    echo "OutOfMemoryCase: $mb MB: $err"
    in_smoother=1
    break
  else
    echo "OutOfMemoryCase: $mb MB: exit $code before the smoother: $(head -c 300 "$dir/stderr")"
  fi
done
[[ -n "$in_smoother" ]] || fail "no limit up to $high MB made the smoother itself run out of memory"
