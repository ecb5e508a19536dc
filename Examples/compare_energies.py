"""The six developability energies side by side, in pvpython.

usage: pvpython compare_energies.py [MESH] [--plugin Developability.so] [--iterations N]

Flows MESH (default Data/bumpy_icosphere.obj) with each EnergyType of DevelopabilityFlow for N
iterations (default 200) without subdivision, then measures every result the same way: the
covariance energy sum of lambda_i (DevelopabilityFlow with MaximumIterations 0 and EnergyType
Covariance on the result), the share of interior vertices whose angle defect is below 1e-3 rad,
and the largest vertex displacement (% of the bounding-box diagonal). Prints a table (the README's
energy comparison) and exits non-zero unless every energy lowered its own value and the sum of
lambda_i.
"""
import argparse
import os
import sys
import time

import numpy as np
from paraview import servermanager
from paraview.simple import LoadPlugin, OpenDataFile, Delete
from paraview.vtk.util.numpy_support import vtk_to_numpy

here = os.path.dirname(os.path.abspath(__file__))
parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
parser.add_argument("mesh", nargs="?", default=os.path.join(here, "..", "Data", "bumpy_icosphere.obj"))
parser.add_argument("--plugin", default=os.path.join(
    here, "..", "build", "lib", "paraview-5.11", "plugins", "Developability", "Developability.so"))
parser.add_argument("--iterations", type=int, default=200, help="MaximumIterations")
args = parser.parse_args()

LoadPlugin(args.plugin, remote=False, ns=globals())
source = OpenDataFile(args.mesh)
if source is None:
    sys.exit("cannot read %s" % args.mesh)
ENERGIES = ["Covariance", "CovarianceMax", "Combinatorial", "CombinatorialMax",
            "IntrinsicCovariance", "IntrinsicMaxWidth"]


def interior_mask(data):
    faces = vtk_to_numpy(data.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    edges = np.sort(np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]]), axis=1)
    unique, count = np.unique(edges, axis=0, return_counts=True)
    interior = np.ones(data.GetNumberOfPoints(), dtype=bool)
    interior[unique[count == 1].ravel()] = False
    return interior


def covariance_sum(proxy):
    """Sum of lambda_i of the proxy's output, and its angle defects: the flow at 0 iterations."""
    evaluate = DevelopabilityFlow(Input=proxy, MaximumIterations=0, EnergyType="Covariance")
    data = servermanager.Fetch(evaluate)
    total = data.GetFieldData().GetArray("TotalEnergy").GetValue(0)
    omega = vtk_to_numpy(data.GetPointData().GetArray("GaussianCurvature"))
    Delete(evaluate)
    return total, omega, data


start_sum, start_omega, start_data = covariance_sum(source)
start_points = vtk_to_numpy(start_data.GetPoints().GetData()).astype(float)
bounds = np.array(start_data.GetBounds()).reshape(3, 2)
diagonal = float(np.linalg.norm(bounds[:, 1] - bounds[:, 0]))
print("%s: %d vertices, sum lambda %.4g, flat share %.1f %%; %d iterations per energy\n" % (
    os.path.basename(args.mesh), len(start_points), start_sum,
    100 * np.mean(np.abs(start_omega[interior_mask(start_data)]) < 1e-3), args.iterations))

rows = []
failures = []
for energy in ENERGIES:
    start = time.perf_counter()
    flow = DevelopabilityFlow(Input=source, EnergyType=energy, MaximumIterations=args.iterations,
                              SubdivisionLevels=0)
    flowed = servermanager.Fetch(flow)
    seconds = time.perf_counter() - start
    history = vtk_to_numpy(flowed.GetFieldData().GetArray("EnergyHistory"))
    total, omega, _ = covariance_sum(flow)
    interior = interior_mask(flowed)
    share = float(np.mean(np.abs(omega[interior]) < 1e-3))
    points = vtk_to_numpy(flowed.GetPoints().GetData()).astype(float)
    moved = (100.0 * float(np.linalg.norm(points - start_points, axis=1).max()) / diagonal
             if len(points) == len(start_points) else float("nan"))  # remeshing may drop vertices
    rows.append((energy, history[0], history[-1], total, share, moved, seconds))
    if not history[-1] < history[0]:
        failures.append("%s did not lower its own energy (%g -> %g)" % (energy, history[0], history[-1]))
    if not total < start_sum:
        failures.append("%s did not lower the sum of lambda_i (%g -> %g)" % (energy, start_sum, total))
    Delete(flow)

print("| EnergyType | own energy before -> after | sum lambda | flat share | max move | time |")
print("|---|---|---|---|---|---|")
for energy, before, after, total, share, moved, seconds in rows:
    print("| %s | %.4g -> %.4g | %.4g | %.1f %% | %.2f %% | %.2f s |" % (
        energy, before, after, total, 100 * share, moved, seconds))
best = min(rows, key=lambda row: row[3])
flattest = max(rows, key=lambda row: row[4])
print("\nlowest sum lambda: %s (%.4g); largest flat share: %s (%.1f %%)" % (
    best[0], best[3], flattest[0], 100 * flattest[4]))
for message in failures:
    print("FAIL:", message)
if failures:
    sys.exit("%d check(s) failed" % len(failures))
