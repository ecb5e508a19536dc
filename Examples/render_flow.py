"""Renders a Developability Flow result next to its input and prints a metrics summary.

usage: pvpython render_flow.py INPUT_MESH FLOW_RESULT.vtp OUTPUT.png
(run under xvfb-run: Debian's ParaView renders through GLX only)

Left: the input, right: the flowed mesh, both coloured by the angle defect (GaussianCurvature) on
the same symmetric scale, so that curvature concentrating on seams shows as thin bright curves.
"""
import os
import sys

import numpy as np
from paraview import servermanager
from paraview.simple import (ColorBy, GetColorTransferFunction, OpenDataFile,
                             SaveScreenshot, Show, Transform, Render, LoadPlugin, GetScalarBar)
from paraview.vtk.util.numpy_support import vtk_to_numpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from render_common import white_view  # noqa: E402

input_file, flow_file, png_file = sys.argv[1], sys.argv[2], sys.argv[3]
plugin = sys.argv[4] if len(sys.argv) > 4 else None

flowed = OpenDataFile(flow_file)
flowed_data = servermanager.Fetch(flowed)
pd = flowed_data.GetPointData()
omega = vtk_to_numpy(pd.GetArray("GaussianCurvature"))
energy = vtk_to_numpy(pd.GetArray("DevelopabilityEnergy"))
history = vtk_to_numpy(flowed_data.GetFieldData().GetArray("EnergyHistory"))
iterations = flowed_data.GetFieldData().GetArray("Iterations").GetValue(0)

# The input coloured by its own angle defect: evaluate it with the flow at 0 iterations.
source = OpenDataFile(input_file)
if plugin:
    LoadPlugin(plugin, remote=False, ns=globals())
    evaluated = globals()["DevelopabilityFlow"](Input=source, MaximumIterations=0)
    input_omega = vtk_to_numpy(servermanager.Fetch(evaluated).GetPointData().GetArray("GaussianCurvature"))
else:
    evaluated = source
    input_omega = None

bounds = flowed_data.GetBounds()
shift = 1.15 * (bounds[1] - bounds[0])
moved = Transform(Input=flowed)
moved.Transform.Translate = [shift, 0.0, 0.0]

view = white_view(1200, 600)
left = Show(evaluated, view)
right = Show(moved, view)
scale = max(1e-3, float(np.percentile(np.abs(omega), 99)))
for display in (left, right):
    ColorBy(display, ("POINTS", "GaussianCurvature"))
lut = GetColorTransferFunction("GaussianCurvature")
lut.ApplyPreset("Cool to Warm", True)
lut.RescaleTransferFunction(-scale, scale)
right.SetScalarBarVisibility(view, True)
bar = GetScalarBar(lut, view)
bar.Title = "Gaussian curvature (angle defect, rad)"
bar.ComponentTitle = ""
bar.TitleColor = [0.1, 0.1, 0.1]
bar.LabelColor = [0.1, 0.1, 0.1]
bar.WindowLocation = "Any Location"
bar.Orientation = "Horizontal"
bar.Position = [0.3, 0.04]
bar.ScalarBarLength = 0.4
Render(view)  # the first render resets the camera; place it afterwards
centre = [0.5 * (bounds[0] + bounds[1]) + 0.5 * shift, 0.5 * (bounds[2] + bounds[3]),
          0.5 * (bounds[4] + bounds[5])]
view.CameraFocalPoint = centre
view.CameraPosition = [centre[0], centre[1] - 0.8 * shift, centre[2] + 2.7 * shift]
view.CameraViewUp = [0.0, 1.0, 0.0]
view.CameraViewAngle = 30.0
Render(view)
SaveScreenshot(png_file, view, ImageResolution=[1200, 600])

interior = omega != 0.0
flat_share = float(np.mean(np.abs(omega[interior]) < 1e-3)) if interior.any() else 1.0
print("metrics: vertices %d, iterations %d, covariance energy %.6g -> %.6g (%.1f %%)" % (
    len(omega), iterations, history[0], history[-1], 100.0 * (history[-1] - history[0]) / history[0]))
print("metrics: |Gaussian curvature| max %.4g mean %.4g median %.4g rad, share < 1e-3 rad: %.1f %%" % (
    np.max(np.abs(omega)), np.mean(np.abs(omega)), np.median(np.abs(omega)), 100.0 * flat_share))
if input_omega is not None:
    input_flat = float(np.mean(np.abs(input_omega[input_omega != 0.0]) < 1e-3))
    print("metrics: input share of |Gaussian curvature| < 1e-3 rad: %.1f %%" % (100.0 * input_flat))
print("wrote", png_file)
