#!/usr/bin/env bash
# Tests of `developability metrics` and `developability pipeline`: usage errors (exit 2), bad input
# (exit 1), every metric documented in --help; the metrics against closed forms (a cube, squares
# at a known distance), against the independent Python implementation Examples/flow_metrics.py
# (1e-9), Σλ against the flow's TotalEnergy, a mesh at distance 0 from itself, the pieces and seam
# length of a cut mesh against Seam Cut's field data, a flattened mesh merged back to the flowed
# one; the pipeline writes every file, its metrics.json parses (python3's json) with the keys of
# the documented metrics and per-stage seconds, equals `metrics flat.vtp INPUT`, and flat.vtp has no flipped
# triangle (checked on its texture coordinates). Real meshes from ../shared/data when present.
# usage: TestMetricsPipeline.sh DEVELOPABILITY_EXECUTABLE SOURCE_DIR WORK_DIR
set -u
cli="$1"
source_dir="$2"
work="$3"
mkdir -p "$work"
py=/usr/bin/python3
# shellcheck source=TestHelpers.sh
source "$(dirname "$0")/TestHelpers.sh"
# check DESCRIPTION PYTHON-ARGUMENTS... (the Python program on stdin): fails with its output.
check() {
  local description="$1"
  shift
  "$py" - "$@" >"$work/check" 2>&1 || fail "$description: $(cat "$work/check")"
}
cube="$source_dir/Data/cube.obj"
sphere="$source_dir/Data/bumpy_icosphere.obj"
metrics_keys="vertices triangles coincident_points_merged interior_vertices max_abs_angle_defect
  mean_abs_angle_defect median_abs_angle_defect flat_fraction energy_vertices covariance_energy
  min_angle_deg max_distance_pct mean_distance_pct max_distance_sym_pct reference_diagonal pieces
  seam_edges seam_length folds_inside_pieces tiny_pieces
  mean_abs_log_conformal_factor max_abs_log_conformal_factor max_quasi_conformal_distortion
  flipped_triangles overlapping_pieces"

# --- metrics: usage and bad input --------------------------------------------------------------
expect_status 0 "metrics --help" "$cli" metrics --help
for key in $metrics_keys --metrics-json; do
  grep -q -- "^  $key \|  $key  " "$work/stdout" || fail "metrics --help does not document $key"
done
expect_status 0 "--help" "$cli" --help
grep -q "^  metrics " "$work/stdout" || fail "--help does not list the metrics command"
grep -q "^  pipeline " "$work/stdout" || fail "--help does not list the pipeline command"
expect_status 2 "metrics without input" "$cli" metrics
grep -q "metrics needs an INPUT mesh" "$work/stderr" || fail "metrics without input: $(cat "$work/stderr")"
expect_status 2 "metrics with three meshes" "$cli" metrics "$cube" "$cube" "$cube"
expect_status 2 "metrics unknown option" "$cli" metrics "$cube" --bogus
grep -q "unknown option '--bogus' for metrics" "$work/stderr" || fail "metrics: unknown option not named"
expect_status 2 "metrics --metrics-json without value" "$cli" metrics "$cube" --metrics-json
expect_status 2 "metrics -o" "$cli" metrics "$cube" -o "$work/x.vtp"
expect_status 1 "metrics missing input" "$cli" metrics "$work/does-not-exist.obj"
grep -q "cannot open input file" "$work/stderr" || fail "metrics: missing input not reported"
expect_status 1 "metrics missing reference" "$cli" metrics "$cube" "$work/does-not-exist.obj"
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nf 1 2 3\nf 2 1 4\nf 1 2 5\n' >"$work/fin.obj"
expect_status 1 "metrics non-manifold" "$cli" metrics "$work/fin.obj"
grep -q "1 non-manifold edge" "$work/stderr" || fail "metrics: non-manifold edge not reported: $(cat "$work/stderr")"
expect_status 1 "metrics unwritable json" "$cli" metrics "$cube" --metrics-json "$work/no-such-dir/m.json"
expect_status 0 "metrics quiet" "$cli" metrics "$cube" -q --metrics-json "$work/cube-quiet.json"
[ ! -s "$work/stdout" ] || fail "metrics -q printed: $(cat "$work/stdout")"

# --- metrics: closed forms -----------------------------------------------------------------------
# The cube [-1, 1]^3: Ω = π/2 at the 8 corners, 0 at the other 90 vertices (Gauss–Bonnet: 4π);
# at a corner A_i = (π/2) I, so λ_i = π/2 where the corner has a term (at least 4 faces).
expect_status 0 "metrics of the cube" "$cli" metrics "$cube" --metrics-json "$work/cube.json"
grep -q "covariance_energy" "$work/stdout" || fail "metrics table lacks covariance_energy: $(cat "$work/stdout")"
cat "$work/stdout"
check "cube metrics" "$work/cube.json" <<'PY'
import json, math, sys
m = json.load(open(sys.argv[1]))
assert m["vertices"] == 98 and m["triangles"] == 192 and m["interior_vertices"] == 98, m
assert m["coincident_points_merged"] == 0, m
assert abs(m["max_abs_angle_defect"] - math.pi / 2) < 1e-12, m
assert abs(m["mean_abs_angle_defect"] - 4 * math.pi / 98) < 1e-12, m
assert abs(m["median_abs_angle_defect"]) < 1e-12, m
assert m["flat_fraction"] == 90 / 98, m
corners_with_term = m["energy_vertices"] - 90
assert 0 <= corners_with_term <= 8, m
assert abs(m["covariance_energy"] - corners_with_term * math.pi / 2) < 1e-9, m
assert abs(m["min_angle_deg"] - 45) < 1e-9, m
for key in ("max_distance_pct", "pieces", "seam_length", "flipped_triangles"):
    assert key not in m, "%s reported without reference / cut / flattening" % key
PY
# Two unit squares 0.1 apart (z = 0 and z = 0.1) and a point 1 beside the square: the distances
# are 0.1 and sqrt(1 + 0.1^2) (percent of the reference's diagonal sqrt 2).
printf 'v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\n' >"$work/square.obj"
printf 'v 0 0 0.1\nv 1 0 0.1\nv 1 1 0.1\nv 0 1 0.1\nv 2 0.5 0.1\nf 1 2 3\nf 1 3 4\nf 2 5 3\n' >"$work/lifted.obj"
expect_status 0 "metrics against a lifted square" "$cli" metrics "$work/lifted.obj" "$work/square.obj" --metrics-json "$work/lifted.json"
check "distance to a square" "$work/lifted.json" <<'PY'
import json, math, sys
m = json.load(open(sys.argv[1]))
d = [0.1] * 4 + [math.hypot(1.0, 0.1)]
# 1e-6 (percent) and 1e-7: VTK 9.1's OBJ reader reads single precision (0.1 -> 0.10000000149).
assert abs(m["max_distance_pct"] - 100 * max(d) / math.sqrt(2)) < 1e-6, m
assert abs(m["mean_distance_pct"] - 100 * sum(d) / len(d) / math.sqrt(2)) < 1e-6, m
assert abs(m["reference_diagonal"] - math.sqrt(2)) < 1e-7, m
assert m["interior_vertices"] == 0 and m["flat_fraction"] == 1.0 and m["max_abs_angle_defect"] == 0.0, m
assert m["energy_vertices"] == 0 and m["covariance_energy"] == 0.0, m
assert abs(m["max_distance_sym_pct"] - m["max_distance_pct"]) < 1e-6, m  # the square is inside
PY
# The other way round: the square's points lie 0.1 from the lifted mesh, but the lifted mesh's
# far point (2, 0.5, 0.1) lies hypot(1, 0.1) from the square; only the symmetric distance sees it.
expect_status 0 "metrics of a square against the lifted mesh" "$cli" metrics "$work/square.obj" "$work/lifted.obj" --metrics-json "$work/square.json"
check "symmetric distance" "$work/square.json" <<'PY'
import json, math, sys
m = json.load(open(sys.argv[1]))
assert abs(m["max_distance_pct"] - 100 * 0.1 / math.sqrt(5)) < 1e-6, m
assert abs(m["mean_distance_pct"] - 100 * 0.1 / math.sqrt(5)) < 1e-6, m
assert abs(m["max_distance_sym_pct"] - 100 * math.hypot(1.0, 0.1) / math.sqrt(5)) < 1e-6, m
PY
# A sheet folded by 170° along x = 0.5 (n = 4: four edges on the fold line): developable, so the
# Punctures cut leaves it one piece, and the four fold edges inside it are folds
# (N·N = cos 170° < −0.9); the default (Seams) cut cuts along them: two pieces, no fold inside.
"$py" - "$work/folded.obj" <<'PY'
import math, sys
n, angle = 4, math.radians(170)
lines = []
for j in range(n + 1):
    for i in range(n + 1):
        x, y = i / n, j / n
        if x > 0.5:
            d = x - 0.5
            lines.append("v %.17g %.17g %.17g" % (0.5 + d * math.cos(angle), y, d * math.sin(angle)))
        else:
            lines.append("v %.17g %.17g 0" % (x, y))
for j in range(n):
    for i in range(n):
        a = j * (n + 1) + i + 1
        b, c, d = a + 1, a + n + 2, a + n + 1
        lines += ["f %d %d %d" % (a, b, c), "f %d %d %d" % (a, c, d)]
open(sys.argv[1], "w").write("\n".join(lines) + "\n")
PY
expect_status 0 "cut the folded sheet" "$cli" cut "$work/folded.obj" --cut-mode Punctures -o "$work/folded-cut.vtp"
expect_status 0 "metrics of the folded sheet" "$cli" metrics "$work/folded-cut.vtp" --metrics-json "$work/folded.json"
check "folds inside pieces" "$work/folded.json" <<'PY'
import json, sys
m = json.load(open(sys.argv[1]))
assert m["pieces"] == 1 and m["seam_edges"] == 0, m
assert m["folds_inside_pieces"] == 4 and m["tiny_pieces"] == 0, m
PY
expect_status 0 "cut the folded sheet along its fold" "$cli" cut "$work/folded.obj" -o "$work/folded-seams.vtp"
expect_status 0 "metrics of the folded sheet cut along its fold" "$cli" metrics "$work/folded-seams.vtp" --metrics-json "$work/folded-seams.json"
check "a fold is cut" "$work/folded-seams.json" <<'PY'
import json, sys
m = json.load(open(sys.argv[1]))
assert m["pieces"] == 2 and m["seam_edges"] == 4, m
assert m["folds_inside_pieces"] == 0 and m["tiny_pieces"] == 0, m
PY

# --- metrics against Examples/flow_metrics.py and the flow's TotalEnergy -------------------------
# compare_with_flow_metrics NAME MESH FLOW_OPTIONS...: flow MESH, then both implementations on it.
compare_with_flow_metrics() {
  local name="$1" mesh="$2"
  shift 2
  expect_status 0 "flow $name" "$cli" flow "$mesh" -o "$work/$name-flow.vtp" "$@"
  expect_status 0 "metrics $name" "$cli" metrics "$work/$name-flow.vtp" "$mesh" --metrics-json "$work/$name.json"
  echo "metrics of $name after flow $*:"
  cat "$work/stdout"
  "$py" "$source_dir/Examples/flow_metrics.py" "$mesh" "$work/$name-flow.vtp" >"$work/$name-python.json" 2>"$work/stderr" ||
    fail "flow_metrics.py on $name: $(head -c 300 "$work/stderr")"
  check "$name: metrics against flow_metrics.py and TotalEnergy" "$work/$name.json" "$work/$name-python.json" "$work/$name-flow.vtp" <<'PY'
import json, sys
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
ours, python = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
shared = sorted(set(ours) & set(python))
assert len(shared) == 9, shared
for key in shared:
    assert abs(ours[key] - python[key]) <= 1e-9, "%s: metrics %r, flow_metrics.py %r" % (key, ours[key], python[key])
reader = vtkXMLPolyDataReader()
reader.SetFileName(sys.argv[3])
reader.Update()
total = reader.GetOutput().GetFieldData().GetArray("TotalEnergy").GetValue(0)
assert abs(ours["covariance_energy"] - total) <= 1e-12 * abs(total), (ours["covariance_energy"], total)
print("%s agree on %s; covariance_energy = TotalEnergy = %.17g" % (sys.argv[1], shared, total))
PY
}
compare_with_flow_metrics sphere "$sphere"
compare_with_flow_metrics sphere-raw "$sphere" --maximum-iterations 0
expect_status 0 "metrics of a mesh against itself" "$cli" metrics "$sphere" "$sphere" --metrics-json "$work/self.json"
check "distance of a mesh to itself" "$work/self.json" <<'PY'
import json, sys
m = json.load(open(sys.argv[1]))
assert m["max_distance_pct"] <= 1e-12 and m["mean_distance_pct"] <= 1e-12, m
PY
real_data="$source_dir/../shared/data"
if [ -f "$real_data/bunny.obj" ] && [ -f "$real_data/hand_lowres.obj" ]; then
  compare_with_flow_metrics bunny "$real_data/bunny.obj" --subdivision-levels 0
  compare_with_flow_metrics hand "$real_data/hand_lowres.obj" --subdivision-levels 0 --maximum-iterations 50
  expect_status 0 "metrics of the bunny against itself" "$cli" metrics "$real_data/bunny.obj" "$real_data/bunny.obj" --metrics-json "$work/bunny-self.json"
  check "distance of the bunny to itself" "$work/bunny-self.json" <<'PY'
import json, sys
m = json.load(open(sys.argv[1]))
assert m["max_distance_pct"] <= 1e-12 and m["mean_distance_pct"] <= 1e-12, m
PY
else
  echo "skipped the real-mesh checks: $real_data/bunny.obj or hand_lowres.obj not present"
fi

# --- metrics of a cut mesh: pieces, seam edges and length as Seam Cut reports them --------------
expect_status 0 "cut the torus" "$cli" cut "$source_dir/Data/torus.obj" --cut-mode Punctures -o "$work/torus-cut.vtp"
cut_edges=$(sed -n 's/^cut: .*(\([0-9]*\) cut edges).*/\1/p' "$work/stdout")
expect_status 0 "metrics of the cut torus" "$cli" metrics "$work/torus-cut.vtp" "$source_dir/Data/torus.obj" --metrics-json "$work/torus-cut.json"
expect_status 0 "metrics of the torus" "$cli" metrics "$source_dir/Data/torus.obj" --metrics-json "$work/torus.json"
check "cut torus: pieces and seams" "$work/torus-cut.json" "$work/torus.json" "$work/torus-cut.vtp" "${cut_edges:--1}" <<'PY'
import json, sys
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
cut, whole = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
reader = vtkXMLPolyDataReader()
reader.SetFileName(sys.argv[3])
reader.Update()
field = reader.GetOutput().GetFieldData()
assert cut["pieces"] == field.GetArray("NumberOfPieces").GetValue(0) == 1, cut
assert cut["seam_edges"] == int(sys.argv[4]), (cut["seam_edges"], sys.argv[4])
seam_length = field.GetArray("SeamLength").GetValue(0)
assert abs(cut["seam_length"] - seam_length) <= 1e-12 * seam_length, (cut["seam_length"], seam_length)
assert cut["coincident_points_merged"] == cut["vertices"] - whole["vertices"] > 0, (cut, whole)
# Merged, the cut torus is the torus: same angle defects and Σλ, distance 0 to it.
for key in ("interior_vertices", "max_abs_angle_defect", "median_abs_angle_defect", "flat_fraction", "energy_vertices"):
    assert cut[key] == whole[key], (key, cut[key], whole[key])
for key in ("mean_abs_angle_defect", "covariance_energy"):
    assert abs(cut[key] - whole[key]) <= 1e-12 * abs(whole[key]), (key, cut[key], whole[key])
assert cut["max_distance_pct"] <= 1e-12, cut
PY

# --- pipeline: usage -----------------------------------------------------------------------------
expect_status 0 "pipeline --help" "$cli" pipeline --help
for option in --output-dir metrics.json seams.vtp layout.vtp pattern.svg pattern.dxf rulings.vtp --units --scale --size '"stages"' '"seconds"'; do
  grep -q -- "$option" "$work/stdout" || fail "--help does not document pipeline's $option"
done
expect_status 2 "pipeline without input" "$cli" pipeline --output-dir "$work/p"
expect_status 2 "pipeline without --output-dir" "$cli" pipeline "$sphere"
grep -q "pipeline needs --output-dir DIR" "$work/stderr" || fail "pipeline without --output-dir: $(cat "$work/stderr")"
expect_status 2 "pipeline --output-dir without value" "$cli" pipeline "$sphere" --output-dir
expect_status 2 "pipeline -o" "$cli" pipeline "$sphere" --output-dir "$work/p" -o "$work/p.vtp"
expect_status 2 "pipeline unknown option" "$cli" pipeline "$sphere" --output-dir "$work/p" --bogus
grep -q "unknown option '--bogus' for pipeline" "$work/stderr" || fail "pipeline: unknown option not named"
expect_status 2 "pipeline bad iteration count" "$cli" pipeline "$sphere" --output-dir "$work/p" --maximum-iterations -3
expect_status 2 "pipeline unavailable energy" "$cli" pipeline "$sphere" --output-dir "$work/p" --energy-type Nonsense
expect_status 1 "pipeline missing input" "$cli" pipeline "$work/does-not-exist.obj" --output-dir "$work/p"
expect_status 1 "pipeline non-manifold" "$cli" pipeline "$work/fin.obj" --output-dir "$work/p" -q
grep -q "1 non-manifold edge" "$work/stderr" || fail "pipeline: non-manifold edge not reported: $(cat "$work/stderr")"
: >"$work/not-a-directory"
expect_status 1 "pipeline output dir is a file" "$cli" pipeline "$sphere" --output-dir "$work/not-a-directory" -q

# --- pipeline on the demo mesh (default options) -------------------------------------------------
out="$work/pipeline"
rm -rf "$out"
expect_status 0 "pipeline" "$cli" pipeline "$sphere" --output-dir "$out"
cat "$work/stdout"
for file in flow.vtp cut.vtp seams.vtp flat.vtp layout.vtp pattern.svg pattern.dxf rulings.vtp metrics.json; do
  [ -s "$out/$file" ] || fail "pipeline did not write $file"
done
for stage in "flow: [0-9]* vertices, [0-9]* triangles" "cut: " "flatten: " "cutting pattern: .* glue tabs .* score lines, wrote $out/pattern.svg and $out/pattern.dxf" "rulings: [0-9]* lines, median deviation from the chord .* % of the length, .* s, wrote $out/rulings.vtp" "pipeline: .* s in total, wrote $out/metrics.json"; do
  grep -q "^$stage" "$work/stdout" || fail "pipeline printed no '$stage' line"
done
grep -q "^  .*  covariance_energy$" "$work/stdout" || fail "pipeline printed no metrics table"
expect_status 0 "metrics of the pipeline's flat.vtp" "$cli" metrics "$out/flat.vtp" "$sphere" --metrics-json "$work/flat.json"
expect_status 0 "metrics of the pipeline's flow.vtp" "$cli" metrics "$out/flow.vtp" "$sphere" --metrics-json "$work/flow.json"
check "pipeline metrics.json" "$out/metrics.json" "$work/flat.json" "$work/flow.json" "$out" "$sphere" <<'PY'
import json, sys
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
m = json.load(open(sys.argv[1]))
flat, flow = json.load(open(sys.argv[2])), json.load(open(sys.argv[3]))
out, mesh = sys.argv[4], sys.argv[5]
spec = ["max_abs_angle_defect", "mean_abs_angle_defect", "median_abs_angle_defect", "flat_fraction",
        "covariance_energy", "max_distance_pct", "mean_distance_pct", "pieces", "seam_length",
        "mean_abs_log_conformal_factor", "max_abs_log_conformal_factor",
        "max_quasi_conformal_distortion", "flipped_triangles", "overlapping_pieces", "seconds"]
missing = [k for k in spec if k not in m]
assert not missing, "metrics.json lacks %s" % missing
assert m["input"] == mesh and m["output_dir"] == out and m["energy"] == "Covariance", m
for stage in ("flow", "cut", "flatten", "pattern", "metrics"):
    assert m["stages"][stage]["seconds"] >= 0, (stage, m["stages"])
assert m["seconds"] >= sum(s["seconds"] for s in m["stages"].values()), m
assert m["flipped_triangles"] == 0 and m["overlapping_pieces"] == 0, m
assert m["stages"]["pattern"]["outlines"] == m["pieces"] and m["stages"]["pattern"]["glue_tabs"] > 0, m["stages"]
assert m["max_distance_sym_pct"] >= m["max_distance_pct"], m
# Folds inside pieces and tiny pieces, computed here from flat.vtp on their own.
import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
flat_reader = vtkXMLPolyDataReader()
flat_reader.SetFileName(out + "/flat.vtp")
flat_reader.Update()
design = flat_reader.GetOutput()
P = vtk_to_numpy(design.GetPoints().GetData()).astype(float)
T = vtk_to_numpy(design.GetPolys().GetConnectivityArray()).reshape(-1, 3)
patch = vtk_to_numpy(design.GetCellData().GetArray("PatchId"))
cross = np.cross(P[T[:, 1]] - P[T[:, 0]], P[T[:, 2]] - P[T[:, 0]])
area = 0.5 * np.linalg.norm(cross, axis=1)
normal = cross / np.linalg.norm(cross, axis=1)[:, None]
sides = {}
for f, t in enumerate(T):
    for c in range(3):
        sides.setdefault(tuple(sorted((t[c], t[(c + 1) % 3]))), []).append(f)
folds = sum(1 for fs in sides.values() if len(fs) == 2 and normal[fs[0]] @ normal[fs[1]] < -0.9)
piece_area = np.bincount(patch, weights=area)
tiny = int(np.sum(piece_area[piece_area > 0] < 0.01 * piece_area.max()))
assert m["folds_inside_pieces"] == folds and m["tiny_pieces"] == tiny, (m["folds_inside_pieces"], folds, m["tiny_pieces"], tiny)
# metrics.json holds the metrics of the written flat.vtp against INPUT.
for key, value in flat.items():
    if key not in ("input", "reference"):
        assert m[key] == value, (key, m[key], value)
# flat.vtp merged back is the flowed mesh.
reader = vtkXMLPolyDataReader()
reader.SetFileName(out + "/flow.vtp")
reader.Update()
total = reader.GetOutput().GetFieldData().GetArray("TotalEnergy").GetValue(0)
assert m["stages"]["flow"]["final_energy"] == total, (m["stages"]["flow"], total)
assert abs(m["covariance_energy"] - total) <= 1e-9 * total, (m["covariance_energy"], total)
assert m["interior_vertices"] == flow["vertices"] == m["stages"]["flow"]["vertices"], (m, flow)
for key in ("max_abs_angle_defect", "flat_fraction", "max_distance_pct", "min_angle_deg"):
    assert abs(m[key] - flow[key]) <= 1e-12, (key, m[key], flow[key])
assert m["pieces"] == m["stages"]["flatten"]["pieces"] >= m["stages"]["cut"]["pieces"] >= 1, m
assert m["seam_length"] >= m["stages"]["cut"]["seam_length"] * (1 - 1e-12) or m["stages"]["flatten"]["glued_crack_edges"] > 0, m
print("metrics.json: %d pieces, flat share %.3f, seconds %.3f" % (m["pieces"], m["flat_fraction"], m["seconds"]))
PY
cat "$work/check"
check "pipeline files" "$out" <<'PY'
import json, sys
import xml.etree.ElementTree as E
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
out = sys.argv[1]

def read(name):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(out + "/" + name)
    reader.Update()
    data = reader.GetOutput()
    assert data.GetNumberOfPoints() > 0, name
    return data

flow, cut, seams, flat, layout = (read(n) for n in ("flow.vtp", "cut.vtp", "seams.vtp", "flat.vtp", "layout.vtp"))
assert flow.GetPointData().GetArray("GaussianCurvature"), "flow.vtp lacks GaussianCurvature"
assert cut.GetCellData().GetArray("PatchId"), "cut.vtp lacks PatchId"
assert seams.GetNumberOfLines() > 0, "seams.vtp has no polylines"
assert layout.GetPointData().GetArray("LogConformalFactor"), "layout.vtp lacks LogConformalFactor"
assert max(abs(layout.GetPoint(p)[2]) for p in range(layout.GetNumberOfPoints())) == 0.0, "layout not flat"
# No flipped triangle: every triangle keeps its orientation in the texture coordinates.
uv = flat.GetPointData().GetTCoords()
assert uv is not None and uv.GetName() == "Texture Coordinates", "flat.vtp lacks its texture coordinates"
assert flat.GetFieldData().GetArray("FlippedTriangles").GetValue(0) == 0
ids = flat.GetPolys().GetConnectivityArray()
flipped = 0
for t in range(flat.GetNumberOfPolys()):
    a, b, c = (uv.GetTuple2(ids.GetValue(3 * t + k)) for k in range(3))
    if (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]) <= 0.0:
        flipped += 1
assert flipped == 0, "%d of %d triangles flipped in flat.vtp" % (flipped, flat.GetNumberOfPolys())
# The cutting pattern has the outlines, glue tabs and score lines metrics.json counts.
root = E.parse(out + "/pattern.svg").getroot()
classes = [p.get("class") for p in root.iter("{http://www.w3.org/2000/svg}path")]
pattern = json.load(open(out + "/metrics.json"))["stages"]["pattern"]
assert pattern["label_overlaps"] == 0, pattern
for name, key in (("outline", "outlines"), ("glue-tab", "glue_tabs"), ("score-line", "score_lines")):
    assert classes.count(name) == pattern[key], "pattern.svg: %d %s paths, metrics.json %s %d" % (
        classes.count(name), name, key, pattern[key])
# The score lines are the lines of rulings.vtp (traced on flat.vtp) mapped into the layout: line by
# line the same piece, and the same length up to the drawing's scale (the pieces are near-isometric).
reader = vtkXMLPolyDataReader()
reader.SetFileName(out + "/rulings.vtp")
reader.Update()
rulings = reader.GetOutput()
scores = [p for p in root.iter("{http://www.w3.org/2000/svg}path") if p.get("class") == "score-line"]
assert len(scores) == rulings.GetNumberOfLines() > 0, (len(scores), rulings.GetNumberOfLines())
ids = rulings.GetLines()
ids.InitTraversal()
from vtkmodules.vtkCommonCore import vtkIdList
line_ids = vtkIdList()
ratios = []
for k, score in enumerate(scores):
    ids.GetNextCell(line_ids)
    assert score.get("id").startswith("P%d-" % rulings.GetCellData().GetArray("PatchId").GetValue(k)), score.get("id")
    points = [tuple(map(float, c.split(","))) for c in score.get("d").replace("M", " ").replace("L", " ").split()]
    drawn = sum(((b[0] - a[0]) ** 2 + (b[1] - a[1]) ** 2) ** 0.5 for a, b in zip(points, points[1:]))
    traced = rulings.GetCellData().GetArray("Length").GetValue(k)
    ratios.append(drawn / traced)
ratios.sort()
scale = ratios[len(ratios) // 2]
assert all(abs(r / scale - 1.0) <= 0.03 for r in ratios), (ratios[0] / scale, ratios[-1] / scale)
print("pattern.svg: %d score lines, the lines of rulings.vtp at %.4g drawing units per unit (within %.2g %%)" % (
    len(scores), scale, 100 * max(abs(r / scale - 1.0) for r in ratios)))
PY
"$py" "$source_dir/Testing/CLI/check_pattern_labels.py" "$out/pattern.svg" >"$work/label-check" 2>&1 ||
  fail "pipeline pattern.svg labels: $(cat "$work/label-check")"
cat "$work/label-check"
# The pattern's size options reach both pattern files.
rm -rf "$work/pipeline-inch"
expect_status 0 "pipeline --units in --size 8" "$cli" pipeline "$sphere" --output-dir "$work/pipeline-inch" \
  --subdivision-levels 0 --maximum-iterations 20 --units in --size 8
grep -q "^cutting pattern: 8 x [0-9.e+-]* in\|^cutting pattern: [0-9.e+-]* x 8 in" "$work/stdout" ||
  fail "pipeline --units in --size 8: the longest side is not 8 in: $(cat "$work/stdout")"
grep -q 'width="[0-9.e+-]*in"' "$work/pipeline-inch/pattern.svg" || fail "pipeline --units in: pattern.svg not in inches"
[ "$(grep -A2 '^\$INSUNITS$' "$work/pipeline-inch/pattern.dxf" | tail -n 1)" = 1 ] ||
  fail "pipeline --units in: pattern.dxf's \$INSUNITS is not 1 (inches)"
# Flow options reach the flow; -q prints nothing.
rm -rf "$work/pipeline-coarse"
expect_status 0 "pipeline with flow options" "$cli" pipeline "$sphere" --output-dir "$work/pipeline-coarse" \
  --subdivision-levels 0 --maximum-iterations 20 --energy-type IntrinsicCovariance -q
[ ! -s "$work/stdout" ] || fail "pipeline -q printed: $(cat "$work/stdout")"
check "pipeline with flow options" "$work/pipeline-coarse/metrics.json" <<'PY'
import json, sys
m = json.load(open(sys.argv[1]))
flow = m["stages"]["flow"]
assert m["energy"] == "IntrinsicCovariance", m["energy"]
assert flow["vertices"] == 642 and 0 < flow["iterations"] <= 20, flow
assert flow["final_energy"] < flow["initial_energy"], flow
PY

if [ "$failures" -gt 0 ]; then
  echo "$failures failure(s)"
  exit 1
fi
echo "TestMetricsPipeline: all checks passed"
