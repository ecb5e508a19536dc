"""A custom coarse-to-fine schedule in pvpython: flow, subdivide, flow, ... with a budget per level.

usage: pvpython custom_schedule.py [MESH] [--plugin Developability.so] [--budgets 200,100,50]
                                   [--energy-type Covariance]

DevelopabilityFlow's SubdivisionLevels runs the paper's schedule with the same MaximumIterations
on every level. This script builds the schedule from the filters instead: one
DevelopabilityFlow (SubdivisionLevels 0) per budget, with a DevelopabilitySubdivide between
consecutive flows, so that each level gets its own iteration budget (here: more on the coarse
levels, where iterations are cheap and the seams form, fewer on the fine ones). It prints each
stage, then the built-in schedule with the same total budget for comparison, and exits non-zero
unless each subdivision quadruples the triangles, keeps the energy (midpoint subdivision leaves
every sum of per-vertex terms unchanged: old vertices keep their stars' normals and angles, new
ones are hinges), and each flow lowers it.
"""
import argparse
import os
import sys
import time

from paraview import servermanager
from paraview.simple import LoadPlugin, OpenDataFile
from paraview.vtk.util.numpy_support import vtk_to_numpy

here = os.path.dirname(os.path.abspath(__file__))
parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
parser.add_argument("mesh", nargs="?", default=os.path.join(here, "..", "Data", "bumpy_icosphere.obj"))
parser.add_argument("--plugin", default=os.path.join(
    here, "..", "build", "lib", "paraview-5.11", "plugins", "Developability", "Developability.so"))
parser.add_argument("--budgets", default="200,100,50", help="iterations per level, coarse to fine")
parser.add_argument("--energy-type", default="Covariance")
args = parser.parse_args()
budgets = [int(b) for b in args.budgets.split(",")]

LoadPlugin(args.plugin, remote=False, ns=globals())
source = OpenDataFile(args.mesh)
if source is None:
    sys.exit("cannot read %s" % args.mesh)
failures = []


def require(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)


def energies(data):
    return vtk_to_numpy(data.GetFieldData().GetArray("EnergyHistory"))


# The custom schedule: Flow(budget 0) -> Subdivide -> Flow(budget 1) -> Subdivide -> ...
stage_input = source
previous = None  # the previous flow's output
start = time.perf_counter()
for level, budget in enumerate(budgets):
    if level > 0:
        stage_input = DevelopabilitySubdivide(Input=stage_input, NumberOfSubdivisions=1)
        fine = servermanager.Fetch(stage_input)
        require(fine.GetNumberOfPolys() == 4 * previous.GetNumberOfPolys(),
                "level %d: subdivision made %d triangles from %d" % (level, fine.GetNumberOfPolys(),
                                                                     previous.GetNumberOfPolys()))
    flow = DevelopabilityFlow(Input=stage_input, EnergyType=args.energy_type, MaximumIterations=budget,
                              SubdivisionLevels=0)
    flowed = servermanager.Fetch(flow)
    history = energies(flowed)
    print("level %d: %6d vertices, %3d of %3d iterations, energy %.4g -> %.4g" % (
        level, flowed.GetNumberOfPoints(), flowed.GetFieldData().GetArray("Iterations").GetValue(0), budget,
        history[0], history[-1]))
    if previous is not None:
        before = previous.GetFieldData().GetArray("TotalEnergy").GetValue(0)
        require(abs(history[0] - before) <= 1e-8 * max(1.0, before),
                "level %d: subdivision changed the energy %.12g -> %.12g" % (level, before, history[0]))
    require(budget == 0 or history[-1] < history[0], "level %d: the flow did not lower the energy" % level)
    previous = flowed
    stage_input = flow
custom_seconds = time.perf_counter() - start
custom_energy = previous.GetFieldData().GetArray("TotalEnergy").GetValue(0)
initial = energies(servermanager.Fetch(DevelopabilityFlow(Input=source, EnergyType=args.energy_type,
                                                          MaximumIterations=0)))[0]
print("custom schedule %s: energy %.4g -> %.4g, %d vertices, %.2f s" % (
    args.budgets, initial, custom_energy, previous.GetNumberOfPoints(), custom_seconds))
require(custom_energy < initial, "the custom schedule did not lower the energy")

# The built-in schedule with the same number of levels and the same total budget, evenly spread.
even = max(1, sum(budgets) // len(budgets))
start = time.perf_counter()
builtin = servermanager.Fetch(DevelopabilityFlow(Input=source, EnergyType=args.energy_type,
                                                 MaximumIterations=even, SubdivisionLevels=len(budgets) - 1))
builtin_seconds = time.perf_counter() - start
builtin_energy = builtin.GetFieldData().GetArray("TotalEnergy").GetValue(0)
print("built-in schedule (SubdivisionLevels %d, %d iterations per level): energy %.4g -> %.4g, "
      "%d vertices, %.2f s" % (len(budgets) - 1, even, initial, builtin_energy, builtin.GetNumberOfPoints(),
                               builtin_seconds))
require(builtin.GetNumberOfPolys() > 0 and builtin_energy < initial, "the built-in schedule did not lower the energy")
if failures:
    sys.exit("%d check(s) failed" % len(failures))
