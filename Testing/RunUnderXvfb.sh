#!/usr/bin/env bash
# Runs one test under xvfb-run: the arguments are the whole xvfb-run command line. Under load a
# test sometimes cannot reach the X server that its own xvfb-run started ("bad X server
# connection", seen in parallel ctest runs, never alone): such a run is repeated once. Any other
# failure is the test's own and is returned as it is.
log="$(mktemp)"
trap 'rm -f "$log"' EXIT
"$@" 2>&1 | tee "$log"
status=${PIPESTATUS[0]}
if [ "$status" -ne 0 ] && grep -q "bad X server connection" "$log"; then
  echo "RunUnderXvfb: the test could not reach its X server; running it once more"
  "$@"
  status=$?
fi
exit "$status"
