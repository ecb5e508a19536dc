"""pvpython test of the flow snapshots as time steps: DevelopabilityFlow with SnapshotInterval
advertises its time steps (TimestepValues, the time keeper, the animation scene), serves the
latest snapshot at or before each requested time with the energies of the run's EnergyHistory,
and runs the flow once however the time changes (NumberOfFlowRuns), again after a parameter
change.

usage: pvpython TestDevelopabilityFlowSnapshots.py PLUGIN.so
"""
import sys

import numpy as np
from paraview import servermanager
from paraview.simple import (LoadPlugin, Sphere, Delete, GetTimeKeeper, GetAnimationScene)
from paraview.vtk.util.numpy_support import vtk_to_numpy

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)


LoadPlugin(sys.argv[1], remote=False, ns=globals())
DevelopabilityFlow = globals()["DevelopabilityFlow"]


def runs(proxy):
    proxy.UpdatePropertyInformation()
    return proxy.GetPropertyValue("NumberOfFlowRuns")


sphere = Sphere(ThetaResolution=14, PhiResolution=10)
flow = DevelopabilityFlow(Input=sphere, MaximumIterations=10, SubdivisionLevels=1, GradientTolerance=0.0)
check(flow.SnapshotInterval == 0, "SnapshotInterval default is not 0")
flow.UpdatePipelineInformation()
check(len(flow.TimestepValues) == 0, "time steps without snapshots: %r" % list(flow.TimestepValues))

flow.SnapshotInterval = 4
flow.UpdatePipelineInformation()
planned = [0.0, 4.0, 8.0, 12.0, 16.0, 20.0]
check(list(flow.TimestepValues) == planned, "TimestepValues %r, expected %r" % (list(flow.TimestepValues), planned))
check(list(GetTimeKeeper().TimestepValues) == planned,
      "the time keeper sees %r" % list(GetTimeKeeper().TimestepValues))
scene = GetAnimationScene()
scene.UpdateAnimationUsingDataTimeSteps()
check((scene.StartTime, scene.EndTime) == (0.0, 20.0), "animation range %r" % ((scene.StartTime, scene.EndTime),))

# The result (a time after the last iteration) and its energy history.
flow.UpdatePipeline(1000.0)
result = servermanager.Fetch(flow)
history = vtk_to_numpy(result.GetFieldData().GetArray("EnergyHistory"))
iterations = result.GetFieldData().GetArray("Iterations").GetValue(0)
check(iterations > 10 and len(history) == iterations + 1, "result: %d iterations, %d history entries" % (iterations, len(history)))
check(runs(flow) == 1, "the first update ran the flow %d times" % runs(flow))
input_points = sphere.GetDataInformation().GetNumberOfPoints()

# Scrub: each time gets the latest snapshot at or before it; the flow does not run again.
for time, snapshot in ((0.0, 0), (5.0, 4), (8.0, 8), (13.5, 12), (16.0, 16), (20.0, iterations if iterations < 20 else 20)):
    flow.UpdatePipeline(time)
    info = flow.GetDataInformation()
    got = flow.FieldData["Iterations"].GetRange()[0]
    check(got == snapshot, "time %g: snapshot of iteration %d, expected %d" % (time, got, snapshot))
    total = flow.FieldData["TotalEnergy"].GetRange()[0]
    check(abs(total - history[int(got)]) <= 1e-12 * max(1.0, abs(total)),
          "time %g: TotalEnergy %.17g, EnergyHistory[%d] %.17g" % (time, total, got, history[int(got)]))
    points = info.GetNumberOfPoints()
    if got <= 10:
        check(points <= input_points, "time %g: %d points before subdivision (input %d)" % (time, points, input_points))
    else:
        check(points > 3 * input_points, "time %g: %d points after subdivision (input %d)" % (time, points, input_points))
    print("time %5.1f: iteration %2d, %4d points, total energy %.6g" % (time, got, points, total))
check(runs(flow) == 1, "scrubbing ran the flow again: %d runs" % runs(flow))

# The animation scene drives the same times (Snap To TimeSteps).
scene.AnimationTime = 8.0
check(GetTimeKeeper().Time == 8.0, "the time keeper is at %g" % GetTimeKeeper().Time)
flow.UpdatePipeline(GetTimeKeeper().Time)  # what a view does at the animation time
eight = servermanager.Fetch(flow)
check(eight.GetFieldData().GetArray("Iterations").GetValue(0) == 8, "the snapshot at animation time 8")
check(eight.GetPointData().GetScalars() is not None and eight.GetPointData().GetScalars().GetName() == "DevelopabilityEnergy",
      "the active scalars are not DevelopabilityEnergy")
check(runs(flow) == 1, "the animation ran the flow again: %d runs" % runs(flow))

# A parameter change runs it once more.
flow.FidelityWeight = 1.0
flow.UpdatePipeline(4.0)
flow.UpdatePipeline(12.0)
check(runs(flow) == 2, "after a parameter change: %d runs, expected 2" % runs(flow))

Delete(flow)
Delete(sphere)
if failures:
    print("%d failure(s)" % len(failures))
    sys.exit(1)
print("TestDevelopabilityFlowSnapshots: all checks passed")
