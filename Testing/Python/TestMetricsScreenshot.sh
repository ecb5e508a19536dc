#!/bin/sh
# The demo's screenshot of the ParaView GUI: Examples/screenshot_gui.sh runs
# Examples/show_metrics.py (the design beside Developability Metrics in a spreadsheet view) to its
# end and writes a 1440 x 900 PNG. usage: TestMetricsScreenshot.sh SOURCE_DIR PLUGIN_DIR WORK_DIR
set -eu
source_dir=$1
plugin_dir=$2
work=$3
rm -rf "$work"
mkdir -p "$work"
mesh="$source_dir/Data/bumpy_icosphere.obj"
"$source_dir/Examples/screenshot_gui.sh" "$plugin_dir" "$source_dir/Examples/show_metrics.py" "$work/metrics.png" \
  DEVELOPABILITY_DESIGN="$mesh" DEVELOPABILITY_INPUT="$mesh"
# The PNG's IHDR: width and height, big-endian, at bytes 16 to 23.
size=$(od -A n -t u1 -j 16 -N 8 "$work/metrics.png" | awk '{ print $1 * 16777216 + $2 * 65536 + $3 * 256 + $4 "x" $5 * 16777216 + $6 * 65536 + $7 * 256 + $8 }')
[ "$size" = 1440x900 ] || { echo "metrics.png is $size, not 1440x900"; exit 1; }
echo "metrics.png: $size"
