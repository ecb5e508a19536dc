"""pvpython test of the Developability plugin: loads the built plugin by its file, runs
DevelopabilityFlow by its pvpython name, and checks the arrays against the paper's definitions
(eq. 3-4 for lambda_i and the ruling eigenvector, the angle defect for Omega_i), recomputed here in
numpy, independently of the C++ code.

usage: pvpython TestDevelopabilityFlowPlugin.py PLUGIN.so Developability.xml
"""
import os
import sys
import xml.etree.ElementTree as ElementTree

import numpy as np
from paraview import servermanager
from paraview.simple import LoadPlugin, Sphere, TrivialProducer, Delete, OpenDataFile
from paraview.vtk.util.numpy_support import vtk_to_numpy, numpy_to_vtk, numpy_to_vtkIdTypeArray
from paraview import vtk

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)


plugin_file, xml_file = sys.argv[1], sys.argv[2]
shared_data = sys.argv[3] if len(sys.argv) > 3 else ""
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import energy_reference  # noqa: E402
LoadPlugin(plugin_file, remote=False, ns=globals())
check("DevelopabilityFlow" in globals(), "LoadPlugin did not define DevelopabilityFlow()")
DevelopabilityFlow = globals()["DevelopabilityFlow"]


def mesh_arrays(data):
    points = vtk_to_numpy(data.GetPoints().GetData()).astype(float)
    polys = vtk_to_numpy(data.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    return points, polys


def reference_terms(points, faces):
    """lambda_i, eigenvector and Omega_i from the paper's definitions, by brute force."""
    n = len(points)
    a, b, c = (points[faces[:, k]] for k in range(3))
    cross = np.cross(b - a, c - a)
    normals = cross / np.linalg.norm(cross, axis=1)[:, None]

    def angle(u, v):
        return np.arctan2(np.linalg.norm(np.cross(u, v), axis=1), np.einsum("ij,ij->i", u, v))

    angles = np.stack([angle(b - a, c - a), angle(c - b, a - b), angle(a - c, b - c)], axis=1)
    # Boundary vertices: endpoints of edges used by one face only.
    edges = {}
    for f in faces:
        for k in range(3):
            key = tuple(sorted((f[k], f[(k + 1) % 3])))
            edges[key] = edges.get(key, 0) + 1
    boundary = np.zeros(n, dtype=bool)
    for (u, v), count in edges.items():
        if count == 1:
            boundary[u] = boundary[v] = True
    covariance = np.zeros((n, 3, 3))
    angle_sum = np.zeros(n)
    degree = np.zeros(n, dtype=int)
    for f, face in enumerate(faces):
        for k in range(3):
            i = face[k]
            covariance[i] += angles[f, k] * np.outer(normals[f], normals[f])
            angle_sum[i] += angles[f, k]
            degree[i] += 1
    has_term = (~boundary) & (degree >= 4)
    lam = np.zeros(n)
    ruling = np.zeros((n, 3))
    for i in np.nonzero(has_term)[0]:
        values, vectors = np.linalg.eigh(covariance[i])
        lam[i] = values[0]
        ruling[i] = vectors[:, 0]
    omega = np.where(boundary, 0.0, 2.0 * np.pi - angle_sum)
    return lam, ruling, omega, has_term, covariance


def check_against_definitions(flow_proxy, input_points, label):
    out = servermanager.Fetch(flow_proxy)
    points, faces = mesh_arrays(out)
    check(np.array_equal(points, input_points), label + ": MaximumIterations=0 changed the points")
    pd = out.GetPointData()
    for name in ("DevelopabilityEnergy", "GaussianCurvature", "RulingDirection"):
        check(pd.GetArray(name) is not None, label + ": missing point array " + name)
    energy = vtk_to_numpy(pd.GetArray("DevelopabilityEnergy"))
    omega = vtk_to_numpy(pd.GetArray("GaussianCurvature"))
    ruling = vtk_to_numpy(pd.GetArray("RulingDirection"))
    lam, ruling_ref, omega_ref, has_term, covariance = reference_terms(points, faces)
    check(np.max(np.abs(energy - lam)) < 1e-12, label + ": DevelopabilityEnergy differs from lambda_min(A_i)")
    check(np.max(np.abs(omega - omega_ref)) < 1e-12, label + ": GaussianCurvature differs from the angle defect")
    # Eigenvectors up to sign: check A x = lambda x and |x| = 1 (robust even where lambda is repeated).
    for i in np.nonzero(has_term)[0]:
        x = ruling[i]
        residual = np.linalg.norm(covariance[i] @ x - lam[i] * x)
        if abs(np.linalg.norm(x) - 1.0) > 1e-12 or residual > 1e-10:
            check(False, label + ": RulingDirection at %d is not the eigenvector of lambda_min" % i)
            break
        gap = np.linalg.eigvalsh(covariance[i])
        if gap[1] - gap[0] > 1e-6 and abs(abs(x @ ruling_ref[i]) - 1.0) > 1e-8:
            check(False, label + ": RulingDirection at %d differs from the reference eigenvector" % i)
            break
    check(np.all(ruling[~has_term] == 0.0), label + ": RulingDirection is not zero where there is no term")
    fd = out.GetFieldData()
    total = fd.GetArray("TotalEnergy").GetValue(0)
    check(abs(total - lam.sum()) < 1e-10, label + ": TotalEnergy is not the sum of lambda_i")
    check(fd.GetArray("Iterations").GetValue(0) == 0, label + ": Iterations is not 0")
    check(fd.GetArray("EnergyHistory").GetNumberOfTuples() == 1, label + ": EnergyHistory has more than the initial value")


# 1. Defaults: the proxy's defaults equal the XML's, which the C++ test compares with the getters.
root = ElementTree.parse(xml_file).getroot()
proxy_xml = root.find(".//SourceProxy[@name='DevelopabilityFlow']")
check(proxy_xml.get("label") == "Developability Flow", "label is not 'Developability Flow'")
sphere = Sphere(ThetaResolution=18, PhiResolution=14)
flow = DevelopabilityFlow(Input=sphere)
expected = {"EnergyType": "Covariance", "Optimizer": "LBFGS", "MaximumIterations": 200,
            "GradientTolerance": 0.001, "StepSize": 0.001, "SubdivisionLevels": 1, "Remesh": 1,
            "SmallAngleThreshold": 0.5, "FidelityWeight": 0.0, "FixedPointsArray": "",
            "MergeCoincidentPoints": 1}
for name, value in expected.items():
    check(flow.GetPropertyValue(name) == value,
          "default of %s is %r, expected %r" % (name, flow.GetPropertyValue(name), value))
entries = [(e.get("value"), e.get("text")) for e in proxy_xml.findall(".//IntVectorProperty[@name='EnergyType']//Entry")]
check(entries == [("0", "Covariance"), ("1", "CovarianceMax"), ("2", "Combinatorial"),
                  ("3", "CombinatorialMax"), ("4", "IntrinsicCovariance"), ("5", "IntrinsicMaxWidth")],
      "EnergyType entries (SPEC section 3 values): %r" % entries)

# 2. MaximumIterations=0 reproduces the definitions on a closed mesh...
flow.EnergyType = "Covariance"
flow.MaximumIterations = 0
sphere_points = mesh_arrays(servermanager.Fetch(sphere))[0]
check_against_definitions(flow, sphere_points, "sphere")

# ... and on an open, noisy, non-developable mesh.
rng = np.random.default_rng(7)
nu, nv = 12, 9
u, v = np.meshgrid(np.linspace(-1, 1, nu + 1), np.linspace(0, 2, nv + 1))
phi = u * 1.2
grid = np.stack([np.sin(phi), v, 1.0 - np.cos(phi)], axis=-1).reshape(-1, 3)
grid += rng.uniform(-0.03, 0.03, grid.shape)
quads = [(j * (nu + 1) + i, j * (nu + 1) + i + 1, (j + 1) * (nu + 1) + i + 1, (j + 1) * (nu + 1) + i)
         for j in range(nv) for i in range(nu)]
triangles = np.array([t for q in quads for t in ((q[0], q[1], q[2]), (q[0], q[2], q[3]))])
sheet = vtk.vtkPolyData()
pts = vtk.vtkPoints()
pts.SetData(numpy_to_vtk(grid, deep=True))
sheet.SetPoints(pts)
cells = vtk.vtkCellArray()
offsets = np.arange(0, 3 * len(triangles) + 1, 3, dtype=np.int64)
cells.SetData(numpy_to_vtkIdTypeArray(offsets, deep=True),
              numpy_to_vtkIdTypeArray(triangles.astype(np.int64).ravel(), deep=True))
sheet.SetPolys(cells)
producer = TrivialProducer()
producer.GetClientSideObject().SetOutput(sheet)
sheet_flow = DevelopabilityFlow(Input=producer, MaximumIterations=0)
check_against_definitions(sheet_flow, grid, "noisy sheet")

# 2b. Every energy type, evaluated with MaximumIterations=0, reproduces its definition per vertex
# (relative error <= 1e-5) on the sphere, the noisy sheet (open) and, when present, real meshes
# with boundaries (hand_lowres) and polygons (spot_control_mesh: quads and pentagons).
energy_names = [e.get("text") for e in proxy_xml.findall(".//IntVectorProperty[@name='EnergyType']//Entry")]
inputs = [("sphere", sphere), ("noisy sheet", producer)]
real_sources = []
for name in ("hand_lowres", "spot_control_mesh"):
    path = os.path.join(shared_data, name + ".obj")
    if shared_data and os.path.exists(path):
        real_sources.append(OpenDataFile(path))
        inputs.append((name, real_sources[-1]))
    else:
        print("skipped the real-mesh definition check on %s: %s not present" % (name, path))
for label, source in inputs:
    evaluator = DevelopabilityFlow(Input=source, MaximumIterations=0)
    for energy in energy_names:
        evaluator.EnergyType = energy
        out = servermanager.Fetch(evaluator)
        points, faces = mesh_arrays(out)
        terms = vtk_to_numpy(out.GetPointData().GetArray("DevelopabilityEnergy"))
        reference = energy_reference.reference_terms(points, faces, energy)
        error = np.abs(terms - reference)
        bad = np.nonzero(error > 1e-5 * np.abs(reference) + 1e-12)[0]
        check(len(bad) == 0, "%s, %s: %d vertices differ from the definition (worst %g at %d: %g vs %g)" % (
            label, energy, len(bad), error.max(), int(np.argmax(error)), terms[np.argmax(error)],
            reference[np.argmax(error)]))
        total = out.GetFieldData().GetArray("TotalEnergy").GetValue(0)
        check(abs(total - terms.sum()) <= 1e-9 * max(1.0, abs(total)), "%s, %s: TotalEnergy is not the sum" % (label, energy))
        # RulingDirection stays the eigenvector of lambda_min(A_i) whatever the energy.
        ruling = vtk_to_numpy(out.GetPointData().GetArray("RulingDirection"))
        lam_ref, _, _, has_term, cov = reference_terms(points, faces)
        residual = max((np.linalg.norm(cov[i] @ ruling[i] - lam_ref[i] * ruling[i]) for i in np.nonzero(has_term)[0]), default=0.0)
        check(residual < 1e-10, "%s, %s: RulingDirection is not the eigenvector of A_i" % (label, energy))
    print("definitions reproduced on %s (%d vertices) for %s" % (label, len(points), ", ".join(energy_names)))
    Delete(evaluator)
for source in real_sources:
    Delete(source)

# 3. A real flow lowers the energy and records its history.
sheet_flow.MaximumIterations = 40
out = servermanager.Fetch(sheet_flow)
fd = out.GetFieldData()
history = vtk_to_numpy(fd.GetArray("EnergyHistory"))
iterations = fd.GetArray("Iterations").GetValue(0)
check(iterations > 0, "no iteration was accepted")
check(len(history) == iterations + 1, "EnergyHistory length is not Iterations + 1")
check(history[-1] < 0.8 * history[0], "40 iterations lowered the energy by less than 20 %%: %g -> %g" % (history[0], history[-1]))
check(np.all(np.diff(history) <= 1e-15), "EnergyHistory is not monotone")

# 4. Developability Subdivide: by its pvpython name, defaults, exact counts, then the chain
# Subdivide -> Flow with the new properties.
check("DevelopabilitySubdivide" in globals(), "LoadPlugin did not define DevelopabilitySubdivide()")
subdivide = globals()["DevelopabilitySubdivide"](Input=producer)
check(subdivide.NumberOfSubdivisions == 1, "NumberOfSubdivisions default is not 1")
check(subdivide.MergeCoincidentPoints == 1, "Subdivide MergeCoincidentPoints default is not 1")
fine = servermanager.Fetch(subdivide)
edges = len({tuple(sorted((t[k], t[(k + 1) % 3]))) for t in triangles for k in range(3)})
check(fine.GetNumberOfPolys() == 4 * len(triangles), "subdivide: F' != 4F")
check(fine.GetNumberOfPoints() == len(grid) + edges, "subdivide: V' != V + E")
check(np.array_equal(mesh_arrays(fine)[0][:len(grid)], grid), "subdivide moved the original points")
chain = DevelopabilityFlow(Input=subdivide, MaximumIterations=30, Optimizer="LBFGS", SubdivisionLevels=1,
                           Remesh=1, FidelityWeight=0.0)
chained = servermanager.Fetch(chain)
history = vtk_to_numpy(chained.GetFieldData().GetArray("EnergyHistory"))
check(chained.GetNumberOfPolys() >= 15 * len(triangles), "SubdivisionLevels=1 did not refine the subdivided sheet")
check(history[-1] < 0.5 * history[0], "Subdivide -> Flow lowered the energy by less than half: %g -> %g" % (history[0], history[-1]))
for name in ("GradientDescent", "FixedStep"):
    chain.Optimizer = name
    chain.SubdivisionLevels = 0
    history = vtk_to_numpy(servermanager.Fetch(chain).GetFieldData().GetArray("EnergyHistory"))
    check(history[-1] < history[0], "Optimizer %s did not lower the energy" % name)
Delete(chain)
Delete(subdivide)

for proxy in (sheet_flow, producer, flow, sphere):
    Delete(proxy)

if failures:
    print("%d failure(s)" % len(failures))
    sys.exit(1)
print("TestDevelopabilityFlowPlugin: all checks passed")
