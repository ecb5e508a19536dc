#include "developability/Parameters.h"

#include "developability/Errors.h"
#include "developability/cut/SeamCut.h"
#include "developability/energy/Energy.h"
#include "developability/flatten/Flatten.h"
#include "developability/rulings/Rulings.h"
#include "developability/flow/DevelopabilityFlow.h"
#include "developability/optim/Optimizer.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace developability
{
namespace
{

constexpr double kPi = 3.14159265358979323846;

/// The shortest decimal text that reads back as @p value ("0.001", "1e+09", "200").
std::string shortestText(double value)
{
  char text[32];
  if (value == static_cast<double>(static_cast<long long>(value)) && std::abs(value) < 1e7)
  {
    std::snprintf(text, sizeof(text), "%lld", static_cast<long long>(value));
    return text;
  }
  for (int digits = 1; digits <= 17; ++digits)
  {
    std::snprintf(text, sizeof(text), "%.*g", digits, value);
    if (std::strtod(text, nullptr) == value)
    {
      break;
    }
  }
  return text;
}

Parameter number(const char* algorithm, const char* name, ParameterType type, double value,
  double minimum, double maximum, const char* valueName, const char* unit, const char* summary)
{
  Parameter parameter;
  parameter.algorithm = algorithm;
  parameter.name = name;
  parameter.type = type;
  parameter.defaultValue = value;
  parameter.minimum = minimum;
  parameter.maximum = maximum;
  parameter.valueName = valueName;
  parameter.unit = unit;
  parameter.summary = summary;
  return parameter;
}

Parameter flag(const char* algorithm, const char* name, bool value, const char* summary)
{
  return number(algorithm, name, ParameterType::Boolean, value ? 1.0 : 0.0, 0.0, 1.0, "", "",
    summary);
}

/// MergeCoincidentPoints of @p algorithm: on by default, a common option of the commands.
Parameter mergeCoincidentPoints(const char* algorithm)
{
  Parameter parameter = flag(algorithm, "MergeCoincidentPoints", true,
    "Merge points with identical coordinates before building the connectivity.");
  parameter.commandLine = false;
  return parameter;
}

template <class Enumeration>
Parameter enumeration(const char* algorithm, const char* name, Enumeration value, int count,
  const char* (*textOf)(Enumeration), const char* summary)
{
  Parameter parameter = number(algorithm, name, ParameterType::Enumeration,
    static_cast<double>(static_cast<int>(value)), 0.0, static_cast<double>(count - 1), "NAME", "",
    summary);
  for (int k = 0; k < count; ++k)
  {
    parameter.entries.push_back(textOf(static_cast<Enumeration>(k)));
  }
  return parameter;
}

std::vector<Parameter> buildParameterTable()
{
  const DevelopabilityFlowOptions flow;
  const SeamCutOptions cut;
  const FlattenOptions flatten;
  const RulingsOptions rulings;
  constexpr auto I = ParameterType::Integer;
  constexpr auto R = ParameterType::Real;
  const int energies = static_cast<int>(EnergyType::IntrinsicMaxWidth) + 1;
  const int optimizers = static_cast<int>(OptimizerType::FixedStep) + 1;
  const int boundaryModes = static_cast<int>(BoundaryMode::BoundaryAngles) + 1;
  const char* F = "DevelopabilityFlow";
  const char* S = "DevelopabilitySubdivide";
  const char* C = "DevelopabilitySeamCut";
  const char* L = "DevelopabilityFlatten";
  const char* G = "DevelopabilityRulings";

  std::vector<Parameter> table;
  // Developability Flow (§4.1–4.3).
  table.push_back(enumeration(F, "EnergyType", flow.energyType, energies, &energyTypeName,
    "The developability energy to minimize (§4.1, eq. 1–6, App. B)."));
  table.push_back(enumeration(F, "Optimizer", flow.optimizer, optimizers, &optimizerTypeName,
    "The descent method: L-BFGS with a weak-Wolfe line search, gradient descent with Armijo "
    "backtracking, or fixed steps."));
  table.push_back(number(F, "MaximumIterations", I, flow.maximumIterations, 0, 100000, "N", "",
    "Accepted steps per resolution level at most (a level after the first also ends when its "
    "energy falls by less than 1 % over 10 steps); 0 evaluates only (no step, remeshing or "
    "subdivision)."));
  table.push_back(number(F, "GradientTolerance", R, flow.gradientTolerance, 0.0, 1.0, "T", "",
    "Stop a level when |gradient| falls to this fraction of its value at the level's start."));
  table.push_back(number(F, "StepSize", R, flow.stepSize, 1e-6, 0.1, "S",
    "fraction of the diagonal", "FixedStep only: the largest move of a coordinate per step."));
  table.push_back(number(F, "SubdivisionLevels", I, flow.subdivisionLevels, 0, 4, "L", "",
    "The coarse-to-fine schedule (§4.2): optimize, 4-1 subdivide, … L times; 0 = no "
    "subdivision."));
  table.push_back(flag(F, "Remesh", flow.remesh,
    "Flip or collapse triangles whose corners fall below SmallAngleThreshold (§4.3)."));
  table.push_back(number(F, "SmallAngleThreshold", R, flow.remeshMinimumAngle * 180.0 / kPi, 0.01,
    20.0, "DEG", "degrees",
    "Corner angle below which remeshing repairs a triangle (the optimizer stops for a repair "
    "below half of it)."));
  table.push_back(number(F, "FidelityWeight", R, flow.fidelityWeight, 0.0, 1e9, "W", "",
    "Weight of a penalty on the distance of every vertex to its start position."));
  table.push_back(number(F, "MaximumDisplacement", R, flow.maximumDisplacement, 0.0, 1.0, "D",
    "fraction of the diagonal",
    "Keeps every vertex within about this distance of its start position; 0 = no limit (the "
    "paper's pure flow)."));
  Parameter fixedPoints = number(F, "FixedPointsArray", ParameterType::Text, 0.0, 0.0, 0.0,
    "NAME", "", "A point-data array whose non-zero points stay where they are.");
  table.push_back(fixedPoints);
  table.push_back(mergeCoincidentPoints(F));
  Parameter snapshots = number(F, "SnapshotInterval", I, flow.snapshotInterval, 0, 100000, "N",
    "", "Keep every N-th iteration as a time step of the output; 0 = only the result.");
  snapshots.commandLine = false;
  table.push_back(snapshots);
  // Developability Subdivide (§4.2).
  table.push_back(number(S, "NumberOfSubdivisions", I, 1, 0, 8, "N", "",
    "Levels of regular 4-1 midpoint subdivision (no smoothing)."));
  table.push_back(mergeCoincidentPoints(S));
  // Developability Seam Cut (§4.4).
  table.push_back(enumeration(C, "CutMode", cut.cutMode, static_cast<int>(CutMode::Punctures) + 1,
    &cutModeName,
    "Seams: cut every closed seam curve between curved vertices in full (one piece per "
    "developable patch) and every fold (N·N < −0.9), then join the rest; Punctures: one tree "
    "through the punctures."));
  table.push_back(number(C, "EnergyThreshold", R, cut.energyThreshold, 0.0, 1e9, "E", "",
    "Interior vertices whose DevelopabilityEnergy exceeds this (the paper's ε) are punctures the "
    "cut passes through."));
  table.push_back(number(C, "AngleDefectThreshold", R, cut.angleDefectThreshold, 0.0, 1e9, "A",
    "radians",
    "Interior vertices whose |GaussianCurvature| exceeds this are punctures too (in Seams mode "
    "the curved vertices the seam curves run through)."));
  table.push_back(enumeration(C, "EnergyType", EnergyType::Covariance, energies, &energyTypeName,
    "The energy computed when the input has no DevelopabilityEnergy array."));
  table.push_back(number(C, "LengthWeight", R, cut.lengthWeight, 0.0, 1e9, "W", "",
    "Weight of the edge length in the cut's edge weight."));
  table.push_back(number(C, "RulingWeight", R, cut.rulingWeight, 0.0, 1e9, "W", "",
    "Weight of the misalignment with the ruling directions in the cut's edge weight."));
  table.push_back(mergeCoincidentPoints(C));
  // Developability Flatten (§4.4).
  table.push_back(number(L, "PieceMargin", R, flatten.pieceMargin, 0.0, 10.0, "M",
    "fraction of the largest piece", "Gap between the pieces of the layout."));
  table.push_back(flag(L, "ResolveOverlaps", flatten.resolveOverlaps,
    "Split pieces whose layout overlaps itself and flatten them again."));
  table.push_back(flag(L, "GlueCracks", flatten.glueCracks,
    "Zip seam branches that end inside a piece when their two sides lie on each other in the "
    "layout, and flatten again."));
  table.push_back(number(L, "CrackTolerance", R, flatten.crackTolerance, 0.0, 1.0, "T",
    "fraction of the edge length", "How close the two sides of a crack must lie to be glued."));
  table.push_back(number(L, "DistortionTolerance", R, flatten.distortionTolerance, 0.0, 1.0, "T",
    "mean |log σ|",
    "Slit a piece whose flattening's mean |log σ| exceeds this from its worst point to its "
    "boundary along the most curved path and flatten it again (0: off)."));
  table.push_back(flag(L, "MergePieces", flatten.mergePieces,
    "Join neighbouring pieces whose layouts fit together along their common seam (fewer pieces, "
    "shorter seams)."));
  table.push_back(enumeration(L, "BoundaryMode", flatten.boundaryMode, boundaryModes,
    &boundaryModeName,
    "What each piece's boundary keeps: its 3D edge lengths or its 3D corner angles."));
  // Developability Rulings (no command of its own: the pipeline traces them with the defaults).
  table.push_back(number(G, "Spacing", R, rulings.spacing, 1e-4, 1.0, "S",
    "fraction of the diagonal", "Distance between neighbouring ruling lines."));
  table.back().commandLine = false;
  table.push_back(number(G, "EnergyThreshold", R, rulings.energyThreshold, 0.0, 1e9, "E", "",
    "A ruling line ends at vertices whose DevelopabilityEnergy exceeds this (the seams)."));
  table.back().commandLine = false;
  return table;
}

} // namespace

std::string Parameter::option() const
{
  std::string text = "--";
  for (size_t k = 0; k < name.size(); ++k)
  {
    const unsigned char c = static_cast<unsigned char>(name[k]);
    if (std::isupper(c) && k > 0)
    {
      text += '-';
    }
    text += static_cast<char>(std::tolower(c));
  }
  return text;
}

std::string Parameter::defaultText() const
{
  switch (type)
  {
    case ParameterType::Boolean:
      return defaultValue != 0.0 ? "on" : "off";
    case ParameterType::Enumeration:
      return entries.at(static_cast<size_t>(defaultValue));
    case ParameterType::Text:
      return "";
    default:
      return shortestText(defaultValue);
  }
}

const std::vector<Parameter>& parameterTable()
{
  static const std::vector<Parameter> table = buildParameterTable();
  return table;
}

const Parameter& findParameter(const std::string& algorithm, const std::string& name)
{
  for (const Parameter& parameter : parameterTable())
  {
    if (parameter.algorithm == algorithm && parameter.name == name)
    {
      return parameter;
    }
  }
  throw InvalidInputError("no parameter " + name + " of " + algorithm);
}

std::string parameterReferenceMarkdown()
{
  std::ostringstream out;
  out << "# Parameters\n\n"
         "Every property of the filters: its name (the same in the C++ filter, the "
         "ParaView panel and pvpython), the command-line option, the default, the accepted range "
         "and what it does. Generated from the engine's parameter table "
         "(`Core/include/developability/Parameters.h`); the filters, the plugin and the command "
         "line take their defaults and ranges from the same table.\n";
  std::string algorithm;
  for (const Parameter& p : parameterTable())
  {
    if (p.algorithm != algorithm)
    {
      algorithm = p.algorithm;
      std::string label = "Developability ";
      for (size_t k = std::string("Developability").size(); k < algorithm.size(); ++k)
      {
        if (std::isupper(static_cast<unsigned char>(algorithm[k])) && k > 14)
        {
          label += ' ';
        }
        label += algorithm[k];
      }
      out << "\n## " << label << " (`" << algorithm << "`)\n\n"
          << "| property | option | default | range | description |\n"
          << "|---|---|---|---|---|\n";
    }
    std::string range;
    switch (p.type)
    {
      case ParameterType::Integer:
      case ParameterType::Real:
        range = shortestText(p.minimum) + " … " + shortestText(p.maximum);
        if (!p.unit.empty())
        {
          range += " (" + p.unit + ")";
        }
        break;
      case ParameterType::Enumeration:
        for (size_t k = 0; k < p.entries.size(); ++k)
        {
          range += (k ? ", " : "") + p.entries[k];
        }
        break;
      case ParameterType::Boolean:
        range = "on, off";
        break;
      case ParameterType::Text:
        range = "an array name";
        break;
    }
    // MergeCoincidentPoints is one of every command's options; the others without one have none.
    const std::string option = !p.commandLine && p.name != "MergeCoincidentPoints"
      ? std::string("(none)")
      : p.type == ParameterType::Boolean
      ? "`" + p.option() + "`, `--no-" + p.option().substr(2) + "`"
      : "`" + p.option() + (p.valueName.empty() ? "" : " " + p.valueName) + "`";
    std::string summary;
    for (const char c : p.summary)
    {
      summary += c == '|' ? std::string("\\|") : std::string(1, c); // a bar inside a table cell
    }
    out << "| `" << p.name << "` | " << option << " | "
        << (p.defaultText().empty() ? "(none)" : p.defaultText()) << " | " << range << " | "
        << summary << " |\n";
  }
  return out.str();
}

} // namespace developability
