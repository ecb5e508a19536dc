"""A ParaView GUI scene for a screenshot of the metrics table: the flattened design in a render
view (coloured by DevelopabilityEnergy, on the plugin's log scale, so that its seams show) beside a
spreadsheet view of Developability Metrics against the input mesh (without that array: uncoloured).

Run inside the ParaView GUI with the plugin loaded, e.g. by Examples/screenshot_gui.sh:
    DEVELOPABILITY_DESIGN=demo-output/flat.vtp DEVELOPABILITY_INPUT=Data/bumpy_icosphere.obj \
    paraview --script=Examples/show_metrics.py
(`paraview --script` passes no arguments: the two files come from the environment). When the
scene is set up it creates the file named by DEVELOPABILITY_DONE, if set, so that a caller knows
when to take the screenshot; the GUI then draws it when it enters its event loop.
"""
import os

import paraview.simple as simple

design_file = os.environ["DEVELOPABILITY_DESIGN"]
input_file = os.environ["DEVELOPABILITY_INPUT"]

design = simple.OpenDataFile(design_file)
simple.RenameSource(os.path.basename(design_file), design)
reference = simple.OpenDataFile(input_file)
simple.RenameSource(os.path.basename(input_file), reference)
metrics = simple.DevelopabilityMetrics(Input=design, Reference=reference)

render_view = simple.GetActiveViewOrCreate("RenderView")
display = simple.Show(design, render_view)
if design.PointData.GetArray("DevelopabilityEnergy") is not None:
    # Its colour map is the plugin's default for the name (log scale); ColorBy() rescales it to
    # the data, so back to the default's 1e-6 … 0.1.
    simple.ColorBy(display, ("POINTS", "DevelopabilityEnergy"))
    simple.GetColorTransferFunction("DevelopabilityEnergy").RescaleTransferFunction(1e-6, 0.1)
    display.SetScalarBarVisibility(render_view, True)
render_view.OrientationAxesVisibility = 0
render_view.ResetCamera()

layout = simple.GetLayout()
layout.SplitHorizontal(0, 0.4)
table_view = simple.CreateView("SpreadSheetView")
simple.AssignViewToLayout(view=table_view, layout=layout, hint=2)
simple.Show(metrics, table_view)
table_view.HiddenColumnLabels = ["Row ID", "Key"]
simple.SetActiveSource(metrics)

done = os.environ.get("DEVELOPABILITY_DONE")
if done:
    open(done, "w").close()
