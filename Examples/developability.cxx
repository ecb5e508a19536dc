// developability — command-line front end of the Developability filters (SPEC §5).
//
//   developability flow INPUT [-o OUTPUT] [--energy-type NAME] [--maximum-iterations N]
//                             [--gradient-tolerance T] [--[no-]merge-coincident-points] [--quiet]
//   developability subdivide INPUT [-o OUTPUT] [--number-of-subdivisions N] ...
//   developability cut INPUT [-o OUT.vtp] [--energy-threshold E] [--angle-defect-threshold A]
//                            [--energy-type NAME]
//                            [--length-weight W] [--ruling-weight W] ...   (seams: OUT.seams.vtp)
//   developability flatten INPUT [-o OUT.vtp] [--piece-margin M] [--[no-]resolve-overlaps]
//                                [--svg FILE] [--units U] [--glue-tabs] [--tab-width W]
//                                [--score-lines] [-q]              (layout: OUT.layout.vtp)
//   developability pipeline INPUT --output-dir DIR [flow options] [-q]
//                                flow -> cut -> flatten, DIR/flow.vtp ... pattern.svg, metrics.json
//   developability metrics INPUT [REFERENCE] [--metrics-json FILE] [-q]     (SPEC §6 metrics)
//
// Reads .obj .ply .stl .vtp .vtk, writes .vtp .obj .ply. Errors go to stderr with exit code 1
// (2 for usage errors).

#include "developability/pattern/CuttingPattern.h"
#include "DesignMetrics.h"

#include "vtkDevelopabilityArrayNames.h"
#include "vtkDevelopabilityFlattenFilter.h"
#include "vtkDevelopabilityFlowFilter.h"
#include "vtkDevelopabilitySeamCutFilter.h"
#include "vtkDevelopabilitySubdivideFilter.h"

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkOBJWriter.h"
#include "vtkPLYReader.h"
#include "vtkPLYWriter.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataAlgorithm.h"
#include "vtkPolyDataReader.h"
#include "vtkSTLReader.h"
#include "vtkSmartPointer.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace
{

/// Thrown for command-line mistakes (exit code 2).
struct UsageError
{
  std::string message;
};
/// Thrown for failures while running (exit code 1).
struct RunError
{
  std::string message;
};

const char* const kUsage = R"(usage: developability <command> INPUT [options]

Commands:
  flow        evolve the mesh toward a piecewise developable surface (Developability Flow)
  subdivide   regular 4-1 midpoint subdivision, no smoothing (Developability Subdivide)
  cut         cut the mesh open along its seams into disk-like pieces (Developability Seam Cut)
  flatten     flatten disk-like pieces into a true-scale layout (Developability Flatten)
  pipeline    flow -> cut -> flatten in one go, every result and metrics.json into a directory
  metrics     the quality metrics of a design (SPEC §6), optionally against a reference surface

INPUT: a surface mesh (.obj .ply .stl .vtp .vtk). Coincident points split by the reader (e.g. at
OBJ texture seams) are merged unless --no-merge-coincident-points is given (flow, subdivide,
cut); flatten never merges them.

Options of every command:
  -o, --output FILE               write the result (.vtp .obj .ply); without it only the summary
                                  is printed (not pipeline, metrics)
  --merge-coincident-points       merge points with identical coordinates (default; not flatten,
                                  metrics)
  --no-merge-coincident-points    keep coincident points apart (not flatten, metrics)
  -q, --quiet                     no progress bar, no summary
  -h, --help                      show this help

Options of `flow` (defaults equal those of the Developability Flow filter):
  --energy-type NAME              energy to minimize: Covariance (default), CovarianceMax,
                                  Combinatorial, CombinatorialMax, IntrinsicCovariance,
                                  IntrinsicMaxWidth
  --optimizer NAME                LBFGS (default), GradientDescent, FixedStep
  --maximum-iterations N          accepted steps per level, 0 = evaluate only (default 200)
  --gradient-tolerance T          stop a level when |gradient| <= T * |gradient at its start|
                                  (default 0.001)
  --subdivision-levels L          coarse-to-fine schedule: L 4-1 subdivisions (default 2)
  --remesh, --no-remesh           flip/collapse small-angle triangles (default on)
  --small-angle-threshold DEG     corner angle below which remeshing acts (default 2)
  --fidelity-weight W             penalty on the distance to the start positions (default 0)
  --maximum-displacement D        largest distance a point may move, as a fraction of the
                                  bounding-box diagonal, in [0, 1] (default 0.02; 0 = no limit)
  --fixed-points-array NAME       point-data array whose non-zero points stay fixed
  --step-size S                   FixedStep: largest move per step, fraction of the diagonal
                                  (default 0.001)

Options of `subdivide`:
  --number-of-subdivisions N      levels of 4-1 subdivision (default 1)

Options of `cut` (defaults equal those of the Developability Seam Cut filter):
  --energy-threshold E            interior points with DevelopabilityEnergy > E are punctures the
                                  cut passes through (the paper's epsilon; default 0.001)
  --angle-defect-threshold A      interior points with |GaussianCurvature| > A radians are
                                  punctures too (cone points; default 0.05)
  --energy-type NAME              energy computed when INPUT has no DevelopabilityEnergy point
                                  array (e.g. not a flow output): Covariance (default),
                                  CovarianceMax, Combinatorial, CombinatorialMax,
                                  IntrinsicCovariance, IntrinsicMaxWidth
  --length-weight W               weight of the edge length in the cut's edge weight (default 1)
  --ruling-weight W               weight of the misalignment with the rulings (default 1); the
                                  two weights may not both be 0
  With -o OUT.vtp (or .obj, .ply) the cut mesh goes to OUT.vtp and the seam polylines to
  OUT.seams.vtp (always .vtp).

Options of `flatten` (defaults equal those of the Developability Flatten filter):
  INPUT is a mesh whose connected components are topological disks, typically the output of
  `cut` (.vtp keeps its vtkOriginalPointIds). Coincident points are never merged: the duplicated
  points along the seams are the cut (an .stl stores every triangle apart and flattens triangle
  by triangle). A piece that is not a disk is an error naming the piece.
  --piece-margin M                gap between the pieces of the layout, as a fraction of the
                                  largest piece's extent, in [0, 10] (default 0.05)
  --resolve-overlaps              split pieces whose layout overlaps itself between the crossing
                                  boundary segments and flatten again (default)
  --no-resolve-overlaps           keep overlapping pieces whole (a warning names their number)
  --glue-cracks                   zip seam branches that end inside a piece closed while their
                                  two sides lie on each other in the layout, and flatten again
                                  (default; sides found by vtkOriginalPointIds or equal positions)
  --no-glue-cracks                keep every seam of INPUT open
  --crack-tolerance T             how close the two sides of a crack must lie to be glued, as a
                                  fraction of the seam edge's length, in [0, 1] (default 0.02)
  --boundary-mode MODE            what each piece's boundary keeps: BoundaryLengths (default: its
                                  3D edge lengths, conformal, isometric on developable pieces) or
                                  BoundaryAngles (its 3D corner angles; the lengths follow)
  --svg FILE                      also write the cutting pattern as SVG: one outline per piece,
                                  a label P<k> per piece, the same label a<n> on both sides of
                                  every seam (sides found by vtkOriginalPointIds, or by equal 3D
                                  positions when INPUT lacks that array)
  --units U                       what one input length unit is in the SVG: mm (default), cm, m,
                                  in or px (true scale; needs --svg)
  --glue-tabs                     add a glue tab (class glue-tab) along one side of every seam:
                                  the side of the piece with the smaller number, outside the
                                  piece, a trapezoid with about 45 degree ends; a tab that would
                                  cover a piece or another tab is halved, then left out (needs
                                  --svg)
  --tab-width W                   width of the glue tabs in input length units (default 2 % of
                                  the largest piece's extent; needs --glue-tabs)
  --score-lines                   add dashed score lines (class score-line) along the rulings of
                                  the bent parts, about every 5 % of a piece's extent, to bend the
                                  sheet along; needs --svg and the point data RulingDirection of
                                  `flow` in INPUT (kept by `cut`)
  With -o OUT.vtp (or .obj, .ply) the 3D mesh with its texture coordinates goes to OUT.vtp and
  the flat layout (z = 0) to OUT.layout.vtp (always .vtp).

Options of `pipeline` (developability pipeline INPUT --output-dir DIR [options]):
  Runs flow -> cut -> flatten with the filters' defaults, printing each stage's summary as it
  finishes and the metrics table (see `metrics`) at the end, and writes into DIR (created when
  missing): flow.vtp, cut.vtp, seams.vtp, flat.vtp, layout.vtp, the cutting pattern pattern.svg
  (mm, with glue tabs and score lines, as flatten --glue-tabs --score-lines) and metrics.json.
  --output-dir DIR                the directory of the results (required; -o does not apply)
  The options of `flow` above (--energy-type, --optimizer, --maximum-iterations,
  --gradient-tolerance, --subdivision-levels, --remesh, --no-remesh, --small-angle-threshold,
  --fidelity-weight, --fixed-points-array, --step-size) and --[no-]merge-coincident-points
  apply to the flow (and the merge flags to the cut); -q prints nothing.
  metrics.json is one JSON object: "input", "output_dir", "energy" (the flow's EnergyType), the
  metrics of flat.vtp against INPUT (the keys of `metrics` below), "stages" with one object per
  stage, each with its wall time "seconds" — "flow" (also "vertices", "triangles",
  "iterations", "initial_energy", "final_energy" of the flow's energy), "cut" ("punctures",
  "pieces", "seam_length"), "flatten" ("pieces", "overlap_splits", "glued_crack_edges"),
  "pattern" ("outlines", "seam_label_pairs", "glue_tabs", "score_lines"), "metrics" — and
  "seconds", the wall time of the whole pipeline (reading and writing included).

Options of `metrics` (developability metrics INPUT [REFERENCE] [options]):
  Prints the metrics of INPUT (a flow, cut or flattened mesh; with REFERENCE, e.g. the mesh the
  design was made from, also its distance to that surface) as a table: label, value, JSON key.
  The angle defects and Σλ are those of INPUT with its coincident points merged (a cut or
  flattened mesh has one copy of every seam point per side: merged, it is the closed surface).
  --metrics-json FILE             also write the metrics as one JSON object: "input",
                                  "reference" (with REFERENCE) and the keys below
  -q, --quiet                     no table
  The metrics (JSON key: meaning), always:
  vertices                        points of INPUT (polygons triangulated), as read
  triangles                       its triangles
  coincident_points_merged        points merged into another one at the same position
  interior_vertices               merged vertices with faces and no boundary edge
  max_abs_angle_defect            largest |Ω_i| over the interior vertices, Ω_i = 2π − Σθ_i the
                                  angle defect (radians; 0 without interior vertices)
  mean_abs_angle_defect           mean |Ω_i| over them (radians)
  median_abs_angle_defect         median |Ω_i| over them (radians)
  flat_fraction                   share of them with |Ω_i| < 1e-3 rad, in [0, 1] (the table shows
                                  %; 1 without interior vertices)
  energy_vertices                 interior vertices with at least 4 faces
  covariance_energy               Σλ_i over those: the covariance energy (paper eq. 3–4), the
                                  flow's TotalEnergy for EnergyType Covariance
  min_angle_deg                   smallest corner angle of all triangles (degrees)
  With REFERENCE:
  max_distance_pct                largest distance of INPUT's points to the REFERENCE surface
                                  (point to triangle), % of REFERENCE's bounding-box diagonal
  mean_distance_pct               mean of these distances, % of that diagonal
  reference_diagonal              REFERENCE's bounding-box diagonal (length units)
  When INPUT is cut (cell data PatchId and field data NumberOfPieces) or has seams:
  pieces                          NumberOfPieces (after `flatten`: its pieces, overlap splits
                                  included)
  seam_edges                      cut edges: edges of the merged mesh whose two sides are boundary
                                  edges of INPUT
  seam_length                     their total length (length units)
  When INPUT carries Flatten's field data (each when present):
  mean_abs_log_conformal_factor   MeanAbsLogConformalFactor: mean |log σ| of the flattening
  max_abs_log_conformal_factor    MaxAbsLogConformalFactor: max |log σ|
  max_quasi_conformal_distortion  MaxQuasiConformalDistortion (1 = conformal)
  flipped_triangles               FlippedTriangles
  overlapping_pieces              OverlappingPieces: pieces whose layout overlaps itself

The flow output carries point data DevelopabilityEnergy, GaussianCurvature, RulingDirection and
field data TotalEnergy, EnergyHistory, Iterations (.vtp keeps them all). The cut mesh carries
point data vtkOriginalPointIds, cell data PatchId and field data NumberOfPieces, SeamLength; the
seams carry cell data Length. The flattened mesh and the layout carry the texture coordinates
"Texture Coordinates" (true scale), point data LogConformalFactor, cell data
QuasiConformalDistortion, AreaDistortion, PatchId and field data MeanAbsLogConformalFactor,
MaxAbsLogConformalFactor, MaxQuasiConformalDistortion, FlippedTriangles, NumberOfPieces,
OverlappingPieces, OverlapSplits.
OMP_NUM_THREADS sets the number of threads; results do not depend on it.

Exit status: 0 on success, 1 when reading, validating, computing or writing fails, 2 on usage
errors.
)";

std::string lowerExtension(const std::string& path)
{
  const size_t dot = path.find_last_of('.');
  const size_t slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && slash > dot))
  {
    return "";
  }
  std::string extension = path.substr(dot);
  std::transform(extension.begin(), extension.end(), extension.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

/// Collects the text of VTK error (and optionally warning) events instead of printing them.
class MessageCollector
{
public:
  void observe(vtkObject* object, bool warnings)
  {
    vtkNew<vtkCallbackCommand> callback;
    callback->SetClientData(this);
    callback->SetCallback(&MessageCollector::onMessage);
    object->AddObserver(vtkCommand::ErrorEvent, callback);
    if (warnings)
    {
      object->AddObserver(vtkCommand::WarningEvent, callback);
    }
  }
  const std::vector<std::string>& errors() const { return errors_; }
  const std::vector<std::string>& warnings() const { return warnings_; }

private:
  static std::string strip(const char* text)
  {
    // VTK messages look like "ERROR: In file, line N\nvtkClass (0x...): message".
    std::string message = text ? text : "";
    const size_t marker = message.find("): ");
    if (marker != std::string::npos)
    {
      message = message.substr(marker + 3);
    }
    while (!message.empty() && std::isspace(static_cast<unsigned char>(message.back())))
    {
      message.pop_back();
    }
    return message;
  }
  static void onMessage(vtkObject*, unsigned long event, void* clientData, void* callData)
  {
    auto* self = static_cast<MessageCollector*>(clientData);
    const std::string text = strip(static_cast<const char*>(callData));
    (event == vtkCommand::ErrorEvent ? self->errors_ : self->warnings_).push_back(text);
  }
  std::vector<std::string> errors_;
  std::vector<std::string> warnings_;
};

/// A progress bar on stderr, drawn only when stderr is a terminal.
class ProgressBar
{
public:
  ProgressBar(vtkAlgorithm* algorithm, const std::string& label, bool enabled)
    : label_(label)
    , enabled_(enabled && isatty(STDERR_FILENO))
  {
    if (enabled_)
    {
      vtkNew<vtkCallbackCommand> callback;
      callback->SetClientData(this);
      callback->SetCallback(&ProgressBar::onProgress);
      algorithm->AddObserver(vtkCommand::ProgressEvent, callback);
    }
  }
  ~ProgressBar()
  {
    if (enabled_ && drawn_)
    {
      std::fprintf(stderr, "\n");
    }
  }

private:
  static void onProgress(vtkObject*, unsigned long, void* clientData, void* callData)
  {
    auto* self = static_cast<ProgressBar*>(clientData);
    const double fraction = *static_cast<double*>(callData);
    const int percent = static_cast<int>(100.0 * fraction);
    if (percent == self->lastPercent_)
    {
      return;
    }
    self->lastPercent_ = percent;
    const int width = 40;
    const int filled = width * percent / 100;
    std::fprintf(stderr, "\r%s [%s%s] %3d%%", self->label_.c_str(),
      std::string(filled, '#').c_str(), std::string(width - filled, ' ').c_str(), percent);
    std::fflush(stderr);
    self->drawn_ = true;
  }
  std::string label_;
  bool enabled_;
  bool drawn_ = false;
  int lastPercent_ = -1;
};

template <class Reader>
vtkSmartPointer<Reader> makeReader(const std::string& path)
{
  auto reader = vtkSmartPointer<Reader>::New();
  reader->SetFileName(path.c_str());
  return reader;
}

vtkSmartPointer<vtkPolyData> readSurface(const std::string& path)
{
  if (!std::ifstream(path).good())
  {
    throw RunError{ "cannot open input file '" + path + "'" };
  }
  const std::string extension = lowerExtension(path);
  vtkSmartPointer<vtkAlgorithm> reader;
  if (extension == ".obj")
  {
    reader = makeReader<vtkOBJReader>(path);
  }
  else if (extension == ".ply")
  {
    reader = makeReader<vtkPLYReader>(path);
  }
  else if (extension == ".stl")
  {
    auto stl = makeReader<vtkSTLReader>(path);
    stl->MergingOff(); // the filter merges coincident points itself (stable order)
    reader = stl;
  }
  else if (extension == ".vtp")
  {
    reader = makeReader<vtkXMLPolyDataReader>(path);
  }
  else if (extension == ".vtk")
  {
    reader = makeReader<vtkPolyDataReader>(path);
  }
  else
  {
    throw RunError{ "unsupported input format '" + extension + "' of '" + path +
      "' (supported: .obj .ply .stl .vtp .vtk)" };
  }
  MessageCollector messages;
  messages.observe(reader, false);
  reader->Update();
  if (!messages.errors().empty())
  {
    throw RunError{ "cannot read '" + path + "': " + messages.errors().front() };
  }
  vtkSmartPointer<vtkPolyData> surface = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  if (!surface || surface->GetNumberOfPoints() == 0)
  {
    throw RunError{ "'" + path + "' contains no surface mesh" };
  }
  return surface;
}

/// Runs @p writer (a vtkWriter or vtkXMLWriter) and turns failures into RunError.
template <class Writer>
void runWriter(Writer* writer, vtkPolyData* surface, const std::string& path)
{
  writer->SetFileName(path.c_str());
  writer->SetInputData(surface);
  MessageCollector messages;
  messages.observe(writer, false);
  const int ok = writer->Write();
  if (!ok || !messages.errors().empty())
  {
    throw RunError{ "cannot write '" + path + "'" +
      (messages.errors().empty() ? std::string() : ": " + messages.errors().front()) };
  }
}

void writeSurface(vtkPolyData* surface, const std::string& path)
{
  const std::string extension = lowerExtension(path);
  if (extension == ".vtp")
  {
    vtkNew<vtkXMLPolyDataWriter> writer;
    // Inline base64 rather than the default appended block: Debian 12's expat (2.5.0+deb12u5,
    // with reparse deferral) makes VTK's XML readers fail on appended data of more than a few kB.
    writer->SetDataModeToBinary();
    runWriter(writer.Get(), surface, path);
  }
  else if (extension == ".obj")
  {
    vtkNew<vtkOBJWriter> writer;
    runWriter(writer.Get(), surface, path);
  }
  else if (extension == ".ply")
  {
    vtkNew<vtkPLYWriter> writer;
    writer->SetFileTypeToBinary();
    runWriter(writer.Get(), surface, path);
  }
  else
  {
    throw RunError{ "unsupported output format '" + extension + "' of '" + path +
      "' (supported: .vtp .obj .ply)" };
  }
}

int parseInteger(const std::string& option, const std::string& text, long lo, long hi)
{
  char* end = nullptr;
  const long value = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || value < lo || value > hi)
  {
    throw UsageError{ option + " expects an integer in [" + std::to_string(lo) + ", " +
      std::to_string(hi) + "], got '" + text + "'" };
  }
  return static_cast<int>(value);
}

double parseNumber(const std::string& option, const std::string& text, double lo, double hi)
{
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !(value >= lo && value <= hi))
  {
    std::ostringstream range;
    range << "[" << lo << ", " << hi << "]";
    throw UsageError{ option + " expects a number in " + range.str() + ", got '" + text + "'" };
  }
  return value;
}

/// The EnergyType value of an --energy-type text (the XML entry texts, SPEC §3).
int parseEnergyType(const std::string& name)
{
  const int type = vtkDevelopabilityFlowFilter::GetEnergyTypeFromName(name.c_str());
  if (type < 0)
  {
    throw UsageError{ "unknown or unavailable --energy-type '" + name +
      "' (available: Covariance, CovarianceMax, Combinatorial, CombinatorialMax, "
      "IntrinsicCovariance, IntrinsicMaxWidth)" };
  }
  return type;
}

double fieldValue(vtkPolyData* data, const char* name, vtkIdType tuple)
{
  vtkDataArray* array = vtkDataArray::SafeDownCast(data->GetFieldData()->GetAbstractArray(name));
  return array && tuple < array->GetNumberOfTuples() ? array->GetComponent(tuple, 0) : 0.0;
}

/// Sets MergeCoincidentPoints of @p filter (flow, subdivide, cut). Returns true.
template <class Filter>
bool setMergeCoincidentPoints(Filter* filter, bool merge)
{
  filter->SetMergeCoincidentPoints(merge);
  return true;
}

/// Flatten has no MergeCoincidentPoints: it never merges (SPEC §3). Returns false, so that the
/// option goes to the command's own handler.
bool setMergeCoincidentPoints(vtkDevelopabilityFlattenFilter*, bool)
{
  return false;
}

/// What every command shares: INPUT, -o, -q, the merge flags, --help.
struct CommonArguments
{
  std::string input;
  std::string output;
  bool quiet = false;
  bool help = false;
};

/// Parses @p arguments of @p command. @p specific(option, value) handles the command's own options
/// (value() fetches the option's value) and returns false for an unknown one.
template <class Filter, class Specific>
CommonArguments parseArguments(const std::string& command,
  const std::vector<std::string>& arguments, Filter* filter, Specific specific)
{
  CommonArguments common;
  for (size_t k = 0; k < arguments.size(); ++k)
  {
    const std::string& a = arguments[k];
    auto value = [&]() -> std::string
    {
      if (k + 1 >= arguments.size())
      {
        throw UsageError{ a + " needs a value" };
      }
      return arguments[++k];
    };
    if (a == "-h" || a == "--help")
    {
      common.help = true;
      return common;
    }
    else if (a == "-o" || a == "--output")
    {
      common.output = value();
    }
    else if ((a == "--merge-coincident-points" || a == "--no-merge-coincident-points") &&
      setMergeCoincidentPoints(filter, a == "--merge-coincident-points"))
    {
      continue;
    }
    else if (a == "-q" || a == "--quiet")
    {
      common.quiet = true;
    }
    else if (!a.empty() && a[0] == '-')
    {
      if (!specific(a, value))
      {
        throw UsageError{ "unknown option '" + a + "' for " + command };
      }
    }
    else if (common.input.empty())
    {
      common.input = a;
    }
    else
    {
      throw UsageError{ "unexpected argument '" + a + "' (one INPUT only)" };
    }
  }
  if (common.input.empty())
  {
    throw UsageError{ command + " needs an INPUT mesh" };
  }
  if (!common.output.empty())
  {
    const std::string extension = lowerExtension(common.output);
    if (extension != ".vtp" && extension != ".obj" && extension != ".ply")
    {
      throw UsageError{ "unsupported output format '" + extension +
        "' (supported: .vtp .obj .ply)" };
    }
  }
  return common;
}

/// Runs @p filter on @p input with a progress bar (unless @p quiet), reports its warnings and
/// turns its errors into RunError. Returns the wall time in seconds.
double updateFilter(vtkPolyDataAlgorithm* filter, vtkPolyData* input, const char* label, bool quiet)
{
  filter->SetInputData(input);
  MessageCollector messages;
  messages.observe(filter, true);
  const auto start = std::chrono::steady_clock::now();
  {
    ProgressBar bar(filter, label, !quiet);
    filter->Update();
  }
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (const std::string& warning : messages.warnings())
  {
    std::cerr << "developability: warning: " << warning << "\n";
  }
  if (!messages.errors().empty())
  {
    throw RunError{ messages.errors().front() };
  }
  return seconds;
}

/// Reads the input, runs @p filter on it (updateFilter()) and writes the output. Returns the wall
/// time of the filter in seconds.
double runFilter(vtkPolyDataAlgorithm* filter, const CommonArguments& common, const char* label)
{
  vtkSmartPointer<vtkPolyData> surface = readSurface(common.input);
  const double seconds = updateFilter(filter, surface, label, common.quiet);
  if (!common.output.empty())
  {
    writeSurface(filter->GetOutput(), common.output);
  }
  return seconds;
}

/// Applies the flow option @p a (value() fetches its value) to @p flow; false for an option that
/// is not one of the flow's.
template <class Value>
bool parseFlowOption(vtkDevelopabilityFlowFilter* flow, const std::string& a, const Value& value)
{
  if (a == "--energy-type")
  {
    flow->SetEnergyType(parseEnergyType(value()));
  }
  else if (a == "--maximum-iterations")
  {
    flow->SetMaximumIterations(parseInteger(a, value(), 0, 100000));
  }
  else if (a == "--gradient-tolerance")
  {
    flow->SetGradientTolerance(parseNumber(a, value(), 0.0, 1.0));
  }
  else if (a == "--optimizer")
  {
    const std::string name = value();
    const int type = vtkDevelopabilityFlowFilter::GetOptimizerFromName(name.c_str());
    if (type < 0)
    {
      throw UsageError{ "unknown --optimizer '" + name +
        "' (available: LBFGS, GradientDescent, FixedStep)" };
    }
    flow->SetOptimizer(type);
  }
  else if (a == "--step-size")
  {
    flow->SetStepSize(parseNumber(a, value(), 1e-6, 0.1));
  }
  else if (a == "--subdivision-levels")
  {
    flow->SetSubdivisionLevels(parseInteger(a, value(), 0, 4));
  }
  else if (a == "--remesh")
  {
    flow->RemeshOn();
  }
  else if (a == "--no-remesh")
  {
    flow->RemeshOff();
  }
  else if (a == "--small-angle-threshold")
  {
    flow->SetSmallAngleThreshold(parseNumber(a, value(), 0.01, 20.0));
  }
  else if (a == "--fidelity-weight")
  {
    flow->SetFidelityWeight(parseNumber(a, value(), 0.0, 1e9));
  }
  else if (a == "--maximum-displacement")
  {
    flow->SetMaximumDisplacement(parseNumber(a, value(), 0.0, 1.0));
  }
  else if (a == "--fixed-points-array")
  {
    flow->SetFixedPointsArray(value().c_str());
  }
  else
  {
    return false;
  }
  return true;
}

/// The summary line of a finished flow; @p written names the file written (may be empty).
std::string flowSummary(
  vtkDevelopabilityFlowFilter* flow, double seconds, const std::string& written)
{
  vtkPolyData* result = flow->GetOutput();
  const double initial = fieldValue(result, vtkDevelopabilityArrayNames::EnergyHistory, 0);
  const double final = fieldValue(result, vtkDevelopabilityArrayNames::TotalEnergy, 0);
  const int iterations =
    static_cast<int>(fieldValue(result, vtkDevelopabilityArrayNames::Iterations, 0));
  std::ostringstream summary;
  summary.precision(6);
  summary << "flow: " << result->GetNumberOfPoints() << " vertices, " << result->GetNumberOfPolys()
          << " triangles, energy "
          << vtkDevelopabilityFlowFilter::GetEnergyTypeName(flow->GetEnergyType()) << ": "
          << initial << " -> " << final;
  if (initial > 0.0)
  {
    summary.precision(3);
    summary << " (" << std::fixed << 100.0 * (final - initial) / initial << " %)";
  }
  summary.unsetf(std::ios::fixed);
  summary.precision(3);
  summary << ", " << iterations << " iterations, " << seconds << " s, "
          << static_cast<int>(fieldValue(result, vtkDevelopabilityArrayNames::Evaluations, 0))
          << " evaluations";
  if (!written.empty())
  {
    summary << ", wrote " << written;
  }
  return summary.str();
}

int runFlow(const std::vector<std::string>& arguments)
{
  vtkNew<vtkDevelopabilityFlowFilter> flow;
  const CommonArguments common = parseArguments("flow", arguments, flow.Get(),
    [&flow](const std::string& a, const auto& value)
    { return parseFlowOption(flow.Get(), a, value); });
  if (common.help)
  {
    std::cout << kUsage;
    return 0;
  }
  const double seconds = runFilter(flow, common, "flow");
  if (common.quiet)
  {
    return 0;
  }
  std::cout << flowSummary(flow, seconds, common.output) << std::endl;
  return 0;
}

int runSubdivide(const std::vector<std::string>& arguments)
{
  vtkNew<vtkDevelopabilitySubdivideFilter> subdivide;
  const CommonArguments common = parseArguments("subdivide", arguments, subdivide.Get(),
    [&subdivide](const std::string& a, const auto& value)
    {
      if (a == "--number-of-subdivisions")
      {
        subdivide->SetNumberOfSubdivisions(parseInteger(a, value(), 0, 8));
        return true;
      }
      return false;
    });
  if (common.help)
  {
    std::cout << kUsage;
    return 0;
  }
  const double seconds = runFilter(subdivide, common, "subdivide");
  if (!common.quiet)
  {
    vtkPolyData* result = subdivide->GetOutput();
    std::cout << "subdivide: " << result->GetNumberOfPoints() << " vertices, "
              << result->GetNumberOfPolys() << " triangles, "
              << subdivide->GetNumberOfSubdivisions() << " levels, " << std::setprecision(3)
              << seconds << " s" << (common.output.empty() ? "" : ", wrote " + common.output)
              << std::endl;
  }
  return 0;
}

/// The seams file of a cut written to @p output: OUT.seams.vtp for OUT.vtp, OUT.obj or OUT.ply.
std::string seamsPath(const std::string& output)
{
  const std::string extension = lowerExtension(output);
  return output.substr(0, output.size() - extension.size()) + ".seams.vtp";
}

std::string cutSummary(
  vtkDevelopabilitySeamCutFilter* cut, double seconds, const std::string& written);

int runCut(const std::vector<std::string>& arguments)
{
  vtkNew<vtkDevelopabilitySeamCutFilter> cut;
  const CommonArguments common = parseArguments("cut", arguments, cut.Get(),
    [&cut](const std::string& a, const auto& value)
    {
      if (a == "--energy-threshold")
      {
        cut->SetEnergyThreshold(parseNumber(a, value(), 0.0, 1e9));
      }
      else if (a == "--angle-defect-threshold")
      {
        cut->SetAngleDefectThreshold(parseNumber(a, value(), 0.0, 1e9));
      }
      else if (a == "--energy-type")
      {
        cut->SetEnergyType(parseEnergyType(value()));
      }
      else if (a == "--length-weight")
      {
        cut->SetLengthWeight(parseNumber(a, value(), 0.0, 1e9));
      }
      else if (a == "--ruling-weight")
      {
        cut->SetRulingWeight(parseNumber(a, value(), 0.0, 1e9));
      }
      else
      {
        return false;
      }
      return true;
    });
  if (common.help)
  {
    std::cout << kUsage;
    return 0;
  }
  if (cut->GetLengthWeight() == 0.0 && cut->GetRulingWeight() == 0.0)
  {
    throw UsageError{ "--length-weight and --ruling-weight may not both be 0" };
  }
  const double seconds = runFilter(cut, common, "cut");
  const std::string seamsFile = common.output.empty() ? std::string() : seamsPath(common.output);
  if (!seamsFile.empty())
  {
    writeSurface(cut->GetOutput(1), seamsFile);
  }
  if (common.quiet)
  {
    return 0;
  }
  std::cout << cutSummary(cut, seconds,
                 common.output.empty() ? std::string() : common.output + " and " + seamsFile)
            << std::endl;
  return 0;
}

/// The summary line of a finished cut; @p written names the files written (may be empty).
std::string cutSummary(
  vtkDevelopabilitySeamCutFilter* cut, double seconds, const std::string& written)
{
  vtkPolyData* result = cut->GetOutput(0);
  vtkPolyData* seams = cut->GetOutput(1);
  // Every cut edge lies in exactly one seam polyline: a polyline of n points has n - 1 of them.
  vtkIdType cutEdges = 0;
  vtkIdType count = 0;
  const vtkIdType* ids = nullptr;
  vtkCellArray* lines = seams->GetLines();
  for (lines->InitTraversal(); lines->GetNextCell(count, ids);)
  {
    cutEdges += count > 0 ? count - 1 : 0;
  }
  std::ostringstream summary;
  summary.precision(6);
  summary << "cut: " << result->GetNumberOfPoints() << " vertices, " << result->GetNumberOfPolys()
          << " triangles, "
          << static_cast<long>(
               fieldValue(result, vtkDevelopabilityArrayNames::NumberOfPunctures, 0))
          << " punctures, "
          << static_cast<long>(fieldValue(result, vtkDevelopabilityArrayNames::NumberOfPieces, 0))
          << " pieces, seam length "
          << fieldValue(result, vtkDevelopabilityArrayNames::SeamLength, 0) << " (" << cutEdges
          << " cut edges)";
  summary.precision(3);
  summary << ", " << seconds << " s";
  if (!written.empty())
  {
    summary << ", wrote " << written;
  }
  return summary.str();
}

/// The layout file of a flatten written to @p output: OUT.layout.vtp for OUT.vtp, OUT.obj or
/// OUT.ply.
std::string layoutPath(const std::string& output)
{
  const std::string extension = lowerExtension(output);
  return output.substr(0, output.size() - extension.size()) + ".layout.vtp";
}

/// The cutting pattern's input from Flatten's outputs: layout = the texture coordinates, the
/// triangles, PatchId, and as original ids the mesh's vtkOriginalPointIds or, without them, one
/// id per distinct 3D position (so that a cut mesh that lost the array still gets seam labels).
/// With @p scoreLines also the 3D points and the point data RulingDirection, which the flow
/// computes and Seam Cut and Flatten pass on; its absence is a RunError naming it.
developability::CuttingPatternInput cuttingPatternInput(vtkPolyData* mesh, bool scoreLines)
{
  developability::CuttingPatternInput pattern;
  vtkDataArray* uv = mesh->GetPointData()->GetTCoords();
  vtkDataArray* patchId = mesh->GetCellData()->GetArray(vtkDevelopabilityArrayNames::PatchId);
  const vtkIdType nPoints = mesh->GetNumberOfPoints();
  if (!uv || uv->GetNumberOfComponents() != 2 || uv->GetNumberOfTuples() != nPoints || !patchId)
  {
    throw RunError{ "the flattened mesh lacks its texture coordinates or PatchId" };
  }
  pattern.layout.resize(static_cast<size_t>(nPoints));
  for (vtkIdType p = 0; p < nPoints; ++p)
  {
    pattern.layout[p] = { uv->GetComponent(p, 0), uv->GetComponent(p, 1) };
  }
  vtkCellArray* polys = mesh->GetPolys();
  vtkIdType count = 0;
  const vtkIdType* ids = nullptr;
  vtkIdType cell = 0;
  for (polys->InitTraversal(); polys->GetNextCell(count, ids); ++cell)
  {
    if (count == 3)
    {
      pattern.triangles.push_back({ ids[0], ids[1], ids[2] });
      pattern.patchId.push_back(static_cast<int>(patchId->GetComponent(cell, 0)));
    }
  }
  pattern.originalPointIds.resize(static_cast<size_t>(nPoints));
  vtkDataArray* original =
    mesh->GetPointData()->GetArray(vtkDevelopabilityArrayNames::vtkOriginalPointIds);
  if (original && original->GetNumberOfTuples() == nPoints)
  {
    for (vtkIdType p = 0; p < nPoints; ++p)
    {
      pattern.originalPointIds[p] = static_cast<long long>(original->GetComponent(p, 0));
    }
  }
  else
  {
    std::map<std::array<double, 3>, long long> idOfPosition;
    for (vtkIdType p = 0; p < nPoints; ++p)
    {
      std::array<double, 3> x;
      mesh->GetPoint(p, x.data());
      pattern.originalPointIds[p] = idOfPosition.emplace(x, p).first->second;
    }
  }
  if (scoreLines)
  {
    vtkDataArray* rulings =
      mesh->GetPointData()->GetArray(vtkDevelopabilityArrayNames::RulingDirection);
    if (!rulings || rulings->GetNumberOfComponents() != 3 ||
      rulings->GetNumberOfTuples() != nPoints)
    {
      throw RunError{ std::string("--score-lines needs the point data ") +
        vtkDevelopabilityArrayNames::RulingDirection +
        " (3 components), which INPUT lacks: flatten the output of `developability flow` (or of "
        "`cut` after it)" };
    }
    pattern.surfacePoints.resize(static_cast<size_t>(nPoints));
    pattern.rulingDirection.resize(static_cast<size_t>(nPoints));
    for (vtkIdType p = 0; p < nPoints; ++p)
    {
      mesh->GetPoint(p, pattern.surfacePoints[p].data());
      rulings->GetTuple(p, pattern.rulingDirection[p].data());
    }
  }
  return pattern;
}

/// Writes the SVG cutting pattern of @p input to @p svgFile; a file that cannot be written is a
/// RunError.
developability::CuttingPatternSummary writeCuttingPattern(
  const developability::CuttingPatternInput& input,
  const developability::CuttingPatternOptions& options, const std::string& svgFile)
{
  std::ofstream svg(svgFile);
  if (!svg)
  {
    throw RunError{ "cannot write '" + svgFile + "'" };
  }
  const developability::CuttingPatternSummary pattern =
    developability::writeCuttingPatternSvg(input, options, svg);
  svg.close();
  if (!svg)
  {
    throw RunError{ "cannot write '" + svgFile + "'" };
  }
  return pattern;
}

std::string flattenSummary(
  vtkDevelopabilityFlattenFilter* flatten, double seconds, const std::vector<std::string>& written);
std::string patternSummary(const developability::CuttingPatternSummary& pattern,
  const developability::CuttingPatternOptions& options);

int runFlatten(const std::vector<std::string>& arguments)
{
  vtkNew<vtkDevelopabilityFlattenFilter> flatten;
  std::string svgFile;
  std::string units;
  developability::CuttingPatternOptions patternOptions;
  bool tabWidthGiven = false;
  const CommonArguments common = parseArguments("flatten", arguments, flatten.Get(),
    [&](const std::string& a, const auto& value)
    {
      if (a == "--piece-margin")
      {
        flatten->SetPieceMargin(parseNumber(a, value(), 0.0, 10.0));
      }
      else if (a == "--resolve-overlaps")
      {
        flatten->ResolveOverlapsOn();
      }
      else if (a == "--no-resolve-overlaps")
      {
        flatten->ResolveOverlapsOff();
      }
      else if (a == "--glue-cracks")
      {
        flatten->GlueCracksOn();
      }
      else if (a == "--no-glue-cracks")
      {
        flatten->GlueCracksOff();
      }
      else if (a == "--crack-tolerance")
      {
        flatten->SetCrackTolerance(parseNumber(a, value(), 0.0, 1.0));
      }
      else if (a == "--boundary-mode")
      {
        const std::string name = value();
        const int mode = vtkDevelopabilityFlattenFilter::GetBoundaryModeFromName(name.c_str());
        if (mode < 0)
        {
          throw UsageError{ "unknown --boundary-mode '" + name +
            "' (available: BoundaryLengths, BoundaryAngles)" };
        }
        flatten->SetBoundaryMode(mode);
      }
      else if (a == "--svg")
      {
        svgFile = value();
      }
      else if (a == "--units")
      {
        units = value();
        if (!developability::isCuttingPatternUnit(units))
        {
          throw UsageError{ "unknown --units '" + units + "' (available: mm, cm, m, in, px)" };
        }
      }
      else if (a == "--glue-tabs")
      {
        patternOptions.glueTabs = true;
      }
      else if (a == "--tab-width")
      {
        const std::string text = value();
        char* end = nullptr;
        patternOptions.tabWidth = std::strtod(text.c_str(), &end);
        if (text.empty() || *end != '\0' || !(patternOptions.tabWidth > 0.0) ||
          !std::isfinite(patternOptions.tabWidth))
        {
          throw UsageError{ "--tab-width expects a positive width in input length units, got '" +
            text + "'" };
        }
        tabWidthGiven = true;
      }
      else if (a == "--score-lines")
      {
        patternOptions.scoreLines = true;
      }
      else if (a == "--merge-coincident-points" || a == "--no-merge-coincident-points")
      {
        throw UsageError{ "flatten never merges coincident points (the duplicated seam points "
                          "of a cut mesh are the cut): " +
          a + " does not apply" };
      }
      else
      {
        return false;
      }
      return true;
    });
  if (common.help)
  {
    std::cout << kUsage;
    return 0;
  }
  if (!units.empty() && svgFile.empty())
  {
    throw UsageError{ "--units sets the size of the cutting pattern: it needs --svg FILE" };
  }
  if (patternOptions.glueTabs && svgFile.empty())
  {
    throw UsageError{ "--glue-tabs draws on the cutting pattern: it needs --svg FILE" };
  }
  if (tabWidthGiven && !patternOptions.glueTabs)
  {
    throw UsageError{ "--tab-width sets the width of the glue tabs: it needs --glue-tabs" };
  }
  if (patternOptions.scoreLines && svgFile.empty())
  {
    throw UsageError{ "--score-lines draws on the cutting pattern: it needs --svg FILE" };
  }
  const double seconds = runFilter(flatten, common, "flatten");
  vtkPolyData* result = flatten->GetOutput(0);
  // The pattern's input before the layout is written: a missing RulingDirection stops here.
  developability::CuttingPatternInput patternInput;
  if (!svgFile.empty())
  {
    patternInput = cuttingPatternInput(result, patternOptions.scoreLines);
  }
  const std::string layoutFile = common.output.empty() ? std::string() : layoutPath(common.output);
  if (!layoutFile.empty())
  {
    writeSurface(flatten->GetOutput(1), layoutFile);
  }
  developability::CuttingPatternSummary pattern;
  if (!svgFile.empty())
  {
    if (!units.empty())
    {
      patternOptions.units = units;
    }
    pattern = writeCuttingPattern(patternInput, patternOptions, svgFile);
  }
  if (common.quiet)
  {
    return 0;
  }
  std::vector<std::string> written;
  if (!common.output.empty())
  {
    written = { common.output, layoutFile };
  }
  if (!svgFile.empty())
  {
    written.push_back(svgFile);
  }
  std::cout << flattenSummary(flatten, seconds, written) << std::endl;
  if (!svgFile.empty())
  {
    std::cout << patternSummary(pattern, patternOptions) << std::endl;
  }
  return 0;
}

/// The summary line of a finished flatten; @p written names the files written.
std::string flattenSummary(
  vtkDevelopabilityFlattenFilter* flatten, double seconds, const std::vector<std::string>& written)
{
  vtkPolyData* result = flatten->GetOutput(0);
  std::ostringstream summary;
  summary.precision(4);
  summary << "flatten: " << result->GetNumberOfPoints() << " vertices, "
          << result->GetNumberOfPolys() << " triangles, "
          << static_cast<long>(fieldValue(result, vtkDevelopabilityArrayNames::NumberOfPieces, 0))
          << " pieces, flipped "
          << static_cast<long>(fieldValue(result, vtkDevelopabilityArrayNames::FlippedTriangles, 0))
          << ", mean |log σ| "
          << fieldValue(result, vtkDevelopabilityArrayNames::MeanAbsLogConformalFactor, 0)
          << ", max |log σ| "
          << fieldValue(result, vtkDevelopabilityArrayNames::MaxAbsLogConformalFactor, 0)
          << ", max QC "
          << fieldValue(result, vtkDevelopabilityArrayNames::MaxQuasiConformalDistortion, 0) << ", "
          << static_cast<long>(fieldValue(result, vtkDevelopabilityArrayNames::OverlapSplits, 0))
          << " overlap splits, "
          << static_cast<long>(fieldValue(result, vtkDevelopabilityArrayNames::GluedCrackEdges, 0))
          << " crack edges glued, "
          << static_cast<long>(
               fieldValue(result, vtkDevelopabilityArrayNames::OverlappingPieces, 0))
          << " overlapping";
  summary.precision(3);
  summary << ", " << seconds << " s";
  for (size_t k = 0; k < written.size(); ++k)
  {
    summary << (k == 0 ? ", wrote " : k + 1 == written.size() ? " and " : ", ") << written[k];
  }
  return summary.str();
}

/// The summary line of a written cutting pattern.
std::string patternSummary(const developability::CuttingPatternSummary& pattern,
  const developability::CuttingPatternOptions& options)
{
  std::ostringstream summary;
  summary << "cutting pattern: " << pattern.outlines << " outlines, " << pattern.seamLabelPairs
          << " seam label pairs";
  if (options.glueTabs)
  {
    summary << ", " << pattern.glueTabs << " glue tabs (" << pattern.glueTabsHalved
            << " at half width, " << pattern.glueTabsDropped << " left out)";
  }
  if (options.scoreLines)
  {
    summary << ", " << pattern.scoreLines << " score lines";
  }
  return summary.str();
}

/// The metrics of @p design (against @p reference, may be null), errors as RunError naming
/// @p name.
developability::DesignMetrics measureDesign(
  vtkPolyData* design, vtkPolyData* reference, const std::string& name)
{
  try
  {
    return developability::computeDesignMetrics(design, reference);
  }
  catch (const std::exception& error)
  {
    throw RunError{ "cannot measure '" + name + "': " + error.what() };
  }
}

/// Writes @p text to @p path; a file that cannot be written is a RunError.
void writeTextFile(const std::string& path, const std::string& text)
{
  std::ofstream file(path);
  file << text;
  file.close();
  if (!file)
  {
    throw RunError{ "cannot write '" + path + "'" };
  }
}

int runMetrics(const std::vector<std::string>& arguments)
{
  std::vector<std::string> meshes;
  std::string jsonFile;
  bool quiet = false;
  for (size_t k = 0; k < arguments.size(); ++k)
  {
    const std::string& a = arguments[k];
    if (a == "-h" || a == "--help")
    {
      std::cout << kUsage;
      return 0;
    }
    else if (a == "--metrics-json")
    {
      if (k + 1 >= arguments.size())
      {
        throw UsageError{ a + " needs a value" };
      }
      jsonFile = arguments[++k];
    }
    else if (a == "-q" || a == "--quiet")
    {
      quiet = true;
    }
    else if (!a.empty() && a[0] == '-')
    {
      throw UsageError{ "unknown option '" + a + "' for metrics" };
    }
    else if (meshes.size() < 2)
    {
      meshes.push_back(a);
    }
    else
    {
      throw UsageError{ "unexpected argument '" + a + "' (INPUT and at most one REFERENCE)" };
    }
  }
  if (meshes.empty())
  {
    throw UsageError{ "metrics needs an INPUT mesh" };
  }
  vtkSmartPointer<vtkPolyData> design = readSurface(meshes[0]);
  vtkSmartPointer<vtkPolyData> reference = meshes.size() > 1 ? readSurface(meshes[1]) : nullptr;
  const std::vector<developability::MetricEntry> entries =
    developability::listDesignMetrics(measureDesign(design, reference, meshes[0]));
  if (!jsonFile.empty())
  {
    std::ostringstream json;
    json << "{\n  \"input\": " << developability::jsonString(meshes[0]) << ",\n";
    if (reference)
    {
      json << "  \"reference\": " << developability::jsonString(meshes[1]) << ",\n";
    }
    developability::writeJsonMembers(entries, "  ", json);
    json << "}\n";
    writeTextFile(jsonFile, json.str());
  }
  if (!quiet)
  {
    developability::printMetricsTable(
      "metrics of " + meshes[0] + (reference ? " against " + meshes[1] : std::string()) + ":",
      entries, std::cout);
  }
  return 0;
}

/// A JSON member of a pipeline stage.
developability::MetricEntry stageValue(const char* key, double value, bool isCount = false)
{
  developability::MetricEntry entry;
  entry.key = key;
  entry.value = value;
  entry.isCount = isCount;
  return entry;
}

int runPipeline(const std::vector<std::string>& arguments)
{
  using Clock = std::chrono::steady_clock;
  using developability::MetricEntry;
  const auto start = Clock::now();
  vtkNew<vtkDevelopabilityFlowFilter> flow;
  std::string outputDir;
  const CommonArguments common = parseArguments("pipeline", arguments, flow.Get(),
    [&](const std::string& a, const auto& value)
    {
      if (a == "--output-dir")
      {
        outputDir = value();
        return true;
      }
      return parseFlowOption(flow.Get(), a, value);
    });
  if (common.help)
  {
    std::cout << kUsage;
    return 0;
  }
  if (!common.output.empty())
  {
    throw UsageError{ "pipeline writes its results into --output-dir DIR: -o does not apply" };
  }
  if (outputDir.empty())
  {
    throw UsageError{ "pipeline needs --output-dir DIR" };
  }
  std::error_code error;
  std::filesystem::create_directories(outputDir, error);
  if (error || !std::filesystem::is_directory(outputDir))
  {
    throw RunError{ "cannot create the output directory '" + outputDir + "'" +
      (error ? ": " + error.message() : std::string()) };
  }
  auto inDir = [&outputDir](const char* name)
  { return (std::filesystem::path(outputDir) / name).string(); };
  const std::string flowFile = inDir("flow.vtp");
  const std::string cutFile = inDir("cut.vtp");
  const std::string seamsFile = inDir("seams.vtp");
  const std::string flatFile = inDir("flat.vtp");
  const std::string layoutFile = inDir("layout.vtp");
  const std::string svgFile = inDir("pattern.svg");
  const std::string jsonFile = inDir("metrics.json");
  auto print = [&common](const std::string& line)
  {
    if (!common.quiet)
    {
      std::cout << line << std::endl;
    }
  };

  // Flow.
  vtkSmartPointer<vtkPolyData> surface = readSurface(common.input);
  const double flowSeconds = updateFilter(flow, surface, "flow", common.quiet);
  vtkPolyData* flowed = flow->GetOutput();
  if (flowed->GetNumberOfPolys() == 0)
  {
    throw RunError{ "'" + common.input + "' has no surface triangles" };
  }
  writeSurface(flowed, flowFile);
  print(flowSummary(flow, flowSeconds, flowFile));

  // Seam Cut of the flowed mesh (its DevelopabilityEnergy), with the flow's merge setting.
  vtkNew<vtkDevelopabilitySeamCutFilter> cut;
  cut->SetMergeCoincidentPoints(flow->GetMergeCoincidentPoints());
  const double cutSeconds = updateFilter(cut, flowed, "cut", common.quiet);
  writeSurface(cut->GetOutput(0), cutFile);
  writeSurface(cut->GetOutput(1), seamsFile);
  print(cutSummary(cut, cutSeconds, cutFile + " and " + seamsFile));

  // Flatten and the cutting pattern with glue tabs and score lines.
  vtkNew<vtkDevelopabilityFlattenFilter> flatten;
  const double flattenSeconds = updateFilter(flatten, cut->GetOutput(0), "flatten", common.quiet);
  vtkPolyData* flat = flatten->GetOutput(0);
  writeSurface(flat, flatFile);
  writeSurface(flatten->GetOutput(1), layoutFile);
  print(flattenSummary(flatten, flattenSeconds, { flatFile, layoutFile }));
  const auto patternStart = Clock::now();
  developability::CuttingPatternOptions patternOptions;
  patternOptions.glueTabs = true;
  patternOptions.scoreLines = true;
  const developability::CuttingPatternSummary pattern =
    writeCuttingPattern(cuttingPatternInput(flat, true), patternOptions, svgFile);
  const double patternSeconds = std::chrono::duration<double>(Clock::now() - patternStart).count();
  print(patternSummary(pattern, patternOptions) + ", wrote " + svgFile);

  // Metrics of the result against INPUT.
  const auto metricsStart = Clock::now();
  const std::vector<MetricEntry> entries =
    developability::listDesignMetrics(measureDesign(flat, surface, flatFile));
  const double metricsSeconds = std::chrono::duration<double>(Clock::now() - metricsStart).count();

  namespace names = vtkDevelopabilityArrayNames;
  vtkPolyData* cutMesh = cut->GetOutput(0);
  const std::vector<std::pair<const char*, std::vector<MetricEntry>>> stages = {
    { "flow",
      { stageValue("seconds", flowSeconds),
        stageValue("vertices", static_cast<double>(flowed->GetNumberOfPoints()), true),
        stageValue("triangles", static_cast<double>(flowed->GetNumberOfPolys()), true),
        stageValue("iterations", fieldValue(flowed, names::Iterations, 0), true),
        stageValue("initial_energy", fieldValue(flowed, names::EnergyHistory, 0)),
        stageValue("final_energy", fieldValue(flowed, names::TotalEnergy, 0)) } },
    { "cut",
      { stageValue("seconds", cutSeconds),
        stageValue("punctures", fieldValue(cutMesh, names::NumberOfPunctures, 0), true),
        stageValue("pieces", fieldValue(cutMesh, names::NumberOfPieces, 0), true),
        stageValue("seam_length", fieldValue(cutMesh, names::SeamLength, 0)) } },
    { "flatten",
      { stageValue("seconds", flattenSeconds),
        stageValue("pieces", fieldValue(flat, names::NumberOfPieces, 0), true),
        stageValue("overlap_splits", fieldValue(flat, names::OverlapSplits, 0), true),
        stageValue("glued_crack_edges", fieldValue(flat, names::GluedCrackEdges, 0), true) } },
    { "pattern",
      { stageValue("seconds", patternSeconds),
        stageValue("outlines", static_cast<double>(pattern.outlines), true),
        stageValue("seam_label_pairs", static_cast<double>(pattern.seamLabelPairs), true),
        stageValue("glue_tabs", static_cast<double>(pattern.glueTabs), true),
        stageValue("score_lines", static_cast<double>(pattern.scoreLines), true) } },
    { "metrics", { stageValue("seconds", metricsSeconds) } },
  };
  std::ostringstream json;
  json << "{\n  \"input\": " << developability::jsonString(common.input) << ",\n"
       << "  \"output_dir\": " << developability::jsonString(outputDir) << ",\n"
       << "  \"energy\": "
       << developability::jsonString(
            vtkDevelopabilityFlowFilter::GetEnergyTypeName(flow->GetEnergyType()))
       << ",\n";
  developability::writeJsonMembers(entries, "  ", json, true);
  json << "  \"stages\": {\n";
  for (size_t k = 0; k < stages.size(); ++k)
  {
    json << "    \"" << stages[k].first << "\": {\n";
    developability::writeJsonMembers(stages[k].second, "      ", json);
    json << "    }" << (k + 1 < stages.size() ? "," : "") << "\n";
  }
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  json << "  },\n  \"seconds\": " << developability::jsonNumber(seconds) << "\n}\n";
  writeTextFile(jsonFile, json.str());
  if (!common.quiet)
  {
    std::ostringstream total;
    total.precision(3);
    total << "pipeline: " << seconds << " s in total, wrote " << jsonFile;
    print(total.str());
    developability::printMetricsTable(
      "metrics of " + flatFile + " against " + common.input + ":", entries, std::cout);
  }
  return 0;
}

} // namespace

int main(int argc, char* argv[])
{
  std::vector<std::string> arguments(argv + 1, argv + argc);
  try
  {
    if (arguments.empty() || arguments[0] == "-h" || arguments[0] == "--help" ||
      arguments[0] == "help")
    {
      std::cout << kUsage;
      return arguments.empty() ? 2 : 0;
    }
    const std::string command = arguments[0];
    arguments.erase(arguments.begin());
    if (command == "flow")
    {
      return runFlow(arguments);
    }
    if (command == "subdivide")
    {
      return runSubdivide(arguments);
    }
    if (command == "cut")
    {
      return runCut(arguments);
    }
    if (command == "flatten")
    {
      return runFlatten(arguments);
    }
    if (command == "pipeline")
    {
      return runPipeline(arguments);
    }
    if (command == "metrics")
    {
      return runMetrics(arguments);
    }
    throw UsageError{ "unknown command '" + command +
      "' (available: flow, subdivide, cut, flatten, pipeline, metrics)" };
  }
  catch (const UsageError& error)
  {
    std::cerr << "developability: " << error.message << "\n(see developability --help)\n";
    return 2;
  }
  catch (const RunError& error)
  {
    std::cerr << "developability: error: " << error.message << "\n";
    return 1;
  }
  catch (const std::exception& error)
  {
    std::cerr << "developability: error: " << error.what() << "\n";
    return 1;
  }
}
