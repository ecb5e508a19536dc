"""Renders the rulings of a Developability Flow result: the traced ruling lines (Developability
Rulings) as dark tubes on the surface, coloured by the flow's GaussianCurvature, so that the
straight lines of the flat pieces and the curved seams between them show together.

usage: pvpython render_rulings.py SURFACE.vtp RULINGS.vtp OUTPUT.png   (e.g. the flow.vtp and
rulings.vtp of `developability pipeline`)
(run under xvfb-run: Debian's ParaView renders through GLX only)

Prints the number of lines read.
"""
import os
import sys

from paraview import servermanager
from paraview.simple import (ColorBy, GetColorTransferFunction, OpenDataFile, Render,
                             SaveScreenshot, Show, Tube)

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from render_common import frame_obliquely, white_view  # noqa: E402

surface_file, rulings_file, png_file = sys.argv[1], sys.argv[2], sys.argv[3]

surface = OpenDataFile(surface_file)
rulings = OpenDataFile(rulings_file)
surface_data = servermanager.Fetch(surface)
lines = servermanager.Fetch(rulings).GetNumberOfLines()
bounds = surface_data.GetBounds()
diagonal = sum((bounds[2 * k + 1] - bounds[2 * k]) ** 2 for k in range(3)) ** 0.5

view = white_view(800, 600)
display = Show(surface, view)
omega = surface_data.GetPointData().GetArray("GaussianCurvature")
if omega is not None:
    ColorBy(display, ("POINTS", "GaussianCurvature"))
    lut = GetColorTransferFunction("GaussianCurvature")
    lut.ApplyPreset("Cool to Warm", True)
    scale = max(1e-3, max(abs(omega.GetRange()[0]), abs(omega.GetRange()[1])) * 0.25)
    lut.AutomaticRescaleRangeMode = "Never"
    lut.RescaleTransferFunction(-scale, scale)
tubes = Tube(Input=rulings)
tubes.Radius = 0.002 * diagonal
tubes.NumberofSides = 6
tube_display = Show(tubes, view)
tube_display.ColorArrayName = ["POINTS", ""]
tube_display.AmbientColor = [0.1, 0.1, 0.1]
tube_display.DiffuseColor = [0.1, 0.1, 0.1]
Render(view)
frame_obliquely(view, bounds)
Render(view)
SaveScreenshot(png_file, view, ImageResolution=[800, 600])
print("rulings: %d lines, wrote %s" % (lines, png_file))
