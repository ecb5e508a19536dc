#!/bin/sh
# Runs a ParaView GUI session test: usage RunGuiSessionTest.sh PARAVIEW PLUGIN_DIR SCRIPT WORK_DIR
# SOURCE_DIR [server]. ParaView runs `--script=SCRIPT` under Xvfb (1440 x 900) with a fresh HOME whose
# settings keep the welcome dialog closed and the plugin auto-loaded; this driver plays the user:
# - when SCRIPT creates WORK_DIR/abort-ready (and starts a long flow), it finds the progress bar's
#   abort button on a screenshot (its red icon in the status bar, enabled only while the
#   Developability filter runs) and clicks it;
# - when SCRIPT creates WORK_DIR/script-done, it lets the event loop draw, takes
#   WORK_DIR/session.png and checks it (check_gui_screenshot.py): the layout in a view of its
#   own, the seams in cyan, the energy's colours;
# With "server", ParaView connects to a pvserver started here (the plugin loaded there too), the
# driver expects the abort button to stay disabled while the flow runs (no abort on a pvserver)
# and skips the screenshot check. Then it closes ParaView. WORK_DIR/status.txt (from SCRIPT) and WORK_DIR/driver.txt (from the
# driver) must hold no FAIL.
set -u
paraview=$1
plugin_dir=$2
script=$3
work=$4
source_dir=$5
mode=${6:-builtin}
rm -rf "$work"
mkdir -p "$work/home/.config/ParaView" "$work/runtime"
chmod 700 "$work/runtime"
# (No welcome dialog; warnings, such as the aborted flow's, do not pop the messages window up
# over the views.)
printf '[General]\nGeneralSettings.ShowWelcomeDialog=0\nOutputMessages.AlwaysOpenForNewMessages=false\n' \
  >"$work/home/.config/ParaView/ParaView5.11.0.ini"
python=/usr/bin/python3
HOME="$work/home" XDG_CONFIG_HOME="$work/home/.config" XDG_RUNTIME_DIR="$work/runtime" \
  PV_PLUGIN_PATH="$plugin_dir" DEVELOPABILITY_GUI_WORK="$work" \
  xvfb-run -a -s "-screen 0 1440x900x24" sh -c '
  paraview="$1"; script="$2"; work="$3"; source_dir="$4"; python="$5"; mode="$6"
  server_pid=
  connect=
  if [ "$mode" = server ]; then
    port=$((20000 + $$ % 20000))
    "$(dirname "$paraview")/pvserver" --server-port=$port >"$work/pvserver.log" 2>&1 &
    server_pid=$!
    n=0
    until grep -q "Accepting connection" "$work/pvserver.log" 2>/dev/null || [ $n -ge 30 ]; do sleep 1; n=$((n + 1)); done
    connect="--server-url=cs://localhost:$port"
  fi
  "$paraview" $connect --script="$script" >"$work/paraview.log" 2>&1 &
  pid=$!
  wait_for() { # wait_for FILE SECONDS
    n=0
    while [ ! -e "$1" ] && [ $n -lt "$2" ] && kill -0 $pid 2>/dev/null; do sleep 1; n=$((n + 1)); done
    [ -e "$1" ]
  }
  fill_screen() { # the window fills the screen (there is no window manager to do it)
    for window in $(xdotool search --name ParaView 2>/dev/null); do
      xdotool windowmove "$window" 0 0 windowsize "$window" 1440 900 2>/dev/null
    done
  }
  if wait_for "$work/abort-ready" 240; then
    # (The GUI handles the resize while the flow runs: the plugin processes its events.)
    fill_screen
    # Until the progress bar shows the enabled abort button (a loaded machine starts slowly).
    n=0
    limit=30
    [ "$mode" = server ] && limit=8
    until [ $n -ge $limit ]; do
      sleep 1
      import -window root "$work/running.png"
      button=$("$python" "$source_dir/Testing/Python/check_gui_screenshot.py" abort-button "$work/running.png") && break
      n=$((n + 1))
    done
    if [ "$mode" = server ]; then
      if [ $n -lt $limit ]; then
        echo "FAIL: driver: the abort button is enabled on a pvserver ($button)" >>"$work/driver.txt"
      else
        echo "driver: the abort button stayed disabled while the flow ran on the pvserver" >>"$work/driver.txt"
      fi
      xdotool mousemove 480 884 click 1
    elif [ $n -lt $limit ]; then
      echo "driver: abort button at $button, clicking" >>"$work/driver.txt"
      xdotool mousemove $button click 1
      sleep 0.5
      xdotool click 1
    else
      echo "FAIL: driver: no enabled abort button on the screen while the flow runs ($button)" >>"$work/driver.txt"
    fi
  else
    echo "FAIL: driver: the script never started the long flow" >>"$work/driver.txt"
  fi
  if wait_for "$work/script-done" 240 && [ "$mode" = server ]; then
    :
  elif [ -e "$work/script-done" ]; then
    fill_screen
    sleep 6
    import -window root "$work/session.png"
    "$python" "$source_dir/Testing/Python/check_gui_screenshot.py" session "$work/session.png" >>"$work/driver.txt" 2>&1 ||
      echo "FAIL: driver: the screenshot check failed" >>"$work/driver.txt"
  else
    echo "FAIL: driver: the script did not end" >>"$work/driver.txt"
  fi
  # SIGTERM, then SIGKILL after 15 s: ParaView (its signal handler) and pvserver may not exit
  # on SIGTERM, and a plain wait would then hang the test until its timeout.
  stop() {
    kill "$1" 2>/dev/null || return 0
    n=0
    while kill -0 "$1" 2>/dev/null && [ $n -lt 15 ]; do sleep 1; n=$((n + 1)); done
    kill -9 "$1" 2>/dev/null
    wait "$1" 2>/dev/null
  }
  stop $pid
  [ -n "$server_pid" ] && stop $server_pid
  exit 0
' driver "$paraview" "$script" "$work" "$source_dir" "$python" "$mode"
cat "$work/status.txt" "$work/driver.txt" 2>/dev/null
if [ ! -s "$work/status.txt" ] || grep -q "FAIL" "$work/status.txt" "$work/driver.txt" ||
  ! grep -q "^SCRIPT PASSED$" "$work/status.txt"; then
  echo "the GUI session test failed; ParaView's log:"
  grep -v '^ *[0-9]* *0x' "$work/paraview.log" | tail -n 30
  exit 1
fi
echo "PASSED"
