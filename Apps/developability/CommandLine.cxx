// What the commands of `developability` share: the help text, the check of the outputs against
// the inputs, parsing option values, running a filter with a progress bar. Reading and writing
// the files: MeshFiles.cxx.

#include "CommandLine.h"

#include "developability/io/OutputFile.h"

#include "vtkAlgorithm.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPolyDataAlgorithm.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <utility>

namespace developability::cli
{

namespace
{

/// The fixed parts of the help text; the options of the filters' parameters come from the
/// parameter table (parameterHelp()).
const char* const kUsageLine = R"(usage: developability <command> INPUT [options]

Commands:
)";
/// One line per command: its name, what it does.
const std::pair<const char*, const char*> kCommands[] = {
  { "flow", "evolve the mesh toward a piecewise developable surface (Developability Flow)" },
  { "subdivide", "regular 4-1 midpoint subdivision, no smoothing (Developability Subdivide)" },
  { "cut", "cut the mesh open along its seams into disk-like pieces (Developability Seam Cut)" },
  { "flatten", "flatten disk-like pieces into a true-scale layout (Developability Flatten)" },
  { "pipeline",
    "flow -> cut -> flatten in one go, every result and metrics.json into a directory" },
  { "metrics", "the quality metrics of a design, optionally against a reference surface" },
};
const char* const kInput = R"(
INPUT: a surface mesh (.obj .ply .stl .vtp .vtk). Coincident points split by the reader (e.g. at
OBJ texture seams) are merged unless --no-merge-coincident-points is given (flow, subdivide,
cut); flatten never merges them.

)";
const char* const kCommonOptions = R"(Options of every command:
  -o, --output FILE               write the result (.vtp .obj .ply); without it only the summary
                                  is printed (not pipeline, metrics)
  --merge-coincident-points       merge points with identical coordinates (default; not flatten,
                                  metrics)
  --no-merge-coincident-points    keep coincident points apart (not flatten, metrics)
  -q, --quiet                     no progress bar, no summary
  -h, --help                      show this help (developability CMD --help: CMD's part only)

)";
const char* const kCutNote =
  R"(  With -o OUT.vtp (or .obj, .ply) the cut mesh goes to OUT.vtp and the seam polylines to
  OUT.seams.vtp (always .vtp).

)";
const char* const kFlattenIntro =
  R"(  INPUT is a mesh whose connected components are topological disks, typically the output of
  `cut` (.vtp keeps its vtkOriginalPointIds). Coincident points are never merged: the duplicated
  points along the seams are the cut (an .stl stores every triangle apart and flattens triangle
  by triangle). A piece that is not a disk is an error naming the piece.
)";
const char* const kFlattenPattern =
  R"(  --svg FILE                      also write the cutting pattern as SVG: one outline per piece,
                                  a label P<k> per piece, the same label a<n> on both sides of
                                  every seam (sides found by vtkOriginalPointIds, or by equal 3D
                                  positions when INPUT lacks that array)
  --dxf FILE                      also write it as ASCII DXF (R2000) for laser cutters and CNC
                                  software: layers CUT (closed outlines), SCORE, TAB, LABEL
  --units U                       the drawing's length unit: mm (default), cm, m, in or px
  --scale S                       drawing units per input length unit (1: true scale); without
                                  it the pattern is scaled to --size
  --size L                        the longest side of the pattern's pieces, in --units (default
                                  300 mm, whatever the units)
  --glue-tabs                     add a glue tab (class glue-tab, layer TAB) along one side of
                                  every seam: the side of the piece with the smaller number,
                                  outside the piece, a trapezoid with about 45 degree ends; a tab
                                  that would cover a piece or another tab is halved, then left out
  --tab-width W                   width of the glue tabs in input length units (default 2 % of
                                  the largest piece's extent; needs --glue-tabs)
  --score-lines                   add score lines (class score-line, layer SCORE) along the
                                  rulings of the bent parts (the lines of Developability Rulings
                                  mapped into the layout), to bend the sheet along; needs the
                                  point data RulingDirection of `flow` in INPUT (kept by `cut`)
  --no-labels                     leave out the piece and seam labels
  The pattern options need --svg or --dxf.
  With -o OUT.vtp (or .obj, .ply) the 3D mesh with its texture coordinates goes to OUT.vtp and
  the flat layout (z = 0) to OUT.layout.vtp (always .vtp).

)";
const char* const kPipelineOptions =
  R"(Options of `pipeline` (developability pipeline INPUT --output-dir DIR [options]):
  Runs flow -> cut -> flatten with the filters' defaults, printing each stage's summary as it
  finishes and the metrics table (see `metrics`) at the end, and writes into DIR (created when
  missing): flow.vtp, cut.vtp, seams.vtp, flat.vtp, layout.vtp, the cutting pattern as
  pattern.svg and pattern.dxf (with glue tabs and score lines, as flatten --glue-tabs
  --score-lines; --units, --scale and --size as for flatten), the ruling lines of the result
  rulings.vtp (Developability Rulings with its defaults) and metrics.json.
  --output-dir DIR                the directory of the results (required; -o does not apply)
  The options of `flow` above (--energy-type, --optimizer, --maximum-iterations,
  --gradient-tolerance, --subdivision-levels, --remesh, --no-remesh, --small-angle-threshold,
  --fidelity-weight, --fixed-points-array, --step-size) and --[no-]merge-coincident-points
  apply to the flow (and the merge flags to the cut); the options of `cut` but --energy-type
  (--cut-mode, --energy-threshold, --angle-defect-threshold, --length-weight, --ruling-weight)
  apply to the cut, which uses the flow's energy; -q prints nothing.
  metrics.json is one JSON object: "input", "output_dir", "energy" (the flow's EnergyType), the
  metrics of flat.vtp against INPUT (the keys of `metrics` below), "stages" with one object per
  stage, each with its wall time "seconds" — "flow" (also "vertices", "triangles",
  "iterations", "initial_energy", "final_energy" of the flow's energy), "cut" ("punctures",
  "pieces", "seam_length"), "flatten" ("pieces", "overlap_splits", "glued_crack_edges"),
  "pattern" ("outlines", "seam_label_pairs", "glue_tabs", "score_lines"), "metrics" — and
  "seconds", the wall time of the whole pipeline (reading and writing included).

)";
const char* const kMetricsOptions =
  R"(Options of `metrics` (developability metrics INPUT [REFERENCE] [options]):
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
  mean_distance_pct               mean of these distances over INPUT's unique points (seam
                                  copies merged), % of that diagonal
  max_distance_sym_pct            symmetric (Hausdorff) distance at the points: the larger of
                                  max_distance_pct and the largest distance of REFERENCE's points
                                  to INPUT's surface, % of that diagonal
  reference_diagonal              REFERENCE's bounding-box diagonal (length units)
  When INPUT is cut (cell data PatchId and field data NumberOfPieces) or has seams:
  pieces                          NumberOfPieces (after `flatten`: its pieces, overlap splits
                                  included)
  seam_edges                      cut edges: edges of the merged mesh whose two sides are boundary
                                  edges of INPUT
  seam_length                     their total length (length units)
  folds_inside_pieces             edges inside a piece (not cut) whose two triangles face nearly
                                  opposite ways (unit normals N·N < −0.9): folds no sheet can make
  tiny_pieces                     pieces with less than 1 % of the largest piece's area
  When INPUT carries Flatten's field data (each when present):
  mean_abs_log_conformal_factor   MeanAbsLogConformalFactor: mean |log σ| of the flattening
  max_abs_log_conformal_factor    MaxAbsLogConformalFactor: max |log σ|
  max_quasi_conformal_distortion  MaxQuasiConformalDistortion (1 = conformal)
  flipped_triangles               FlippedTriangles
  overlapping_pieces              OverlappingPieces: pieces whose layout overlaps itself

)";
const char* const kOutputArrays =
  R"(The flow output carries point data DevelopabilityEnergy, GaussianCurvature, RulingDirection and
field data TotalEnergy, EnergyHistory, Iterations (.vtp keeps them all). The cut mesh carries
point data vtkOriginalPointIds, cell data PatchId and field data NumberOfPieces, SeamLength,
NumberOfPunctures, PieceCurvature (per piece, Σ|Ω| of the points inside it); the
seams carry cell data Length. The flattened mesh and the layout carry the texture coordinates
"Texture Coordinates" (true scale), point data LogConformalFactor, cell data
QuasiConformalDistortion, AreaDistortion, PatchId and field data MeanAbsLogConformalFactor,
MaxAbsLogConformalFactor, MaxQuasiConformalDistortion, FlippedTriangles, NumberOfPieces,
OverlappingPieces, OverlapSplits.
OMP_NUM_THREADS sets the number of threads; results do not depend on it.

)";
const char* const kExitStatus =
  R"(Exit status: 0 on success, 1 when reading, validating, computing or writing fails, 2 on usage
errors.
)";

} // namespace

std::string parameterHelp(const char* algorithm)
{
  constexpr size_t indent = 34;
  constexpr size_t width = 100;
  std::string text;
  for (const developability::Parameter& p : developability::parameterTable())
  {
    if (p.algorithm != algorithm || !p.commandLine)
    {
      continue;
    }
    using Type = developability::ParameterType;
    std::string option = "  " + p.option();
    if (p.type == Type::Boolean)
    {
      option += ", --no-" + p.option().substr(2);
    }
    else if (!p.valueName.empty())
    {
      option += " " + p.valueName;
    }
    // The summary, then its default and range; "default X" never breaks across lines (\x01).
    std::string description = p.summary;
    if (!description.empty() && description.back() == '.')
    {
      description.pop_back();
    }
    switch (p.type)
    {
      case Type::Boolean:
        description += "; default\x01" + p.defaultText() + ".";
        break;
      case Type::Enumeration:
      {
        std::string entries;
        for (size_t k = 0; k < p.entries.size(); ++k)
        {
          entries += (k ? ", " : "") + p.entries[k] +
            (static_cast<double>(k) == p.defaultValue ? "\x01(default)" : "");
        }
        description += ". " + p.valueName + ": " + entries + ".";
        break;
      }
      case Type::Text:
        description += "; default: none.";
        break;
      default:
      {
        std::ostringstream range;
        range << p.minimum << " to " << p.maximum;
        description += "; default\x01" + p.defaultText() + ", range " + range.str() +
          (p.unit.empty() ? "" : " (" + p.unit + ")") + ".";
      }
    }
    // The option in the first column, the description wrapped beside it.
    std::string line = option;
    if (line.size() + 1 > indent)
    {
      text += line + "\n";
      line.clear();
    }
    line.resize(indent, ' ');
    std::istringstream words(description);
    std::string word;
    bool first = true;
    while (words >> word)
    {
      if (!first && line.size() + 1 + word.size() > width)
      {
        text += line + "\n";
        line = std::string(indent, ' ');
        first = true;
      }
      line += (first ? "" : " ") + word;
      first = false;
    }
    text += line + "\n";
  }
  std::replace(text.begin(), text.end(), '\x01', ' ');
  return text;
}

const developability::Parameter& parameterOf(const char* algorithm, const char* name)
{
  return developability::findParameter(algorithm, name);
}

int parseIntegerParameter(const developability::Parameter& parameter, const std::string& text)
{
  return parseInteger(parameter.option(), text, static_cast<long>(parameter.minimum),
    static_cast<long>(parameter.maximum));
}

double parseNumberParameter(const developability::Parameter& parameter, const std::string& text)
{
  return parseNumber(parameter.option(), text, parameter.minimum, parameter.maximum);
}

int parseEnumerationParameter(const developability::Parameter& parameter, const std::string& text)
{
  std::string available;
  for (size_t k = 0; k < parameter.entries.size(); ++k)
  {
    if (parameter.entries[k] == text)
    {
      return static_cast<int>(k);
    }
    available += (k ? ", " : "") + parameter.entries[k];
  }
  throw UsageError{ "unknown " + parameter.option() + " '" + text + "' (available: " + available +
    ")" };
}

std::string usageText(const std::string& command)
{
  // Each command's part: its options, what it writes.
  auto part = [](const std::string& name)
  {
    std::string text;
    if (name == "flow")
    {
      text += "Options of `flow` (defaults equal those of the Developability Flow filter):\n";
      text += parameterHelp("DevelopabilityFlow");
      text += "\n";
    }
    else if (name == "subdivide")
    {
      text += "Options of `subdivide`:\n";
      text += parameterHelp("DevelopabilitySubdivide");
      text += "\n";
    }
    else if (name == "cut")
    {
      text += "Options of `cut` (defaults equal those of the Developability Seam Cut filter):\n";
      text += parameterHelp("DevelopabilitySeamCut");
      text += kCutNote;
    }
    else if (name == "flatten")
    {
      text += "Options of `flatten` (defaults equal those of the Developability Flatten filter):\n";
      text += kFlattenIntro;
      text += parameterHelp("DevelopabilityFlatten");
      text += kFlattenPattern;
    }
    else if (name == "pipeline")
    {
      text += kPipelineOptions;
    }
    else if (name == "metrics")
    {
      text += kMetricsOptions;
    }
    return text;
  };
  std::string text;
  if (command.empty())
  {
    text += kUsageLine;
    for (const auto& [name, summary] : kCommands)
    {
      std::string line = "  " + std::string(name);
      line.resize(14, ' ');
      text += line + summary + "\n";
    }
    text += kInput;
    text += kCommonOptions;
    for (const auto& entry : kCommands)
    {
      text += part(entry.first);
    }
  }
  else
  {
    const char* summary = "";
    for (const auto& [name, what] : kCommands)
    {
      summary = command == name ? what : summary;
    }
    text += "usage: developability " + command +
      (command == "pipeline"     ? " INPUT --output-dir DIR [options]"
          : command == "metrics" ? " INPUT [REFERENCE] [options]"
                                 : " INPUT [options]") +
      "\n\n  " + summary + "\n" + kInput;
    if (command != "metrics")
    {
      text += kCommonOptions;
    }
    text += part(command);
  }
  if (command != "metrics")
  {
    text += kOutputArrays;
  }
  text += kExitStatus;
  if (!command.empty())
  {
    text += "\n(developability --help shows every command)\n";
  }
  return text;
}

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

void checkOutputFiles(const std::vector<NamedFile>& inputs, const std::vector<NamedFile>& outputs)
{
  auto describe = [](const NamedFile& file)
  { return file.role + " '" + file.path + "'"; };
  for (size_t k = 0; k < outputs.size(); ++k)
  {
    const NamedFile& output = outputs[k];
    if (output.path.empty())
    {
      continue;
    }
    for (const NamedFile& input : inputs)
    {
      if (!input.path.empty() && developability::sameFile(output.path, input.path))
      {
        throw UsageError{ describe(output) + " is " + describe(input) +
          ": an output never overwrites an input (choose another name)" };
      }
    }
    for (size_t j = 0; j < k; ++j)
    {
      if (!outputs[j].path.empty() && developability::sameFile(output.path, outputs[j].path))
      {
        throw UsageError{ describe(output) + " and " + describe(outputs[j]) +
          " are the same file: one would overwrite the other (choose another name)" };
      }
    }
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

double fieldValue(vtkPolyData* data, const char* name, vtkIdType tuple)
{
  vtkDataArray* array = vtkDataArray::SafeDownCast(data->GetFieldData()->GetAbstractArray(name));
  return array && tuple < array->GetNumberOfTuples() ? array->GetComponent(tuple, 0) : 0.0;
}

/// Runs @p filter on @p input with a progress bar (unless @p quiet), reports its warnings and
/// turns its errors into RunError. Returns the wall time in seconds.
double updateFilter(vtkPolyDataAlgorithm* filter, vtkPolyData* input, const char* label, bool quiet)
{
  filter->SetInputData(input);
  MessageCollector messages;
  messages.observe(filter, true);
  // The executive's own report of a failed request ("returned failure for request", with a dump
  // of the request) repeats the filter's error: collected, and shown only if it is the only one.
  MessageCollector pipelineMessages;
  pipelineMessages.observe(filter->GetExecutive(), false);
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
  if (!pipelineMessages.errors().empty())
  {
    throw RunError{ pipelineMessages.errors().front() };
  }
  return seconds;
}

/// Reads the input, runs @p filter on it (updateFilter()) and writes the output. Returns the wall
/// time of the filter in seconds.
double runFilter(vtkPolyDataAlgorithm* filter, const CommonArguments& common, const char* label,
  const std::vector<NamedFile>& otherOutputs)
{
  std::vector<NamedFile> outputs{ { "the output (-o)", common.output } };
  outputs.insert(outputs.end(), otherOutputs.begin(), otherOutputs.end());
  checkOutputFiles({ { "INPUT", common.input } }, outputs);
  vtkSmartPointer<vtkPolyData> surface = readSurface(common.input);
  const double seconds = updateFilter(filter, surface, label, common.quiet);
  if (!common.output.empty())
  {
    writeSurface(filter->GetOutput(), common.output);
  }
  return seconds;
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

} // namespace developability::cli
