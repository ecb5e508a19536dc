"""ParaView GUI test on a pvserver, run by RunGuiSessionTest.sh ... server: the limitation the
README states. Connected to a pvserver, the GUI cannot abort a Developability filter: the server
computes in its own process and reads no message from the client until the filter has finished,
so the plugin leaves the abort button disabled. The script (DEVELOPABILITY_GUI_WORK is its work
directory) writes WORK/abort-ready, runs a long flow on the server (the driver checks that the
button stays disabled and clicks where it is) and checks that it ran exactly as the same flow run
again without a click, with the input's points; then it creates WORK/script-done.
"""
import os
import traceback

work = os.environ["DEVELOPABILITY_GUI_WORK"]
status = open(os.path.join(work, "status.txt"), "w")
failures = []


def log(message):
    status.write(message + "\n")
    status.flush()


try:
    import paraview.simple as simple
    from paraview import servermanager

    remote = servermanager.ActiveConnection.IsRemote()
    log("connected to a pvserver: %s" % remote)
    if not remote:
        failures.append("not connected to a pvserver")
    sphere = simple.Sphere(ThetaResolution=64, PhiResolution=64)
    flow = simple.DevelopabilityFlow(Input=sphere, MaximumIterations=4000, GradientTolerance=0.0, Remesh=0,
                                     SubdivisionLevels=0)
    open(os.path.join(work, "abort-ready"), "w").close()
    flow.UpdatePipeline()
    result = servermanager.Fetch(flow)
    iterations = result.GetFieldData().GetArray("Iterations").GetValue(0)
    # The same flow again, with nobody clicking: the click changed nothing.
    again = simple.DevelopabilityFlow(Input=sphere, MaximumIterations=4000, GradientTolerance=0.0,
                                      Remesh=0, SubdivisionLevels=0)
    again.UpdatePipeline()
    undisturbed = servermanager.Fetch(again).GetFieldData().GetArray("Iterations").GetValue(0)
    log("the flow on the pvserver ran %d iterations with the click, %d without (no abort there)"
        % (iterations, undisturbed))
    if iterations != undisturbed or result.GetNumberOfPoints() != sphere.GetDataInformation().GetNumberOfPoints():
        failures.append("the flow on the pvserver did not run as without the click, with the input's points")
except Exception:
    failures.append("exception")
    log("FAIL: " + traceback.format_exc())

for failure in failures:
    log("FAIL: " + failure)
log("SCRIPT PASSED" if not failures else "SCRIPT FAILED (%d)" % len(failures))
status.close()
open(os.path.join(work, "script-done"), "w").close()
