"""Checks the labels of cutting-pattern SVGs independently of the writer: each label's box (its
text's extent: 0.64 x font size per character, 0.72 bold, 0.9 x font size high, centred and turned
as the text) must lie inside one piece's outline (a label of class "outside", beside a piece with
no room for it: outside every piece), cross no outline segment and overlap no other label's box.
Prints per file the labels and the three counts; exits 1 when any count is not 0.

usage: python3 check_pattern_labels.py PATTERN.svg...
"""
import math
import re
import sys
import xml.etree.ElementTree as ElementTree

NS = "{http://www.w3.org/2000/svg}"


def loops(d):
    result = []
    for part in d.replace("Z", " ").split("M")[1:]:
        points = [tuple(float(v) for v in p.split(",")) for p in part.replace("L", " ").split()]
        result.append(points)
    return result


def inside(p, piece_loops):
    crossings = 0
    for loop in piece_loops:
        for (ax, ay), (bx, by) in zip(loop, loop[1:] + loop[:1]):
            if (ay > p[1]) != (by > p[1]) and p[0] < ax + (p[1] - ay) * (bx - ax) / (by - ay):
                crossings += 1
    return crossings % 2 == 1


def box_of(text):
    x, y, size = float(text.get("x")), float(text.get("y")), float(text.get("font-size"))
    angle = 0.0
    rotate = re.search(r"rotate\(([-0-9.e+]+)", text.get("transform") or "")
    if rotate:
        angle = float(rotate.group(1))
    theta = math.radians(angle)  # on the page, y down: the text's direction (cos, sin)
    bold = "piece-label" in (text.get("class") or "").split()
    return {"centre": (x, y), "axis": (math.cos(theta), math.sin(theta)),
            "hw": 0.5 * len(text.text) * (0.72 if bold else 0.64) * size, "hh": 0.45 * size}


def corners(box):
    (cx, cy), (ux, uy) = box["centre"], box["axis"]
    vx, vy = -uy, ux
    return [(cx + s * box["hw"] * ux + t * box["hh"] * vx, cy + s * box["hw"] * uy + t * box["hh"] * vy)
            for s in (1, -1) for t in (1, -1)]


def radius(box, n):
    (ux, uy) = box["axis"]
    return box["hw"] * abs(ux * n[0] + uy * n[1]) + box["hh"] * abs(-uy * n[0] + ux * n[1])


def overlap(a, b, shrink):
    d = (b["centre"][0] - a["centre"][0], b["centre"][1] - a["centre"][1])
    for box in (a, b):
        ux, uy = box["axis"]
        for n in ((ux, uy), (-uy, ux)):
            if abs(d[0] * n[0] + d[1] * n[1]) > radius(a, n) + radius(b, n) - shrink:
                return False
    return True


def meets(box, a, b, shrink):
    (cx, cy), (ux, uy) = box["centre"], box["axis"]
    for n, half in (((ux, uy), box["hw"]), ((-uy, ux), box["hh"])):
        pa = (a[0] - cx) * n[0] + (a[1] - cy) * n[1]
        pb = (b[0] - cx) * n[0] + (b[1] - cy) * n[1]
        if min(pa, pb) > half - shrink or max(pa, pb) < -half + shrink:
            return False
    length = math.dist(a, b)
    if length > 0:
        n = (-(b[1] - a[1]) / length, (b[0] - a[0]) / length)
        if abs((a[0] - cx) * n[0] + (a[1] - cy) * n[1]) > radius(box, n) - shrink:
            return False
    return True


failed = False
for path in sys.argv[1:]:
    root = ElementTree.parse(path).getroot()
    view = [float(v) for v in root.get("viewBox").split()]
    shrink = 1e-7 * math.hypot(view[2], view[3])
    pieces = [loops(p.get("d")) for p in root.iter(NS + "path") if p.get("class") == "outline"]
    segments = [(a, b) for piece in pieces for loop in piece for a, b in zip(loop, loop[1:] + loop[:1])]
    classes = lambda t: (t.get("class") or "").split()
    texts = [t for t in root.iter(NS + "text") if {"piece-label", "seam-label"} & set(classes(t))]
    boxes = [box_of(t) for t in texts]
    overlaps = sum(1 for i in range(len(boxes)) for j in range(i + 1, len(boxes))
                   if overlap(boxes[i], boxes[j], shrink))
    outside = 0
    beside = 0
    for text, box in zip(texts, boxes):
        if "outside" in classes(text):
            beside += 1
            if any(inside(c, piece) for c in corners(box) + [box["centre"]] for piece in pieces):
                outside += 1
            continue
        homes = [k for k, piece in enumerate(pieces) if inside(box["centre"], piece)]
        if len(homes) != 1 or not all(inside(c, pieces[homes[0]]) for c in corners(box)):
            outside += 1
    crossing = sum(1 for box in boxes if any(meets(box, a, b, shrink) for a, b in segments))
    print("%s: %d labels (%d beside their piece), %d overlapping pairs, %d misplaced, "
          "%d crossing an outline" % (path, len(boxes), beside, overlaps, outside, crossing))
    failed = failed or overlaps > 0 or outside > 0 or crossing > 0
sys.exit(1 if failed else 0)
