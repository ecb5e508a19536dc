// The parameter table: defaults read from the option structs and within their ranges, one name
// table per enumeration, options in kebab case, and docs/parameters.md generated from it.
// DEVELOPABILITY_UPDATE_DOCS=1 rewrites docs/parameters.md instead of comparing.

#include "developability/Errors.h"
#include "developability/Parameters.h"
#include "developability/rulings/Rulings.h"
#include "developability/cut/SeamCut.h"
#include "developability/energy/Energy.h"
#include "developability/flatten/Flatten.h"
#include "developability/flow/DevelopabilityFlow.h"
#include "developability/optim/Optimizer.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace developability
{
namespace
{

TEST(Parameters, EveryFilterPropertyIsListedOnceWithADefaultInItsRange)
{
  std::map<std::string, int> count;
  std::set<std::string> seen;
  for (const Parameter& p : parameterTable())
  {
    EXPECT_TRUE(seen.insert(p.algorithm + "." + p.name).second) << p.name << " listed twice";
    ++count[p.algorithm];
    EXPECT_FALSE(p.summary.empty()) << p.name;
    if (p.type == ParameterType::Integer || p.type == ParameterType::Real ||
      p.type == ParameterType::Enumeration || p.type == ParameterType::Boolean)
    {
      EXPECT_LE(p.minimum, p.defaultValue) << p.algorithm << "." << p.name;
      EXPECT_LE(p.defaultValue, p.maximum) << p.algorithm << "." << p.name;
    }
    if (p.type == ParameterType::Enumeration)
    {
      EXPECT_EQ(p.maximum + 1.0, static_cast<double>(p.entries.size())) << p.name;
    }
  }
  EXPECT_EQ(count["DevelopabilityFlow"], 13);
  EXPECT_EQ(count["DevelopabilitySubdivide"], 2);
  EXPECT_EQ(count["DevelopabilitySeamCut"], 7);
  EXPECT_EQ(count["DevelopabilityFlatten"], 7);
  EXPECT_EQ(count["DevelopabilityRulings"], 2);
  EXPECT_EQ(parameterTable().size(), 31u);
}

TEST(Parameters, DefaultsAreThoseOfTheOptionStructs)
{
  const DevelopabilityFlowOptions flow;
  const SeamCutOptions cut;
  const FlattenOptions flatten;
  const char* F = "DevelopabilityFlow";
  EXPECT_EQ(findParameter(F, "EnergyType").defaultValue, static_cast<int>(flow.energyType));
  EXPECT_EQ(findParameter(F, "Optimizer").defaultValue, static_cast<int>(flow.optimizer));
  EXPECT_EQ(findParameter(F, "MaximumIterations").defaultValue, flow.maximumIterations);
  EXPECT_EQ(findParameter(F, "GradientTolerance").defaultValue, flow.gradientTolerance);
  EXPECT_EQ(findParameter(F, "StepSize").defaultValue, flow.stepSize);
  EXPECT_EQ(findParameter(F, "SubdivisionLevels").defaultValue, flow.subdivisionLevels);
  EXPECT_EQ(findParameter(F, "Remesh").defaultValue, flow.remesh ? 1.0 : 0.0);
  // Degrees in the filters, radians in the Core: the round trip is exact for the default.
  EXPECT_EQ(findParameter(F, "SmallAngleThreshold").defaultValue, 2.0);
  EXPECT_EQ(findParameter(F, "SmallAngleThreshold").defaultValue * 3.14159265358979323846 / 180.0,
    flow.remeshMinimumAngle);
  EXPECT_EQ(findParameter(F, "FidelityWeight").defaultValue, flow.fidelityWeight);
  EXPECT_EQ(findParameter(F, "MaximumDisplacement").defaultValue, flow.maximumDisplacement);
  EXPECT_EQ(findParameter(F, "SnapshotInterval").defaultValue, flow.snapshotInterval);
  const char* C = "DevelopabilitySeamCut";
  EXPECT_EQ(findParameter(C, "EnergyThreshold").defaultValue, cut.energyThreshold);
  EXPECT_EQ(findParameter(C, "CutMode").defaultValue, static_cast<int>(cut.cutMode));
  EXPECT_EQ(findParameter(C, "AngleDefectThreshold").defaultValue, cut.angleDefectThreshold);
  EXPECT_EQ(findParameter(C, "LengthWeight").defaultValue, cut.lengthWeight);
  EXPECT_EQ(findParameter(C, "RulingWeight").defaultValue, cut.rulingWeight);
  const char* L = "DevelopabilityFlatten";
  const RulingsOptions rulings;
  EXPECT_EQ(findParameter("DevelopabilityRulings", "Spacing").defaultValue, rulings.spacing);
  EXPECT_EQ(
    findParameter("DevelopabilityRulings", "EnergyThreshold").defaultValue, rulings.energyThreshold);
  EXPECT_EQ(rulings.energyThreshold, cut.energyThreshold) << "Rulings ends lines at Seam Cut's seams";
  EXPECT_EQ(findParameter(L, "PieceMargin").defaultValue, flatten.pieceMargin);
  EXPECT_EQ(findParameter(L, "ResolveOverlaps").defaultValue, flatten.resolveOverlaps ? 1 : 0);
  EXPECT_EQ(findParameter(L, "GlueCracks").defaultValue, flatten.glueCracks ? 1 : 0);
  EXPECT_EQ(findParameter(L, "MergePieces").defaultValue, flatten.mergePieces ? 1 : 0);
  EXPECT_EQ(findParameter(L, "CrackTolerance").defaultValue, flatten.crackTolerance);
  EXPECT_EQ(findParameter(L, "DistortionTolerance").defaultValue, flatten.distortionTolerance);
  EXPECT_EQ(
    findParameter(L, "BoundaryMode").defaultValue, static_cast<int>(flatten.boundaryMode));
  EXPECT_THROW(findParameter(F, "NoSuchThing"), InvalidInputError);
}

TEST(Parameters, EnumerationEntriesAreTheEnumerationsNameTables)
{
  const Parameter& energy = findParameter("DevelopabilityFlow", "EnergyType");
  for (size_t k = 0; k < energy.entries.size(); ++k)
  {
    EnergyType type;
    ASSERT_TRUE(parseEnergyType(energy.entries[k], type));
    EXPECT_EQ(static_cast<size_t>(type), k);
    EXPECT_EQ(energy.entries[k], energyTypeName(type));
  }
  EXPECT_EQ(findParameter("DevelopabilitySeamCut", "EnergyType").entries, energy.entries);
  const Parameter& optimizer = findParameter("DevelopabilityFlow", "Optimizer");
  ASSERT_EQ(optimizer.entries.size(), 3u);
  for (size_t k = 0; k < optimizer.entries.size(); ++k)
  {
    OptimizerType type;
    ASSERT_TRUE(parseOptimizerType(optimizer.entries[k], type));
    EXPECT_EQ(static_cast<size_t>(type), k);
  }
  const Parameter& boundary = findParameter("DevelopabilityFlatten", "BoundaryMode");
  ASSERT_EQ(boundary.entries.size(), 2u);
  for (size_t k = 0; k < boundary.entries.size(); ++k)
  {
    BoundaryMode mode = BoundaryMode::BoundaryLengths;
    ASSERT_TRUE(parseBoundaryMode(boundary.entries[k], mode));
    EXPECT_EQ(static_cast<size_t>(mode), k);
    EXPECT_EQ(boundary.entries[k], boundaryModeName(mode));
  }
  BoundaryMode mode = BoundaryMode::BoundaryAngles;
  EXPECT_FALSE(parseBoundaryMode("Angles", mode));
  EXPECT_EQ(mode, BoundaryMode::BoundaryAngles);
  EXPECT_STREQ(boundaryModeName(static_cast<BoundaryMode>(7)), "Unknown");
}

TEST(Parameters, OptionsAreTheNamesInKebabCase)
{
  EXPECT_EQ(findParameter("DevelopabilityFlow", "MaximumIterations").option(),
    "--maximum-iterations");
  EXPECT_EQ(findParameter("DevelopabilityFlow", "FixedPointsArray").option(),
    "--fixed-points-array");
  EXPECT_EQ(findParameter("DevelopabilitySeamCut", "AngleDefectThreshold").option(),
    "--angle-defect-threshold");
  EXPECT_EQ(findParameter("DevelopabilityFlow", "GradientTolerance").defaultText(), "0.001");
  EXPECT_EQ(findParameter("DevelopabilityFlow", "Remesh").defaultText(), "on");
  EXPECT_EQ(findParameter("DevelopabilityFlow", "EnergyType").defaultText(), "Covariance");
}

TEST(Parameters, TheParameterReferenceIsGeneratedFromTheTable)
{
  const std::string path = std::string(DEVELOPABILITY_SOURCE_DIR) + "/docs/parameters.md";
  const std::string expected = parameterReferenceMarkdown();
  const char* update = std::getenv("DEVELOPABILITY_UPDATE_DOCS");
  if (update && std::string(update) == "1")
  {
    std::ofstream(path) << expected;
  }
  std::ifstream file(path);
  ASSERT_TRUE(file.good()) << path << " is missing: run the Core tests with "
                           << "DEVELOPABILITY_UPDATE_DOCS=1 to write it";
  std::stringstream text;
  text << file.rdbuf();
  EXPECT_EQ(text.str(), expected) << path << " is out of date: run the Core tests with "
                                  << "DEVELOPABILITY_UPDATE_DOCS=1 to regenerate it";
  for (const Parameter& p : parameterTable())
  {
    EXPECT_NE(expected.find("`" + p.name + "`"), std::string::npos) << p.name;
  }
}

} // namespace
} // namespace developability
