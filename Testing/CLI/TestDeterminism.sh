#!/usr/bin/env bash
# Determinism: `developability pipeline` with the same input and options gives
# byte-identical files across runs and thread counts (OMP_NUM_THREADS 1, 2 and 2 again): flow.vtp,
# cut.vtp, seams.vtp, flat.vtp, layout.vtp, pattern.svg, and metrics.json except its "seconds" and output_dir.
# Also the single commands (flow with subdivision and remeshing, cut, flatten) written as .vtp.
# usage: TestDeterminism.sh DEVELOPABILITY_EXECUTABLE SOURCE_DIR WORK_DIR
set -u
cli="$1"
source_dir="$2"
work="$3"
rm -rf "$work"
mkdir -p "$work"
# shellcheck source=TestHelpers.sh
source "$(dirname "$0")/TestHelpers.sh"
input="$source_dir/Data/bumpy_icosphere.obj"
# A needle-free but noisy sphere: 1 subdivision level, remeshing on, all default filters after.
flow_options=(--maximum-iterations 40 --subdivision-levels 1)
runs=("1:a" "2:b" "2:c")
for run in "${runs[@]}"; do
  threads="${run%%:*}"
  name="${run##*:}"
  dir="$work/$name"
  OMP_NUM_THREADS=$threads "$cli" pipeline "$input" --output-dir "$dir" "${flow_options[@]}" -q \
    >"$work/$name.out" 2>&1 || fail "pipeline ($threads threads) failed: $(head -c 300 "$work/$name.out")"
  OMP_NUM_THREADS=$threads "$cli" flow "$input" "${flow_options[@]}" -q -o "$dir/single-flow.vtp" \
    >>"$work/$name.out" 2>&1 || fail "flow ($threads threads) failed"
  OMP_NUM_THREADS=$threads "$cli" cut "$dir/single-flow.vtp" -q -o "$dir/single-cut.vtp" \
    >>"$work/$name.out" 2>&1 || fail "cut ($threads threads) failed"
  OMP_NUM_THREADS=$threads "$cli" flatten "$dir/single-cut.vtp" -q -o "$dir/single-flat.vtp" \
    >>"$work/$name.out" 2>&1 || fail "flatten ($threads threads) failed"
  # metrics.json without its timings.
  /usr/bin/python3 "$source_dir/Testing/CLI/strip_metrics.py" "$dir/metrics.json" "$dir/metrics-untimed.json" seconds output_dir \
    || fail "metrics.json of run $name"
done

files="flow.vtp cut.vtp seams.vtp flat.vtp layout.vtp pattern.svg metrics-untimed.json
  single-flow.vtp single-cut.vtp single-flat.vtp"
compared=0
for file in $files; do
  [ -s "$work/a/$file" ] || { fail "run a did not write $file"; continue; }
  for other in b c; do
    if cmp -s "$work/a/$file" "$work/$other/$file"; then
      compared=$((compared + 1))
    else
      fail "$file differs between run a (1 thread) and run $other (2 threads)"
    fi
  done
done
echo "compared $compared file pairs byte for byte"
[ "$failures" -eq 0 ] && [ "$compared" -eq 20 ] || { echo "$failures failure(s)"; exit 1; }
echo "pipeline outputs are byte-identical across runs and thread counts"
