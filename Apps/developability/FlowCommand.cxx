// `developability flow`: Developability Flow on a mesh.

#include "CommandLine.h"

#include "vtkDevelopabilityArrayNames.h"

#include <iostream>
#include <sstream>

namespace developability::cli
{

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
    std::cout << usageText("flow");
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

} // namespace developability::cli
