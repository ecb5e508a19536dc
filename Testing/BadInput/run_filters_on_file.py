"""pvpython worker of TestBadInputFilters.py: opens one mesh file with ParaView's reader and runs
each Developability filter on it directly (Flow, Subdivide, Seam Cut, Flatten), then the chain
Flow -> Seam Cut -> Flatten. Before each filter it prints a marker line to stdout and stderr, so
that the driver can attribute VTK's error messages (stderr) to the filter; after each filter one
line `RESULT <filter> <points> <cells>` per output port, and whether the reader's output (the
filter's input) is unchanged.

usage: pvpython run_filters_on_file.py PLUGIN.so MESH_FILE
"""
import sys

import numpy as np
from paraview import servermanager
from paraview.simple import LoadPlugin, OpenDataFile, Delete
from paraview.vtk.util.numpy_support import vtk_to_numpy

plugin_file, mesh_file = sys.argv[1], sys.argv[2]
LoadPlugin(plugin_file, remote=False, ns=globals())
FLOW = dict(MaximumIterations=20, SubdivisionLevels=1)


def marker(text):
    for stream in (sys.stdout, sys.stderr):
        stream.write("=== %s\n" % text)
        stream.flush()


def snapshot(proxy):
    data = servermanager.Fetch(proxy)
    if data is None or not data.GetNumberOfPoints():
        return (0, 0, b"")
    points = vtk_to_numpy(data.GetPoints().GetData())
    return (data.GetNumberOfPoints(), data.GetNumberOfCells(), np.ascontiguousarray(points).tobytes())


def report(name, proxy, ports):
    proxy.UpdatePipeline()
    for port in range(ports):
        data = servermanager.Fetch(proxy, idx=port)
        points = data.GetNumberOfPoints() if data else 0
        cells = data.GetNumberOfCells() if data else 0
        finite = True
        if points:
            finite = bool(np.isfinite(vtk_to_numpy(data.GetPoints().GetData())).all())
        print("RESULT %s %d %d %d %s" % (name, port, points, cells, "finite" if finite else "non-finite"))
        sys.stdout.flush()


marker("open")
reader = OpenDataFile(mesh_file)
if reader is None:
    print("NOREADER")
    sys.exit(0)
reader.UpdatePipeline()
before = snapshot(reader)
print("READ %d %d" % before[:2])
filters = [("Flow", lambda: DevelopabilityFlow(Input=reader, **FLOW), 1),
           ("Subdivide", lambda: DevelopabilitySubdivide(Input=reader), 1),
           ("SeamCut", lambda: DevelopabilitySeamCut(Input=reader), 2),
           ("Flatten", lambda: DevelopabilityFlatten(Input=reader), 2)]
for name, make, ports in filters:
    marker(name)
    proxy = make()
    report(name, proxy, ports)
    Delete(proxy)
marker("Chain")
flow = DevelopabilityFlow(Input=reader, **FLOW)
cut = DevelopabilitySeamCut(Input=flow)
flat = DevelopabilityFlatten(Input=cut)
report("Chain", flat, 2)
for proxy in (flat, cut, flow):
    Delete(proxy)
marker("end")
print("INPUT %s" % ("unchanged" if snapshot(reader) == before else "CHANGED"))
print("DONE")
