"""The whole Developability pipeline in pvpython: Flow -> Seam Cut -> Flatten.

usage: pvpython pipeline.py [MESH] [--plugin Developability.so] [--iterations N] [--levels L]
                            [--output-dir DIR]

MESH (.obj .ply .stl .vtp .vtk; default Data/bumpy_icosphere.obj) is flowed toward a piecewise
developable surface (DevelopabilityFlow, L subdivision levels of N iterations each; defaults 200
and 2, the filter's), cut along its seams into disks (DevelopabilitySeamCut) and flattened
(DevelopabilityFlatten). Prints what each stage did; with --output-dir writes flow.vtp, cut.vtp,
seams.vtp, flat.vtp and layout.vtp. Exits non-zero when the result is not what the pipeline
promises: the energy must drop, every piece must flatten without flipped or overlapping
triangles, at true scale.

The plugin is loaded from --plugin, else from the build tree next to this script
(build/lib/paraview-5.11/plugins/Developability/Developability.so).
"""
import argparse
import os
import sys
import time

import numpy as np
from paraview import servermanager
from paraview.simple import LoadPlugin, OpenDataFile, SaveData
from paraview.vtk.util.numpy_support import vtk_to_numpy

here = os.path.dirname(os.path.abspath(__file__))
parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
parser.add_argument("mesh", nargs="?", default=os.path.join(here, "..", "Data", "bumpy_icosphere.obj"))
parser.add_argument("--plugin", default=os.path.join(
    here, "..", "build", "lib", "paraview-5.11", "plugins", "Developability", "Developability.so"))
parser.add_argument("--iterations", type=int, default=200, help="MaximumIterations (per level)")
parser.add_argument("--levels", type=int, default=2, help="SubdivisionLevels")
parser.add_argument("--output-dir", help="write the stages' outputs here")
args = parser.parse_args()

LoadPlugin(args.plugin, remote=False, ns=globals())
source = OpenDataFile(args.mesh)
if source is None:
    sys.exit("cannot read %s" % args.mesh)


def field(data, name):
    return data.GetFieldData().GetArray(name).GetValue(0)


def flat_share(data):
    """Share of interior vertices with |angle defect| < 1e-3 rad (the README's flat share)."""
    faces = vtk_to_numpy(data.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    edges = np.sort(np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]]), axis=1)
    unique, count = np.unique(edges, axis=0, return_counts=True)
    interior = np.ones(data.GetNumberOfPoints(), dtype=bool)
    interior[unique[count == 1].ravel()] = False
    omega = vtk_to_numpy(data.GetPointData().GetArray("GaussianCurvature"))[interior]
    return float(np.mean(np.abs(omega) < 1e-3)) if len(omega) else 1.0


failures = []


def require(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)


# 1. Flow.
start = time.perf_counter()
flow = DevelopabilityFlow(Input=source, MaximumIterations=args.iterations, SubdivisionLevels=args.levels)
flowed = servermanager.Fetch(flow)
flow_seconds = time.perf_counter() - start
history = vtk_to_numpy(flowed.GetFieldData().GetArray("EnergyHistory"))
print("Flow:     %d -> %d vertices, %d iterations, energy %.4g -> %.4g (%.1fx), flat share %.1f %%, %.2f s" % (
    servermanager.Fetch(source).GetNumberOfPoints(), flowed.GetNumberOfPoints(), field(flowed, "Iterations"),
    history[0], history[-1], history[0] / max(history[-1], 1e-300), 100 * flat_share(flowed), flow_seconds))
require(history[-1] < history[0], "the flow did not lower the energy")

# 2. Seam Cut.
start = time.perf_counter()
cut = DevelopabilitySeamCut(Input=flow)
cut_mesh = servermanager.Fetch(cut, idx=0)
seams = servermanager.Fetch(cut, idx=1)
cut_seconds = time.perf_counter() - start
pieces = field(cut_mesh, "NumberOfPieces")
print("Seam Cut: %d pieces, %d punctures, %d seam curves, seam length %.4g, %.2f s" % (
    pieces, field(cut_mesh, "NumberOfPunctures"), seams.GetNumberOfLines(), field(cut_mesh, "SeamLength"),
    cut_seconds))
require(pieces >= 1 and cut_mesh.GetNumberOfPolys() == flowed.GetNumberOfPolys(),
        "the cut lost triangles or made no piece")

# 3. Flatten.
start = time.perf_counter()
flatten = DevelopabilityFlatten(Input=cut)
flat = servermanager.Fetch(flatten, idx=0)
layout = servermanager.Fetch(flatten, idx=1)
flat_seconds = time.perf_counter() - start
flipped = field(flat, "FlippedTriangles")
overlapping = field(flat, "OverlappingPieces")
mean_log, max_log = field(flat, "MeanAbsLogConformalFactor"), field(flat, "MaxAbsLogConformalFactor")
print("Flatten:  %d pieces, %d flipped, %d overlapping, mean / max |log sigma| %.3g / %.3g, "
      "max quasi-conformal distortion %.4g, %.2f s" % (
          field(flat, "NumberOfPieces"), flipped, overlapping, mean_log, max_log,
          field(flat, "MaxQuasiConformalDistortion"), flat_seconds))
require(flipped == 0, "%d flipped triangles" % flipped)
require(overlapping == 0, "%d overlapping pieces" % overlapping)
require(flat.GetPointData().GetTCoords() is not None, "no texture coordinates")
# True scale: the layout's total area equals the 3D area up to the (small) distortion.
points = vtk_to_numpy(flat.GetPoints().GetData()).astype(float)
uv = vtk_to_numpy(layout.GetPoints().GetData()).astype(float)
faces = vtk_to_numpy(flat.GetPolys().GetConnectivityArray()).reshape(-1, 3)


def area(p):
    return 0.5 * np.linalg.norm(np.cross(p[faces[:, 1]] - p[faces[:, 0]], p[faces[:, 2]] - p[faces[:, 0]]), axis=1).sum()


ratio = area(uv) / area(points)
print("Layout:   area ratio flat / 3D %.4f" % ratio)
require(abs(ratio - 1.0) < 0.25, "the layout is not at true scale (area ratio %.4f)" % ratio)

if args.output_dir:
    os.makedirs(args.output_dir, exist_ok=True)
    for name, proxy, port in (("flow", flow, 0), ("cut", cut, 0), ("seams", cut, 1), ("flat", flatten, 0),
                              ("layout", flatten, 1)):
        SaveData(os.path.join(args.output_dir, name + ".vtp"), proxy=servermanager.OutputPort(proxy, port))
    print("wrote flow.vtp, cut.vtp, seams.vtp, flat.vtp, layout.vtp to", args.output_dir)

if failures:
    sys.exit("%d check(s) failed" % len(failures))
