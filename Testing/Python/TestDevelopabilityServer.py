"""pvpython test of the filters in ParaView's distributed engine: the chain Flow -> Seam Cut ->
Flatten run in the builtin session, on a `pvserver` (one process, client/server over 127.0.0.1)
and on `mpiexec -n 2 pvserver` (two MPI ranks, the data in pieces), with the plugin loaded on the
server. Each server must give the serial result:
- a surface stored as a partitioned file (.pvtp, two pieces; rank r reads piece r under MPI): the
  same numbers, bit for bit, as the builtin session (the filters gather the pieces on the first
  rank in rank order, the order in which a serial reader appends them);
- a surface redistributed over the ranks (RedistributeDataSet -> ExtractSurface: each rank holds
  some of the triangles, points duplicated at the partition boundary): the same surface up to the
  order of the points (sorted point sets within 1e-9, energies, counts of points, triangles, seams
  and pieces equal), so no seam at the partition boundary, also with MergeCoincidentPoints off
  (the points the partition copies are merged when the pieces are gathered).
Also checks that the data did arrive in pieces (ProcessId of the sources' points spans both ranks)
and that the whole result is held by the first rank.

usage: pvpython TestDevelopabilityServer.py PLUGIN.so WORK_DIR MESH.obj PVSERVER [MPIEXEC]
"""
import os
import socket
import subprocess
import sys
import time

import numpy as np
from paraview import servermanager
from paraview.simple import (LoadPlugin, Sphere, Delete, Connect, Disconnect, OpenDataFile,
                             ProcessIdScalars, RedistributeDataSet, ExtractSurface)
from paraview.vtk.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOGeometry import vtkOBJReader
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
from vtkmodules.vtkFiltersCore import vtkCleanPolyData
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)


plugin_file, work_dir, mesh_file = sys.argv[1], sys.argv[2], sys.argv[3]
pvserver = sys.argv[4]
mpiexec = sys.argv[5] if len(sys.argv) > 5 else ""
os.makedirs(work_dir, exist_ok=True)
FLOW = dict(MaximumIterations=25, SubdivisionLevels=0)


def write_partitioned_file():
    """The mesh split in two pieces by the x of the triangle centroids, each piece with its own
    points (the boundary points duplicated), as piece_0.vtp, piece_1.vtp and mesh.pvtp."""
    reader = vtkOBJReader()
    reader.SetFileName(mesh_file)
    clean = vtkCleanPolyData()
    clean.SetInputConnection(reader.GetOutputPort())
    clean.Update()
    mesh = clean.GetOutput()
    points = vtk_to_numpy(mesh.GetPoints().GetData()).astype(np.float64)
    faces = vtk_to_numpy(mesh.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    centroid_x = points[faces].mean(axis=1)[:, 0]
    pieces = [faces[centroid_x < np.median(centroid_x)], faces[centroid_x >= np.median(centroid_x)]]
    for index, piece_faces in enumerate(pieces):
        used, local = np.unique(piece_faces, return_inverse=True)
        piece = vtkPolyData()
        vtk_points = vtkPoints()
        vtk_points.SetDataTypeToDouble()
        for p in points[used]:
            vtk_points.InsertNextPoint(*p)
        piece.SetPoints(vtk_points)
        cells = vtkCellArray()
        for f in local.reshape(-1, 3):
            cells.InsertNextCell(3, [int(v) for v in f])
        piece.SetPolys(cells)
        writer = vtkXMLPolyDataWriter()
        writer.SetFileName(os.path.join(work_dir, "piece_%d.vtp" % index))
        writer.SetInputData(piece)
        writer.Write()
    with open(os.path.join(work_dir, "mesh.pvtp"), "w") as out:
        out.write('<?xml version="1.0"?>\n'
                  '<VTKFile type="PPolyData" version="0.1" byte_order="LittleEndian">\n'
                  '  <PPolyData GhostLevel="0">\n'
                  '    <PPoints><PDataArray type="Float64" NumberOfComponents="3"/></PPoints>\n'
                  '    <Piece Source="piece_0.vtp"/>\n'
                  '    <Piece Source="piece_1.vtp"/>\n'
                  '  </PPolyData>\n'
                  '</VTKFile>\n')
    return len(points), len(faces)


def fetch(proxy, port=0):
    data = servermanager.Fetch(proxy, idx=port)
    result = {"points": vtk_to_numpy(data.GetPoints().GetData()).astype(np.float64)
              if data.GetNumberOfPoints() else np.zeros((0, 3)),
              "cells": data.GetNumberOfCells()}
    if data.GetPolys() and data.GetPolys().GetNumberOfCells():
        result["polys"] = vtk_to_numpy(data.GetPolys().GetConnectivityArray()).copy()
    for name in ("DevelopabilityEnergy", "GaussianCurvature", "PatchId", "LogConformalFactor"):
        array = data.GetPointData().GetArray(name) or data.GetCellData().GetArray(name)
        if array:
            result[name] = vtk_to_numpy(array).astype(np.float64).copy()
    for name in ("TotalEnergy", "Iterations", "GluedCrackEdges"):
        array = data.GetFieldData().GetArray(name)
        if array:
            result[name] = array.GetTuple1(0)
    return result


def process_range(proxy):
    ids = ProcessIdScalars(Input=proxy)
    ids.UpdatePipeline()
    value_range = ids.PointData["ProcessId"].GetRange()
    Delete(ids)
    return value_range


def run_chain(source, merge=True):
    """Flow -> Seam Cut -> Flatten on the active connection (the flow and the cut with
    MergeCoincidentPoints @p merge); fetched results and where the source's and the flow's points
    are."""
    flow = DevelopabilityFlow(Input=source, MergeCoincidentPoints=int(merge), **FLOW)
    cut = DevelopabilitySeamCut(Input=flow, MergeCoincidentPoints=int(merge))
    flat = DevelopabilityFlatten(Input=cut)
    flat.UpdatePipeline()
    results = {"flow": fetch(flow), "cut": fetch(cut), "seams": fetch(cut, 1),
               "flat": fetch(flat), "layout": fetch(flat, 1),
               "source_ranks": process_range(source), "flow_ranks": process_range(flow)}
    for proxy in (flat, cut, flow):
        Delete(proxy)
    return results


def run_session(label):
    LoadPlugin(plugin_file, remote=servermanager.ActiveConnection.IsRemote(), ns=globals())
    reader = OpenDataFile(os.path.join(work_dir, "mesh.pvtp"))
    mesh = OpenDataFile(mesh_file)
    redistributed = RedistributeDataSet(Input=mesh)
    surface = ExtractSurface(Input=redistributed)
    results = {"file": run_chain(reader), "redistributed": run_chain(surface),
               "redistributed, no merge": run_chain(surface, merge=False)}
    for proxy in (surface, redistributed, mesh, reader):
        Delete(proxy)
    print("%s: redistributed flow %d points, TotalEnergy %.12g; file flow %d points, TotalEnergy %.12g"
          % (label, len(results["redistributed"]["flow"]["points"]), results["redistributed"]["flow"]["TotalEnergy"],
             len(results["file"]["flow"]["points"]), results["file"]["flow"]["TotalEnergy"]))
    return results


def compare_exact(label, reference, result):
    for stage in ("flow", "cut", "seams", "flat", "layout"):
        ref, got = reference[stage], result[stage]
        check(sorted(ref) == sorted(got), "%s %s: arrays %s vs serial %s" % (label, stage, sorted(got), sorted(ref)))
        for key in ref:
            if key in got:
                same = np.array_equal(np.asarray(ref[key]), np.asarray(got[key]))
                check(same, "%s %s: %s differs from the serial result" % (label, stage, key))


def sorted_rows(points):
    return points[np.lexsort(points.T[::-1])]


def compare_up_to_order(label, reference, result, tolerance):
    for stage in ("flow", "cut", "flat"):
        ref, got = reference[stage], result[stage]
        check(len(ref["points"]) == len(got["points"]) and ref["cells"] == got["cells"],
              "%s %s: %d points / %d cells vs serial %d / %d" % (label, stage, len(got["points"]),
                                                                 got["cells"], len(ref["points"]), ref["cells"]))
    ref, got = reference["flow"], result["flow"]
    if len(ref["points"]) == len(got["points"]):
        difference = np.abs(sorted_rows(ref["points"]) - sorted_rows(got["points"])).max()
        print("%s: flow points differ from serial by %.3g (sorted)" % (label, difference))
        check(difference < tolerance, "%s: flow points %.3g from serial" % (label, difference))
    energy = abs(ref["TotalEnergy"] - got["TotalEnergy"]) / max(ref["TotalEnergy"], 1e-300)
    check(energy < tolerance, "%s: TotalEnergy %.3g (relative) from serial" % (label, energy))
    check(reference["seams"]["cells"] == result["seams"]["cells"],
          "%s: %d seams vs serial %d" % (label, result["seams"]["cells"], reference["seams"]["cells"]))
    for stage in ("flat", "layout"):
        pieces = len(np.unique(result[stage]["PatchId"])) if "PatchId" in result[stage] else -1
        serial = len(np.unique(reference[stage]["PatchId"])) if "PatchId" in reference[stage] else -1
        check(pieces == serial, "%s %s: %d pieces vs serial %d" % (label, stage, pieces, serial))


def free_port():
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


def server_environment():
    # pvpython initialises MPI itself; its OMPI_*/PMIX_* variables make a nested mpiexec exit.
    return {k: v for k, v in os.environ.items()
            if not k.startswith(("OMPI_", "PMIX_", "PRTE_", "OPAL_"))}


def with_server(label, command):
    port = free_port()
    log_path = os.path.join(work_dir, label.replace(" ", "_") + ".log")
    with open(log_path, "w") as log:
        server = subprocess.Popen(command + ["--hostname=127.0.0.1", "--server-port=%d" % port],
                                  stdout=log, stderr=subprocess.STDOUT, env=server_environment())
    try:
        # Connect once the server listens (a Connect before that retries for a minute).
        deadline = time.time() + 120
        listening = False
        while not listening and time.time() < deadline and server.poll() is None:
            time.sleep(0.2)
            with open(log_path) as log:
                listening = "Accepting connection" in log.read()
        connection = Connect("127.0.0.1", port) if listening else None
        if connection is None:
            with open(log_path) as log:
                print(log.read())
            check(False, "%s: could not connect (server %s)" % (label, "exited" if server.poll() is not None else "not listening"))
            return None
        partitions = servermanager.ActiveConnection.GetNumberOfDataPartitions()
        print("%s: connected, %d data partition(s)" % (label, partitions))
        results = run_session(label)
        results["partitions"] = partitions
        Disconnect()
        return results
    finally:
        try:
            server.wait(timeout=5)  # the server usually exits when its client disconnects
        except subprocess.TimeoutExpired:
            server.terminate()
            try:
                server.wait(timeout=20)
            except subprocess.TimeoutExpired:
                server.kill()
                server.wait()


points, faces = write_partitioned_file()
print("partitioned file: %d points, %d triangles in two pieces" % (points, faces))
serial = run_session("builtin")
check(serial["file"]["flow"]["cells"] == faces, "builtin: the file's flow has %d triangles, not %d"
      % (serial["file"]["flow"]["cells"], faces))
Disconnect()

one = with_server("pvserver", [pvserver])
if one:
    check(one["partitions"] == 1, "pvserver: %d partitions" % one["partitions"])
    compare_exact("pvserver file", serial["file"], one["file"])
    compare_exact("pvserver redistributed", serial["redistributed"], one["redistributed"])

if mpiexec:
    two = with_server("mpiexec -n 2 pvserver",
                      [mpiexec, "--allow-run-as-root", "--oversubscribe", "-n", "2", pvserver])
    if two:
        check(two["partitions"] == 2, "2 ranks: %d partitions" % two["partitions"])
        for case in ("file", "redistributed", "redistributed, no merge"):
            check(two[case]["source_ranks"] == (0.0, 1.0),
                  "2 ranks %s: the source's points are on ranks %s, not in pieces on both"
                  % (case, two[case]["source_ranks"]))
            check(two[case]["flow_ranks"] == (0.0, 0.0),
                  "2 ranks %s: the flow's result is on ranks %s, not on the first" % (case, two[case]["flow_ranks"]))
        compare_exact("2 ranks file", serial["file"], two["file"])
        compare_up_to_order("2 ranks redistributed", serial["redistributed"], two["redistributed"], 1e-9)
        # The points the partition copies are merged also with MergeCoincidentPoints off: no seam
        # along the partition boundary.
        compare_up_to_order("2 ranks redistributed, MergeCoincidentPoints off", serial["redistributed"],
                            two["redistributed, no merge"], 1e-9)
else:
    print("mpiexec not given: the two-rank case is skipped")

if failures:
    print("%d failure(s)" % len(failures))
    sys.exit(1)
print("distributed sessions reproduce the serial result")
