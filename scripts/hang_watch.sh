#!/usr/bin/env bash
# Prints the stacks of a test that seems to hang, so a CI log says where it stopped: the
# processes whose command line starts with one of the PREFIXes and that have run longer than
# SECONDS get one `gdb -batch "thread apply all bt"` each, on stderr. Runs until killed;
# sanitize.sh starts it in the background around the sanitizer stages. Usage:
#   scripts/hang_watch.sh SECONDS PREFIX...
set -uo pipefail
limit="$1"
shift
prefixes=("$@")
command -v gdb >/dev/null 2>&1 || exit 0
declare -A dumped=()
while sleep 15; do
  while read -r pid elapsed args; do
    [ -n "${pid:-}" ] || continue
    match=
    for p in "${prefixes[@]}"; do case "$args" in "$p"*) match=1 ;; esac; done
    [ -n "$match" ] || continue
    [ "$elapsed" -ge "$limit" ] || continue
    [ -z "${dumped[$pid]:-}" ] || continue
    dumped[$pid]=1
    {
      echo "hang_watch.sh: pid $pid has run ${elapsed} s: $args"
      timeout 120 gdb -p "$pid" -batch -nx -ex "set pagination off" -ex "thread apply all bt 30" 2>&1 |
        grep -v '^\[New LWP\|^\[Thread debugging\|^Using host libthread_db'
      echo "hang_watch.sh: end of pid $pid's stacks"
    } >&2
  done < <(ps -eo pid=,etimes=,args=)
done
