#!/usr/bin/env bash
# The client-server path of issue 15: `mpiexec -n RANKS pvserver` on the loopback, and the
# test script in pvpython connected to it (TestDistributed.py --server PORT ...).
# usage: run_pvserver_test.sh MPIEXEC PVSERVER PVPYTHON RANKS SCRIPT ARGS...
set -u
mpiexec=$1 pvserver=$2 pvpython=$3 ranks=$4 script=$5
shift 5
log=$(mktemp /tmp/eq-pvserver.XXXXXX)
port=$((20000 + RANDOM % 20000))
"$mpiexec" --allow-run-as-root --oversubscribe -np "$ranks" \
  "$pvserver" --force-offscreen-rendering --server-port="$port" >"$log" 2>&1 &
server=$!
for _ in $(seq 120); do
  grep -q "Accepting connection" "$log" && break
  kill -0 "$server" 2>/dev/null || break
  sleep 0.5
done
if ! grep -q "Accepting connection" "$log"; then
  echo "pvserver did not start:"
  cat "$log"
  kill "$server" 2>/dev/null
  exit 1
fi
"$pvpython" --force-offscreen-rendering "$script" --server "$port" "$@"
status=$?
# The server ends when its client disconnects; make sure.
for _ in $(seq 20); do
  kill -0 "$server" 2>/dev/null || break
  sleep 0.5
done
kill "$server" 2>/dev/null
wait "$server" 2>/dev/null
rm -f "$log"
exit $status
