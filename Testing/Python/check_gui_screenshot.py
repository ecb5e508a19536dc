"""Reads screenshots of the ParaView GUI (1440 x 900, the window filling the screen) for
RunGuiSessionTest.sh.

usage: check_gui_screenshot.py abort-button PNG   prints "X Y", the centre of the enabled abort
                                                 button (its red icon, left of the progress bar
                                                 in the status bar); exit 1 when there is none
       check_gui_screenshot.py session PNG        checks the views after the session script:
                                                 the 3D view (left half of the views' area)
                                                 shows the energy's colours and the seams in
                                                 cyan, a second view (right half) shows the
                                                 flat layout in the scale error's colours;
                                                 prints what it counted, exit 1 on a failure
"""
import sys

from PIL import Image


def pixels(image, box):
    region = image.crop(box).convert("RGB")
    return list(region.getdata())


def abort_button(image):
    width, height = image.size
    # The status bar: the last 40 rows. The enabled abort icon is a red cross (disabled: grey).
    top = height - 40
    red = [(x, y) for y in range(top, height) for x in range(0, width // 2)
           if (lambda p: p[0] > 170 and p[1] < 90 and p[2] < 90)(image.getpixel((x, y)))]
    if len(red) < 6:
        print("%d red pixels in the status bar" % len(red))
        return 1
    print("%d %d" % (sum(x for x, _ in red) // len(red), sum(y for _, y in red) // len(red)))
    return 0


def session(image):
    width, height = image.size
    rgb = image.convert("RGB")
    # The views' area: right of the docked panels, below the toolbars, above the status bar.
    left, top, right, bottom = 300, 200, width - 5, height - 45
    middle = (left + right) // 2
    # The views' background: the commonest colour along the layout view's top edge.
    edge = pixels(rgb, (middle + 20, top + 5, right - 20, top + 8))
    background = max(set(edge), key=edge.count)

    def near(p, q, tolerance=12):
        return all(abs(a - b) <= tolerance for a, b in zip(p, q))

    three_d = pixels(rgb, (left, top, middle - 10, bottom))
    # (The layout view's left part: its scalar bar is at its right edge.)
    layout = pixels(rgb, (middle + 10, top, middle + int(0.7 * (right - middle)), bottom))
    cyan = sum(1 for r, g, b in three_d if r < 110 and g > 150 and b > 200)
    # Inferno: dark purple to orange and yellow (r well above b, or dark with b above g).
    inferno = sum(1 for r, g, b in three_d if (r > 150 and b < 100 and g < 200) or (r < 140 and g < 60 and b > g + 20))
    content = sum(1 for p in layout if not near(p, background))
    # Cool to Warm around 0: light grey, blue or red, never the background's slate.
    scale = sum(1 for r, g, b in layout if (abs(r - g) < 20 and abs(g - b) < 20 and r > 150) or (b > r + 60 and b > 150))
    print("session: background %r; 3D view: %d cyan (seams), %d energy-coloured pixels; "
          "layout view: %d drawn, %d in the scale error's colours" % (background, cyan, inferno, content, scale))
    failed = 0
    for ok, what in ((cyan > 300, "no cyan seams in the 3D view"),
                     (inferno > 3000, "the 3D view is not in the energy's colours"),
                     (content > 0.03 * len(layout), "the right half shows no second view with the layout"),
                     (scale > 0.5 * content, "the layout view is not in the scale error's colours")):
        if not ok:
            print("FAIL: " + what)
            failed = 1
    return failed


if __name__ == "__main__":
    mode, png = sys.argv[1], sys.argv[2]
    picture = Image.open(png)
    sys.exit(abort_button(picture) if mode == "abort-button" else session(picture))
