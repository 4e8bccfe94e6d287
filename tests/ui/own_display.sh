#!/bin/sh
# Runs a command on an X server of its own: Xvfb picks a free display number itself (-displayfd), so that
# the real input events one editor test posts never reach another test's window, whatever runs beside it.
# Usage: own_display.sh COMMAND [ARGS...]; exits with the command's status.
set -u
fifo_dir=$(mktemp -d)
Xvfb -displayfd 3 -screen 0 1920x1080x24 -nolisten tcp -noreset 3>"$fifo_dir/display" 2>"$fifo_dir/log" &
xvfb=$!
tries=0
while [ ! -s "$fifo_dir/display" ]; do
  if ! kill -0 "$xvfb" 2>/dev/null || [ "$tries" -gt 200 ]; then
    echo "own_display.sh: Xvfb did not start: $(cat "$fifo_dir/log")" >&2
    rm -rf "$fifo_dir"
    exit 125
  fi
  tries=$((tries + 1))
  sleep 0.05
done
DISPLAY=":$(head -n 1 "$fifo_dir/display")"
export DISPLAY
"$@"
status=$?
kill "$xvfb" 2>/dev/null
wait "$xvfb" 2>/dev/null
rm -rf "$fifo_dir"
exit "$status"
