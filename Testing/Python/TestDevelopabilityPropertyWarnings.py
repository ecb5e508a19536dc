"""pvpython: values outside a property's range (or NaN) set through paraview.simple are reported
as a warning of the filter naming the property, the value given and the value used; values
inside give none.

usage: pvpython TestDevelopabilityPropertyWarnings.py PLUGIN_FILE
"""
import sys

from paraview.simple import LoadPlugin, Sphere

LoadPlugin(sys.argv[1], remote=False, ns=globals())
failures = []


def warnings_of(proxy, settings):
    """The warnings the filter of @p proxy gives when @p settings (name: value) are applied."""
    messages = []
    vtk_filter = proxy.GetClientSideObject()

    def record(obj, event, text=None):
        messages.append(text)
    record.CallDataType = "string0"
    tag = vtk_filter.AddObserver("WarningEvent", record)
    for name, value in settings.items():
        setattr(proxy, name, value)
    proxy.UpdateVTKObjects()
    vtk_filter.RemoveObserver(tag)
    return messages


sphere = Sphere()
flow = DevelopabilityFlow(Input=sphere)
cases = [
    ({"EnergyType": 99}, "EnergyType 99 is outside its range [0, 5]: using 5."),
    ({"MaximumIterations": -5}, "MaximumIterations -5 is outside its range [0, 100000]: using 0."),
    ({"SubdivisionLevels": 12}, "SubdivisionLevels 12 is outside its range [0, 4]: using 4."),
    ({"GradientTolerance": float("nan")}, "GradientTolerance nan is not a number: keeping 0.001."),
    ({"FidelityWeight": float("nan")}, "FidelityWeight nan is not a number: keeping"),
]
for settings, expected in cases:
    got = warnings_of(flow, settings)
    if len(got) != 1 or expected not in got[0]:
        failures.append("%s: expected one warning '%s', got %r" % (settings, expected, got))
got = warnings_of(flow, {"EnergyType": 1, "MaximumIterations": 50, "GradientTolerance": 1e-4})
if got:
    failures.append("values inside the range gave warnings: %r" % got)
cut = DevelopabilitySeamCut(Input=flow)
got = warnings_of(cut, {"LengthWeight": -1.0})
if len(got) != 1 or "LengthWeight -1 is outside its range [0, 1000000000]: using 0." not in got[0]:
    failures.append("Seam Cut LengthWeight -1: %r" % got)

for failure in failures:
    print("FAIL:", failure)
if failures:
    sys.exit(1)
print("all property warnings as expected")
