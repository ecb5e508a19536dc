#!/usr/bin/env python3
"""The bad-input corpus (generate_bad_inputs.py) through each ParaView filter of the plugin, in
pvpython: each case is opened by ParaView's own reader and run through Developability Flow,
Subdivide, Seam Cut and Flatten directly, then through the chain Flow -> Seam Cut -> Flatten (one
pvpython process per case: run_filters_on_file.py).

usage: TestBadInputFilters.py PVPYTHON PLUGIN.so SOURCE_DIR WORK_DIR

For every case and filter: no crash and no hang of pvpython; a refused input gives a VTK error
from the filter naming the problem (a keyword of the CLI's table in TestBadInput.py, which the
filters share: the same Core validation), and empty outputs; an accepted input gives non-empty
first output with finite points; an empty input gives empty outputs without an error; no error escapes
as a Python exception; the reader's output (the filters' input) is unchanged afterwards.
"""

import os
import re
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import generate_bad_inputs  # noqa: E402
from TestBadInput import EXPECTED, OK, REFUSED, EITHER, CRASH_MARKERS  # noqa: E402

EMPTY = "empty"
# The filters' outcome: that of the CLI command running the same Core code.
FILTER_COMMAND = {"Flow": "flow", "Subdivide": "subdivide", "SeamCut": "cut", "Flatten": "flatten"}
OVERRIDES = {
    # ParaView's reader gives an empty surface: the filters' documented empty output, no error.
    ("empty", "*"): (EMPTY, []),
    ("random_bytes", "*"): (EITHER, []),
}
PORTS = {"Flow": 1, "Subdivide": 1, "SeamCut": 2, "Flatten": 2, "Chain": 2}
TIME_LIMIT = 600

failures = []


def fail(message):
    print("FAIL: " + message)
    failures.append(message)


def expected(case, name):
    if name == "Chain":
        flow, _ = expected(case, "Flow")
        return (flow if flow != OK else OK), EXPECTED[case]["flow"][1]
    for key in ((case, name), (case, "*")):
        if key in OVERRIDES:
            return OVERRIDES[key]
    return EXPECTED[case][FILTER_COMMAND[name]]


def sections(text):
    """Splits a stream at the worker's `=== NAME` markers."""
    parts, name = {}, None
    for line in text.splitlines():
        match = re.match(r"^=== (\w+)$", line)
        if match:
            name = match.group(1)
            parts.setdefault(name, [])
        elif name:
            parts[name].append(line)
    return {k: "\n".join(v) for k, v in parts.items()}


def main():
    if len(sys.argv) != 5:
        sys.exit("usage: TestBadInputFilters.py PVPYTHON PLUGIN.so SOURCE_DIR WORK_DIR")
    pvpython, plugin, source_dir, work = sys.argv[1:]
    shutil.rmtree(work, ignore_errors=True)
    paths = generate_bad_inputs.write_corpus(source_dir, os.path.join(work, "corpus"))
    worker = os.path.join(os.path.dirname(os.path.abspath(__file__)), "run_filters_on_file.py")
    for case, path in sorted(paths.items()):
        args = [pvpython, "--force-offscreen-rendering", worker, plugin, path]
        try:
            run = subprocess.run(args, capture_output=True, text=True, errors="replace",
                                 timeout=TIME_LIMIT)
        except subprocess.TimeoutExpired:
            fail("%s: no result after %d s (hang?)" % (case, TIME_LIMIT))
            continue
        if run.returncode != 0 or "DONE" not in run.stdout:
            fail("%s: pvpython status %d (crash or exception): %s"
                 % (case, run.returncode, run.stderr[-800:]))
            continue
        markers = [m for m in CRASH_MARKERS + ("Traceback",) if m in run.stderr]
        if markers:
            fail("%s: %s on stderr: %s" % (case, markers[0], run.stderr[-500:]))
        if "INPUT unchanged" not in run.stdout:
            fail("%s: the filters changed their input" % case)
        out, err = sections(run.stdout), sections(run.stderr)
        for name in ("Flow", "Subdivide", "SeamCut", "Flatten", "Chain"):
            outcome, keywords = expected(case, name)
            results = re.findall(r"^RESULT %s (\d+) (\d+) (\d+) (\S+)$" % name, out.get(name, ""),
                                 re.M)
            errors = [line for line in err.get(name, "").splitlines()
                      if "ERR|" in line and "vtkDevelopability" in line]
            label = "%s %s" % (name, case)
            if len(results) != PORTS[name]:
                fail("%s: %d output ports reported, expected %d" % (label, len(results), PORTS[name]))
                continue
            points = [int(r[1]) for r in results]
            if any(r[3] != "finite" for r in results):
                fail("%s: non-finite output points" % label)
            message = re.sub(r".*ERR\| ", "", errors[0]).strip() if errors else ""
            message = re.sub(r"\x1b\[[0-9;]*m", "", message)
            if errors:
                if outcome in (OK, EMPTY):
                    fail("%s: refused, expected %s: %s" % (label, outcome, message))
                elif outcome == REFUSED and not any(k in message for k in keywords):
                    fail("%s: the error names none of %s: %s" % (label, keywords, message))
                if any(points):
                    fail("%s: refused but its outputs are not empty (%s points)" % (label, points))
                print("%-28s refused: %s" % (label, message[:140]))
            elif points[0]:  # accepted (a disk's Seam Cut has no seam: port 1 may be empty)
                if outcome in (REFUSED, EMPTY):
                    fail("%s: accepted (%s points), expected %s" % (label, points, outcome))
                print("%-28s accepted: %s points" % (label, points))
            elif not any(points):
                if outcome not in (EMPTY, EITHER):
                    fail("%s: empty outputs without an error, expected %s" % (label, outcome))
                print("%-28s empty outputs, no error" % label)
            else:
                fail("%s: an empty surface but other outputs (%s points)" % (label, points))
    if failures:
        print("%d failure(s)" % len(failures))
        return 1
    print("all bad-input cases behave as documented in every filter")
    return 0


if __name__ == "__main__":
    sys.exit(main())
