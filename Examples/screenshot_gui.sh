#!/usr/bin/env bash
# usage: Examples/screenshot_gui.sh PLUGIN_DIR SCRIPT OUTPUT.png [NAME=VALUE ...]
#
# A screenshot of the ParaView GUI (1440 x 900) after SCRIPT has set up a scene: runs
# `paraview --script=SCRIPT` under Xvfb with the plugin auto-loaded from PLUGIN_DIR, a fresh HOME
# whose settings keep the welcome dialog closed, and the NAME=VALUE pairs in the environment
# (paraview --script passes no arguments). SCRIPT creates the file named by DEVELOPABILITY_DONE
# when its scene is ready; a few seconds later (the GUI draws it) the screen is captured with
# ImageMagick's `import` and ParaView is closed. Fails when SCRIPT fails or its scene is not ready
# in 120 s.
set -euo pipefail
[ $# -ge 3 ] || { sed -n '2,10p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
plugin_dir=$(cd "$1" && pwd)
script=$(cd "$(dirname "$2")" && pwd)/$(basename "$2")
output=$3
shift 3
for tool in paraview xvfb-run xdotool import; do
  command -v "$tool" >/dev/null || { echo "screenshot_gui.sh: $tool not found (scripts/setup installs it)" >&2; exit 1; }
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/home/.config/ParaView"
printf '[General]\nGeneralSettings.ShowWelcomeDialog=0\n' >"$work/home/.config/ParaView/ParaView5.11.0.ini"

export HOME="$work/home" XDG_CONFIG_HOME="$work/home/.config" XDG_RUNTIME_DIR="$work"
export PV_PLUGIN_PATH="$plugin_dir" DEVELOPABILITY_DONE="$work/done"
for pair in "$@"; do
  export "${pair?}"
done
# Inside xvfb-run: ParaView in the background; once the scene is ready, the window fills the
# screen (no window manager: xdotool sizes it), the GUI draws, the screen is captured.
xvfb-run -a -s "-screen 0 1440x900x24" bash -c '
  paraview --script="$1" >"$2/paraview.log" 2>&1 &
  pid=$!
  for _ in $(seq 120); do
    [ -e "$DEVELOPABILITY_DONE" ] && break
    kill -0 $pid 2>/dev/null || break
    grep -q "^Traceback" "$2/paraview.log" && break # the script failed
    sleep 1
  done
  status=1
  if [ -e "$DEVELOPABILITY_DONE" ]; then
    sleep 3
    for window in $(xdotool search --name "ParaView" 2>/dev/null); do
      xdotool windowmove "$window" 0 0 windowsize "$window" 1440 900 2>/dev/null || true
    done
    sleep 4
    import -window root "$3" && status=0
  fi
  # SIGTERM, then SIGKILL after 15 s (ParaView may not exit on SIGTERM).
  kill $pid 2>/dev/null
  n=0
  while kill -0 $pid 2>/dev/null && [ $n -lt 15 ]; do sleep 1; n=$((n + 1)); done
  kill -9 $pid 2>/dev/null
  wait $pid 2>/dev/null
  exit $status
' screenshot "$script" "$work" "$output" || {
  echo "screenshot_gui.sh: no screenshot; ParaView's log:" >&2
  grep -v '^ *[0-9]* *0x' "$work/paraview.log" | tail -n 20 >&2
  exit 1
}
echo "screenshot_gui.sh: wrote $output"
