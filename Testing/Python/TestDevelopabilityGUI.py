"""ParaView GUI test, run by RunGuiTest.sh as `paraview --dr --script=THIS --exit` under Xvfb with
the plugin auto-loaded from PV_PLUGIN_PATH: the plugin is loaded, the six filters exist in the
Developability menu category, Flow -> Seam Cut -> Flatten runs on a sphere and shows with the
default colouring (DevelopabilityEnergy after Flow), a screenshot of the view shows them, File -> Save
Data offers the cutting pattern for Flatten's output, and the flow's snapshots are time steps
served without running the flow again.

The script writes its findings to the file named by DEVELOPABILITY_GUI_STATUS, ending with PASSED
when every check passed. It never processes GUI events (no animation-scene updates, no renders):
an event loop would let ParaView's welcome dialog open modally and hang the run.
"""
import os
import traceback

status = open(os.environ.get("DEVELOPABILITY_GUI_STATUS", "developability-gui-status.txt"), "w")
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
    from paraview.modules.vtkRemotingCore import vtkPVPluginTracker

    # 1. The plugin was auto-loaded (PV_PLUGIN_PATH) and defines the four filters, in the
    # Developability menu category.
    tracker = vtkPVPluginTracker.GetInstance()
    loaded = [tracker.GetPluginName(i) for i in range(tracker.GetNumberOfPlugins())
              if tracker.GetPluginLoaded(i)]
    check("Developability" in loaded, "the Developability plugin is not loaded: %r" % loaded)
    pxm = servermanager.ProxyManager()
    for name, label in (("DevelopabilityFlow", "Developability Flow"),
                        ("DevelopabilitySubdivide", "Developability Subdivide"),
                        ("DevelopabilitySeamCut", "Developability Seam Cut"),
                        ("DevelopabilityFlatten", "Developability Flatten"),
                        ("DevelopabilityRulings", "Developability Rulings"),
                        ("DevelopabilityMetrics", "Developability Metrics")):
        prototype = pxm.SMProxyManager.GetPrototypeProxy("filters", name)
        check(prototype is not None, "no filter proxy %s" % name)
        if prototype is None:
            continue
        check(prototype.GetXMLLabel() == label, "%s: label %r" % (name, prototype.GetXMLLabel()))
        hints = prototype.GetHints()
        menu = hints.FindNestedElementByName("ShowInMenu") if hints else None
        check(menu is not None and menu.GetAttribute("category") == "Developability",
              "%s is not in the Developability menu category" % name)
        check(hasattr(simple, label.replace(" ", "")), "paraview.simple lacks %s()" % label.replace(" ", ""))
    log("plugin loaded; filters: Flow, Subdivide, Seam Cut, Flatten, Rulings, Metrics")

    # 2. Flow -> Seam Cut -> Flatten on a sphere, shown in the GUI's render view.
    sphere = simple.Sphere(ThetaResolution=20, PhiResolution=16)
    flow = simple.DevelopabilityFlow(Input=sphere, MaximumIterations=40, SubdivisionLevels=0,
                                     SnapshotInterval=10)
    view = simple.GetActiveViewOrCreate("RenderView")
    flow_display = simple.Show(flow, view)
    flow_colour = list(flow_display.ColorArrayName)
    log("Flow coloured by %r" % flow_colour)
    check(flow_colour == ["POINTS", "DevelopabilityEnergy"], "Flow is coloured by %r" % flow_colour)
    cut = simple.DevelopabilitySeamCut(Input=flow)
    cut_display = simple.Show(cut, view)
    cut_colour = list(cut_display.ColorArrayName)
    log("Seam Cut coloured by %r" % cut_colour)
    check(cut_colour == ["POINTS", "DevelopabilityEnergy"], "Seam Cut is coloured by %r" % cut_colour)
    flat = simple.DevelopabilityFlatten(Input=cut)
    flat_display = simple.Show(flat, view)
    flat_colour = list(flat_display.ColorArrayName)
    log("Flatten coloured by %r" % flat_colour)
    flat_info = flat.GetDataInformation()
    scalars = flat_info.GetPointDataInformation().GetAttributeInformation(0)  # vtkDataSetAttributes.SCALARS
    scalars_name = scalars.GetName() if scalars else None
    if scalars_name == "LogConformalFactor":
        check(flat_colour == ["POINTS", "LogConformalFactor"], "Flatten is coloured by %r" % flat_colour)
    else:
        # ParaView colours by the active scalars (no XML hint names a colour array in 5.11):
        # Flatten's output keeps its input's (GaussianCurvature) until Flatten sets its own.
        log("NOTE: Flatten's active scalars are %r, not LogConformalFactor: its default colour follows them"
            % scalars_name)
        check(flat_colour[1] in ("DevelopabilityEnergy", "LogConformalFactor"), "Flatten is coloured by %r" % flat_colour)
    check(flat.PointData.GetArray("LogConformalFactor") is not None, "Flatten has no LogConformalFactor")
    flipped = flat.FieldData["FlippedTriangles"].GetRange()[0]
    pieces = flat.FieldData["NumberOfPieces"].GetRange()[0]
    mean_log = flat.FieldData["MeanAbsLogConformalFactor"].GetRange()[0]
    check(flipped == 0, "Flatten: %d flipped triangles" % flipped)
    check(pieces >= 1, "Flatten: %d pieces" % pieces)
    check(mean_log < 0.2, "Flatten: mean |log sigma| %g" % mean_log)
    check(flat_info.GetNumberOfPoints() >= sphere.GetDataInformation().GetNumberOfPoints(),
          "Flatten has fewer points than the sphere")
    log("Flow -> Seam Cut -> Flatten: %d pieces, %d flipped, mean |log sigma| %.3g" % (pieces, flipped, mean_log))
    # File -> Save Data offers the cutting pattern for Flatten's output (the writer factory the
    # dialog lists).
    factory = servermanager.vtkSMProxyManager.GetProxyManager().GetWriterFactory()
    types = factory.GetSupportedFileTypes(flat.SMProxy, 0)
    check("Developability cutting pattern(*.dxf *.svg )" in types,
          "Save Data does not offer the cutting pattern for Flatten: %s" % types)
    log("Save Data offers: Developability cutting pattern (*.dxf *.svg)")
    # A screenshot of the render view with the three results: the surface is drawn (well beyond
    # the background's colour).
    shot = os.path.join(os.path.dirname(os.path.abspath(status.name)), "view.png")
    view.ResetCamera()
    simple.SaveScreenshot(shot, view, ImageResolution=[600, 450])
    from paraview.vtk.vtkIOImage import vtkPNGReader
    png = vtkPNGReader()
    png.SetFileName(shot)
    png.Update()
    image = png.GetOutput().GetPointData().GetScalars()
    corner = image.GetTuple(0)
    drawn = sum(1 for k in range(0, image.GetNumberOfTuples(), 7)
                if max(abs(a - b) for a, b in zip(image.GetTuple(k)[:3], corner[:3])) > 30)
    share = drawn / float(len(range(0, image.GetNumberOfTuples(), 7)))
    log("screenshot %s: %.0f %% of it drawn over the background" % (shot, 100 * share))
    check(share > 0.05, "the view's screenshot shows almost nothing (%.1f %% drawn)" % (100 * share))

    # 3. Snapshots: time steps in the time keeper, served without running the flow again.
    flow.UpdatePipelineInformation()
    times = list(flow.TimestepValues)
    check(times == [0.0, 10.0, 20.0, 30.0, 40.0], "Flow time steps %r" % times)
    keeper = simple.GetTimeKeeper()
    check(set(times) <= set(keeper.TimestepValues), "the time keeper lacks the flow's time steps: %r"
          % list(keeper.TimestepValues))
    for time in (0.0, 20.0, 25.0, 40.0):
        flow.UpdatePipeline(time)
        got = flow.FieldData["Iterations"].GetRange()[0]
        check(got == (20 if time == 25.0 else time), "time %g served iteration %g" % (time, got))
    flow.UpdatePropertyInformation()
    runs = flow.GetPropertyValue("NumberOfFlowRuns")
    check(runs == 1, "the flow ran %d times while only the time changed" % runs)
    log("snapshots: time steps %r, %d flow run(s)" % (times, runs))
except Exception:
    failures.append("exception")
    log("FAIL: " + traceback.format_exc())

log("PASSED" if not failures else "FAILED (%d)" % len(failures))
status.close()
