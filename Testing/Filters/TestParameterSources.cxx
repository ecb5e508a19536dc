// One source for every parameter: for each entry of the Core's parameter table, the filter's
// default and clamp range, the plugin XML's default_values, range domain and enumeration entries,
// and the command line's help and accepted range are those of the table — property by property,
// and no filter property, XML property or table entry is left out.

#include "developability/Parameters.h"

#include "vtkDevelopabilityFlattenFilter.h"
#include "vtkDevelopabilityFlowFilter.h"
#include "vtkDevelopabilityRulingsFilter.h"
#include "vtkDevelopabilitySeamCutFilter.h"
#include "vtkDevelopabilitySubdivideFilter.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"
#include "vtkXMLDataElement.h"
#include "vtkXMLUtilities.h"

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <utility>

namespace
{

using developability::Parameter;
using developability::ParameterType;

/// A property of a fresh filter: its default, and the value it keeps after Set(value) with the
/// number of warnings that Set gave.
struct Accessor
{
  std::function<double()> defaultValue;
  std::function<std::pair<double, int>(double)> setAndGetWithWarnings;
  double setAndGet(double value) const { return setAndGetWithWarnings(value).first; }
};

template <class Filter, class Get, class Set>
Accessor accessor(Get get, Set set)
{
  return { [get]()
    {
      vtkNew<Filter> filter;
      return static_cast<double>((filter.Get()->*get)());
    },
    [get, set](double value)
    {
      vtkNew<Filter> filter;
      int warnings = 0;
      vtkNew<vtkCallbackCommand> counter;
      counter->SetClientData(&warnings);
      counter->SetCallback([](vtkObject*, unsigned long, void* count, void*)
        { ++*static_cast<int*>(count); });
      filter->AddObserver(vtkCommand::WarningEvent, counter);
      using Argument = decltype((filter.Get()->*get)());
      (filter.Get()->*set)(static_cast<Argument>(value));
      return std::make_pair(static_cast<double>((filter.Get()->*get)()), warnings);
    } };
}

#define DEVELOPABILITY_PROPERTY(FILTER, ALGORITHM, NAME)                                           \
  {                                                                                                \
    std::string(ALGORITHM) + "." #NAME, accessor<FILTER>(&FILTER::Get##NAME, &FILTER::Set##NAME)   \
  }

std::map<std::string, Accessor> filterProperties()
{
  using Flow = vtkDevelopabilityFlowFilter;
  using Subdivide = vtkDevelopabilitySubdivideFilter;
  using Cut = vtkDevelopabilitySeamCutFilter;
  using Flatten = vtkDevelopabilityFlattenFilter;
  using Rulings = vtkDevelopabilityRulingsFilter;
  const char* G = "DevelopabilityRulings";
  const char* F = "DevelopabilityFlow";
  const char* S = "DevelopabilitySubdivide";
  const char* C = "DevelopabilitySeamCut";
  const char* L = "DevelopabilityFlatten";
  return {
    DEVELOPABILITY_PROPERTY(Flow, F, EnergyType),
    DEVELOPABILITY_PROPERTY(Flow, F, Optimizer),
    DEVELOPABILITY_PROPERTY(Flow, F, MaximumIterations),
    DEVELOPABILITY_PROPERTY(Flow, F, GradientTolerance),
    DEVELOPABILITY_PROPERTY(Flow, F, StepSize),
    DEVELOPABILITY_PROPERTY(Flow, F, SubdivisionLevels),
    DEVELOPABILITY_PROPERTY(Flow, F, Remesh),
    DEVELOPABILITY_PROPERTY(Flow, F, SmallAngleThreshold),
    DEVELOPABILITY_PROPERTY(Flow, F, FidelityWeight),
    DEVELOPABILITY_PROPERTY(Flow, F, MaximumDisplacement),
    DEVELOPABILITY_PROPERTY(Flow, F, MergeCoincidentPoints),
    DEVELOPABILITY_PROPERTY(Flow, F, SnapshotInterval),
    DEVELOPABILITY_PROPERTY(Subdivide, S, NumberOfSubdivisions),
    DEVELOPABILITY_PROPERTY(Subdivide, S, MergeCoincidentPoints),
    DEVELOPABILITY_PROPERTY(Cut, C, CutMode),
    DEVELOPABILITY_PROPERTY(Cut, C, EnergyThreshold),
    DEVELOPABILITY_PROPERTY(Cut, C, AngleDefectThreshold),
    DEVELOPABILITY_PROPERTY(Cut, C, EnergyType),
    DEVELOPABILITY_PROPERTY(Cut, C, LengthWeight),
    DEVELOPABILITY_PROPERTY(Cut, C, RulingWeight),
    DEVELOPABILITY_PROPERTY(Cut, C, MergeCoincidentPoints),
    DEVELOPABILITY_PROPERTY(Flatten, L, PieceMargin),
    DEVELOPABILITY_PROPERTY(Flatten, L, ResolveOverlaps),
    DEVELOPABILITY_PROPERTY(Flatten, L, GlueCracks),
    DEVELOPABILITY_PROPERTY(Flatten, L, CrackTolerance),
    DEVELOPABILITY_PROPERTY(Flatten, L, DistortionTolerance),
    DEVELOPABILITY_PROPERTY(Flatten, L, MergePieces),
    DEVELOPABILITY_PROPERTY(Flatten, L, BoundaryMode),
    DEVELOPABILITY_PROPERTY(Rulings, G, Spacing),
    DEVELOPABILITY_PROPERTY(Rulings, G, EnergyThreshold),
  };
}

bool isNumeric(const Parameter& p)
{
  return p.type == ParameterType::Integer || p.type == ParameterType::Real;
}

TEST(ParameterSources, FilterDefaultsAndClampRangesAreTheTables)
{
  const std::map<std::string, Accessor> properties = filterProperties();
  std::set<std::string> checked;
  for (const Parameter& p : developability::parameterTable())
  {
    const std::string key = p.algorithm + "." + p.name;
    if (p.name == "FixedPointsArray")
    {
      vtkNew<vtkDevelopabilityFlowFilter> flow;
      EXPECT_EQ(flow->GetFixedPointsArray(), std::string()) << key;
      checked.insert(key);
      continue;
    }
    const auto found = properties.find(key);
    ASSERT_NE(found, properties.end()) << key << " is in the table but not checked here";
    checked.insert(key);
    EXPECT_EQ(found->second.defaultValue(), p.defaultValue) << key;
    if (p.type == ParameterType::Boolean)
    {
      continue;
    }
    // The setters hold the table's range: values beyond it come back as its ends, with one
    // warning; values inside it give none; NaN keeps the default, with a warning.
    const double span = p.maximum - p.minimum + 1.0;
    using Result = std::pair<double, int>;
    const Accessor& property = found->second;
    EXPECT_EQ(property.setAndGetWithWarnings(p.maximum), Result(p.maximum, 0)) << key;
    EXPECT_EQ(property.setAndGetWithWarnings(p.minimum), Result(p.minimum, 0)) << key;
    EXPECT_EQ(property.setAndGetWithWarnings(p.maximum + span), Result(p.maximum, 1)) << key;
    EXPECT_EQ(property.setAndGetWithWarnings(p.minimum - span), Result(p.minimum, 1)) << key;
    if (p.type == ParameterType::Real)
    {
      EXPECT_EQ(property.setAndGetWithWarnings(std::nan("")), Result(p.defaultValue, 1)) << key;
    }
  }
  EXPECT_EQ(checked.size(), properties.size() + 1) << "a filter property is not in the table";
}

/// The SourceProxy @p name of the plugin XML.
vtkXMLDataElement* proxyOf(vtkXMLDataElement* root, const std::string& name)
{
  vtkXMLDataElement* group = root->FindNestedElementWithName("ProxyGroup");
  for (int k = 0; group && k < group->GetNumberOfNestedElements(); ++k)
  {
    vtkXMLDataElement* proxy = group->GetNestedElement(k);
    if (proxy->GetAttribute("name") && name == proxy->GetAttribute("name"))
    {
      return proxy;
    }
  }
  return nullptr;
}

TEST(ParameterSources, PluginXmlDefaultsRangesAndEntriesAreTheTables)
{
  vtkSmartPointer<vtkXMLDataElement> root;
  root.TakeReference(vtkXMLUtilities::ReadElementFromFile(DEVELOPABILITY_PLUGIN_XML));
  ASSERT_TRUE(root) << DEVELOPABILITY_PLUGIN_XML;
  std::map<std::string, int> tableProperties;
  for (const Parameter& p : developability::parameterTable())
  {
    ++tableProperties[p.algorithm];
    const std::string key = p.algorithm + "." + p.name;
    vtkXMLDataElement* proxy = proxyOf(root, p.algorithm);
    ASSERT_NE(proxy, nullptr) << p.algorithm;
    vtkXMLDataElement* property =
      proxy->FindNestedElementWithNameAndAttribute(p.type == ParameterType::Real
          ? "DoubleVectorProperty"
          : (p.type == ParameterType::Text ? "StringVectorProperty" : "IntVectorProperty"),
        "name", p.name.c_str());
    ASSERT_NE(property, nullptr) << key << " is not in the plugin XML (or has another type)";
    EXPECT_EQ(std::string(property->GetAttribute("command")), "Set" + p.name) << key;
    const char* defaults = property->GetAttribute("default_values");
    if (p.type == ParameterType::Text)
    {
      EXPECT_EQ(std::string(defaults ? defaults : ""), "") << key; // the parser drops ""
      continue;
    }
    ASSERT_NE(defaults, nullptr) << key;
    EXPECT_EQ(std::strtod(defaults, nullptr), p.defaultValue) << key << " default_values";
    if (isNumeric(p))
    {
      vtkXMLDataElement* range = property->FindNestedElementWithName(
        p.type == ParameterType::Real ? "DoubleRangeDomain" : "IntRangeDomain");
      ASSERT_NE(range, nullptr) << key << " has no range domain";
      EXPECT_EQ(std::strtod(range->GetAttribute("min"), nullptr), p.minimum) << key << " min";
      // A slider only over a short integer range (levels); everything else is an entry field
      // (no max: ParaView draws no slider over 0 … 1e9), the filter still refusing values above
      // the table's maximum.
      if (p.type == ParameterType::Integer && p.maximum - p.minimum <= 100)
      {
        ASSERT_NE(range->GetAttribute("max"), nullptr) << key << " has no slider";
        EXPECT_EQ(std::strtod(range->GetAttribute("max"), nullptr), p.maximum) << key << " max";
      }
      else
      {
        EXPECT_EQ(range->GetAttribute("max"), nullptr)
          << key << ": a slider over [" << p.minimum << ", " << p.maximum << "]";
      }
    }
    if (p.type == ParameterType::Enumeration)
    {
      vtkXMLDataElement* domain = property->FindNestedElementWithName("EnumerationDomain");
      ASSERT_NE(domain, nullptr) << key;
      ASSERT_EQ(static_cast<size_t>(domain->GetNumberOfNestedElements()), p.entries.size()) << key;
      for (int k = 0; k < domain->GetNumberOfNestedElements(); ++k)
      {
        vtkXMLDataElement* entry = domain->GetNestedElement(k);
        EXPECT_EQ(std::stoi(entry->GetAttribute("value")), k) << key;
        EXPECT_EQ(std::string(entry->GetAttribute("text")), p.entries[k]) << key;
      }
    }
    if (p.type == ParameterType::Boolean)
    {
      EXPECT_NE(property->FindNestedElementWithName("BooleanDomain"), nullptr) << key;
    }
  }
  // Every settable XML property of the four proxies is in the table.
  for (const auto& [algorithm, count] : tableProperties)
  {
    vtkXMLDataElement* proxy = proxyOf(root, algorithm);
    int settable = 0;
    for (int k = 0; k < proxy->GetNumberOfNestedElements(); ++k)
    {
      vtkXMLDataElement* property = proxy->GetNestedElement(k);
      const std::string tag = property->GetName();
      const char* informationOnly = property->GetAttribute("information_only");
      if (tag.find("VectorProperty") != std::string::npos &&
        !(informationOnly && std::string(informationOnly) == "1"))
      {
        ++settable;
      }
    }
    EXPECT_EQ(settable, count) << algorithm << ": XML properties not in the parameter table";
  }
}

/// Runs the command line with @p arguments; returns its exit status and its output (stdout and
/// stderr).
std::pair<int, std::string> runCommandLine(const std::string& arguments)
{
  const std::string command = std::string("\"") + DEVELOPABILITY_CLI + "\" " + arguments + " 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  std::string output;
  std::array<char, 4096> buffer;
  size_t read = 0;
  while (pipe && (read = std::fread(buffer.data(), 1, buffer.size(), pipe.get())) > 0)
  {
    output.append(buffer.data(), read);
  }
  const int status = pipe ? pclose(pipe.release()) : -1;
  return { WIFEXITED(status) ? WEXITSTATUS(status) : -1, output };
}

TEST(ParameterSources, CommandLineHelpAndRangesAreTheTables)
{
  const auto [helpStatus, help] = runCommandLine("--help");
  ASSERT_EQ(helpStatus, 0) << help;
  const std::map<std::string, std::string> command = { { "DevelopabilityFlow", "flow" },
    { "DevelopabilitySubdivide", "subdivide" }, { "DevelopabilitySeamCut", "cut" },
    { "DevelopabilityFlatten", "flatten" } };
  const std::string mesh = std::string(DEVELOPABILITY_SOURCE_DIR) + "/Data/cube.obj";
  for (const Parameter& p : developability::parameterTable())
  {
    if (!p.commandLine)
    {
      continue;
    }
    const std::string key = p.algorithm + "." + p.name;
    const size_t at = help.find("  " + p.option());
    ASSERT_NE(at, std::string::npos) << key << ": " << p.option() << " not in --help";
    // The entry (up to the next option line) names the default.
    const std::string entry = help.substr(at, help.find("\n  --", at + 3) - at);
    const std::string expected = p.type == ParameterType::Enumeration
      ? p.defaultText() + " (default)"
      : (p.type == ParameterType::Text ? std::string("default: none")
                                       : "default " + p.defaultText());
    EXPECT_NE(entry.find(expected), std::string::npos) << key << ": " << entry;
    if (isNumeric(p))
    {
      // The ends of the range are accepted by the parser, a value beyond them is a usage error.
      std::ostringstream beyond;
      beyond.precision(17);
      beyond << p.maximum + (p.maximum - p.minimum + 1.0);
      const auto [status, output] = runCommandLine(
        command.at(p.algorithm) + " \"" + mesh + "\" " + p.option() + " " + beyond.str() + " -q");
      EXPECT_EQ(status, 2) << key << ": " << output;
      std::ostringstream range;
      range << "[" << p.minimum << ", " << p.maximum << "]";
      EXPECT_NE(output.find(range.str()), std::string::npos) << key << ": " << output;
    }
    if (p.type == ParameterType::Enumeration)
    {
      const auto [status, output] =
        runCommandLine(command.at(p.algorithm) + " \"" + mesh + "\" " + p.option() + " Nonsense");
      EXPECT_EQ(status, 2) << key << ": " << output;
      for (const std::string& entryText : p.entries)
      {
        EXPECT_NE(output.find(entryText), std::string::npos) << key << ": " << output;
      }
    }
  }
}

} // namespace
