#!/usr/bin/env bash
# An input that is already piecewise developable comes out of `developability pipeline` true to
# scale: a cylinder with a cone frustum on top, meeting at a sharp crease (flat everywhere but on
# the crease circle), written here as an OBJ. Without any flow (--maximum-iterations 0) Seam Cut
# cuts it exactly along the crease into two pieces, flat inside, which flatten isometrically (mean
# and max |log σ| at the points' rounding level) and which Flatten's piece merging joins along
# one crease edge (the crease bends the pattern everywhere else, so the rest of it stays a seam);
# with the default flow the mean |log σ| stays under 0.002.
# usage: TestDevelopableInputs.sh DEVELOPABILITY_EXECUTABLE SOURCE_DIR WORK_DIR
set -u
cli="$1"
work="$3"
rm -rf "$work"
mkdir -p "$work"
# shellcheck source=TestHelpers.sh
source "$(dirname "$0")/TestHelpers.sh"
/usr/bin/python3 - "$work/assembly.obj" <<'PY'
import math, sys
segments, cylinder_rows, cone_rows = 32, 6, 5
points = []
for j in range(cylinder_rows + cone_rows + 1):
    if j <= cylinder_rows:
        radius, z = 1.0, 1.5 * j / cylinder_rows
    else:
        s = (j - cylinder_rows) / cone_rows
        radius, z = 1.0 - 0.6 * s, 1.5 + s
    for i in range(segments):
        phi = 2 * math.pi * i / segments
        points.append((radius * math.cos(phi), radius * math.sin(phi), z))
lines = ["v %.17g %.17g %.17g" % p for p in points]
for j in range(cylinder_rows + cone_rows):
    for i in range(segments):
        a, b = j * segments + i, j * segments + (i + 1) % segments
        c, d = b + segments, a + segments
        lines += ["f %d %d %d" % (a + 1, b + 1, c + 1), "f %d %d %d" % (a + 1, c + 1, d + 1)]
open(sys.argv[1], "w").write("\n".join(lines) + "\n")
PY
for iterations in 0 default; do
  options=()
  [ "$iterations" = default ] || options=(--maximum-iterations "$iterations")
  if ! "$cli" pipeline "$work/assembly.obj" "${options[@]}" --output-dir "$work/$iterations" -q \
      >"$work/$iterations.out" 2>&1; then
    fail "pipeline ($iterations iterations): $(head -c 300 "$work/$iterations.out")"
    continue
  fi
  /usr/bin/python3 - "$work/$iterations/metrics.json" "$iterations" <<'PY' || fail "pipeline ($iterations iterations): see above"
import json, sys
m, iterations = json.load(open(sys.argv[1])), sys.argv[2]
print("%s iterations: %d pieces, seam length %.3f, mean |log σ| %.3g, max %.3g" % (
    iterations, m["pieces"], m["seam_length"], m["mean_abs_log_conformal_factor"],
    m["max_abs_log_conformal_factor"]))
assert m["flipped_triangles"] == 0 and m["overlapping_pieces"] == 0, m
if iterations == "0":
    # The cut: the crease circle (32 edges) and one slit from it to each open end (6 + 5 edges).
    assert m["stages"]["cut"]["pieces"] == 2, m
    # Flatten joins the two pieces along one crease edge.
    assert m["pieces"] == 1 and m["seam_edges"] == 32 + 6 + 5 - 1, m
    # 1e-6: VTK 9.1's OBJ reader reads the points in single precision (9.2's: 1e-15).
    assert m["mean_abs_log_conformal_factor"] < 1e-6 and m["max_abs_log_conformal_factor"] < 1e-6, m
    assert m["max_distance_sym_pct"] == 0.0, m
else:
    assert m["mean_abs_log_conformal_factor"] <= 0.002, m
PY
done
[ "$failures" -eq 0 ] || { echo "$failures failure(s)"; exit 1; }
echo "already-developable input: passed"
