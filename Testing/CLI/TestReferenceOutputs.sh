#!/usr/bin/env bash
# Reference outputs: every file `developability pipeline` writes with the default options, on
# Data/bumpy_icosphere.obj and (when the test-mesh folder beside the checkout holds it) on the
# Stanford bunny, is byte-identical to the recorded SHA-256 of REFERENCE_FILE. First recorded
# from the engine before its code was reorganized (which it then reproduced byte for byte);
# re-recorded when Seam Cut gained CutMode Seams, its default, with the angle defect threshold
# 0.003 and the PieceCurvature field array (which change the cut and everything after it), and
# again when Flatten gained DistortionTolerance (distortion slits, default 0.001), and when it
# gained MergePieces (default on: neighbouring pieces joined where their layouts fit), and when Seam
# Cut's Seams mode began to cut along folds, and when the displacement limit began to hold the
# start positions of collapsed-away vertices, and when piece merging gained its second stage. One
# file per VTK version
# (ReferenceOutputs-vtk<major>.<minor>.sha256): VTK 9.1's OBJ reader splits the icosphere's points
# differently from 9.2's (496 against 462 coincident points to merge), so the merged meshes and
# every result after them differ between the two. metrics.json is compared without the entries
# that name the run rather than its result ("seconds", "input", "output_dir").
# A change that is meant to change results must regenerate the file (--update) and say why.
# usage: TestReferenceOutputs.sh DEVELOPABILITY_EXECUTABLE SOURCE_DIR MESH_DIR WORK_DIR
#          REFERENCE_FILE [--update]
set -u
cli="$1"
source_dir="$2"
mesh_dir="$3"
work="$4"
reference="$5"
update="${6:-}"
rm -rf "$work"
mkdir -p "$work"
# shellcheck source=TestHelpers.sh
source "$(dirname "$0")/TestHelpers.sh"
files="flow.vtp cut.vtp seams.vtp flat.vtp layout.vtp pattern.svg pattern.dxf rulings.vtp metrics-result.json"

run_case() { # run_case NAME INPUT
  local name="$1" input="$2" dir="$work/$1"
  echo "--- $name: developability pipeline $(basename "$input") (defaults)"
  if ! "$cli" pipeline "$input" --output-dir "$dir" -q >"$work/$name.out" 2>&1; then
    fail "pipeline on $name failed: $(head -c 400 "$work/$name.out")"
    return
  fi
  /usr/bin/python3 "$source_dir/Testing/CLI/strip_metrics.py" "$dir/metrics.json" "$dir/metrics-result.json" seconds input output_dir \
    || fail "metrics.json of $name"
  local file
  for file in $files; do
    [ -s "$dir/$file" ] || { fail "$name: no $file"; continue; }
    (cd "$work" && sha256sum "$name/$file") >>"$work/actual.sha256"
  done
}

run_case bumpy_icosphere "$source_dir/Data/bumpy_icosphere.obj"
if [ -f "$mesh_dir/bunny.obj" ]; then
  run_case bunny "$mesh_dir/bunny.obj"
else
  echo "skipped the bunny: $mesh_dir/bunny.obj not present (only the bumpy icosphere compared)"
fi

[ -f "$reference" ] || [ "$update" = --update ] || {
  echo "FAIL: no reference file $reference"
  exit 1
}
if [ "$update" = --update ]; then
  cp "$work/actual.sha256" "$reference"
  echo "wrote $reference"
  exit 0
fi
compared=0
while read -r sum path; do
  expected=$(awk -v p="$path" '$2 == p { print $1 }' "$reference")
  if [ -z "$expected" ]; then
    fail "$path has no reference in $reference"
  elif [ "$expected" != "$sum" ]; then
    fail "$path differs from its reference (sha256 $sum, expected $expected)"
  else
    compared=$((compared + 1))
  fi
done <"$work/actual.sha256"
echo "compared $compared files with their references"
[ "$failures" -eq 0 ] && [ "$compared" -ge 7 ] || { echo "$failures failure(s)"; exit 1; }
echo "pipeline outputs equal the reference outputs byte for byte"
