"""Renders a Developability Seam Cut result: the seams as dark tubes on the cut surface, coloured by
the flow's GaussianCurvature when present (else by PatchId).

usage: pvpython render_cut.py CUT.vtp SEAMS.vtp OUTPUT.png   (e.g. the cut.vtp and seams.vtp of
`developability pipeline`, or OUT.vtp and OUT.seams.vtp of `developability cut -o OUT.vtp`)
(run under xvfb-run: Debian's ParaView renders through GLX only)

Prints the number of pieces and the seam length read from the field data.
"""
import sys

from paraview import servermanager
from paraview.simple import (ColorBy, CreateView, GetColorTransferFunction, OpenDataFile, Render,
                             SaveScreenshot, Show, Tube)

cut_file, seams_file, png_file = sys.argv[1], sys.argv[2], sys.argv[3]

cut = OpenDataFile(cut_file)
seams = OpenDataFile(seams_file)
cut_data = servermanager.Fetch(cut)
pieces = cut_data.GetFieldData().GetArray("NumberOfPieces").GetValue(0)
seam_length = cut_data.GetFieldData().GetArray("SeamLength").GetValue(0)
bounds = cut_data.GetBounds()
diagonal = sum((bounds[2 * k + 1] - bounds[2 * k]) ** 2 for k in range(3)) ** 0.5

view = CreateView("RenderView")
view.ViewSize = [800, 600]
view.OrientationAxesVisibility = 0
view.Background = [1.0, 1.0, 1.0]
try:
    view.UseColorPaletteForBackground = 0
except AttributeError:
    pass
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
centre = [0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), 0.5 * (bounds[4] + bounds[5])]
view.CameraFocalPoint = centre
view.CameraPosition = [centre[0] + 0.4 * diagonal, centre[1] - 0.6 * diagonal, centre[2] + 1.1 * diagonal]
view.CameraViewUp = [0.0, 1.0, 0.0]
view.CameraViewAngle = 30.0
view.ResetCamera()  # keep the direction, fit the whole surface
view.GetActiveCamera().Dolly(1.25)
Render(view)
SaveScreenshot(png_file, view, ImageResolution=[800, 600])
print("seam cut: %d pieces, seam length %.4g (%.1f diagonals), wrote %s"
      % (pieces, seam_length, seam_length / diagonal, png_file))
