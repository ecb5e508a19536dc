"""Renders a Developability Seam Cut result: the seams as dark tubes on the cut surface, coloured by
the flow's GaussianCurvature when present (else by PatchId).

usage: pvpython render_cut.py CUT.vtp SEAMS.vtp OUTPUT.png   (e.g. the cut.vtp and seams.vtp of
`developability pipeline`, or OUT.vtp and OUT.seams.vtp of `developability cut -o OUT.vtp`)
(run under xvfb-run: Debian's ParaView renders through GLX only)

Prints the number of pieces and the seam length read from the field data.
"""
import os
import sys

from paraview import servermanager
from paraview.simple import (ColorBy, GetColorTransferFunction, OpenDataFile, Render,
                             SaveScreenshot, Show, Tube)

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from render_common import frame_obliquely, white_view  # noqa: E402

cut_file, seams_file, png_file = sys.argv[1], sys.argv[2], sys.argv[3]

cut = OpenDataFile(cut_file)
seams = OpenDataFile(seams_file)
cut_data = servermanager.Fetch(cut)
pieces = cut_data.GetFieldData().GetArray("NumberOfPieces").GetValue(0)
seam_length = cut_data.GetFieldData().GetArray("SeamLength").GetValue(0)
bounds = cut_data.GetBounds()
diagonal = sum((bounds[2 * k + 1] - bounds[2 * k]) ** 2 for k in range(3)) ** 0.5

view = white_view(800, 600)
surface = Show(cut, view)
omega = cut_data.GetPointData().GetArray("GaussianCurvature")
if omega is not None:
    ColorBy(surface, ("POINTS", "GaussianCurvature"))
    lut = GetColorTransferFunction("GaussianCurvature")
    lut.ApplyPreset("Cool to Warm", True)
    scale = max(1e-3, max(abs(omega.GetRange()[0]), abs(omega.GetRange()[1])) * 0.25)
    lut_range = (-scale, scale)
else:
    ColorBy(surface, ("CELLS", "PatchId"))
    lut = GetColorTransferFunction("PatchId")
    lut.ApplyPreset("Rainbow Uniform", True)
    lut_range = (0.0, max(1.0, float(pieces - 1)))
tubes = Tube(Input=seams)
tubes.Radius = 0.004 * diagonal
tubes.NumberofSides = 8
tube_display = Show(tubes, view)
tube_display.ColorArrayName = ["POINTS", ""]
tube_display.AmbientColor = [0.05, 0.05, 0.05]
tube_display.DiffuseColor = [0.05, 0.05, 0.05]
# Showing the tubes (whose points carry GaussianCurvature too) grows the shared colour map to their
# data range: fix the surface's symmetric range again and keep it.
lut.AutomaticRescaleRangeMode = "Never"
lut.RescaleTransferFunction(*lut_range)
Render(view)
frame_obliquely(view, bounds)
Render(view)
SaveScreenshot(png_file, view, ImageResolution=[800, 600])
print("seam cut: %d pieces, seam length %.4g (%.1f diagonals), wrote %s"
      % (pieces, seam_length, seam_length / diagonal, png_file))
