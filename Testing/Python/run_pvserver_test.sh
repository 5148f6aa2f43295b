#!/usr/bin/env bash
# The client-server path of issue 15: `mpiexec -n RANKS pvserver` on the loopback, and a
# client connected to it: pvpython running TestDistributed.py --server PORT ..., or the
# paraview GUI (run_gui_test.sh ... --server-url=cs://localhost:PORT). Every argument "@PORT@"
# of the client command is replaced by the port; SERVER_ARGUMENTS are added to pvserver's.
# usage: run_pvserver_test.sh MPIEXEC PVSERVER RANKS CLIENT ARGS...
set -u
mpiexec=$1 pvserver=$2 ranks=$3
shift 3
log=$(mktemp /tmp/eq-pvserver.XXXXXX)
port=$((20000 + RANDOM % 20000))
client=()
for argument in "$@"; do
  client+=("${argument//@PORT@/$port}")
done
"$mpiexec" --allow-run-as-root --oversubscribe -np "$ranks" \
  "$pvserver" --force-offscreen-rendering ${SERVER_ARGUMENTS:-} --server-port="$port" >"$log" 2>&1 &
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
"${client[@]}"
status=$?
# The server ends when its client disconnects; make sure (xvfb-run, mpiexec and the ranks).
for _ in $(seq 20); do
  kill -0 "$server" 2>/dev/null || break
  sleep 0.5
done
kill "$server" 2>/dev/null
pkill -f -- "--server-port=$port" 2>/dev/null
wait "$server" 2>/dev/null
if [[ $status -ne 0 ]]; then
  echo "the server's output:"
  cat "$log"
fi
rm -f "$log"
exit $status
