"""A ParaView GUI scene for a screenshot of the plugin's default views: Developability Flow (with
snapshots), Seam Cut and Flatten on a mesh, as a user builds them — the cut mesh coloured by the
energy (log scale) with the seams as tubes in the 3D view, the layout in its own 2D view coloured
by the scale error, the animation time on the flow's result.

Run inside the ParaView GUI with the plugin loaded, e.g. by Examples/screenshot_gui.sh:
    DEVELOPABILITY_INPUT=Data/bumpy_icosphere.obj paraview --script=Examples/show_pipeline.py
(`paraview --script` passes no arguments: the mesh comes from the environment; the flow uses one
subdivision level to stay quick). When the scene is set up it creates the file named by
DEVELOPABILITY_DONE, if set; the GUI then lays out and draws the views in its event loop.
"""
import os

import paraview.simple as simple

mesh = simple.OpenDataFile(os.environ["DEVELOPABILITY_INPUT"])
simple.RenameSource(os.path.basename(os.environ["DEVELOPABILITY_INPUT"]), mesh)
flow = simple.DevelopabilityFlow(Input=mesh, SubdivisionLevels=1, SnapshotInterval=50)
view = simple.GetActiveViewOrCreate("RenderView")
simple.Show(flow, view)
simple.Render(view)
cut = simple.DevelopabilitySeamCut(Input=flow)
simple.Hide(flow, view)
simple.Show(cut, view)
simple.Show(simple.OutputPort(cut, 1), view)
flat = simple.DevelopabilityFlatten(Input=cut)
simple.Show(simple.OutputPort(flat, 1), view)
simple.Render(view)
simple.SetActiveSource(flow)

done = os.environ.get("DEVELOPABILITY_DONE")
if done:
    open(done, "w").close()
