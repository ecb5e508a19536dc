"""Quality metrics of a Developability Flow result against its input (a subset of `developability metrics`).

usage: python3 flow_metrics.py INPUT_MESH FLOW_RESULT.vtp   (Debian's /usr/bin/python3 or pvpython)

Prints one JSON object: interior |angle defect| statistics (max, mean, median, share < 1e-3 rad),
the distance of the result's vertices to the input surface (max and mean, % of the input's
bounding-box diagonal), the smallest corner angle (degrees) and the vertex / triangle counts.
"""
import json
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkCellLocator
from vtkmodules.vtkFiltersCore import vtkCleanPolyData, vtkTriangleFilter
from vtkmodules.vtkIOGeometry import vtkOBJReader, vtkSTLReader
from vtkmodules.vtkIOPLY import vtkPLYReader
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
from vtkmodules.vtkCommonCore import mutable, reference


def read(path):
    reader = {".obj": vtkOBJReader, ".ply": vtkPLYReader, ".stl": vtkSTLReader,
              ".vtp": vtkXMLPolyDataReader}[path[path.rfind("."):].lower()]()
    reader.SetFileName(path)
    triangles = vtkTriangleFilter()
    triangles.SetInputConnection(reader.GetOutputPort())
    triangles.Update()
    return triangles.GetOutput()


source, result = read(sys.argv[1]), read(sys.argv[2])
bounds = np.array(source.GetBounds()).reshape(3, 2)
diagonal = float(np.linalg.norm(bounds[:, 1] - bounds[:, 0]))
locator = vtkCellLocator()
locator.SetDataSet(source)
locator.BuildLocator()
points = vtk_to_numpy(result.GetPoints().GetData()).astype(float)
distances = []
closest = [0.0, 0.0, 0.0]
cell, sub, d2 = reference(0), reference(0), reference(0.0)
for p in points:
    locator.FindClosestPoint(p.tolist(), closest, cell, sub, d2)
    distances.append(float(d2) ** 0.5)
distances = np.array(distances)
omega = vtk_to_numpy(result.GetPointData().GetArray("GaussianCurvature"))
interior = omega != 0.0
faces = vtk_to_numpy(result.GetPolys().GetConnectivityArray()).reshape(-1, 3)
a, b, c = (points[faces[:, k]] for k in range(3))


def angle(u, v):
    return np.arctan2(np.linalg.norm(np.cross(u, v), axis=1), np.einsum("ij,ij->i", u, v))


angles = np.degrees(np.concatenate([angle(b - a, c - a), angle(c - b, a - b), angle(a - c, b - c)]))
abs_omega = np.abs(omega[interior]) if interior.any() else np.zeros(1)
print(json.dumps({
    "vertices": int(len(points)), "triangles": int(len(faces)),
    "flat_fraction": float(np.mean(abs_omega < 1e-3)),
    "max_abs_angle_defect": float(abs_omega.max()), "mean_abs_angle_defect": float(abs_omega.mean()),
    "median_abs_angle_defect": float(np.median(abs_omega)),
    "max_distance_pct": 100.0 * float(distances.max()) / diagonal,
    "mean_distance_pct": 100.0 * float(distances.mean()) / diagonal,
    "min_angle_deg": float(angles.min()),
}))
