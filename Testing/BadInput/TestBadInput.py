#!/usr/bin/env python3
"""The bad-input corpus (generate_bad_inputs.py) through the CLI's flow, cut, flatten, subdivide
and pipeline.

usage: TestBadInput.py DEVELOPABILITY_EXECUTABLE SOURCE_DIR WORK_DIR

For every case and command: no crash (no signal, exit status below 128, no sanitizer, abort or
terminate output on stderr), no hang (a time limit per run); a refused input exits with status 1
and a message containing the case's keyword; an accepted input writes its output files. Where cut
accepts an input, flatten runs on the cut too and must accept it; subdivide refuses what cut does
(but takes zero-area triangles); pipeline refuses what flow refuses and otherwise writes all its files. The bumpy icosphere scaled by 1e6
and 1e-6 gives the unscaled flow result after rescaling (energies and positions). EXPECTED below
is the table of README.md's "Bad input" section.
"""

import os
import re
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import generate_bad_inputs  # noqa: E402

# EITHER: accepted (then with its outputs) or refused with status 1, both without a crash.
OK, REFUSED, EITHER = "accepted", "refused", "either"
DISK = "not a topological disk"
# case: {command: (outcome, keywords: one of them must be on stderr when refused)}
EXPECTED = {
    "empty": dict.fromkeys(
        ("flow", "cut", "flatten"), (REFUSED, ["contains no surface mesh", "cannot read"])),
    # Refused by VTK 9.2's OBJ reader ("Line longer than 262144"); what other readers make of
    # random bytes is theirs to decide, but it must not crash.
    "random_bytes": dict.fromkeys(
        ("flow", "cut", "flatten"), (EITHER, ["cannot read", "contains no surface mesh"])),
    "out_of_range_index": dict.fromkeys(
        ("flow", "cut", "flatten"), (REFUSED, ["names vertex 7; the file has 4", "1 face index out of range"])),
    # vtkOBJReader (ParaView's VTK 9.2) reads "nan" as 0: the mesh that arrives is finite.
    "nan_coordinates": {"flow": (EITHER, ["NaN"]), "cut": (EITHER, ["NaN"]),
                        "flatten": (REFUSED, ["NaN", DISK])},
    "nan_coordinates_ply": dict.fromkeys(
        ("flow", "cut", "flatten"), (REFUSED, ["1 vertex with NaN/Inf"])),
    "non_manifold_edge": dict.fromkeys(
        ("flow", "cut", "flatten"), (REFUSED, ["1 non-manifold edge"])),
    "bow_tie": dict.fromkeys(("flow", "cut", "flatten"), (REFUSED, ["1 non-manifold vertex"])),
    "mobius_strip": dict.fromkeys(
        ("flow", "cut", "flatten"), (REFUSED, ["1 edge with inconsistent face orientation"])),
    "degenerate_faces": dict.fromkeys(
        ("flow", "cut", "flatten"), (REFUSED, ["1 degenerate (zero-area) triangle"])),
    "duplicate_faces": dict.fromkeys(("flow", "cut", "flatten"), (REFUSED, ["non-manifold edges"])),
    "doubled_triangle": dict.fromkeys(
        ("flow", "cut", "flatten"), (REFUSED, ["1 pair of triangles on the same three vertices"])),
    "isolated_vertices": {"flow": (OK, []), "cut": (OK, []), "flatten": (REFUSED, [DISK])},
    "single_triangle": dict.fromkeys(("flow", "cut", "flatten"), (OK, [])),
    "unscaled": {"flow": (OK, []), "cut": (OK, []), "flatten": (REFUSED, [DISK])},
    "scaled_1e6": {"flow": (OK, []), "cut": (OK, []), "flatten": (REFUSED, [DISK])},
    "scaled_1e-6": {"flow": (OK, []), "cut": (OK, []), "flatten": (REFUSED, [DISK])},
    "quads": {"flow": (OK, []), "cut": (OK, []), "flatten": (REFUSED, [DISK])},
    "mixed_polygons": {"flow": (OK, []), "cut": (OK, []), "flatten": (REFUSED, [DISK])},
}
# subdivide validates like cut, except that, being linear, it takes zero-area triangles (not a
# triangle with a repeated vertex).
for _outcomes in EXPECTED.values():
    _outcomes.setdefault("subdivide", _outcomes["cut"])
EXPECTED["degenerate_faces"]["subdivide"] = (REFUSED, ["1 degenerate triangle with a repeated vertex"])
# The flow on the bumpy icosphere and its scaled copies: one level, 100 iterations (seconds).
BUMPY_FLOW_OPTIONS = ["--subdivision-levels", "0", "--maximum-iterations", "100"]
SCALES = {"unscaled": 1.0, "scaled_1e6": 2.0 ** 20, "scaled_1e-6": 2.0 ** -20}  # about 1e±6
CRASH_MARKERS = ("AddressSanitizer", "LeakSanitizer", "UndefinedBehaviorSanitizer",
                 "runtime error:", "terminate called", "Segmentation fault", "Aborted",
                 "core dumped")
TIME_LIMIT = 600  # seconds per run: far above any case, so only a hang reaches it
OUTPUTS = {"flow": [".vtp"], "cut": [".vtp", ".seams.vtp"], "flatten": [".vtp", ".layout.vtp"],
           "subdivide": [".vtp"]}
# `pipeline` (flow -> cut -> flatten into a directory) refuses what flow refuses and otherwise
# writes every file; `subdivide` validates like cut.
PIPELINE_FILES = ("flow.vtp", "cut.vtp", "seams.vtp", "flat.vtp", "layout.vtp", "pattern.svg",
                  "pattern.dxf", "rulings.vtp", "metrics.json")
PIPELINE_OPTIONS = ["--maximum-iterations", "20"]

failures = []


def fail(message):
    print("FAIL: " + message)
    failures.append(message)


def run(cli, command, input_path, output_base, extension=".vtp", extra=()):
    """Runs one CLI command; returns (status, stdout, stderr) or None after a crash or hang."""
    for suffix in OUTPUTS[command]:
        path = output_base + suffix.replace(".vtp", extension, 1)
        if os.path.exists(path):
            os.remove(path)
    return run_arguments([cli, command, input_path, "-o", output_base + extension, *extra])


def run_arguments(args):
    """Runs one CLI invocation; returns (status, stdout, stderr) or None after a crash or hang."""
    shown = " ".join(args)
    try:
        result = subprocess.run(args, capture_output=True, text=True, errors="replace",
                                timeout=TIME_LIMIT)
    except subprocess.TimeoutExpired:
        fail("%s: no result after %d s (hang?)" % (shown, TIME_LIMIT))
        return None
    if result.returncode < 0 or result.returncode >= 128:
        fail("%s: crashed (status %d): %s" % (shown, result.returncode, result.stderr[-500:]))
        return None
    markers = [m for m in CRASH_MARKERS if m in result.stderr]
    if markers:
        fail("%s: %s on stderr: %s" % (shown, markers[0], result.stderr[-500:]))
        return None
    return result.returncode, result.stdout, result.stderr


def error_line(stderr):
    lines = [line for line in stderr.splitlines() if line.startswith("developability: ")]
    return lines[-1] if lines else stderr.strip()[-300:]


def check(cli, case, command, input_path, output_base, extra=()):
    """Runs and checks one (case, command) against EXPECTED; returns True when accepted."""
    outcome, keywords = EXPECTED[case][command]
    result = run(cli, command, input_path, output_base, extra=extra)
    if result is None:
        return False
    status, stdout, stderr = result
    label = "%s %s" % (command, case)
    if status == 0:
        if outcome == REFUSED:
            fail("%s: accepted, expected refused (%s)" % (label, " / ".join(keywords)))
        for suffix in OUTPUTS[command]:
            path = output_base + suffix
            if not os.path.exists(path) or os.path.getsize(path) == 0:
                fail("%s: accepted but wrote no %s" % (label, path))
        summary = stdout.strip().splitlines()[-1] if stdout.strip() else ""
        print("%-30s accepted: %s" % (label, summary))
        return True
    check_refused(label, outcome, keywords, status, stderr)
    return False


def check_refused(label, outcome, keywords, status, stderr):
    """A run that exited with status != 0: expected, with status 1 and a keyword on stderr."""
    message = error_line(stderr)
    if outcome == OK:
        fail("%s: refused (status %d), expected accepted: %s" % (label, status, message))
    elif status != 1:
        fail("%s: status %d, expected 1 for a refused input: %s" % (label, status, message))
    elif outcome == REFUSED and not any(k in stderr for k in keywords):
        fail("%s: message names none of %s: %s" % (label, keywords, message))
    print("%-30s refused:  %s" % (label, message))


def check_pipeline(cli, case, input_path, work):
    """`developability pipeline` on one case: refused like flow, or every file written."""
    outcome, keywords = EXPECTED[case]["flow"]
    directory = os.path.join(work, "pipeline-" + case)
    shutil.rmtree(directory, ignore_errors=True)
    result = run_arguments(
        [cli, "pipeline", input_path, "--output-dir", directory, "-q", *PIPELINE_OPTIONS])
    if result is None:
        return
    status, _, stderr = result
    label = "pipeline " + case
    if status == 0:
        if outcome == REFUSED:
            fail("%s: accepted, expected refused (%s)" % (label, " / ".join(keywords)))
        missing = [f for f in PIPELINE_FILES
                   if not os.path.isfile(os.path.join(directory, f))
                   or not os.path.getsize(os.path.join(directory, f))]
        if missing:
            fail("%s: accepted but did not write %s" % (label, ", ".join(missing)))
        print("%-30s accepted: %d files" % (label, len(PIPELINE_FILES) - len(missing)))
        return
    check_refused(label, outcome, keywords, status, stderr)


def read_obj_vertices(path):
    with open(path) as f:
        return [tuple(float(c) for c in line.split()[1:4]) for line in f if line.startswith("v ")]


def summary_energies(stdout):
    match = re.search(r"energy [A-Za-z]*: (\S+) -> (\S+) ", stdout)
    return (float(match.group(1)), float(match.group(2))) if match else None


def check_scale_invariance(cli, paths, work):
    """The flow of the scaled icospheres, rescaled, against the unscaled flow."""
    results = {}
    for case, scale in SCALES.items():
        output = os.path.join(work, "scale-" + case)
        result = run(cli, "flow", paths[case], output, ".obj", BUMPY_FLOW_OPTIONS)
        if result is not None and result[0] == 0 and not os.path.getsize(output + ".obj"):
            fail("flow %s: accepted but wrote an empty %s.obj" % (case, output))
        if result is None or result[0] != 0:
            fail("flow %s %s failed: %s" % (case, " ".join(BUMPY_FLOW_OPTIONS),
                                            result and error_line(result[2])))
            return
        results[case] = (summary_energies(result[1]),
                         [tuple(c / scale for c in v) for v in read_obj_vertices(output + ".obj")])
    energies, reference = results["unscaled"]
    lows = [min(v[k] for v in reference) for k in range(3)]
    highs = [max(v[k] for v in reference) for k in range(3)]
    diagonal = sum((h - l) ** 2 for h, l in zip(highs, lows)) ** 0.5
    for case in ("scaled_1e6", "scaled_1e-6"):
        case_energies, vertices = results[case]
        if energies is None or case_energies is None:
            fail("flow %s: no energy summary" % case)
            continue
        for before_after, a, b in zip(("initial", "final"), energies, case_energies):
            if abs(a - b) > 1e-4 * abs(a):
                fail("flow %s: %s energy %g, unscaled %g" % (case, before_after, b, a))
        if len(vertices) != len(reference):
            fail("flow %s: %d vertices, unscaled %d" % (case, len(vertices), len(reference)))
            continue
        distance = max(abs(p - q) for u, v in zip(reference, vertices) for p, q in zip(u, v))
        print("%-30s rescaled positions within %.2e of the unscaled flow (diagonal %.3g), "
              "energy %g -> %g" % ("flow " + case, distance, diagonal, *case_energies))
        if not distance <= 1e-5 * diagonal:
            fail("flow %s: rescaled positions differ from the unscaled flow by %g (diagonal %g)"
                 % (case, distance, diagonal))


def main():
    if len(sys.argv) != 4:
        sys.exit("usage: TestBadInput.py DEVELOPABILITY_EXECUTABLE SOURCE_DIR WORK_DIR")
    cli, source_dir, work = sys.argv[1:]
    shutil.rmtree(work, ignore_errors=True)
    corpus = os.path.join(work, "corpus")
    paths = generate_bad_inputs.write_corpus(source_dir, corpus)
    if set(paths) != set(EXPECTED):
        fail("the corpus and EXPECTED list different cases: %s"
             % sorted(set(paths) ^ set(EXPECTED)))
    for case, path in paths.items():
        for command in ("flow", "cut", "flatten", "subdivide"):
            if command == "flow" and case in SCALES:
                continue  # check_scale_invariance() runs and checks these
            base = os.path.join(work, "%s-%s" % (command, case))
            accepted = check(cli, case, command, path, base)
            if command == "cut" and accepted:
                # The cut is made of disks: flatten must accept it.
                flat = os.path.join(work, "flatten-cut-%s" % case)
                result = run(cli, "flatten", base + ".vtp", flat)
                if result is not None and result[0] != 0:
                    fail("flatten of cut %s: refused: %s" % (case, error_line(result[2])))
                elif result is not None:
                    print("%-30s accepted" % ("flatten (cut) " + case))
        check_pipeline(cli, case, path, work)
    check_scale_invariance(cli, paths, work)
    if failures:
        print("%d failure(s)" % len(failures))
        return 1
    print("all bad-input cases behave as documented")
    return 0


if __name__ == "__main__":
    sys.exit(main())
