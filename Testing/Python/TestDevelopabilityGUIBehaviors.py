"""ParaView GUI test of the plugin's GUI behaviours, run by RunGuiSessionTest.sh as
`paraview --script=THIS` under Xvfb (a fresh HOME, the plugin auto-loaded). The script
(DEVELOPABILITY_GUI_WORK is its work directory):

1. Snapshots open on the result: a Flow with SnapshotInterval shown in the render view puts the
   animation time on its last time step; scrubbing stays; a new run (another MaximumIterations)
   opens on its last step again; the data there is the result; a Seam Cut downstream computes on
   it; the energy's colour map is the plugin's (log scale, fixed range).
2. Shows Seam Cut's seams and Flatten's layout (the driver checks the screenshot: the layout in a
   2D view of its own, the seams as cyan tubes).
3. Abort: writes WORK/abort-ready and runs a long flow; the driver clicks the progress bar's
   abort button; the flow must return early with a valid mesh and its arrays.

Findings go to WORK/status.txt; the script creates WORK/script-done when it ends (ParaView keeps
running: the driver takes the screenshot after the event loop has drawn the views).
"""
import math
import os
import time
import traceback

work = os.environ["DEVELOPABILITY_GUI_WORK"]
status = open(os.path.join(work, "status.txt"), "w")
failures = []


def log(message):
    status.write(message + "\n")
    status.flush()


def check(condition, message):
    if not condition:
        failures.append(message)
        log("FAIL: " + message)


try:
    import paraview.simple as simple
    from paraview import servermanager

    # 1. Snapshots open on the result.
    sphere = simple.Sphere(ThetaResolution=24, PhiResolution=18)
    flow = simple.DevelopabilityFlow(Input=sphere, MaximumIterations=40, SubdivisionLevels=0,
                                     SnapshotInterval=10)
    view = simple.GetActiveViewOrCreate("RenderView")
    simple.Show(flow, view)
    simple.Render(view)
    times = list(flow.TimestepValues)
    scene = simple.GetAnimationScene()
    log("snapshots %r, animation time %g" % (times, scene.AnimationTime))
    check(times == [0.0, 10.0, 20.0, 30.0, 40.0], "Flow time steps %r" % times)
    check(scene.AnimationTime == times[-1],
          "after the flow ran, the animation time is %g, not its last step %g" % (scene.AnimationTime, times[-1]))
    flow.UpdatePipeline(scene.AnimationTime)
    shown = flow.FieldData["Iterations"].GetRange()[0]
    check(shown == 40, "the data at the animation time is iteration %g, not the result (40)" % shown)
    # Scrubbing stays where the user puts it (no run); a new run opens on its result again.
    scene.AnimationTime = 10.0
    simple.Render(view)
    check(scene.AnimationTime == 10.0, "scrubbed to 10, the animation time went to %g" % scene.AnimationTime)
    flow.MaximumIterations = 30
    simple.Render(view)
    log("scrubbed to 10 and stayed; MaximumIterations 30: the animation time is %g" % scene.AnimationTime)
    check(scene.AnimationTime == 30.0,
          "after a run with MaximumIterations 30 the animation time is %g, not 30" % scene.AnimationTime)
    flow.MaximumIterations = 40
    simple.Render(view)
    cut = simple.DevelopabilitySeamCut(Input=flow)
    simple.Show(cut, view)
    simple.Render(view)
    cut_data = servermanager.Fetch(cut)
    result = servermanager.Fetch(flow)
    energy_cut = cut_data.GetPointData().GetArray("DevelopabilityEnergy").GetRange()
    energy_result = result.GetPointData().GetArray("DevelopabilityEnergy").GetRange()
    check(abs(energy_cut[1] - energy_result[1]) <= 1e-12 * max(1.0, energy_result[1]),
          "Seam Cut downstream computed on another time: energy max %r vs the result's %r" % (energy_cut, energy_result))
    display = simple.GetDisplayProperties(flow, view)
    colour = list(display.ColorArrayName)
    lut = simple.GetColorTransferFunction("DevelopabilityEnergy")
    points = list(lut.RGBPoints)
    log("Flow coloured by %r; its colour map: log %d, range [%g, %g]" % (colour, lut.UseLogScale, points[0], points[-4]))
    check(colour == ["POINTS", "DevelopabilityEnergy"], "Flow is coloured by %r" % colour)
    check(lut.UseLogScale == 1 and math.isclose(points[0], 1e-6) and math.isclose(points[-4], 0.1),
          "the energy's colour map is not the plugin's (log %r, range [%g, %g])" % (lut.UseLogScale, points[0], points[-4]))

    # 2. The seams and the layout, for the driver's screenshot.
    simple.Hide(flow, view)
    simple.Show(simple.OutputPort(cut, 1), view)
    flat = simple.DevelopabilityFlatten(Input=cut)
    simple.Show(simple.OutputPort(flat, 1), view)
    simple.Render(view)
    log("shown: Seam Cut's mesh and seams, Flatten's layout")

    # 3. Abort mid-flow.
    big = simple.Sphere(ThetaResolution=64, PhiResolution=64)
    long_flow = simple.DevelopabilityFlow(Input=big, MaximumIterations=20000, GradientTolerance=0.0, Remesh=0,
                                          SubdivisionLevels=0)
    open(os.path.join(work, "abort-ready"), "w").close()
    start = time.time()
    long_flow.UpdatePipeline()
    seconds = time.time() - start
    aborted = servermanager.Fetch(long_flow)
    iterations = aborted.GetFieldData().GetArray("Iterations").GetValue(0)
    energy = aborted.GetPointData().GetArray("DevelopabilityEnergy")
    log("the long flow returned after %d of 20000 iterations in %.1f s" % (iterations, seconds))
    check(0 < iterations < 20000, "the flow was not aborted: %d iterations" % iterations)
    check(aborted.GetNumberOfPoints() == big.GetDataInformation().GetNumberOfPoints() and
          aborted.GetNumberOfPolys() == big.GetDataInformation().GetNumberOfCells(),
          "the aborted flow's mesh is not the input's topology")
    check(energy is not None and energy.GetNumberOfTuples() == aborted.GetNumberOfPoints() and
          all(math.isfinite(energy.GetValue(k)) for k in range(energy.GetNumberOfTuples())),
          "the aborted flow's DevelopabilityEnergy is missing or not finite")
except Exception:
    failures.append("exception")
    log("FAIL: " + traceback.format_exc())

log("SCRIPT PASSED" if not failures else "SCRIPT FAILED (%d)" % len(failures))
status.close()
open(os.path.join(work, "script-done"), "w").close()
