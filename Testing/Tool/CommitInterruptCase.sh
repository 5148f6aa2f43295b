#!/usr/bin/env bash
# quadsmooth interrupted (SIGINT) at every moment of putting OUTPUT and the --metrics file in
# place: between any two of its link/rename/unlink/fsync calls (the LD_PRELOAD shim
# InterruptAtCall.c raises SIGINT just before or just after call N, for every N). Each run must
# leave both files as they were or both new - never one new beside the other old, never a
# previous file lost - and no temporary or kept file behind; once with previous files in
# place, once with none. Without an interrupt the call order must be durable: each temporary
# fsync'ed before it is renamed over its destination, the folder fsync'ed after the renames.
#
#   CommitInterruptCase.sh QUADSMOOTH SHIM INPUT CASE_DIR
set -u
tool=$1
shim=$2
input=$3
dir=$4
fail() { echo "CommitInterruptCase: $*" >&2; exit 1; }
rm -rf "$dir" && mkdir -p "$dir" || fail "cannot make $dir"
dir=$(cd "$dir" && pwd)
printf '%s' 'previous output, must survive or be replaced together with the metrics' > "$dir/old_mesh"
printf '%s' '{"previous": "metrics"}' > "$dir/old_metrics"

# run NAME [INTERRUPT_AT_CALL]: quadsmooth in $dir/NAME with the shim; sets code. One sweep
# and no shape phase: the files are what is checked here, and the runs are many.
run() {
  (cd "$dir/$1" && INTERRUPT_LOG="$dir/$1.log" INTERRUPT_AT_CALL="${2:-}" LD_PRELOAD="$shim" \
    "$tool" --quiet --max-sweeps 1 --shape-phase 0 "$input" out.vtp --metrics m.json \
    > stdout 2> stderr)
  code=$?
}

# state NAME: "old", "new" or "none" when both files agree; anything else is a failure.
state() {
  local d=$dir/$1 mesh metrics
  if [[ ! -e $d/out.vtp ]]; then mesh=none
  elif cmp -s "$d/out.vtp" "$dir/old_mesh"; then mesh=old
  elif head -c 100 "$d/out.vtp" | grep -q '<VTKFile type="PolyData"'; then mesh=new
  else mesh="damaged"; fi
  if [[ ! -e $d/m.json ]]; then metrics=none
  elif cmp -s "$d/m.json" "$dir/old_metrics"; then metrics=old
  elif grep -q '"settings"' "$d/m.json"; then metrics=new
  else metrics="damaged"; fi
  [[ $mesh == "$metrics" ]] || fail "$1: OUTPUT is $mesh but the metrics file is $metrics (log: $(tr '\n' ';' < "$dir/$1.log"))"
  local leftovers
  leftovers=$(cd "$d" && compgen -G ".*quadsmooth-*" || true)
  [[ -z $leftovers ]] || fail "$1: files left behind: $leftovers"
  echo "$mesh"
}

# --- the calls of an uninterrupted run, and their order
mkdir -p "$dir/plain" && cp "$dir/old_mesh" "$dir/plain/out.vtp" &&
  cp "$dir/old_metrics" "$dir/plain/m.json"
run plain
((code == 0)) || fail "an uninterrupted run failed: $(cat "$dir/plain/stderr")"
[[ $(state plain) == new ]] || fail "an uninterrupted run did not replace both files"
log=$dir/plain.log
calls=$(wc -l < "$log")
echo "CommitInterruptCase: an uninterrupted run makes $calls calls:"
sed 's/^/  /' "$log"
for name in out.vtp m.json; do
  temp_fsync=$(grep -n " fsync $dir/plain/[.]$name[.]quadsmooth-" "$log" | head -1 | cut -d: -f1)
  rename=$(grep -n " rename [^ ]*[.]$name[.]quadsmooth-[^ ]* $name$" "$log" | head -1 | cut -d: -f1)
  [[ -n $temp_fsync ]] || fail "the temporary of $name is never fsync'ed"
  [[ -n $rename ]] || fail "the temporary of $name is never renamed over it"
  ((temp_fsync < rename)) || fail "the temporary of $name is renamed before it is fsync'ed"
  folder_fsync=$(awk -v after="$rename" -v d="$dir/plain" 'NR > after && $2 == "fsync" && $3 == d { print NR; exit }' "$log")
  [[ -n $folder_fsync ]] || fail "the folder is not fsync'ed after $name is renamed into it"
done
echo "CommitInterruptCase: each temporary fsync'ed, then renamed, then the folder fsync'ed"

# --- SIGINT before and after every call, with previous files and without
for previous in yes no; do
  # Without previous files there is nothing kept to drop: fewer calls.
  mkdir -p "$dir/count-$previous"
  if [[ $previous == yes ]]; then
    cp "$dir/old_mesh" "$dir/count-$previous/out.vtp"
    cp "$dir/old_metrics" "$dir/count-$previous/m.json"
  fi
  run "count-$previous"
  ((code == 0)) || fail "an uninterrupted run failed: $(cat "$dir/count-$previous/stderr")"
  calls=$(wc -l < "$dir/count-$previous.log")
  kept=0 replaced=0
  for ((n = 1; n <= calls; ++n)); do
    for when in "" "+"; do
      name="previous-$previous-$n$when"
      mkdir -p "$dir/$name"
      if [[ $previous == yes ]]; then
        cp "$dir/old_mesh" "$dir/$name/out.vtp"
        cp "$dir/old_metrics" "$dir/$name/m.json"
      fi
      run "$name" "$n$when"
      ((code == 130)) || fail "$name: exit $code, expected 130 (SIGINT)"
      s=$(state "$name") || exit 1
      case $s in
        old | none) kept=$((kept + 1)) ;;
        new) replaced=$((replaced + 1)) ;;
      esac
      [[ $previous == yes && $s == none ]] && fail "$name: the previous files were lost"
      [[ $previous == no && $s == old ]] && fail "$name: impossible state"
      rm -rf "$dir/$name" "$dir/$name.log"
    done
  done
  echo "CommitInterruptCase: previous files: $previous; $((2 * calls)) interrupts: $kept left both as they were, $replaced left both new"
  ((kept > 0 && replaced > 0)) || fail "the interrupts did not fall on both sides of the commit point"
done
