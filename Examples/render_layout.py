"""Renders a Developability Flatten layout: the flat pieces coloured by LogConformalFactor (the
local scale change of the flattening, 0 = true scale; colour range ±0.01, or up to ±0.05 when
the largest |log scale| is beyond 0.01), their outlines in black.

usage: pvpython render_layout.py LAYOUT.vtp OUTPUT.png   (e.g. the layout.vtp of `developability
pipeline`, or OUT.layout.vtp of `developability flatten -o OUT.vtp`)
(run under xvfb-run: Debian's ParaView renders through GLX only)

Prints the number of pieces and the distortion figures read from the field data.
"""
import os
import sys

from paraview import servermanager
from paraview.simple import (ColorBy, FeatureEdges, GetColorTransferFunction,
                             GetScalarBar, OpenDataFile, Render, SaveScreenshot, Show)

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from render_common import white_view  # noqa: E402

layout_file, png_file = sys.argv[1], sys.argv[2]

layout = OpenDataFile(layout_file)
data = servermanager.Fetch(layout)
field = data.GetFieldData()
pieces = field.GetArray("NumberOfPieces").GetValue(0)
mean_u = field.GetArray("MeanAbsLogConformalFactor").GetValue(0)
max_u = field.GetArray("MaxAbsLogConformalFactor").GetValue(0)
flipped = field.GetArray("FlippedTriangles").GetValue(0)

view = white_view(1000, 700)
view.CameraParallelProjection = 1
surface = Show(layout, view)
ColorBy(surface, ("POINTS", "LogConformalFactor"))
lut = GetColorTransferFunction("LogConformalFactor")
lut.ApplyPreset("Cool to Warm", True)
# A fixed range of ±0.01 (±1 % scale) so that renderings compare; wider when the layout needs it.
scale = max(0.01, min(0.05, max_u))
lut.RescaleTransferFunction(-scale, scale)
surface.SetScalarBarVisibility(view, True)
bar = GetScalarBar(lut, view)
bar.Title = "log scale factor"
bar.ComponentTitle = ""
bar.TitleColor = [0.1, 0.1, 0.1]
bar.LabelColor = [0.1, 0.1, 0.1]
outlines = FeatureEdges(Input=layout)
outlines.BoundaryEdges = 1
outlines.FeatureEdges = 0
outlines.NonManifoldEdges = 0
outlines.ManifoldEdges = 0
outline_display = Show(outlines, view)
outline_display.ColorArrayName = ["POINTS", ""]
outline_display.AmbientColor = [0.0, 0.0, 0.0]
outline_display.DiffuseColor = [0.0, 0.0, 0.0]
outline_display.LineWidth = 1.0
Render(view)
bounds = data.GetBounds()
centre = [0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), 0.0]
view.CameraFocalPoint = centre
view.CameraPosition = [centre[0], centre[1], 10.0 * max(bounds[1] - bounds[0], bounds[3] - bounds[2])]
view.CameraViewUp = [0.0, 1.0, 0.0]
view.ResetCamera()
Render(view)
SaveScreenshot(png_file, view, ImageResolution=[1000, 700])
print("flatten: %d pieces, %d flipped triangles, mean |log scale| %.3g, max %.3g, wrote %s"
      % (pieces, flipped, mean_u, max_u, png_file))
