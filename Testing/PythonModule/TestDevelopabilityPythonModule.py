"""Python.DevelopabilityPythonModule: the wrapped filters outside ParaView.

Run with /usr/bin/python3 and PYTHONPATH set to the build tree's Python package directory:
`from developability import ...`, then Flow -> Seam Cut -> Flatten on a vtkSphereSource with
numeric checks (energy drops, every piece is flattened, no flipped triangle, texture coordinates).
"""
import math
import sys

from developability import (
    vtkDevelopabilityFlattenFilter,
    vtkDevelopabilityFlowFilter,
    vtkDevelopabilitySeamCutFilter,
    vtkDevelopabilitySubdivideFilter,
)
from vtkmodules.vtkFiltersSources import vtkSphereSource


def field_value(data, name, index=0):
    array = data.GetFieldData().GetArray(name)
    if array is None or index >= array.GetNumberOfTuples():
        raise AssertionError(f"field data {name} missing")
    return array.GetComponent(index, 0)


failures = []


def check(condition, message):
    print(("ok   " if condition else "FAIL ") + message)
    if not condition:
        failures.append(message)


sphere = vtkSphereSource()
sphere.SetThetaResolution(24)
sphere.SetPhiResolution(16)

flow = vtkDevelopabilityFlowFilter()
flow.SetInputConnection(sphere.GetOutputPort())
flow.SetMaximumIterations(100)
flow.SetSubdivisionLevels(0)
check(flow.GetEnergyType() == vtkDevelopabilityFlowFilter.COVARIANCE, "default EnergyType Covariance")

cut = vtkDevelopabilitySeamCutFilter()
cut.SetInputConnection(flow.GetOutputPort())
flatten = vtkDevelopabilityFlattenFilter()
flatten.SetInputConnection(cut.GetOutputPort())
flatten.Update()

flowed = flow.GetOutput()
initial = field_value(flowed, "EnergyHistory", 0)
final = field_value(flowed, "TotalEnergy")
print(f"energy {initial:.6g} -> {final:.6g} in {field_value(flowed, 'Iterations'):.0f} iterations")
check(math.isfinite(initial) and math.isfinite(final), "energies finite")
check(final < 0.5 * initial, "flow lowers the energy by more than half")
check(flowed.GetPointData().GetArray("GaussianCurvature") is not None, "GaussianCurvature present")

pieces = cut.GetOutput()
number_of_pieces = field_value(pieces, "NumberOfPieces")
check(number_of_pieces >= 1, f"seam cut gives {number_of_pieces:.0f} piece(s)")
check(field_value(pieces, "SeamLength") > 0, "a closed sphere gets a seam")
check(cut.GetOutput(1).GetNumberOfCells() > 0, "seams on port 1")

flat = flatten.GetOutput(0)
layout = flatten.GetOutput(1)
check(field_value(flat, "FlippedTriangles") == 0, "no flipped triangle")
check(flat.GetPointData().GetTCoords() is not None, "texture coordinates present")
check(layout.GetNumberOfPoints() == flat.GetNumberOfPoints(), "layout has the mesh's points")
bounds = layout.GetBounds()
check(bounds[4] == 0.0 and bounds[5] == 0.0, "layout is flat (z = 0)")
check(math.isfinite(field_value(flat, "MeanAbsLogConformalFactor")), "distortion finite")

subdivide = vtkDevelopabilitySubdivideFilter()
subdivide.SetInputConnection(sphere.GetOutputPort())
subdivide.Update()
check(subdivide.GetOutput().GetNumberOfCells() == 4 * sphere.GetOutput().GetNumberOfCells(),
      "subdivide: F' = 4F")

if failures:
    print(f"{len(failures)} check(s) failed", file=sys.stderr)
    sys.exit(1)
print("all checks passed")
