#!/usr/bin/env bash
# Tests of the `developability` command line: usage errors, bad input, output formats, the flow
# on a generated mesh and (when ../shared/data is present) on a real mesh, cut, and flatten with its
# SVG cutting pattern.
# usage: TestCommandLine.sh DEVELOPABILITY_EXECUTABLE SOURCE_DIR WORK_DIR
set -u
cli="$1"
source_dir="$2"
work="$3"
mkdir -p "$work"
# shellcheck source=TestHelpers.sh
source "$(dirname "$0")/TestHelpers.sh"
energy_drop_percent() { # prints the relative change (percent) from the summary line of stdout
  sed -n 's/.*energy [A-Za-z]*: \([^ ]*\) -> \([^ ]*\) .*/\1 \2/p' "$work/stdout" |
    awk '{ if ($1 > 0) printf "%.3f", 100 * ($1 - $2) / $1; else print "nan" }'
}

# OpenMP's threads wait passively unless the user chose a policy (the program restarts itself once
# with OMP_WAIT_POLICY=PASSIVE; GCC's runtime then spins 0 times, and shows it with
# OMP_DISPLAY_ENV=verbose).
env -u OMP_WAIT_POLICY -u GOMP_SPINCOUNT OMP_DISPLAY_ENV=verbose "$cli" --help >"$work/stdout" 2>"$work/stderr"
grep -q "GOMP_SPINCOUNT = '0'" "$work/stderr" || fail "the threads do not wait passively by default"
env -u GOMP_SPINCOUNT OMP_WAIT_POLICY=active OMP_DISPLAY_ENV=verbose "$cli" --help >"$work/stdout" 2>"$work/stderr"
! grep -q "GOMP_SPINCOUNT = '0'" "$work/stderr" || fail "OMP_WAIT_POLICY=active was not respected"

# Usage.
expect_status 0 "--help" "$cli" --help
grep -q -- "--maximum-iterations" "$work/stdout" || fail "--help does not document --maximum-iterations"
grep -q -- "--gradient-tolerance" "$work/stdout" || fail "--help does not document --gradient-tolerance"
full_help_lines=$(wc -l <"$work/stdout")
# CMD --help: that command's usage, the shared options and its own, not the others'.
for command in flow subdivide cut flatten pipeline metrics; do
  expect_status 0 "$command --help" "$cli" "$command" --help
  head -n 1 "$work/stdout" | grep -q "^usage: developability $command " ||
    fail "$command --help does not start with its usage: $(head -n 1 "$work/stdout")"
  lines=$(wc -l <"$work/stdout")
  [ "$lines" -lt "$full_help_lines" ] || fail "$command --help prints $lines lines, as many as --help ($full_help_lines)"
  for other in flow subdivide cut flatten pipeline metrics; do
    [ "$other" = "$command" ] && continue
    ! grep -q "^Options of \`$other\`" "$work/stdout" || fail "$command --help prints the options of $other"
  done
done
expect_status 0 "flow --help" "$cli" flow --help
grep -q -- "--maximum-iterations" "$work/stdout" || fail "flow --help does not document --maximum-iterations"
! grep -q -- "--piece-margin" "$work/stdout" || fail "flow --help documents flatten's --piece-margin"
expect_status 2 "no arguments" "$cli"
expect_status 2 "unknown command" "$cli" frobnicate x.obj
grep -q "unknown command 'frobnicate'" "$work/stderr" || fail "unknown command not named"
expect_status 2 "unknown option" "$cli" flow "$source_dir/Data/cube.obj" --bogus
expect_status 2 "bad iteration count" "$cli" flow "$source_dir/Data/cube.obj" --maximum-iterations -3
expect_status 2 "unavailable energy" "$cli" flow "$source_dir/Data/cube.obj" --energy-type Nonsense
expect_status 2 "unsupported output format" "$cli" flow "$source_dir/Data/cube.obj" -o "$work/out.xyz"

# Bad input.
expect_status 1 "missing input" "$cli" flow "$work/does-not-exist.obj"
grep -q "cannot open input file" "$work/stderr" || fail "missing input not reported"
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nf 1 2 3\nf 2 1 4\nf 1 2 5\n' >"$work/fin.obj"
expect_status 1 "non-manifold input" "$cli" flow "$work/fin.obj" -q
grep -q "1 non-manifold edge" "$work/stderr" || fail "non-manifold edge not reported: $(cat "$work/stderr")"
# One message, not preceded by VTK's dump of the failed pipeline request.
[ "$(wc -l <"$work/stderr")" -eq 1 ] && ! grep -q "returned failure" "$work/stderr" ||
  fail "a failed filter should print only its own message: $(cat "$work/stderr")"
printf 'not a mesh\n' >"$work/garbage.ply"
expect_status 1 "unreadable input" "$cli" flow "$work/garbage.ply" -q

# Coincident points split by the reader are merged (square with a duplicated corner).
printf 'v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 1 5 4\n' >"$work/split.obj"
expect_status 0 "split square" "$cli" flow "$work/split.obj" --maximum-iterations 0
grep -q "flow: 4 vertices, 2 triangles" "$work/stdout" || fail "split points were not merged: $(cat "$work/stdout")"
expect_status 1 "split square without merging" "$cli" flow "$work/split.obj" --no-merge-coincident-points -q
grep -q "non-manifold vertex" "$work/stderr" || fail "unmerged split square not reported"

# Flow on a generated mesh, every output format.
for extension in vtp obj ply; do
  rm -f "$work/sheet.$extension"
  expect_status 0 "flow -> .$extension" "$cli" flow "$source_dir/Data/noisy_developable_sheet.obj" \
    --maximum-iterations 30 -o "$work/sheet.$extension"
  [ -s "$work/sheet.$extension" ] || fail "flow did not write sheet.$extension"
done
drop=$(energy_drop_percent)
awk -v d="$drop" 'BEGIN { exit !(d > 50) }' || fail "30 iterations on the noisy sheet lowered the energy by only $drop %"
grep -q "DevelopabilityEnergy" "$work/sheet.vtp" || fail "sheet.vtp lacks DevelopabilityEnergy"
grep -q "EnergyHistory" "$work/sheet.vtp" || fail "sheet.vtp lacks EnergyHistory"
# What we write, we read back (all three formats; the default SubdivisionLevels 2 made 625 vertices 9409).
for extension in vtp obj ply; do
  expect_status 0 "read back .$extension" "$cli" flow "$work/sheet.$extension" --maximum-iterations 0
  grep -q "flow: 9409 vertices, 18432 triangles" "$work/stdout" || fail "sheet.$extension did not read back: $(cat "$work/stdout" "$work/stderr" | head -c 300)"
done

# Zero iterations: the points are the input points (up to the readers' precision: VTK 9.1's OBJ
# reader stores single-precision points).
expect_status 0 "evaluate only" "$cli" flow "$source_dir/Data/torus.obj" --maximum-iterations 0 -o "$work/torus.obj"
paste -d' ' <(grep '^v ' "$source_dir/Data/torus.obj") <(grep '^v ' "$work/torus.obj") |
  awk 'function abs(x) { return x < 0 ? -x : x }
       NF != 8 { bad = 1 }
       { for (c = 2; c <= 4; ++c) if (abs($c - $(c + 4)) > 1e-6 * (1 + abs($c))) bad = 1 }
       END { exit bad }' || fail "--maximum-iterations 0 moved points"
[ "$(grep -c '^v ' "$work/torus.obj")" -eq 512 ] || fail "--maximum-iterations 0 changed the point count"

# Every energy type: 30 iterations give byte-identical outputs with 1 and 2 threads, and lower it.
for energy in Covariance CovarianceMax Combinatorial CombinatorialMax IntrinsicCovariance IntrinsicMaxWidth; do
  for threads in 1 2; do
    OMP_NUM_THREADS=$threads "$cli" flow "$source_dir/Data/bumpy_icosphere.obj" --energy-type "$energy" \
      --maximum-iterations 30 -o "$work/threads-$energy-$threads.vtp" >"$work/stdout" 2>"$work/stderr" ||
      fail "flow --energy-type $energy with $threads threads: $(head -c 300 "$work/stderr")"
  done
  drop=$(energy_drop_percent)
  awk -v d="$drop" 'BEGIN { exit !(d > 0) }' || fail "30 iterations of $energy did not lower it ($drop %)"
  cmp -s "$work/threads-$energy-1.vtp" "$work/threads-$energy-2.vtp" ||
    fail "$energy: outputs with 1 and 2 threads differ"
done

# Subdivide: exact counts (cube 98 v., 192 f., 288 e. -> 386 v., 768 f.), then two levels.
expect_status 0 "subdivide" "$cli" subdivide "$source_dir/Data/cube.obj" -o "$work/cube1.vtp"
grep -q "subdivide: 386 vertices, 768 triangles, 1 levels" "$work/stdout" || fail "subdivide counts: $(cat "$work/stdout")"
expect_status 0 "subdivide twice" "$cli" subdivide "$source_dir/Data/cube.obj" --number-of-subdivisions 2
grep -q "subdivide: 1538 vertices, 3072 triangles, 2 levels" "$work/stdout" || fail "subdivide 2 counts: $(cat "$work/stdout")"
expect_status 2 "subdivide bad level" "$cli" subdivide "$source_dir/Data/cube.obj" --number-of-subdivisions 12
expect_status 1 "subdivide non-manifold" "$cli" subdivide "$work/fin.obj" -q
grep -q "1 non-manifold edge" "$work/stderr" || fail "subdivide: non-manifold edge not reported"

# Cut: both ports written (OUT.vtp and OUT.seams.vtp), summary, usage and input errors.
summary_field() { # summary_field WORD: the number before WORD in the `cut:` summary line of stdout
  sed -n "s/^cut: .* \([0-9][0-9]*\) $1.*/\1/p" "$work/stdout"
}
expect_status 0 "cut --help" "$cli" cut --help
for option in --energy-threshold --angle-defect-threshold --energy-type --length-weight --ruling-weight; do
  grep -q -- "$option" "$work/stdout" || fail "--help does not document cut's $option"
done
rm -f "$work/torus-cut.vtp" "$work/torus-cut.seams.vtp"
# Punctures mode: one cut graph, so the torus stays one piece (Seams, the default, may cut the
# patches between its seam curves apart; checked below).
expect_status 0 "cut torus" "$cli" cut "$source_dir/Data/torus.obj" --cut-mode Punctures -o "$work/torus-cut.vtp"
[ -s "$work/torus-cut.vtp" ] || fail "cut did not write torus-cut.vtp"
[ -s "$work/torus-cut.seams.vtp" ] || fail "cut did not write torus-cut.seams.vtp"
grep -q "^cut: [0-9]* vertices, 1024 triangles, [0-9]* punctures, 1 pieces, seam length [0-9.e+-]* ([0-9]* cut edges), .*, wrote $work/torus-cut.vtp and $work/torus-cut.seams.vtp" "$work/stdout" ||
  fail "cut summary on the torus: $(cat "$work/stdout")"
for name in PatchId vtkOriginalPointIds NumberOfPieces SeamLength; do
  grep -q "Name=\"$name\"" "$work/torus-cut.vtp" || fail "torus-cut.vtp lacks $name"
done
for name in Length vtkOriginalPointIds SeamLength; do
  grep -q "Name=\"$name\"" "$work/torus-cut.seams.vtp" || fail "torus-cut.seams.vtp lacks $name"
done
grep -q "<Lines" "$work/torus-cut.seams.vtp" || fail "torus-cut.seams.vtp has no polylines"
# Written files read back: the cut mesh keeps its triangles (and, split along the seams, more points).
expect_status 0 "cut torus, Seams mode" "$cli" cut "$source_dir/Data/torus.obj" -o "$work/torus-seams.vtp"
grep -q "^cut: [0-9]* vertices, 1024 triangles, 512 punctures, [0-9]* pieces" "$work/stdout" ||
  fail "cut summary on the torus in Seams mode: $(cat "$work/stdout")"
expect_status 2 "unknown cut mode" "$cli" cut "$source_dir/Data/torus.obj" --cut-mode Steiner
grep -q "unknown --cut-mode 'Steiner' (available: Seams, Punctures)" "$work/stderr" ||
  fail "unknown --cut-mode message: $(cat "$work/stderr")"
expect_status 0 "flow reads the cut back" "$cli" flow "$work/torus-cut.vtp" --maximum-iterations 0 --no-merge-coincident-points
grep -q "flow: [0-9]* vertices, 1024 triangles" "$work/stdout" || fail "torus-cut.vtp did not read back: $(cat "$work/stdout" "$work/stderr" | head -c 300)"
# .obj and .ply outputs: the seams still go to OUT.seams.vtp.
for extension in obj ply; do
  rm -f "$work/sphere-cut.$extension" "$work/sphere-cut.seams.vtp"
  expect_status 0 "cut -> .$extension" "$cli" cut "$source_dir/Data/bumpy_icosphere.obj" --energy-threshold 0.01 \
    --ruling-weight 2 --length-weight 0.5 --energy-type CovarianceMax -o "$work/sphere-cut.$extension"
  [ -s "$work/sphere-cut.$extension" ] || fail "cut did not write sphere-cut.$extension"
  [ -s "$work/sphere-cut.seams.vtp" ] || fail "cut -o sphere-cut.$extension did not write sphere-cut.seams.vtp"
done
grep -q "pieces" "$work/stdout" || fail "cut summary does not mention pieces: $(cat "$work/stdout")"
expect_status 0 "cut quiet" "$cli" cut "$source_dir/Data/cube.obj" -q
[ ! -s "$work/stdout" ] || fail "cut -q printed: $(cat "$work/stdout")"
expect_status 2 "cut unknown option" "$cli" cut "$source_dir/Data/cube.obj" --bogus
grep -q "unknown option '--bogus' for cut" "$work/stderr" || fail "cut: unknown option not named"
expect_status 2 "cut bad threshold" "$cli" cut "$source_dir/Data/cube.obj" --energy-threshold -1
expect_status 2 "cut missing threshold value" "$cli" cut "$source_dir/Data/cube.obj" --energy-threshold
expect_status 2 "cut unavailable energy" "$cli" cut "$source_dir/Data/cube.obj" --energy-type Nonsense
expect_status 2 "cut zero weights" "$cli" cut "$source_dir/Data/cube.obj" --length-weight 0 --ruling-weight 0
expect_status 2 "cut without input" "$cli" cut
expect_status 2 "cut unsupported output format" "$cli" cut "$source_dir/Data/cube.obj" -o "$work/cut.xyz"
expect_status 1 "cut missing input" "$cli" cut "$work/does-not-exist.obj"
grep -q "cannot open input file" "$work/stderr" || fail "cut: missing input not reported"
expect_status 1 "cut non-manifold" "$cli" cut "$work/fin.obj" -q
grep -q "1 non-manifold edge" "$work/stderr" || fail "cut: non-manifold edge not reported: $(cat "$work/stderr")"
expect_status 1 "cut split square without merging" "$cli" cut "$work/split.obj" --no-merge-coincident-points -q
expect_status 0 "cut split square" "$cli" cut "$work/split.obj"
grep -q "^cut: 4 vertices, 2 triangles, 0 punctures, 1 pieces, seam length 0 (0 cut edges)" "$work/stdout" ||
  fail "cut of the (merged) split square: $(cat "$work/stdout")"
# The chain flow -> cut: the cut takes the flow's DevelopabilityEnergy; the flow lowered the
# energy, so fewer vertices exceed the threshold than on the raw mesh.
expect_status 0 "cut raw icosphere" "$cli" cut "$source_dir/Data/bumpy_icosphere.obj"
raw_punctures=$(summary_field punctures)
expect_status 0 "flow before cut" "$cli" flow "$source_dir/Data/bumpy_icosphere.obj" --maximum-iterations 30 \
  --subdivision-levels 0 -o "$work/flowed.vtp"
rm -f "$work/flowed-cut.vtp" "$work/flowed-cut.seams.vtp"
expect_status 0 "cut after flow" "$cli" cut "$work/flowed.vtp" -o "$work/flowed-cut.vtp"
[ -s "$work/flowed-cut.vtp" ] && [ -s "$work/flowed-cut.seams.vtp" ] || fail "flow -> cut did not write both files"
flowed_punctures=$(summary_field punctures)
pieces=$(summary_field pieces)
cut_points=$(sed -n 's/^cut: \([0-9][0-9]*\) vertices.*/\1/p' "$work/stdout")
cut_edges=$(sed -n 's/^cut: .*(\([0-9]*\) cut edges).*/\1/p' "$work/stdout")
echo "flow -> cut on bumpy_icosphere: $(grep '^cut:' "$work/stdout") (raw mesh: $raw_punctures punctures)"
[ "${pieces:-0}" -ge 1 ] || fail "flow -> cut: no pieces: $(cat "$work/stdout")"
[ "${cut_edges:-0}" -ge 2 ] || fail "flow -> cut: the closed sphere was not cut: $(cat "$work/stdout")"
[ "${flowed_punctures:-999999}" -lt "${raw_punctures:-0}" ] ||
  fail "flow -> cut: $flowed_punctures punctures after the flow, not fewer than the raw mesh's $raw_punctures"

# Flatten: the cut mesh of the flow -> cut chain above (flowed-cut.vtp), both ports (OUT.vtp and
# OUT.layout.vtp), the SVG cutting pattern, usage and input errors.
py=/usr/bin/python3
expect_status 0 "flatten --help" "$cli" flatten --help
for option in --piece-margin --resolve-overlaps --no-resolve-overlaps --glue-cracks --no-glue-cracks --merge-pieces --no-merge-pieces --crack-tolerance --boundary-mode --svg --units --glue-tabs --tab-width --score-lines; do
  grep -q -- "$option" "$work/stdout" || fail "--help does not document flatten's $option"
done
grep -q "default 0.05" "$work/stdout" || fail "--help does not give the --piece-margin default"
grep -q "mm (default)" "$work/stdout" || fail "--help does not give the --units default"
grep -q "default 2 % of" "$work/stdout" || fail "--help does not give the --tab-width default"
rm -f "$work/flat.vtp" "$work/flat.layout.vtp" "$work/pattern.svg"
expect_status 0 "flatten the cut" "$cli" flatten "$work/flowed-cut.vtp" -o "$work/flat.vtp" --svg "$work/pattern.svg"
echo "flow -> cut -> flatten on bumpy_icosphere: $(grep '^flatten:' "$work/stdout")"
[ -s "$work/flat.vtp" ] || fail "flatten did not write flat.vtp"
[ -s "$work/flat.layout.vtp" ] || fail "flatten did not write flat.layout.vtp"
[ -s "$work/pattern.svg" ] || fail "flatten did not write pattern.svg"
number='[0-9.e+-]*'
grep -q "^flatten: [0-9]* vertices, 1280 triangles, [0-9]* pieces, flipped 0, mean |log σ| $number, max |log σ| $number, max QC $number, [0-9]* overlap splits, [0-9]* crack edges glued, 0 overlapping, [0-9]* distortion slits, [0-9]* merged, $number s, wrote $work/flat.vtp, $work/flat.layout.vtp and $work/pattern.svg$" "$work/stdout" ||
  fail "flatten summary: $(cat "$work/stdout")"
flat_pieces=$(sed -n 's/^flatten: .* \([0-9][0-9]*\) pieces.*/\1/p' "$work/stdout")
glued_default=$(sed -n 's/^flatten: .* \([0-9][0-9]*\) crack edges glued.*/\1/p' "$work/stdout")
splits=$(sed -n 's/^flatten: .* \([0-9][0-9]*\) overlap splits.*/\1/p' "$work/stdout")
merged=$(sed -n 's/^flatten: .* \([0-9][0-9]*\) merged.*/\1/p' "$work/stdout")
# Every overlap split cuts one disk into two, every merge joins two.
[ "${flat_pieces:-0}" -eq "$((${pieces:-0} + ${splits:-0} - ${merged:-0}))" ] ||
  fail "flatten found ${flat_pieces:-?} pieces after ${splits:-?} overlap splits and ${merged:-?} merges, the cut made ${pieces:-?}"
[ "${merged:-0}" -gt 0 ] || fail "flatten merged no pieces of the bumpy icosphere's cut"
mean_log=$(sed -n 's/^flatten: .*mean |log σ| \([^,]*\),.*/\1/p' "$work/stdout")
awk -v m="$mean_log" 'BEGIN { exit !(m < 0.1) }' || fail "flatten after the flow: mean |log σ| $mean_log is not small"
for file in flat.vtp flat.layout.vtp; do
  for name in "Texture Coordinates" LogConformalFactor QuasiConformalDistortion AreaDistortion PatchId \
    MeanAbsLogConformalFactor MaxAbsLogConformalFactor MaxQuasiConformalDistortion FlippedTriangles \
    NumberOfPieces OverlappingPieces OverlapSplits vtkOriginalPointIds; do
    grep -q "Name=\"$name\"" "$work/$file" || fail "$file lacks $name"
  done
done
# The SVG: valid XML in the SVG namespace, in mm at the default size (the pieces' longest side
# 300 mm, the scale the summary line reports), one outline and one label per piece, every seam
# label on exactly two sides.
pattern_size=$(sed -n 's/^cutting pattern: \([0-9.e+-]*\) x \([0-9.e+-]*\) mm (1 input unit = \([0-9.e+-]*\) mm).*/\1 \2 \3/p' "$work/stdout")
[ -n "$pattern_size" ] || fail "flatten --svg: no size in the pattern summary: $(cat "$work/stdout")"
"$py" - "$work/pattern.svg" "${flat_pieces:-0}" $pattern_size >"$work/svg-check" 2>&1 <<'PY' || fail "pattern.svg: $(cat "$work/svg-check")"
import collections, re, sys
import xml.etree.ElementTree as E
root = E.parse(sys.argv[1]).getroot()
pieces = int(sys.argv[2])
ns = "{http://www.w3.org/2000/svg}"
assert root.tag == ns + "svg", root.tag
width, height = root.get("width"), root.get("height")
assert re.fullmatch(r"[0-9.e+-]+mm", width) and re.fullmatch(r"[0-9.e+-]+mm", height), (width, height)
view = [float(v) for v in root.get("viewBox").split()]
pattern_width, pattern_height, scale = (float(v) for v in sys.argv[3:6])
assert abs(max(pattern_width, pattern_height) - 300) <= 0.05, (pattern_width, pattern_height)
# User units are millimetres: the viewBox has the numbers of the width and height.
assert abs(view[2] - float(width[:-2])) <= 1e-6 * view[2] and abs(view[3] - float(height[:-2])) <= 1e-6 * view[3], (view, width, height)
outlines = [p for p in root.iter(ns + "path") if p.get("class") == "outline"]
assert len(outlines) == pieces, "%d outlines for %d pieces" % (len(outlines), pieces)
for p in outlines:
    assert p.get("d").strip().endswith("Z"), "an outline is not closed"
labels = sorted(t.text for t in root.iter(ns + "text") if "piece-label" in t.get("class").split())
assert labels == sorted("P%d" % k for k in range(pieces)), labels
seams = collections.Counter(t.text for t in root.iter(ns + "text") if "seam-label" in t.get("class").split())
assert seams, "no seam labels on a cut mesh"
odd = [label for label, count in seams.items() if count != 2]
assert not odd, "seam labels not on exactly two sides: %r" % odd[:10]
print("pattern.svg: %d outlines, %d seam label pairs, %s x %s" % (len(outlines), len(seams), width, height))
PY
cat "$work/svg-check"
# Every label inside its piece, off the outline, off the other labels (checked on the SVG alone).
"$py" "$source_dir/Testing/CLI/check_pattern_labels.py" "$work/pattern.svg" >"$work/label-check" 2>&1 ||
  fail "pattern.svg labels: $(cat "$work/label-check")"
cat "$work/label-check"
if command -v rsvg-convert >/dev/null; then
  rsvg-convert --width 1200 --background-color white "$work/pattern.svg" -o "$work/pattern.png" 2>"$work/stderr" ||
    fail "rsvg-convert cannot render pattern.svg: $(cat "$work/stderr")"
  [ -s "$work/pattern.png" ] || fail "rsvg-convert wrote no pattern.png"
  ! grep -q "WARNING" "$work/stderr" || fail "rsvg-convert warns on pattern.svg: $(head -c 300 "$work/stderr")"
fi
# Without overlap splitting and piece merging the pieces are the cut's (the overlaps reported,
# with a warning).
expect_status 0 "flatten --no-resolve-overlaps" "$cli" flatten "$work/flowed-cut.vtp" --no-resolve-overlaps --no-merge-pieces
grep -q "^flatten: [0-9]* vertices, 1280 triangles, ${pieces:-x} pieces, flipped 0, .*, 0 overlap splits, [0-9]* crack edges glued, [0-9]* overlapping, [0-9]* distortion slits, 0 merged," "$work/stdout" ||
  fail "flatten --no-resolve-overlaps: $(cat "$work/stdout")"
overlapping=$(sed -n 's/^flatten: .* \([0-9][0-9]*\) overlapping.*/\1/p' "$work/stdout")
if [ "${overlapping:-0}" -gt 0 ]; then
  grep -q "warning: .*overlap.* itself in the layout (ResolveOverlaps is off)" "$work/stderr" ||
    fail "flatten --no-resolve-overlaps: no warning about $overlapping overlapping pieces: $(cat "$work/stderr")"
fi
[ "${splits:-0}" -eq 0 ] || [ "${overlapping:-0}" -gt 0 ] ||
  fail "flatten split pieces that --no-resolve-overlaps does not find overlapping"
# Crack gluing: off keeps every seam (the points of the cut); on, the glued points are gone
# (distortion slits and piece merging off: they add and remove points of their own).
expect_status 0 "flatten --no-glue-cracks" "$cli" flatten "$work/flowed-cut.vtp" --no-glue-cracks --no-resolve-overlaps --distortion-tolerance 0 --no-merge-pieces
grep -q "^flatten: $cut_points vertices, .* 0 crack edges glued," "$work/stdout" ||
  fail "flatten --no-glue-cracks changed the points ($cut_points in the cut): $(cat "$work/stdout")"
expect_status 0 "flatten --glue-cracks" "$cli" flatten "$work/flowed-cut.vtp" --glue-cracks --no-resolve-overlaps --distortion-tolerance 0 --no-merge-pieces
grep -q ", 0 distortion slits, " "$work/stdout" || fail "--distortion-tolerance 0 slit: $(cat "$work/stdout")"
kept=$(sed -n 's/^flatten: \([0-9][0-9]*\) vertices, .* \([0-9][0-9]*\) crack edges glued.*/\1 \2/p' "$work/stdout")
[ -n "$kept" ] && [ "$(echo "$kept" | awk '{ print $1 + $2 }')" -eq "$cut_points" ] && [ "${kept#* }" -gt 0 ] ||
  fail "flatten --glue-cracks: every glued crack edge should remove one of the cut's $cut_points points: $(cat "$work/stdout")"
expect_status 0 "flatten --crack-tolerance 0.5" "$cli" flatten "$work/flowed-cut.vtp" --crack-tolerance 0.5
loose=$(sed -n 's/^flatten: .* \([0-9][0-9]*\) crack edges glued.*/\1/p' "$work/stdout")
[ -n "$loose" ] && [ "$loose" -ge "${glued_default:-0}" ] ||
  fail "a looser --crack-tolerance glued fewer crack edges ($loose < ${glued_default:-?})"
expect_status 2 "flatten --crack-tolerance 2" "$cli" flatten "$work/flowed-cut.vtp" --crack-tolerance 2
expect_status 0 "flatten --boundary-mode BoundaryAngles" "$cli" flatten "$work/flowed-cut.vtp" --boundary-mode BoundaryAngles
grep -q "^flatten: .* flipped 0," "$work/stdout" || fail "flatten --boundary-mode BoundaryAngles: $(cat "$work/stdout")"
expect_status 2 "flatten --boundary-mode Angles" "$cli" flatten "$work/flowed-cut.vtp" --boundary-mode Angles
grep -q "unknown --boundary-mode 'Angles'" "$work/stderr" || fail "no message for an unknown boundary mode: $(cat "$work/stderr")"
# The layout is flat with the same connectivity: flattening it again is an isometry.
expect_status 0 "flatten the layout" "$cli" flatten "$work/flat.layout.vtp"
max_log=$(sed -n 's/^flatten: .*max |log σ| \([^,]*\),.*/\1/p' "$work/stdout")
grep -q "flipped 0," "$work/stdout" && awk -v m="$max_log" 'BEGIN { exit !(m < 1e-6) }' ||
  fail "flattening the layout again is not an isometry: $(cat "$work/stdout")"
# --units, --scale, --size: user units are the drawing's unit (mm for m); the default size is
# 300 mm in any unit; --scale 1 is true scale (one input unit = one unit); --size L makes the
# longest side L.
expect_status 0 "flatten --units m" "$cli" flatten "$work/flowed-cut.vtp" --svg "$work/pattern-m.svg" --units m -q
expect_status 0 "flatten --units in" "$cli" flatten "$work/flowed-cut.vtp" --svg "$work/pattern-in.svg" --units in -q
expect_status 0 "flatten --scale 1" "$cli" flatten "$work/flowed-cut.vtp" --svg "$work/pattern-true.svg" --scale 1 -q
expect_status 0 "flatten --units cm --scale 2" "$cli" flatten "$work/flowed-cut.vtp" --svg "$work/pattern-cm2.svg" --units cm --scale 2 -q
expect_status 0 "flatten --units in --size 10" "$cli" flatten "$work/flowed-cut.vtp" --svg "$work/pattern-in10.svg" --units in --size 10
grep -q "^cutting pattern: 10 x [0-9.e+-]* in\|^cutting pattern: [0-9.e+-]* x 10 in" "$work/stdout" ||
  fail "flatten --units in --size 10: the longest side is not 10 in: $(cat "$work/stdout")"
"$py" - "$work/pattern.svg" "$work/pattern-m.svg" "$work/pattern-in.svg" "$work/pattern-true.svg" \
  "$work/pattern-cm2.svg" $(echo $pattern_size | cut -d' ' -f3) >"$work/svg-check" 2>&1 <<'PY' || fail "--units: $(cat "$work/svg-check")"
import sys
import xml.etree.ElementTree as E
mm, m, inch, true, cm2 = (E.parse(f).getroot() for f in sys.argv[1:6])
assert m.get("width").endswith("mm") and inch.get("width").endswith("in"), (m.get("width"), inch.get("width"))
width = lambda svg: float(svg.get("width")[:-2])
view = lambda svg: [float(v) for v in svg.get("viewBox").split()]
for svg in (mm, m, inch, true, cm2):
    assert abs(view(svg)[2] - width(svg)) <= 1e-6 * width(svg), (view(svg), svg.get("width"))
assert abs(width(m) - width(mm)) <= 1e-6 * width(mm), (width(m), width(mm))
assert abs(width(inch) * 25.4 - width(mm)) <= 1e-6 * width(mm), (width(inch), width(mm))
# True scale: the drawing at one input unit per mm is the default one divided by its scale.
scale = float(sys.argv[6])
assert true.get("width").endswith("mm") and abs(width(true) * scale - width(mm)) <= 1e-3 * width(mm), (true.get("width"), scale)
assert cm2.get("width").endswith("cm") and abs(width(cm2) / 2 - width(true)) <= 1e-6 * width(true), (cm2.get("width"), true.get("width"))
PY
# The DXF, read by an independent reader (ezdxf): R2000 with the layers CUT, SCORE, TAB and LABEL,
# no audit error; per boundary loop of the layout one closed LWPOLYLINE on CUT whose length is the
# loop's length in the layout times the scale (1e-6); one TEXT per label; a LINE per segment of a score line.
expect_status 0 "flatten --dxf" "$cli" flatten "$work/flowed-cut.vtp" -o "$work/flat-dxf.vtp" \
  --dxf "$work/pattern.dxf" --svg "$work/pattern-dxf.svg" --units cm --scale 3 --glue-tabs --score-lines
grep -q "^flatten: .*, wrote $work/flat-dxf.vtp, $work/flat-dxf.layout.vtp, $work/pattern-dxf.svg and $work/pattern.dxf$" "$work/stdout" ||
  fail "flatten --dxf summary: $(cat "$work/stdout")"
if "$py" -c "import ezdxf" 2>/dev/null; then
  "$py" - "$work/pattern.dxf" "$work/flat-dxf.layout.vtp" "$work/pattern-dxf.svg" >"$work/dxf-check" 2>&1 <<'PY' || fail "pattern.dxf: $(cat "$work/dxf-check")"
import collections, math, sys
import xml.etree.ElementTree as E
import ezdxf
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
doc = ezdxf.readfile(sys.argv[1])
assert doc.dxfversion == "AC1015", doc.dxfversion
auditor = doc.audit()
assert not auditor.errors and not auditor.fixes, (auditor.errors[:3], auditor.fixes[:3])
assert doc.header["$INSUNITS"] == 5, doc.header["$INSUNITS"]
layers = {layer.dxf.name for layer in doc.layers}
assert {"CUT", "SCORE", "TAB", "LABEL"} <= layers, layers
entities = collections.Counter((e.dxftype(), e.dxf.layer) for e in doc.modelspace())
assert set(entities) <= {("LWPOLYLINE", "CUT"), ("LWPOLYLINE", "TAB"), ("LINE", "SCORE"), ("TEXT", "LABEL"), ("LINE", "LABEL")}, entities
assert entities[("LINE", "LABEL")] == 3, "the scale bar: %r" % entities
cut = [e for e in doc.modelspace() if e.dxftype() == "LWPOLYLINE" and e.dxf.layer == "CUT"]
assert all(e.closed for e in cut), "an outline is not closed"
def perimeter(points):
    return sum(math.dist(points[k], points[(k + 1) % len(points)]) for k in range(len(points)))
dxf_lengths = sorted(perimeter([(x, y) for x, y, *_ in e.get_points()]) for e in cut)
# The layout's boundary loops: edges used by one triangle, chained.
reader = vtkXMLPolyDataReader()
reader.SetFileName(sys.argv[2])
reader.Update()
layout = reader.GetOutput()
count = collections.Counter()
for c in range(layout.GetNumberOfCells()):
    ids = [layout.GetCell(c).GetPointId(k) for k in range(3)]
    for k in range(3):
        count[tuple(sorted((ids[k], ids[(k + 1) % 3])))] += 1
boundary = [e for e, n in count.items() if n == 1]
neighbours = collections.defaultdict(list)
for a, b in boundary:
    neighbours[a].append(b)
    neighbours[b].append(a)
point = lambda p: layout.GetPoint(p)[:2]
seen, loops = set(), []
for a, b in boundary:
    if (a, b) in seen:
        continue
    length, previous, current = 0.0, a, b
    seen.add((a, b))
    length += math.dist(point(a), point(b))
    while current != a:
        step = next(n for n in neighbours[current] if n != previous and tuple(sorted((current, n))) not in seen)
        seen.add(tuple(sorted((current, step))))
        length += math.dist(point(current), point(step))
        previous, current = current, step
    loops.append(length)
assert len(loops) == len(dxf_lengths), (len(loops), len(dxf_lengths))
for ours, theirs in zip(dxf_lengths, sorted(3 * l for l in loops)):
    assert abs(ours - theirs) <= 1e-6 * theirs, (ours, theirs)
svg = E.parse(sys.argv[3]).getroot()
ns = "{http://www.w3.org/2000/svg}"
texts = [t for t in svg.iter(ns + "text")]
assert entities[("TEXT", "LABEL")] == len(texts), (entities, len(texts))
lines = [p for p in svg.iter(ns + "path") if p.get("class") == "score-line"]
tabs = [p for p in svg.iter(ns + "path") if p.get("class") == "glue-tab"]
# One LINE per segment of each score line's path (M x,y L x,y …).
segments = sum(p.get("d").count("L") for p in lines)
assert entities[("LINE", "SCORE")] == segments and entities[("LWPOLYLINE", "TAB")] == len(tabs), (entities, segments, len(tabs))
print("pattern.dxf: %d outlines (lengths as the layout's boundary loops), %d tabs, %d score lines, %d labels" % (
    len(cut), len(tabs), len(lines), len(texts)))
PY
  cat "$work/dxf-check"
else
  echo "ezdxf (python3-ezdxf) is not installed: the DXF is not read back (scripts/setup installs it)"
fi
expect_status 0 "flatten --no-labels" "$cli" flatten "$work/flowed-cut.vtp" --svg "$work/pattern-plain.svg" --no-labels -q
! grep -q "<text" "$work/pattern-plain.svg" || fail "flatten --no-labels wrote labels"
grep -q 'class="outline"' "$work/pattern-plain.svg" || fail "flatten --no-labels wrote no outlines"
# Glue tabs and score lines on the flowed + cut mesh: the counts of the summary are the drawn
# paths; every tab starts on an outline segment (its fold line) and has no point inside a piece;
# every score line is dashed and lies inside (or on) the outline of the piece it names; with
# --tab-width W no tab point is farther than W from the outline, and some reach W/2 (the half
# width a covering tab falls back to).
expect_status 0 "flatten --glue-tabs --score-lines" "$cli" flatten "$work/flowed-cut.vtp" \
  --svg "$work/pattern-tabs.svg" --glue-tabs --score-lines
pattern_line=$(grep '^cutting pattern:' "$work/stdout")
echo "flow -> cut -> flatten --glue-tabs --score-lines on bumpy_icosphere: $pattern_line"
tab_count=$(echo "$pattern_line" | sed -n 's/.* \([0-9]*\) glue tabs (\([0-9]*\) at half width, \([0-9]*\) left out).*/\1/p')
score_count=$(echo "$pattern_line" | sed -n 's/.* \([0-9]*\) score lines$/\1/p')
[ -n "$tab_count" ] && [ -n "$score_count" ] || fail "flatten --glue-tabs --score-lines summary: $(cat "$work/stdout")"
expect_status 0 "flatten --tab-width" "$cli" flatten "$work/flowed-cut.vtp" --svg "$work/pattern-narrow.svg" \
  --glue-tabs --tab-width 0.05 --scale 1 -q
"$py" - "$work/pattern-tabs.svg" "${tab_count:--1}" "${score_count:--1}" "$work/pattern-narrow.svg" 0.05 \
  >"$work/svg-check" 2>&1 <<'PY' || fail "glue tabs / score lines: $(cat "$work/svg-check")"
import math, re, sys
import xml.etree.ElementTree as E
ns = "{http://www.w3.org/2000/svg}"
pair = re.compile(r"([-+0-9.eE]+),([-+0-9.eE]+)")

def loops(d):  # the closed subpaths of a path, as point lists
    return [[(float(x), float(y)) for x, y in pair.findall(part)] for part in d.split("M") if part.strip()]

def distance_to_segment(p, a, b):
    dx, dy = b[0] - a[0], b[1] - a[1]
    t = ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / (dx * dx + dy * dy) if dx or dy else 0.0
    t = min(1.0, max(0.0, t))
    return math.hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy)

def inside(p, piece_loops):  # even-odd, as the outlines are filled
    crossings = 0
    for loop in piece_loops:
        for (ax, ay), (bx, by) in zip(loop, loop[1:] + loop[:1]):
            if (ay > p[1]) != (by > p[1]) and p[0] < ax + (p[1] - ay) * (bx - ax) / (by - ay):
                crossings += 1
    return crossings % 2 == 1

def read(path):
    root = E.parse(path).getroot()
    view = [float(v) for v in root.get("viewBox").split()]
    tolerance = 1e-6 * math.hypot(view[2], view[3])
    pieces = {p.get("id"): loops(p.get("d")) for p in root.iter(ns + "path") if p.get("class") == "outline"}
    segments = [(a, b) for piece in pieces.values() for loop in piece for a, b in zip(loop, loop[1:] + loop[:1])]
    paths = lambda name: [p for p in root.iter(ns + "path") if p.get("class") == name]
    return tolerance, pieces, segments, paths

def outline_distance(p, segments):
    return min(distance_to_segment(p, a, b) for a, b in segments)

tolerance, pieces, segments, paths = read(sys.argv[1])
tabs, scores = paths("glue-tab"), paths("score-line")
assert len(tabs) >= 1, "no glue tab"
assert len(tabs) == int(sys.argv[2]), "%d glue-tab paths, the summary says %s" % (len(tabs), sys.argv[2])
assert len(scores) >= 1, "no score line"
assert len(scores) == int(sys.argv[3]), "%d score-line paths, the summary says %s" % (len(scores), sys.argv[3])
for tab in tabs:
    points = loops(tab.get("d"))[0]
    assert tab.get("d").strip().endswith("Z") and len(points) >= 4, "tab %s is no polygon" % tab.get("id")
    assert any(distance_to_segment(points[0], a, b) <= tolerance and distance_to_segment(points[1], a, b) <= tolerance
               for a, b in segments), "tab %s does not start on an outline segment: %r" % (tab.get("id"), points[:2])
    for p in points:
        if outline_distance(p, segments) > tolerance:
            covered = [name for name, piece in pieces.items() if inside(p, piece)]
            assert not covered, "tab %s has the point %r inside %s" % (tab.get("id"), p, covered)
for line in scores:
    assert line.get("stroke-dasharray"), "score line %s is not dashed" % line.get("id")
    piece = pieces[line.get("id").split("-")[0]]
    points = loops(line.get("d"))[0]
    assert len(points) >= 2, line.get("d")
    for p in points:
        assert inside(p, piece) or outline_distance(p, segments) <= tolerance, \
            "score line %s leaves its piece at %r" % (line.get("id"), p)
# --tab-width W: tabs within W of the outline, the widest reaching at least W/2.
tolerance, pieces, segments, paths = read(sys.argv[4])
width = float(sys.argv[5])
reach = max(outline_distance(p, segments) for tab in paths("glue-tab") for p in loops(tab.get("d"))[0])
assert 0.5 * width - tolerance <= reach <= width + tolerance, "--tab-width %g: tabs reach %g from the outline" % (width, reach)
print("%d glue tabs, %d score lines; --tab-width %g reaches %g" % (len(tabs), len(scores), width, reach))
PY
cat "$work/svg-check"
"$py" "$source_dir/Testing/CLI/check_pattern_labels.py" "$work/pattern-tabs.svg" "$work/pattern-dxf.svg" \
  >"$work/label-check" 2>&1 || fail "labels with glue tabs and score lines: $(cat "$work/label-check")"
cat "$work/label-check"
# .obj output: the texture coordinates go along; the layout still goes to OUT.layout.vtp.
rm -f "$work/flat.obj" "$work/flat.layout.vtp"
expect_status 0 "flatten -> .obj" "$cli" flatten "$work/flowed-cut.vtp" -o "$work/flat.obj" --piece-margin 0.2
grep -q "^vt " "$work/flat.obj" || fail "flat.obj has no texture coordinates"
[ -s "$work/flat.layout.vtp" ] || fail "flatten -o flat.obj did not write flat.layout.vtp"
# Two separate squares: two pieces, two outlines; nothing is merged (the split square's corner
# stays apart, so its two triangles only touch at a vertex: non-manifold).
printf 'v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 3 0 0\nv 4 0 0\nv 4 1 0\nv 3 1 0\nf 1 2 3\nf 1 3 4\nf 5 6 7\nf 5 7 8\n' >"$work/two-squares.obj"
expect_status 0 "flatten two squares" "$cli" flatten "$work/two-squares.obj" --svg "$work/two-squares.svg"
grep -q "^flatten: 8 vertices, 4 triangles, 2 pieces, flipped 0," "$work/stdout" || fail "flatten two squares: $(cat "$work/stdout")"
[ "$(grep -c 'class="outline"' "$work/two-squares.svg")" -eq 2 ] || fail "two-squares.svg does not have two outlines"
"$py" -c "import xml.etree.ElementTree as E, sys; E.parse(sys.argv[1])" "$work/two-squares.svg" || fail "two-squares.svg is not XML"
expect_status 1 "flatten does not merge" "$cli" flatten "$work/split.obj" -q
grep -q "1 non-manifold vertex" "$work/stderr" || fail "flatten merged the split square: $(cat "$work/stderr")"
expect_status 0 "flatten quiet" "$cli" flatten "$work/two-squares.obj" -q
[ ! -s "$work/stdout" ] || fail "flatten -q printed: $(cat "$work/stdout")"
# A closed mesh is not a disk: exit 1, the piece named.
expect_status 1 "flatten a closed torus" "$cli" flatten "$source_dir/Data/torus.obj"
grep -q "piece 0 .*is not a topological disk: Euler characteristic 0, 0 boundary loops" "$work/stderr" ||
  fail "flatten of the torus does not name the piece: $(cat "$work/stderr")"
expect_status 1 "flatten missing input" "$cli" flatten "$work/does-not-exist.vtp"
expect_status 1 "flatten non-manifold" "$cli" flatten "$work/fin.obj" -q
grep -q "1 non-manifold edge" "$work/stderr" || fail "flatten: non-manifold edge not reported"
# Usage errors.
expect_status 2 "flatten without input" "$cli" flatten
expect_status 2 "flatten unknown option" "$cli" flatten "$work/two-squares.obj" --bogus
grep -q "unknown option '--bogus' for flatten" "$work/stderr" || fail "flatten: unknown option not named"
expect_status 2 "flatten negative margin" "$cli" flatten "$work/two-squares.obj" --piece-margin -1
expect_status 2 "flatten margin too large" "$cli" flatten "$work/two-squares.obj" --piece-margin 11
expect_status 2 "flatten margin not a number" "$cli" flatten "$work/two-squares.obj" --piece-margin wide
expect_status 2 "flatten missing margin value" "$cli" flatten "$work/two-squares.obj" --piece-margin
expect_status 2 "flatten missing svg value" "$cli" flatten "$work/two-squares.obj" --svg
expect_status 2 "flatten unknown units" "$cli" flatten "$work/two-squares.obj" --svg "$work/x.svg" --units km
expect_status 2 "flatten units without svg" "$cli" flatten "$work/two-squares.obj" --units cm
expect_status 2 "flatten scale without svg" "$cli" flatten "$work/two-squares.obj" --scale 2
expect_status 2 "flatten zero scale" "$cli" flatten "$work/two-squares.obj" --svg "$work/x.svg" --scale 0
grep -q -- "--scale expects a positive number" "$work/stderr" || fail "flatten: --scale 0 not explained: $(cat "$work/stderr")"
expect_status 2 "flatten negative size" "$cli" flatten "$work/two-squares.obj" --dxf "$work/x.dxf" --size -3
expect_status 2 "flatten svg not .svg" "$cli" flatten "$work/two-squares.obj" --svg "$work/x.dxf"
expect_status 2 "flatten dxf not .dxf" "$cli" flatten "$work/two-squares.obj" --dxf "$work/x.svg"
expect_status 2 "flatten pattern over input" "$cli" flatten "$work/two-squares.obj" --svg "$work/two-squares.obj"
grep -q "must end in .svg" "$work/stderr" || fail "flatten: --svg naming INPUT not refused: $(cat "$work/stderr")"
expect_status 2 "flatten glue tabs without svg" "$cli" flatten "$work/two-squares.obj" --glue-tabs
grep -q -- "--glue-tabs.* need --svg" "$work/stderr" || fail "flatten: --glue-tabs without --svg not explained: $(cat "$work/stderr")"
expect_status 2 "flatten negative tab width" "$cli" flatten "$work/two-squares.obj" --svg "$work/x.svg" --glue-tabs --tab-width -1
grep -q -- "--tab-width" "$work/stderr" || fail "flatten: negative --tab-width not named: $(cat "$work/stderr")"
expect_status 2 "flatten zero tab width" "$cli" flatten "$work/two-squares.obj" --svg "$work/x.svg" --glue-tabs --tab-width 0
expect_status 2 "flatten tab width without tabs" "$cli" flatten "$work/two-squares.obj" --svg "$work/x.svg" --tab-width 1
expect_status 2 "flatten score lines without svg" "$cli" flatten "$work/two-squares.obj" --score-lines
grep -q -- "--score-lines.* need --svg" "$work/stderr" || fail "flatten: --score-lines without --svg not explained: $(cat "$work/stderr")"
expect_status 1 "flatten score lines without rulings" "$cli" flatten "$work/two-squares.obj" --svg "$work/x.svg" --score-lines
grep -q "RulingDirection" "$work/stderr" || fail "flatten --score-lines on an .obj does not name RulingDirection: $(cat "$work/stderr")"
expect_status 2 "flatten merge option" "$cli" flatten "$work/two-squares.obj" --merge-coincident-points
grep -q "flatten never merges coincident points" "$work/stderr" || fail "flatten: merge option not explained"
expect_status 2 "flatten no-merge option" "$cli" flatten "$work/two-squares.obj" --no-merge-coincident-points
expect_status 2 "flatten unsupported output format" "$cli" flatten "$work/two-squares.obj" -o "$work/flat.xyz"

# The flow's schedule and optimizers from the command line.
expect_status 0 "flow with subdivision" "$cli" flow "$source_dir/Data/bumpy_icosphere.obj" \
  --subdivision-levels 1 --maximum-iterations 10 -o "$work/levels.vtp"
vertices=$(sed -n 's/^flow: \([0-9]*\) vertices.*/\1/p' "$work/stdout")
[ "${vertices:-0}" -gt 2000 ] || fail "--subdivision-levels 1 did not refine: $(cat "$work/stdout")"
for optimizer in LBFGS GradientDescent FixedStep; do
  expect_status 0 "flow --optimizer $optimizer" "$cli" flow "$source_dir/Data/bumpy_icosphere.obj" \
    --optimizer "$optimizer" --maximum-iterations 20 --no-remesh
  drop=$(energy_drop_percent)
  awk -v d="$drop" 'BEGIN { exit !(d > 5) }' || fail "--optimizer $optimizer lowered the energy by only $drop %"
done
expect_status 2 "unknown optimizer" "$cli" flow "$source_dir/Data/cube.obj" --optimizer Newton
expect_status 1 "missing fixed-points array" "$cli" flow "$source_dir/Data/cube.obj" --fixed-points-array Nope -q
grep -q "no numeric point-data array named 'Nope'" "$work/stderr" || fail "missing fixed-points array not reported"

# A real mesh: 50 iterations lower the covariance energy by at least 20 % .
real_mesh="$source_dir/../shared/data/bunny.obj"
if [ -f "$real_mesh" ]; then
  expect_status 0 "flow on the bunny" "$cli" flow "$real_mesh" --maximum-iterations 50 --subdivision-levels 0 -o "$work/bunny.vtp"
  drop=$(energy_drop_percent)
  echo "bunny, 50 iterations: $(grep '^flow:' "$work/stdout")"
  awk -v d="$drop" 'BEGIN { exit !(d >= 20) }' || fail "50 iterations on the bunny lowered the energy by only $drop %"
else
  echo "skipped the real-mesh check: $real_mesh not present"
fi

if [ "$failures" -gt 0 ]; then
  echo "$failures failure(s)"
  exit 1
fi
echo "TestCommandLine: all checks passed"
