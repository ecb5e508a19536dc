#!/bin/sh
# Runs a ParaView GUI test script: usage RunGuiTest.sh PARAVIEW PLUGIN_DIR SCRIPT WORK_DIR.
# A fresh HOME (no user settings, --dr: no registry) under Xvfb, the plugin auto-loaded from
# PV_PLUGIN_PATH; the script writes WORK_DIR/status.txt, ending with PASSED on success. ParaView is
# killed after 240 s (a modal dialog would otherwise hang the run).
# xvfb-run occasionally hands over a display before the X server accepts connections ("bad X
# server connection", "could not connect to display"): when ParaView never reached the script (no
# status.txt) and its log says so, the run is tried again, up to three times. A failure of the
# script itself is never retried.
set -u
paraview=$1
plugin_dir=$2
script=$3
work=$4
attempt=1
while :; do
  rm -rf "$work"
  mkdir -p "$work/home"
  HOME="$work/home" XDG_CONFIG_HOME="$work/home/.config" XDG_RUNTIME_DIR="$work" \
    PV_PLUGIN_PATH="$plugin_dir" DEVELOPABILITY_GUI_STATUS="$work/status.txt" \
    xvfb-run -a -s "-screen 0 1280x1024x24" \
    timeout -k 10 240 "$paraview" --dr --script="$script" --exit > "$work/paraview.log" 2>&1
  code=$?
  [ "$code" -ne 0 ] && [ ! -e "$work/status.txt" ] && [ "$attempt" -lt 3 ] &&
    grep -q -i 'bad X server connection\|connect to display\|Xvfb failed to start\|cannot open display' \
      "$work/paraview.log" || break
  echo "attempt $attempt: the X server was not ready: $(grep -m1 -i 'X server\|display\|Xvfb' "$work/paraview.log")"
  attempt=$((attempt + 1))
  sleep 2
done
cat "$work/status.txt" 2>/dev/null
if [ "$code" -ne 0 ]; then
  echo "paraview exited with $code (124: killed after 240 s, e.g. by a modal dialog)"
  tail -n 20 "$work/paraview.log"
  exit 1
fi
grep -q '^PASSED$' "$work/status.txt" 2>/dev/null || { echo "the GUI script did not pass"; exit 1; }
