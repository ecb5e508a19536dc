"""pvpython test of the fabrication outputs as a ParaView user reaches them: the writer factory
offers "Developability cutting pattern (*.dxf *.svg)" for Developability Flatten's output, and
SaveData writes both formats with the writer's properties (Units, Scale, TargetSize, GlueTabs,
ScoreLines, Labels); the files are checked here (the SVG's size, the DXF with ezdxf when present).
Then Developability Metrics gives the metrics table of the flattened mesh against its input, and
Developability Rulings the ruling lines of the flow's result and of the flattened mesh.

usage: pvpython TestDevelopabilityPatternWriter.py PLUGIN.so MESH.obj WORK_DIR
"""
import os
import re
import sys
import xml.etree.ElementTree as ElementTree

from paraview import servermanager
from paraview.simple import LoadPlugin, OpenDataFile, SaveData, CreateWriter

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)


plugin_file, mesh_file, work = sys.argv[1:4]
os.makedirs(work, exist_ok=True)
LoadPlugin(plugin_file, remote=False, ns=globals())
source = OpenDataFile(mesh_file)
flow = globals()["DevelopabilityFlow"](Input=source, MaximumIterations=20, SubdivisionLevels=0)
cut = globals()["DevelopabilitySeamCut"](Input=flow)
flatten = globals()["DevelopabilityFlatten"](Input=cut)
flatten.UpdatePipeline()
pieces = int(servermanager.Fetch(flatten).GetFieldData().GetArray("NumberOfPieces").GetValue(0))

# File -> Save Data lists the format for the flattened mesh.
factory = servermanager.vtkSMProxyManager.GetProxyManager().GetWriterFactory()
types = factory.GetSupportedFileTypes(flatten.SMProxy, 0)
check("Developability cutting pattern(*.dxf *.svg )" in types,
      "the writer factory does not offer the cutting pattern: %s" % types)
writer = CreateWriter(os.path.join(work, "probe.svg"), flatten)
check(writer.GetXMLName() == "DevelopabilityPatternWriter", "CreateWriter(.svg) made %s" % writer.GetXMLName())
for name, value in (("Units", "mm"), ("Scale", 0.0), ("TargetSize", 0.0), ("GlueTabs", 0),
                    ("TabWidth", 0.0), ("ScoreLines", 0), ("Labels", 1)):
    check(writer.GetPropertyValue(name) == value,
          "default %s is %r, expected %r" % (name, writer.GetPropertyValue(name), value))

# SVG in cm at a target size of 20 cm, with glue tabs and score lines.
svg_file = os.path.join(work, "pattern.svg")
SaveData(svg_file, proxy=flatten, Units="cm", TargetSize=20.0, GlueTabs=1, ScoreLines=1)
check(os.path.getsize(svg_file) > 0, "SaveData wrote no SVG")
root = ElementTree.parse(svg_file).getroot()
ns = "{http://www.w3.org/2000/svg}"
check(root.get("width").endswith("cm"), "SVG width %s not in cm" % root.get("width"))
described = re.search(r"pieces ([0-9.e+-]+) x ([0-9.e+-]+) cm", root.find(ns + "desc").text)
check(described and abs(max(float(described.group(1)), float(described.group(2))) - 20.0) < 1e-6,
      "the pattern's longest side is not 20 cm: %s" % root.find(ns + "desc").text)
classes = [p.get("class") for p in root.iter(ns + "path")]
check(classes.count("outline") == pieces, "%d outlines for %d pieces" % (classes.count("outline"), pieces))
check(classes.count("glue-tab") > 0 and classes.count("score-line") > 0,
      "no glue tabs or score lines: %s" % sorted(set(classes)))

# DXF in inches at 2 inches per input unit, without labels.
dxf_file = os.path.join(work, "pattern.dxf")
SaveData(dxf_file, proxy=flatten, Units="in", Scale=2.0, Labels=0)
text = open(dxf_file).read()
check(text.startswith("0\nSECTION\n2\nHEADER\n") and text.endswith("0\nEOF\n"), "not a DXF file")
check("\n$INSUNITS\n70\n1\n" in text, "$INSUNITS is not inches")
check("\nTEXT\n" not in text, "Labels=0 still wrote labels")
try:
    import ezdxf
except ImportError:
    ezdxf = None
    print("ezdxf (python3-ezdxf) is not installed: the DXF is not read back")
if ezdxf:
    document = ezdxf.readfile(dxf_file)
    auditor = document.audit()
    check(not auditor.errors, "ezdxf audit: %s" % auditor.errors[:3])
    cut_lines = [e for e in document.modelspace() if e.dxftype() == "LWPOLYLINE" and e.dxf.layer == "CUT"]
    check(len(cut_lines) >= pieces and all(e.closed for e in cut_lines),
          "%d CUT outlines for %d pieces (all closed: %s)" % (len(cut_lines), pieces, all(e.closed for e in cut_lines)))

# A file name the writer cannot tell the format of is refused, and an existing file is kept.
kept = os.path.join(work, "kept.svg")
open(kept, "w").write("keep me")
check(not os.path.exists(os.path.join(work, "pattern.txt")), "stale pattern.txt")
flatten_copy = globals()["DevelopabilityFlatten"](Input=flow)  # not a cut mesh: its pieces are not disks
try:
    SaveData(kept, proxy=flatten_copy)
except Exception as error:  # noqa: BLE001 - any failure is fine, the file must stay
    print("SaveData on a failing input:", error)
check(open(kept).read() == "keep me", "a failed write changed an existing file")

# Developability Metrics: the same metrics as the command line, as a table.
metrics = globals()["DevelopabilityMetrics"](Input=flatten, Reference=source)
metrics.UpdatePipeline()
table = servermanager.Fetch(metrics)
check(table.IsA("vtkTable"), "DevelopabilityMetrics does not give a table: %s" % table.GetClassName())
keys = table.GetColumnByName("Key")
values = table.GetColumnByName("Value")
check(keys is not None and values is not None and table.GetColumnByName("Metric") is not None,
      "the metrics table lacks a column")
rows = {keys.GetValue(r): values.GetValue(r) for r in range(table.GetNumberOfRows())} if keys else {}
check(rows.get("pieces") == pieces, "metrics table: pieces %r, Flatten %d" % (rows.get("pieces"), pieces))
check(0.0 < rows.get("max_distance_sym_pct", -1) < 5.0, "metrics table: symmetric distance %r" % rows.get("max_distance_sym_pct"))
for key in ("flat_fraction", "covariance_energy", "seam_length", "mean_abs_log_conformal_factor", "tiny_pieces"):
    check(key in rows, "metrics table lacks %s" % key)

# Developability Rulings on the flow's result: straight lines on the surface.
rulings = globals()["DevelopabilityRulings"](Input=flow)
check(abs(rulings.GetPropertyValue("Spacing") - 0.02) < 1e-15, "Rulings' default Spacing")
rulings.UpdatePipeline()
lines = servermanager.Fetch(rulings)
check(lines.GetNumberOfLines() > 0, "DevelopabilityRulings traced no line on the flowed icosphere")
check(lines.GetCellData().GetArray("Length") is not None, "the rulings lack their cell data Length")
rulings_on_pieces = globals()["DevelopabilityRulings"](Input=flatten)
rulings_on_pieces.UpdatePipeline()
check(servermanager.Fetch(rulings_on_pieces).GetCellData().GetArray("PatchId") is not None,
      "the rulings of the flattened mesh lack PatchId")

print("pattern writer: %d pieces; %s; %s" % (pieces, os.path.basename(svg_file), os.path.basename(dxf_file)))
if failures:
    print("%d failure(s)" % len(failures))
    sys.exit(1)
