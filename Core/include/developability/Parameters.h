#pragma once
/// @file Parameters.h
/// The one table of the user-facing parameters: for each property of the filters its name
/// (the C++ ivar, the plugin's XML property and the pvpython property), type, default, accepted
/// range, unit, enumeration texts and a one-line description. The defaults are read from the
/// Core's option structs (DevelopabilityFlowOptions, SeamCutOptions, FlattenOptions), so the
/// table cannot drift from the engine. The filters initialise their properties from it, the
/// command line takes its options (--kebab-case of the name), ranges, defaults and help from it,
/// the parameter reference is generated from it, and a test checks the plugin XML against it.

#include <string>
#include <vector>

namespace developability
{

/// The value type of a parameter.
enum class ParameterType
{
  Integer,
  Real,
  Boolean,
  Enumeration, ///< an integer value 0 … entries.size() − 1, with one text per value
  Text,
};

/// One parameter of one filter.
struct Parameter
{
  std::string algorithm; ///< the filter's pvpython name: "DevelopabilityFlow", …
  std::string name;      ///< property name: "MaximumIterations"
  ParameterType type = ParameterType::Real;
  double defaultValue = 0.0;   ///< booleans 0/1, enumerations their value; unused for Text
  double minimum = 0.0;        ///< the accepted range [minimum, maximum] (numbers only)
  double maximum = 0.0;        ///< (the filters' clamp range, the CLI's accepted range)
  std::vector<std::string> entries; ///< Enumeration: the texts, indexed by value
  std::string unit;                 ///< "degrees", "radians", "fraction of the diagonal", or ""
  std::string valueName;            ///< the CLI's placeholder: "N", "T", "NAME", … ("" for flags)
  std::string summary;              ///< one sentence: what it does
  /// Whether the command's own options include it (MergeCoincidentPoints is one of every
  /// command's options; SnapshotInterval has no command-line option: the CLI writes one result).
  bool commandLine = true;

  /// The command-line option: "--" + the name in kebab case ("--maximum-iterations").
  std::string option() const;
  /// The default as the CLI and the docs print it ("200", "0.001", "on", "Covariance").
  std::string defaultText() const;
};

/// Every parameter, grouped by filter in the order Flow, Subdivide, Seam Cut, Flatten, Rulings, and within
/// a filter in the order of its properties panel.
const std::vector<Parameter>& parameterTable();

/// The parameter @p name of @p algorithm. Throws InvalidInputError when there is none.
const Parameter& findParameter(const std::string& algorithm, const std::string& name);

/// The parameter reference (Markdown, one table per filter), as docs/parameters.md holds it.
std::string parameterReferenceMarkdown();

} // namespace developability
