// `developability subdivide`: Developability Subdivide on a mesh.

#include "CommandLine.h"

#include "vtkDevelopabilitySubdivideFilter.h"

#include "vtkNew.h"

#include <iomanip>
#include <iostream>

namespace developability::cli
{

int runSubdivide(const std::vector<std::string>& arguments)
{
  vtkNew<vtkDevelopabilitySubdivideFilter> subdivide;
  const CommonArguments common = parseArguments("subdivide", arguments, subdivide.Get(),
    [&subdivide](const std::string& a, const auto& value)
    {
      if (a == parameterOf("DevelopabilitySubdivide", "NumberOfSubdivisions").option())
      {
        subdivide->SetNumberOfSubdivisions(parseIntegerParameter(
          parameterOf("DevelopabilitySubdivide", "NumberOfSubdivisions"), value()));
        return true;
      }
      return false;
    });
  if (common.help)
  {
    std::cout << usageText("subdivide");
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

} // namespace developability::cli
