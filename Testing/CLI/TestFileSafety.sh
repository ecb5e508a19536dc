#!/usr/bin/env bash
# Tests of the files `developability` reads and writes: a full disk (a 16 kB tmpfs when the test
# may mount one, and /dev/full through a link) gives an error, exit 1 and no half file; a failed
# write leaves an existing file as it was; outputs never overwrite an input or each other; PLY,
# STL and OBJ files whose counts or indices the file cannot back are refused before VTK's readers
# see them; a file of points without polygons is refused by every command.
# usage: TestFileSafety.sh DEVELOPABILITY_EXECUTABLE SOURCE_DIR WORK_DIR
set -u
cli="$1"
source_dir="$2"
work="$3"
rm -rf "$work"
mkdir -p "$work"
# shellcheck source=TestHelpers.sh
source "$(dirname "$0")/TestHelpers.sh"
expect_message() { # description pattern: stderr of the last command matches pattern
  grep -q -- "$2" "$work/stderr" || fail "$1: stderr lacks '$2': $(head -c 300 "$work/stderr")"
}
# A copy: a command that wrongly wrote over its input must not touch the source tree.
cp "$source_dir/Data/icosphere.obj" "$work/icosphere.obj"
mesh="$work/icosphere.obj"

# --- A full disk -------------------------------------------------------------------------------
# /dev/full through a link: every write fails with ENOSPC.
for extension in vtp obj ply; do
  ln -sfn /dev/full "$work/full.$extension"
  expect_status 1 "write .$extension to /dev/full" "$cli" subdivide "$mesh" -o "$work/full.$extension"
  expect_message "write .$extension to /dev/full" "No space left on device"
  ! grep -q "wrote" "$work/stdout" || fail ".$extension to /dev/full claims it wrote"
done
ln -sfn /dev/full "$work/full.json"
expect_status 1 "metrics JSON to /dev/full" "$cli" metrics "$mesh" -q --metrics-json "$work/full.json"
expect_message "metrics JSON to /dev/full" "No space left on device"
ln -sfn /dev/full "$work/full.svg"
"$cli" cut "$mesh" -q -o "$work/cut.vtp" || fail "cut of the icosphere"
expect_status 1 "SVG to /dev/full" "$cli" flatten "$work/cut.vtp" -q --svg "$work/full.svg"
expect_message "SVG to /dev/full" "No space left on device"
# A real file system that fills up (root may mount a tmpfs; elsewhere this part is skipped).
small="$work/small-disk"
mkdir -p "$small"
if mount -t tmpfs -o size=16k tmpfs "$small" 2>/dev/null; then
  for extension in vtp obj ply; do
    expect_status 1 "subdivide -o .$extension on a full disk" \
      "$cli" subdivide "$mesh" --number-of-subdivisions 2 -o "$small/s.$extension"
    expect_message "subdivide -o .$extension on a full disk" "cannot write '$small/s.$extension': No space left on device"
    [ -z "$(ls -A "$small")" ] || fail "a full disk keeps files after a failed .$extension write: $(ls -A "$small")"
  done
  expect_status 1 "pipeline on a full disk" "$cli" pipeline "$mesh" --output-dir "$small/p" -q \
    --subdivision-levels 0 --maximum-iterations 2
  expect_message "pipeline on a full disk" "No space left on device"
  for file in "$small"/p/* "$small"/p/.*; do
    [ -f "$file" ] || continue
    case "$(basename "$file")" in
      .*tmp-*) fail "the pipeline leaves the temporary file $file" ;;
    esac
  done
  # A failed write leaves the file it would have replaced as it was.
  printf 'previous content\n' >"$small/keep.vtp"
  expect_status 1 "replacing a file on a full disk" \
    "$cli" subdivide "$mesh" --number-of-subdivisions 2 -o "$small/keep.vtp"
  [ "$(cat "$small/keep.vtp")" = "previous content" ] || fail "a failed write changed the file it would replace"
  umount "$small"
else
  echo "note: cannot mount a tmpfs here (not root?): the full-file-system part is skipped (/dev/full covered it)"
fi

# --- Outputs never overwrite an input or each other ---------------------------------------------
"$cli" subdivide "$mesh" -q -o "$work/a.vtp" || fail "subdivide of the icosphere"
cp "$work/a.vtp" "$work/a-before.vtp"
expect_status 2 "-o equal to INPUT" "$cli" flow "$work/a.vtp" -o "$work/a.vtp" --maximum-iterations 2
expect_message "-o equal to INPUT" "'$work/a.vtp' is INPUT"
expect_status 2 "-o equal to INPUT, spelled differently" "$cli" flow "$work/a.vtp" \
  -o "$work/../$(basename "$work")/./a.vtp" --maximum-iterations 2
ln -sfn a.vtp "$work/a-link.vtp"
expect_status 2 "-o equal to INPUT through a link" "$cli" flow "$work/a-link.vtp" -o "$work/a.vtp" --maximum-iterations 2
ln -f "$work/a.vtp" "$work/a-hard.vtp"
expect_status 2 "-o a hard link of INPUT" "$cli" subdivide "$work/a.vtp" -o "$work/a-hard.vtp"
expect_status 2 "--metrics-json equal to INPUT" "$cli" metrics "$work/a.vtp" --metrics-json "$work/a.vtp"
expect_message "--metrics-json equal to INPUT" "the metrics JSON (--metrics-json) '$work/a.vtp' is INPUT"
expect_status 2 "--metrics-json equal to REFERENCE" "$cli" metrics "$work/a.vtp" "$mesh" --metrics-json "$mesh"
expect_message "--metrics-json equal to REFERENCE" "is REFERENCE"
"$cli" cut "$work/a.vtp" -q -o "$work/k.vtp" || fail "cut of a.vtp"
cp "$work/k.seams.vtp" "$work/k.seams-before.vtp"
expect_status 2 "cut's seams file equal to INPUT" "$cli" cut "$work/k.seams.vtp" -o "$work/k.vtp"
expect_message "cut's seams file equal to INPUT" "the seams file '$work/k.seams.vtp' is INPUT"
cmp -s "$work/k.seams.vtp" "$work/k.seams-before.vtp" || fail "a refused cut changed its input"
"$cli" flatten "$work/k.vtp" -q -o "$work/f.vtp" || fail "flatten of k.vtp"
expect_status 2 "flatten's layout equal to INPUT" "$cli" flatten "$work/f.layout.vtp" -o "$work/f.vtp"
expect_message "flatten's layout equal to INPUT" "the layout file '$work/f.layout.vtp' is INPUT"
"$cli" flatten "$work/k.vtp" --svg "$work/p.svg" -q || fail "flatten --svg"
ln -sfn p.svg "$work/q.dxf"
expect_status 2 "--dxf a link to the --svg file" "$cli" flatten "$work/k.vtp" --svg "$work/p.svg" --dxf "$work/q.dxf" -q
expect_message "--dxf a link to the --svg file" "are the same file"
"$cli" pipeline "$mesh" --output-dir "$work/D" -q --subdivision-levels 0 --maximum-iterations 2 ||
  fail "pipeline into D"
cp "$work/D/flow.vtp" "$work/flow-before.vtp"
expect_status 2 "pipeline whose INPUT is one of its outputs" "$cli" pipeline "$work/D/flow.vtp" --output-dir "$work/D" -q
expect_message "pipeline whose INPUT is one of its outputs" "the output '$work/D/flow.vtp' is INPUT"
cmp -s "$work/D/flow.vtp" "$work/flow-before.vtp" || fail "a refused pipeline changed its input"
cmp -s "$work/a.vtp" "$work/a-before.vtp" || fail "a refused command changed its input a.vtp"
# Replacing an output of an earlier run stays allowed, and leaves no temporary file.
expect_status 0 "replacing an earlier output" "$cli" subdivide "$mesh" -q -o "$work/k.vtp"
! ls -A "$work" | grep -q "tmp-" || fail "temporary files left in $work: $(ls -A "$work" | grep tmp-)"
# A link to a regular file is followed: the file is replaced, the link stays.
ln -sfn k.vtp "$work/k-link.vtp"
expect_status 0 "writing through a link" "$cli" subdivide "$mesh" -q -o "$work/k-link.vtp"
[ -L "$work/k-link.vtp" ] || fail "writing through a link replaced the link"
# /dev/null stays a valid place to throw a JSON away.
expect_status 0 "metrics JSON to /dev/null" "$cli" metrics "$mesh" -q --metrics-json /dev/null
[ -c /dev/null ] || fail "/dev/null is no longer a device"
# The written formats read back with the same counts.
for extension in obj ply; do
  "$cli" cut "$mesh" -q -o "$work/c.$extension" || fail "cut -o .$extension"
  "$cli" metrics "$work/c.$extension" --metrics-json "$work/c-$extension.json" -q || fail "metrics of c.$extension"
  grep -q '"triangles": 1280,' "$work/c-$extension.json" || fail "c.$extension does not read back with 1280 triangles: $(grep triangles "$work/c-$extension.json")"
done

# --- Malformed files are refused before VTK's readers see them ----------------------------------
header='ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n'
printf "${header}9 0 1 2\n" >"$work/list-count.ply"
expect_status 1 "ASCII PLY list count past its indices" "$cli" flow "$work/list-count.ply" -q
expect_message "ASCII PLY list count past its indices" "fewer values than its properties need"
printf "${header}3 0 1 7\n" >"$work/index.ply"
expect_status 1 "ASCII PLY vertex index out of range" "$cli" flow "$work/index.ply" -q
expect_message "ASCII PLY vertex index out of range" "names vertex 7; there are 3"
printf 'ply\nformat ascii 1.0\nelement vertex 2147483648\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n' >"$work/huge-header.ply"
expect_status 1 "PLY header claiming 2^31 vertices" "$cli" flow "$work/huge-header.ply" -q
expect_message "PLY header claiming 2^31 vertices" "claims 2147483648 records"
printf 'ply\nformat binary_little_endian 1.0\nelement vertex 1000000000\nproperty float x\nproperty float y\nproperty float z\nend_header\n0123456789abcdef' >"$work/huge-binary.ply"
expect_status 1 "binary PLY with a huge count" "$cli" flow "$work/huge-binary.ply" -q
expect_message "binary PLY with a huge count" "need at least 12000000000 bytes after the header; the file has 16"
# A binary PLY whose face list count (255) runs past the end of the file.
{ printf 'ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n'
  head -c 36 /dev/zero; printf '\377'; head -c 12 /dev/zero; } >"$work/binary-list.ply"
expect_status 1 "binary PLY list past the end" "$cli" flow "$work/binary-list.ply" -q
expect_message "binary PLY list past the end" "claims 255 values, past the end of the file"
head -c 3000 /dev/urandom | { printf 'xx'; cat; } >"$work/garbage.stl"
expect_status 1 "garbage .stl" "$cli" flow "$work/garbage.stl" -q
expect_message "garbage .stl" "not a valid STL file"
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999999999999\n' >"$work/big-index.obj"
expect_status 1 "OBJ index that overflows" "$cli" flow "$work/big-index.obj" -q
expect_message "OBJ index that overflows" "not a valid OBJ file"
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n' >"$work/index.obj"
expect_status 1 "OBJ index past the vertices" "$cli" flow "$work/index.obj" -q
expect_message "OBJ index past the vertices" "names vertex 4; the file has 3"
# Points without polygons: refused by every command.
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\n' >"$work/points.obj"
for command in flow subdivide cut flatten; do
  expect_status 1 "points-only input to $command" "$cli" "$command" "$work/points.obj" -q -o "$work/points-$command.vtp"
  expect_message "points-only input to $command" "has 3 points but no polygons"
  [ ! -e "$work/points-$command.vtp" ] || fail "$command wrote an output for a points-only input"
done
expect_status 1 "points-only input to metrics" "$cli" metrics "$work/points.obj" -q
expect_message "points-only input to metrics" "has 3 points but no polygons"
expect_status 1 "points-only REFERENCE to metrics" "$cli" metrics "$mesh" "$work/points.obj" -q
expect_message "points-only REFERENCE to metrics" "has 3 points but no polygons"
expect_status 1 "points-only input to pipeline" "$cli" pipeline "$work/points.obj" -q --output-dir "$work/P"
expect_message "points-only input to pipeline" "has 3 points but no polygons"

# --- A cut read back from .ply (no vtkOriginalPointIds) keeps its seams: found by position -------
"$cli" flow "$source_dir/Data/bumpy_icosphere.obj" -q --maximum-iterations 30 -o "$work/bumpy-flow.vtp" || fail "flow of the bumpy icosphere"
"$cli" cut "$work/bumpy-flow.vtp" -q -o "$work/bumpy-cut.vtp" || fail "cut -o .vtp"
"$cli" cut "$work/bumpy-flow.vtp" -q -o "$work/bumpy-cut.ply" || fail "cut -o .ply"
pairs_of() { sed -n 's/.* \([0-9]*\) seam label pairs.* \([0-9]*\) glue tabs.*/\1 \2/p' "$work/stdout"; }
expect_status 0 "flatten of the .vtp cut" "$cli" flatten "$work/bumpy-cut.vtp" --svg "$work/bumpy-vtp.svg" --glue-tabs
from_vtp=$(pairs_of)
expect_status 0 "flatten of the .ply cut" "$cli" flatten "$work/bumpy-cut.ply" --svg "$work/bumpy-ply.svg" --glue-tabs
from_ply=$(pairs_of)
[ -n "$from_vtp" ] && [ "${from_vtp%% *}" -gt 0 ] || fail "the .vtp cut gives no seam label pairs: '$from_vtp'"
[ "$from_ply" = "$from_vtp" ] || fail "seam label pairs and glue tabs of the .ply cut ($from_ply) differ from the .vtp cut's ($from_vtp)"

# --- metrics validates REFERENCE like every input ------------------------------------------------
for value in nan inf 1e300; do
  printf 'ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n%s 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n' "$value" >"$work/reference-$value.ply"
  expect_status 1 "metrics against a REFERENCE with a $value point" "$cli" metrics "$mesh" "$work/reference-$value.ply" -q
  expect_message "metrics against a REFERENCE with a $value point" "the reference, its coincident points merged, is not a valid surface: 1 vertex with NaN/Inf coordinates"
done

# --- Sizes that cannot fit are refused before any work -------------------------------------------
bunny="$source_dir/../shared/data/bunny.obj"
available_kb=$(awk '/^MemAvailable:/ { print $2 }' /proc/meminfo 2>/dev/null)
if [ -f "$bunny" ] && [ -n "$available_kb" ] && [ "$available_kb" -lt 50000000 ]; then
  start=$(date +%s)
  expect_status 1 "8 subdivision levels of the bunny (55 GB)" "$cli" subdivide "$bunny" --number-of-subdivisions 8 -q -o "$work/huge.vtp"
  expect_message "8 subdivision levels of the bunny (55 GB)" "8 levels of subdivision would make 432406528 triangles and 216203266 vertices, about 55.3 GB, more than the"
  [ $(($(date +%s) - start)) -lt 20 ] || fail "the refusal of 8 levels took $(($(date +%s) - start)) s (it must come before the work)"
  [ ! -e "$work/huge.vtp" ] || fail "a refused subdivision wrote its output"
else
  echo "note: the bunny is not in ../shared/data (or this machine has 50 GB free): the size refusal is checked in Core only"
fi

if [ "$failures" -ne 0 ]; then
  echo "$failures failure(s)"
  exit 1
fi
echo "all file checks passed"
