"""pvpython test of the Developability plugin: loads the built plugin by its file, runs
DevelopabilityFlow by its pvpython name, and checks the arrays against the paper's definitions
(eq. 3-4 for lambda_i and the ruling eigenvector, the angle defect for Omega_i), recomputed here in
numpy, independently of the C++ code; then Subdivide, Seam Cut and the chain
Subdivide -> Flow -> Seam Cut -> Flatten with the flattening's distortion arrays recomputed.

usage: pvpython TestDevelopabilityFlowPlugin.py PLUGIN.so Developability.xml
"""
import os
import re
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
            "GradientTolerance": 0.001, "StepSize": 0.001, "SubdivisionLevels": 2, "Remesh": 1,
            "SmallAngleThreshold": 2.0, "FidelityWeight": 0.0, "MaximumDisplacement": 0.02, "FixedPointsArray": "",
            "MergeCoincidentPoints": 1}
for name, value in expected.items():
    check(flow.GetPropertyValue(name) == value,
          "default of %s is %r, expected %r" % (name, flow.GetPropertyValue(name), value))
entries = [(e.get("value"), e.get("text")) for e in proxy_xml.findall(".//IntVectorProperty[@name='EnergyType']//Entry")]
check(entries == [("0", "Covariance"), ("1", "CovarianceMax"), ("2", "Combinatorial"),
                  ("3", "CombinatorialMax"), ("4", "IntrinsicCovariance"), ("5", "IntrinsicMaxWidth")],
      "EnergyType entries (the fixed values): %r" % entries)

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

# 5. Developability Seam Cut: by its pvpython name, defaults equal to the C++ ones (the ivar
# initializers of the header, as the proxy gets no Python-wrapped object), then the chain
# DevelopabilityFlow -> DevelopabilitySeamCut on a closed and an open mesh: every piece is a disk,
# every puncture lies on the seams, the seams hold every cut edge once.
check("DevelopabilitySeamCut" in globals(), "LoadPlugin did not define DevelopabilitySeamCut()")
DevelopabilitySeamCut = globals()["DevelopabilitySeamCut"]
cut_xml = root.find(".//SourceProxy[@name='DevelopabilitySeamCut']")
check(cut_xml is not None and cut_xml.get("label") == "Developability Seam Cut",
      "label is not 'Developability Seam Cut'")
header = os.path.join(os.path.dirname(os.path.abspath(xml_file)), "..", "Filters",
                      "vtkDevelopabilitySeamCutFilter.h")
with open(header) as stream:
    header_text = stream.read()
with open(os.path.join(os.path.dirname(header), "vtkDevelopabilityAlgorithm.h")) as stream:
    base_header_text = stream.read()  # the filters' common base holds EnergyTypes
enum_values = dict(re.findall(r"^\s*([A-Z_]+) = (\d+),?", base_header_text + "\n" + header_text,
                              re.M))
cxx_defaults = {}
for kind, name, value in re.findall(r"^\s*(double|int|bool) (\w+) = ([^;]+);", header_text, re.M):
    if kind == "double":
        cxx_defaults[name] = float(value)
    elif kind == "bool":
        cxx_defaults[name] = 1 if value == "true" else 0
    else:
        cxx_defaults[name] = int(enum_values.get(value, value))
check(sorted(cxx_defaults) == ["AngleDefectThreshold", "CutMode", "EnergyThreshold", "EnergyType", "LengthWeight", "MergeCoincidentPoints", "RulingWeight"],
      "unexpected ivars in the Seam Cut header: %r" % sorted(cxx_defaults))
expected_cut = {"CutMode": 0, "EnergyThreshold": 1e-3, "AngleDefectThreshold": 0.003, "EnergyType": 0, "LengthWeight": 1.0, "RulingWeight": 1.0,
                "MergeCoincidentPoints": 1}
check(cxx_defaults == expected_cut, "C++ defaults of Seam Cut %r, documented %r" % (cxx_defaults, expected_cut))
flow_on_sphere = DevelopabilityFlow(Input=sphere, MaximumIterations=30, SubdivisionLevels=0)
seam_cut = DevelopabilitySeamCut(Input=flow_on_sphere)
for name, value in expected_cut.items():
    actual = seam_cut.GetPropertyValue(name)
    if name == "EnergyType":  # the proxy gives the entry text
        actual = int(dict((text, value) for value, text in entries).get(seam_cut.GetProperty(name).GetData(), -1))
    if name == "CutMode":
        actual = {"Seams": 0, "Punctures": 1}.get(seam_cut.GetProperty(name).GetData(), -1)
    check(actual == value, "Seam Cut default of %s is %r, expected %r" % (name, actual, value))
    xml_default = cut_xml.find(".//*[@name='%s']" % name).get("default_values")
    check(float(xml_default) == float(value), "Seam Cut XML default of %s is %s, expected %r" % (name, xml_default, value))
cut_entries = [(e.get("value"), e.get("text")) for e in cut_xml.findall(".//IntVectorProperty[@name='EnergyType']//Entry")]
check(cut_entries == entries, "Seam Cut EnergyType entries differ from the flow's: %r" % cut_entries)
check(seam_cut.SMProxy.GetNumberOfOutputPorts() == 2, "Seam Cut does not have two output ports")
check([seam_cut.SMProxy.GetOutputPortName(k) for k in range(2)] == ["Cut Mesh", "Seams"],
      "Seam Cut output port names: %r" % [seam_cut.SMProxy.GetOutputPortName(k) for k in range(2)])


def pieces_are_disks(cut_faces, patch_id, label):
    """V - E + F = 1 and exactly one boundary loop for every PatchId."""
    for piece in np.unique(patch_id):
        faces = cut_faces[patch_id == piece]
        edges = np.sort(np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]]), axis=1)
        unique_edges, counts = np.unique(edges, axis=0, return_counts=True)
        chi = len(np.unique(faces)) - len(unique_edges) + len(faces)
        boundary = unique_edges[counts == 1]
        parent = {v: v for v in np.unique(boundary)}

        def find(v):
            while parent[v] != v:
                parent[v] = parent[parent[v]]
                v = parent[v]
            return v
        for a, b in boundary:
            parent[find(a)] = find(b)
        loops = len({find(v) for v in parent})
        degrees = np.bincount(boundary.ravel())
        check(chi == 1, "%s: piece %d has Euler characteristic %d, not 1" % (label, piece, chi))
        check(loops == 1, "%s: piece %d has %d boundary loops, not 1" % (label, piece, loops))
        check(np.all(degrees[degrees > 0] == 2), "%s: piece %d has a non-simple boundary" % (label, piece))


def check_seam_cut(cut_proxy, flowed_proxy, label):
    flowed = servermanager.Fetch(flowed_proxy)
    flowed_points, flowed_faces = mesh_arrays(flowed)
    cut_mesh = servermanager.Fetch(cut_proxy, idx=0)
    seams = servermanager.Fetch(cut_proxy, idx=1)
    points, faces = mesh_arrays(cut_mesh)
    pd, cd, fd = cut_mesh.GetPointData(), cut_mesh.GetCellData(), cut_mesh.GetFieldData()
    check(pd.GetArray("vtkOriginalPointIds") is not None, label + ": port 0 lacks vtkOriginalPointIds")
    check(cd.GetArray("PatchId") is not None, label + ": port 0 lacks PatchId")
    if pd.GetArray("vtkOriginalPointIds") is None or cd.GetArray("PatchId") is None:
        return
    check(pd.GetArray("vtkOriginalPointIds").GetDataType() == vtk.VTK_ID_TYPE, label + ": vtkOriginalPointIds is not vtkIdType")
    check(cd.GetArray("PatchId").GetDataType() == vtk.VTK_INT, label + ": PatchId is not int")
    original = vtk_to_numpy(pd.GetArray("vtkOriginalPointIds"))
    patch_id = vtk_to_numpy(cd.GetArray("PatchId"))
    pieces = fd.GetArray("NumberOfPieces").GetValue(0)
    seam_length = fd.GetArray("SeamLength").GetValue(0)
    check(len(faces) == len(flowed_faces), label + ": the cut changed the number of triangles")
    check(np.array_equal(original[faces], flowed_faces), label + ": cut triangle c is not input triangle c")
    check(np.array_equal(points, flowed_points[original]), label + ": copies are not at their input points")
    check(len(np.unique(patch_id)) == pieces and patch_id.min() == 0 and patch_id.max() == pieces - 1,
          label + ": PatchId does not run over 0 .. NumberOfPieces - 1")
    pieces_are_disks(faces, patch_id, label)
    # Port 1: polylines with Length, summing to SeamLength; every cut edge exactly once.
    check(seams.GetNumberOfLines() > 0 and seams.GetNumberOfPolys() == 0, label + ": port 1 has no polylines")
    length = seams.GetCellData().GetArray("Length")
    check(length is not None and length.GetNumberOfTuples() == seams.GetNumberOfLines(), label + ": port 1 lacks Length")
    if length is None:
        return
    check(abs(vtk_to_numpy(length).sum() - seam_length) <= 1e-9 * max(1.0, seam_length),
          label + ": the seams' Length does not sum to SeamLength")
    seam_original = vtk_to_numpy(seams.GetPointData().GetArray("vtkOriginalPointIds"))
    connectivity = vtk_to_numpy(seams.GetLines().GetConnectivityArray())
    offsets = vtk_to_numpy(seams.GetLines().GetOffsetsArray())
    seam_edges = []
    for k in range(len(offsets) - 1):
        line = seam_original[connectivity[offsets[k]:offsets[k + 1]]]
        seam_edges += [tuple(sorted(e)) for e in zip(line[:-1], line[1:])]
    copies = {}
    for f in faces:
        for k in range(3):
            a, b = f[k], f[(k + 1) % 3]
            copies.setdefault(tuple(sorted((original[a], original[b]))), []).append(tuple(sorted((a, b))))
    cut_edges = {e for e, c in copies.items() if len(c) == 2 and c[0] != c[1]}
    check(len(seam_edges) == len(set(seam_edges)), label + ": a cut edge is in two seams")
    check(set(seam_edges) == cut_edges, label + ": the seams are not the cut edges")
    # Every puncture (interior vertex with E_i > EnergyThreshold or |Omega_i| > AngleDefectThreshold)
    # lies on the seams.
    energy = vtk_to_numpy(flowed.GetPointData().GetArray("DevelopabilityEnergy"))
    omega = vtk_to_numpy(flowed.GetPointData().GetArray("GaussianCurvature"))
    edge_count = {}
    for f in flowed_faces:
        for k in range(3):
            e = tuple(sorted((f[k], f[(k + 1) % 3])))
            edge_count[e] = edge_count.get(e, 0) + 1
    interior = np.ones(len(flowed_points), dtype=bool)
    interior[[v for e, c in edge_count.items() if c == 1 for v in e]] = False
    interior[np.setdiff1d(np.arange(len(flowed_points)), flowed_faces.ravel())] = False
    punctures = np.nonzero(interior & ((energy > cut_proxy.EnergyThreshold) |
                                       (np.abs(omega) > cut_proxy.AngleDefectThreshold)))[0]
    check(fd.GetArray("NumberOfPunctures").GetValue(0) == len(punctures), label + ": NumberOfPunctures")
    check(set(punctures) <= set(seam_original), label + ": a puncture is not on the seams")
    print("%s: %d pieces, %d punctures, %d cut edges, seam length %.4g" % (
        label, pieces, len(punctures), len(cut_edges), seam_length))


check_seam_cut(seam_cut, flow_on_sphere, "flow -> cut, sphere")
flow_on_sheet = DevelopabilityFlow(Input=producer, MaximumIterations=30, SubdivisionLevels=0)
sheet_cut = DevelopabilitySeamCut(Input=flow_on_sheet, EnergyThreshold=1e-4, RulingWeight=2.0)
check_seam_cut(sheet_cut, flow_on_sheet, "flow -> cut, noisy sheet")
for proxy in (sheet_cut, flow_on_sheet, seam_cut, flow_on_sphere):
    Delete(proxy)

# 5b. Real meshes after the flow: hand_lowres (a hole) and the torus (genus 1) appended into one
# input of two components -> Flow -> Seam Cut: every piece a disk, one per component.
hand_path, torus_path = (os.path.join(shared_data, n + ".obj") for n in ("hand_lowres", "torus"))
if shared_data and os.path.exists(hand_path) and os.path.exists(torus_path):
    hand, torus = OpenDataFile(hand_path), OpenDataFile(torus_path)
    moved_torus = Transform(Input=torus)
    moved_torus.Transform.Translate = [3.0, 0.0, 0.0]
    both = AppendGeometry(Input=[hand, moved_torus])
    real_flow = DevelopabilityFlow(Input=both, MaximumIterations=50, SubdivisionLevels=1)
    real_cut = DevelopabilitySeamCut(Input=real_flow, CutMode="Punctures")  # one graph per component
    check_seam_cut(real_cut, real_flow, "flow -> cut, hand_lowres + torus")
    seams_cut = DevelopabilitySeamCut(Input=real_flow)  # Seams: patches may be pieces of their own
    check_seam_cut(seams_cut, real_flow, "flow -> cut (Seams), hand_lowres + torus")
    check(servermanager.Fetch(real_cut, idx=0).GetFieldData().GetArray("NumberOfPieces").GetValue(0) == 2,
          "hand_lowres + torus: expected one piece per component")
    for proxy in (seams_cut, real_cut, real_flow, both, moved_torus, torus, hand):
        Delete(proxy)
else:
    print("skipped the real-mesh seam cut check: %s or %s not present" % (hand_path, torus_path))

# 6. Developability Flatten: by its pvpython name, defaults equal to the C++ ones (the header's
# ivar initializers), then the chain DevelopabilitySubdivide -> DevelopabilityFlow ->
# DevelopabilitySeamCut -> DevelopabilityFlatten on the noisy sheet, with the distortion arrays
# recomputed here from the 3D triangles and the texture coordinates.
check("DevelopabilityFlatten" in globals(), "LoadPlugin did not define DevelopabilityFlatten()")
DevelopabilityFlatten = globals()["DevelopabilityFlatten"]
flatten_xml = root.find(".//SourceProxy[@name='DevelopabilityFlatten']")
check(flatten_xml is not None and flatten_xml.get("label") == "Developability Flatten",
      "label is not 'Developability Flatten'")
header = os.path.join(os.path.dirname(os.path.abspath(xml_file)), "..", "Filters",
                      "vtkDevelopabilityFlattenFilter.h")
with open(header) as stream:
    header_text = stream.read()
flatten_enum_values = dict(re.findall(r"^\s*([A-Z_]+) = (\d+),?", header_text, re.M))
flatten_defaults = {}
for kind, name, value in re.findall(r"^\s*(double|int|bool) (\w+) = ([^;]+);", header_text, re.M):
    if kind == "double":
        flatten_defaults[name] = float(value)
    elif kind == "bool":
        flatten_defaults[name] = 1 if value == "true" else 0
    else:
        flatten_defaults[name] = int(flatten_enum_values.get(value, value))
expected_flatten = {"PieceMargin": 0.05, "ResolveOverlaps": 1, "BoundaryMode": 0, "GlueCracks": 1,
                    "CrackTolerance": 0.02, "DistortionTolerance": 0.001,
                    "MergePieces": 1}
check(flatten_defaults == expected_flatten,
      "C++ defaults of Flatten %r, documented %r" % (flatten_defaults, expected_flatten))
fine_sheet = globals()["DevelopabilitySubdivide"](Input=producer)
flowed_sheet = DevelopabilityFlow(Input=fine_sheet, MaximumIterations=20, SubdivisionLevels=0)
cut_sheet = DevelopabilitySeamCut(Input=flowed_sheet, EnergyThreshold=1e-4)
flattened = DevelopabilityFlatten(Input=cut_sheet)
for name, value in expected_flatten.items():
    actual = flattened.GetPropertyValue(name)
    if isinstance(actual, servermanager.EnumerationProperty):  # the proxy gives the entry text
        actual = actual.GetData()
        actual = int(dict((e.get("text"), e.get("value")) for e in
                          flatten_xml.findall(".//*[@name='%s']//Entry" % name)).get(actual, -1))
    check(actual == value, "Flatten default of %s is %r, expected %r" % (name, actual, value))
    xml_property = flatten_xml.find(".//*[@name='%s']" % name)
    check(float(xml_property.get("default_values")) == value,
          "Flatten XML default of %s is %s, expected %r" % (name, xml_property.get("default_values"), value))
check(flatten_xml.find(".//DoubleVectorProperty[@name='PieceMargin']/DoubleRangeDomain[@min='0']") is not None,
      "Flatten XML range of PieceMargin does not start at 0")
check(flatten_xml.find(".//IntVectorProperty[@name='ResolveOverlaps']/BooleanDomain") is not None,
      "Flatten XML ResolveOverlaps is not a boolean")
check(flattened.GetProperty("MergeCoincidentPoints") is None, "Flatten has a MergeCoincidentPoints property")
check(flattened.SMProxy.GetNumberOfOutputPorts() == 2, "Flatten does not have two output ports")
check([flattened.SMProxy.GetOutputPortName(k) for k in range(2)] == ["Flattened Mesh", "Layout"],
      "Flatten output port names: %r" % [flattened.SMProxy.GetOutputPortName(k) for k in range(2)])

cut_out = servermanager.Fetch(cut_sheet, idx=0)
mesh_out = servermanager.Fetch(flattened, idx=0)
layout_out = servermanager.Fetch(flattened, idx=1)
cut_points, cut_faces = mesh_arrays(cut_out)
points, faces = mesh_arrays(mesh_out)
layout_points, layout_faces = mesh_arrays(layout_out)
split_points = mesh_out.GetFieldData().GetArray("OverlapSplits")
glued_array = mesh_out.GetFieldData().GetArray("GluedCrackEdges")
glued = int(glued_array.GetValue(0)) if glued_array is not None else -1
if split_points is not None and split_points.GetValue(0) == 0 and glued == 0:
    check(np.array_equal(points, cut_points) and np.array_equal(faces, cut_faces),
          "Flatten port 0 is not the cut mesh's points and triangles")
elif split_points is not None and split_points.GetValue(0) == 0:
    # Each glued crack edge makes one pair of seam copies one point (a crack tip zips a path).
    check(len(points) == len(cut_points) - glued,
          "Flatten port 0: %d points, expected the cut's %d minus %d glued" % (len(points), len(cut_points), glued))
check(len(faces) == len(cut_faces) and np.array_equal(points[faces], cut_points[cut_faces]),
      "Flatten port 0 triangle c is not the cut mesh's triangle c")
check(np.array_equal(layout_faces, faces), "Flatten port 1 has other triangles than port 0")
names_ok = True
for label, data in (("port 0", mesh_out), ("port 1", layout_out)):
    pd, cd, fd = data.GetPointData(), data.GetCellData(), data.GetFieldData()
    present = (pd.GetTCoords() is not None and pd.GetTCoords().GetName() == "Texture Coordinates"
               and pd.GetTCoords().GetNumberOfComponents() == 2)
    check(present, "Flatten %s: the active texture coordinates are not 'Texture Coordinates' (2 components)" % label)
    for name in ("LogConformalFactor", "vtkOriginalPointIds"):
        present = present and pd.GetArray(name) is not None
        check(pd.GetArray(name) is not None, "Flatten %s lacks point array %s" % (label, name))
    for name in ("QuasiConformalDistortion", "AreaDistortion", "PatchId"):
        present = present and cd.GetArray(name) is not None
        check(cd.GetArray(name) is not None, "Flatten %s lacks cell array %s" % (label, name))
    for name in ("MeanAbsLogConformalFactor", "MaxAbsLogConformalFactor", "MaxQuasiConformalDistortion",
                 "FlippedTriangles", "NumberOfPieces", "OverlappingPieces", "OverlapSplits"):
        present = present and fd.GetArray(name) is not None
        check(fd.GetArray(name) is not None, "Flatten %s lacks field array %s" % (label, name))
    names_ok = names_ok and present
if names_ok:
    pd, cd, fd = mesh_out.GetPointData(), mesh_out.GetCellData(), mesh_out.GetFieldData()
    check(cd.GetArray("PatchId").GetDataType() == vtk.VTK_INT, "Flatten PatchId is not int")
    check(fd.GetArray("FlippedTriangles").GetDataType() == vtk.VTK_INT, "FlippedTriangles is not int")
    uv = vtk_to_numpy(pd.GetTCoords()).astype(float)
    check(np.all(layout_points[:, 2] == 0.0), "Flatten port 1 is not flat (z != 0)")
    check(np.array_equal(uv, layout_points[:, :2]), "Texture Coordinates differ from port 1's x, y")
    patch_id = vtk_to_numpy(cd.GetArray("PatchId"))
    pieces = fd.GetArray("NumberOfPieces").GetValue(0)
    check(len(np.unique(patch_id)) == pieces, "PatchId has %d values for NumberOfPieces %d" % (len(np.unique(patch_id)), pieces))
    splits = fd.GetArray("OverlapSplits").GetValue(0)
    merged = fd.GetArray("MergedPieces").GetValue(0)
    check(pieces == cut_out.GetFieldData().GetArray("NumberOfPieces").GetValue(0) + splits - merged,
          "Flatten's NumberOfPieces is not Seam Cut's plus one per overlap split minus one per merge")
    check(fd.GetArray("OverlappingPieces").GetValue(0) == 0, "a piece still overlaps itself after splitting")
    flipped = fd.GetArray("FlippedTriangles").GetValue(0)
    check(flipped == 0, "Subdivide -> Flow -> Seam Cut -> Flatten: %d flipped triangles" % flipped)
    mean_log = fd.GetArray("MeanAbsLogConformalFactor").GetValue(0)
    check(mean_log < 0.1, "MeanAbsLogConformalFactor %g is not small after the flow" % mean_log)
    # Independent recomputation: the Jacobian of each triangle's map 3D -> 2D in an orthonormal
    # frame of the triangle, its singular values, the signed area ratio, the per-vertex log scale.
    a, b, c = (points[faces[:, k]] for k in range(3))
    e1, e2 = b - a, c - a
    x_axis = e1 / np.linalg.norm(e1, axis=1)[:, None]
    y_axis = e2 - np.einsum("ij,ij->i", e2, x_axis)[:, None] * x_axis
    y_axis /= np.linalg.norm(y_axis, axis=1)[:, None]
    source = np.stack([np.stack([np.einsum("ij,ij->i", e1, x_axis), np.einsum("ij,ij->i", e2, x_axis)], axis=1),
                       np.stack([np.einsum("ij,ij->i", e1, y_axis), np.einsum("ij,ij->i", e2, y_axis)], axis=1)], axis=1)
    target = np.stack([uv[faces[:, 1]] - uv[faces[:, 0]], uv[faces[:, 2]] - uv[faces[:, 0]]], axis=2)
    jacobian = target @ np.linalg.inv(source)
    sigma = np.linalg.svd(jacobian, compute_uv=False)
    determinant = np.linalg.det(jacobian)
    check(np.all(determinant > 0), "recomputed: %d layout triangles are flipped" % np.count_nonzero(determinant <= 0))
    qc = vtk_to_numpy(cd.GetArray("QuasiConformalDistortion"))
    area_ratio = vtk_to_numpy(cd.GetArray("AreaDistortion"))
    check(np.allclose(qc, sigma[:, 0] / sigma[:, 1], rtol=1e-6, atol=0), "QuasiConformalDistortion is not sigma1/sigma2")
    check(np.allclose(area_ratio, determinant, rtol=1e-6, atol=0), "AreaDistortion is not the signed area ratio")
    area3d = 0.5 * np.linalg.norm(np.cross(e1, e2), axis=1)
    around3d = np.bincount(faces.ravel(), np.repeat(area3d, 3), minlength=len(points))
    around2d = np.bincount(faces.ravel(), np.repeat(area3d * determinant, 3), minlength=len(points))
    log_factor = vtk_to_numpy(pd.GetArray("LogConformalFactor"))
    check(np.allclose(log_factor, 0.5 * np.log(around2d / around3d), rtol=1e-6, atol=1e-12),
          "LogConformalFactor is not half the log of the area ratio around each point")
    check(abs(mean_log - np.mean(np.abs(log_factor))) <= 1e-9, "MeanAbsLogConformalFactor is not the mean of |LogConformalFactor|")
    check(abs(fd.GetArray("MaxQuasiConformalDistortion").GetValue(0) - qc.max()) <= 1e-12 * qc.max(),
          "MaxQuasiConformalDistortion is not the max of QuasiConformalDistortion")
    # True scale: every edge keeps its length up to the (small) distortion of a nearly developable piece.
    edge_3d = np.linalg.norm(np.concatenate([e1, e2, c - b]), axis=1)
    edge_2d = np.linalg.norm(np.concatenate([uv[faces[:, 1]] - uv[faces[:, 0]], uv[faces[:, 2]] - uv[faces[:, 0]],
                                             uv[faces[:, 2]] - uv[faces[:, 1]]]), axis=1)
    ratio = edge_2d / edge_3d
    check(abs(np.median(ratio) - 1.0) < 0.02, "the layout is not at true scale: median edge-length ratio %g" % np.median(ratio))
    print("subdivide -> flow -> cut -> flatten, noisy sheet: %d pieces (%d overlap splits), flipped %d, "
          "mean |log sigma| %.3g, max QC %.4g, edge-length ratio %.4f .. %.4f" % (
              pieces, splits, flipped, mean_log, qc.max(), ratio.min(), ratio.max()))
for proxy in (flattened, cut_sheet, flowed_sheet, fine_sheet):
    Delete(proxy)

for proxy in (sheet_flow, producer, flow, sphere):
    Delete(proxy)

if failures:
    print("%d failure(s)" % len(failures))
    sys.exit(1)
print("TestDevelopabilityFlowPlugin: all checks passed")
