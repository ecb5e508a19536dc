#pragma once
/// @file CommandLine.h
/// What the commands of the `developability` program share: errors, reading and writing meshes,
/// option parsing, running a filter with a progress bar, and the summary lines that more than one
/// command prints. One source file per command (FlowCommand.cxx, …) holds its run function.

#include "vtkDevelopabilityDesignMetrics.h"

#include "developability/Parameters.h"
#include "developability/pattern/CuttingPattern.h"

#include "vtkDevelopabilityFlattenFilter.h"
#include "vtkDevelopabilityFlowFilter.h"
#include "vtkDevelopabilityRulingsFilter.h"
#include "vtkDevelopabilitySeamCutFilter.h"

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

class vtkPolyDataAlgorithm;

namespace developability::cli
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

/// The text of `developability --help` (every command) or, for @p command ("flow", …), of
/// `developability COMMAND --help` (its usage, the shared options and its own); the options of
/// the filters' parameters, their defaults and ranges come from the parameter table
/// (developability/Parameters.h).
std::string usageText(const std::string& command = "");

/// The help lines of the command-line options of @p algorithm's parameters ("DevelopabilityFlow",
/// …): one entry per parameter with its option, value name, description, default and range.
std::string parameterHelp(const char* algorithm);

/// The parameter @p name of the filter @p algorithm (see developability::findParameter).
const developability::Parameter& parameterOf(const char* algorithm, const char* name);

/// The integer value @p text of the Integer parameter @p parameter, in its range; otherwise a
/// UsageError naming its option and range.
int parseIntegerParameter(const developability::Parameter& parameter, const std::string& text);
/// The number @p text of the Real parameter @p parameter, in its range; otherwise a UsageError.
double parseNumberParameter(const developability::Parameter& parameter, const std::string& text);
/// The value of the Enumeration parameter @p parameter named by @p text (one of its entries);
/// otherwise a UsageError listing them.
int parseEnumerationParameter(const developability::Parameter& parameter, const std::string& text);

/// The extension of @p path in lower case, with its dot ("" when there is none).
std::string lowerExtension(const std::string& path);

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
  static void onProgress(vtkObject* caller, unsigned long, void* clientData, void* callData)
  {
    auto* self = static_cast<ProgressBar*>(clientData);
    const double fraction = *static_cast<double*>(callData);
    const int percent = static_cast<int>(100.0 * fraction);
    // The filter's stage, from its progress text "<label>: <stage>" (the flow's levels).
    std::string stage;
    auto* algorithm = vtkAlgorithm::SafeDownCast(caller);
    const char* text = algorithm ? algorithm->GetProgressText() : nullptr;
    if (text && std::strstr(text, ": "))
    {
      stage = std::strstr(text, ": ") + 2;
    }
    if (percent == self->lastPercent_ && stage == self->lastStage_)
    {
      return;
    }
    self->lastPercent_ = percent;
    self->lastStage_ = stage;
    const int width = 40;
    const int filled = width * percent / 100;
    std::string line = self->label_ + " [" + std::string(filled, '#') +
      std::string(width - filled, ' ') + "] " + std::to_string(percent) + "%" +
      (stage.empty() ? "" : ", " + stage);
    // Blank out what a longer earlier line left.
    const size_t shown = line.size();
    line.resize(std::max(shown, self->drawnLength_), ' ');
    self->drawnLength_ = shown;
    std::fprintf(stderr, "\r%s", line.c_str());
    std::fflush(stderr);
    self->drawn_ = true;
  }
  std::string label_;
  bool enabled_;
  bool drawn_ = false;
  int lastPercent_ = -1;
  std::string lastStage_;
  size_t drawnLength_ = 0;
};

/// Reads the surface of @p path (.obj .ply .stl .vtp .vtk); failures are RunErrors.
vtkSmartPointer<vtkPolyData> readSurface(const std::string& path);

/// Writes @p surface to @p path by its extension (.vtp .obj .ply); failures are RunErrors.
void writeSurface(vtkPolyData* surface, const std::string& path);

/// A file a command reads or writes, and what it is to the user ("INPUT", "the seams file", ...).
struct NamedFile
{
  std::string role;
  std::string path;
};

/// Refuses (UsageError) an output of @p outputs that is one of @p inputs or another output (the
/// same file, whatever the spelling of its path or the links to it), naming both; entries with
/// an empty path are ignored. Called before any computing, so that nothing is lost.
void checkOutputFiles(const std::vector<NamedFile>& inputs, const std::vector<NamedFile>& outputs);

/// The integer @p text of @p option, in [@p lo, @p hi]; otherwise a UsageError.
int parseInteger(const std::string& option, const std::string& text, long lo, long hi);

/// The number @p text of @p option, in [@p lo, @p hi]; otherwise a UsageError.
double parseNumber(const std::string& option, const std::string& text, double lo, double hi);

/// Component 0 of tuple @p tuple of the field-data array @p name of @p data (0 when absent).
double fieldValue(vtkPolyData* data, const char* name, vtkIdType tuple);

/// Sets MergeCoincidentPoints of @p filter (flow, subdivide, cut). Returns true.
template <class Filter>
bool setMergeCoincidentPoints(Filter* filter, bool merge)
{
  filter->SetMergeCoincidentPoints(merge);
  return true;
}

/// Flatten has no MergeCoincidentPoints: it never merges. Returns false, so that the
/// option goes to the command's own handler.
inline bool setMergeCoincidentPoints(vtkDevelopabilityFlattenFilter*, bool)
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
double updateFilter(
  vtkPolyDataAlgorithm* filter, vtkPolyData* input, const char* label, bool quiet);

/// Checks the outputs (-o and @p otherOutputs, the files the command writes beside it) against
/// INPUT and each other (checkOutputFiles()), reads the input, runs @p filter on it
/// (updateFilter()) and writes the output. Returns the wall time of the filter in seconds.
double runFilter(vtkPolyDataAlgorithm* filter, const CommonArguments& common, const char* label,
  const std::vector<NamedFile>& otherOutputs = {});

/// Writes @p text to @p path; a file that cannot be written is a RunError.
void writeTextFile(const std::string& path, const std::string& text);

/// Applies the Seam Cut option @p a (value() fetches its value) to @p cut, except --energy-type
/// (the cut's energy is the flow's in a pipeline); false for an option that is not one of these.
template <class Value>
bool parseCutOption(vtkDevelopabilitySeamCutFilter* cut, const std::string& a, const Value& value)
{
  auto parameter = [](const char* name) -> const developability::Parameter&
  { return parameterOf("DevelopabilitySeamCut", name); };
  auto is = [&a, &parameter](const char* name) { return a == parameter(name).option(); };
  if (is("CutMode"))
  {
    cut->SetCutMode(parseEnumerationParameter(parameter("CutMode"), value()));
  }
  else if (is("EnergyThreshold"))
  {
    cut->SetEnergyThreshold(parseNumberParameter(parameter("EnergyThreshold"), value()));
  }
  else if (is("AngleDefectThreshold"))
  {
    cut->SetAngleDefectThreshold(parseNumberParameter(parameter("AngleDefectThreshold"), value()));
  }
  else if (is("LengthWeight"))
  {
    cut->SetLengthWeight(parseNumberParameter(parameter("LengthWeight"), value()));
  }
  else if (is("RulingWeight"))
  {
    cut->SetRulingWeight(parseNumberParameter(parameter("RulingWeight"), value()));
  }
  else
  {
    return false;
  }
  return true;
}

/// Applies the flow option @p a (value() fetches its value) to @p flow; false for an option that
/// is not one of the flow's.
template <class Value>
bool parseFlowOption(vtkDevelopabilityFlowFilter* flow, const std::string& a, const Value& value)
{
  auto parameter = [](const char* name) -> const developability::Parameter&
  { return parameterOf("DevelopabilityFlow", name); };
  auto is = [&a, &parameter](const char* name) { return a == parameter(name).option(); };
  if (is("EnergyType"))
  {
    flow->SetEnergyType(parseEnumerationParameter(parameter("EnergyType"), value()));
  }
  else if (is("MaximumIterations"))
  {
    flow->SetMaximumIterations(parseIntegerParameter(parameter("MaximumIterations"), value()));
  }
  else if (is("GradientTolerance"))
  {
    flow->SetGradientTolerance(parseNumberParameter(parameter("GradientTolerance"), value()));
  }
  else if (is("Optimizer"))
  {
    flow->SetOptimizer(parseEnumerationParameter(parameter("Optimizer"), value()));
  }
  else if (is("StepSize"))
  {
    flow->SetStepSize(parseNumberParameter(parameter("StepSize"), value()));
  }
  else if (is("SubdivisionLevels"))
  {
    flow->SetSubdivisionLevels(parseIntegerParameter(parameter("SubdivisionLevels"), value()));
  }
  else if (is("Remesh"))
  {
    flow->RemeshOn();
  }
  else if (a == "--no-remesh")
  {
    flow->RemeshOff();
  }
  else if (is("SmallAngleThreshold"))
  {
    flow->SetSmallAngleThreshold(parseNumberParameter(parameter("SmallAngleThreshold"), value()));
  }
  else if (is("FidelityWeight"))
  {
    flow->SetFidelityWeight(parseNumberParameter(parameter("FidelityWeight"), value()));
  }
  else if (is("MaximumDisplacement"))
  {
    flow->SetMaximumDisplacement(parseNumberParameter(parameter("MaximumDisplacement"), value()));
  }
  else if (is("FixedPointsArray"))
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
  vtkDevelopabilityFlowFilter* flow, double seconds, const std::string& written);

/// The summary line of a finished cut; @p written names the files written (may be empty).
std::string cutSummary(
  vtkDevelopabilitySeamCutFilter* cut, double seconds, const std::string& written);

/// The summary line of a finished flatten; @p written names the files written.
std::string flattenSummary(
  vtkDevelopabilityFlattenFilter* flatten, double seconds, const std::vector<std::string>& written);

/// The median over the polylines of @p rulings of their largest distance from their chord, as a
/// fraction of their length (0 for straight lines; 0 without lines).
double medianChordDeviation(vtkPolyData* rulings);

/// The summary line of traced rulings: lines, their median length and straightness.
std::string rulingsSummary(vtkPolyData* rulings, double seconds);

/// The summary line of a written cutting pattern.
std::string patternSummary(const developability::CuttingPatternSummary& pattern,
  const developability::CuttingPatternOptions& options);

/// The options of the cutting pattern given on the command line.
struct PatternArguments
{
  developability::CuttingPatternOptions options;
  bool sizeGiven = false;     ///< --units, --scale or --size
  bool tabWidthGiven = false; ///< --tab-width
};

/// A positive finite number given to @p option; otherwise a UsageError saying what it expects.
double parsePositiveNumber(const std::string& option, const std::string& text, const char* what);

/// Applies the cutting-pattern size option @p a (--units, --scale, --size; value() fetches its
/// value) to @p pattern, and with @p drawing also the drawing options (--glue-tabs, --tab-width,
/// --score-lines, --no-labels); false for an option that is not one of these.
template <class Value>
bool parsePatternOption(
  const std::string& a, const Value& value, PatternArguments& pattern, bool drawing)
{
  developability::CuttingPatternOptions& options = pattern.options;
  if (a == "--units")
  {
    options.units = value();
    if (!developability::isCuttingPatternUnit(options.units))
    {
      throw UsageError{ "unknown --units '" + options.units + "' (available: mm, cm, m, in, px)" };
    }
    pattern.sizeGiven = true;
  }
  else if (a == "--scale")
  {
    options.scale = parsePositiveNumber(a, value(), "drawing units per input length unit");
    pattern.sizeGiven = true;
  }
  else if (a == "--size")
  {
    options.targetSize = parsePositiveNumber(a, value(), "the longest side of the pattern");
    pattern.sizeGiven = true;
  }
  else if (drawing && a == "--glue-tabs")
  {
    options.glueTabs = true;
  }
  else if (drawing && a == "--tab-width")
  {
    options.tabWidth = parsePositiveNumber(a, value(), "a width in input length units");
    pattern.tabWidthGiven = true;
  }
  else if (drawing && a == "--score-lines")
  {
    options.scoreLines = true;
  }
  else if (drawing && a == "--no-labels")
  {
    options.labels = false;
  }
  else
  {
    return false;
  }
  return true;
}

/// Writes the cutting pattern of Flatten's first output @p flattened to @p file (.svg or .dxf)
/// with vtkDevelopabilityPatternWriter; its errors are a RunError.
developability::CuttingPatternSummary writeCuttingPattern(vtkPolyData* flattened,
  const developability::CuttingPatternOptions& options, const std::string& file);

/// The metrics of @p design (against @p reference, may be null), errors as RunError naming
/// @p name.
developability::DesignMetrics measureDesign(
  vtkPolyData* design, vtkPolyData* reference, const std::string& name);

/// The commands: each parses its @p arguments (after the command name), runs and returns the
/// exit code; usage errors are thrown as UsageError, failures as RunError.
int runFlow(const std::vector<std::string>& arguments);
int runSubdivide(const std::vector<std::string>& arguments);
int runCut(const std::vector<std::string>& arguments);
int runFlatten(const std::vector<std::string>& arguments);
int runMetrics(const std::vector<std::string>& arguments);
int runPipeline(const std::vector<std::string>& arguments);

} // namespace developability::cli
