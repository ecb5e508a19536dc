// `developability cut`: Developability Seam Cut on a mesh, the seams beside the cut mesh.

#include "CommandLine.h"

#include "vtkDevelopabilityArrayNames.h"

#include "vtkCellArray.h"
#include "vtkNew.h"

#include <iostream>
#include <sstream>

namespace developability::cli
{

/// The seams file of a cut written to @p output: OUT.seams.vtp for OUT.vtp, OUT.obj or OUT.ply.
std::string seamsPath(const std::string& output)
{
  const std::string extension = lowerExtension(output);
  return output.substr(0, output.size() - extension.size()) + ".seams.vtp";
}

int runCut(const std::vector<std::string>& arguments)
{
  vtkNew<vtkDevelopabilitySeamCutFilter> cut;
  const CommonArguments common = parseArguments("cut", arguments, cut.Get(),
    [&cut](const std::string& a, const auto& value)
    {
      if (a == parameterOf("DevelopabilitySeamCut", "EnergyType").option())
      {
        cut->SetEnergyType(
          parseEnumerationParameter(parameterOf("DevelopabilitySeamCut", "EnergyType"), value()));
        return true;
      }
      return parseCutOption(cut.Get(), a, value);
    });
  if (common.help)
  {
    std::cout << usageText("cut");
    return 0;
  }
  if (cut->GetLengthWeight() == 0.0 && cut->GetRulingWeight() == 0.0)
  {
    throw UsageError{ "--length-weight and --ruling-weight may not both be 0" };
  }
  const std::string seamsFile = common.output.empty() ? std::string() : seamsPath(common.output);
  const double seconds = runFilter(cut, common, "cut", { { "the seams file", seamsFile } });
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

} // namespace developability::cli
