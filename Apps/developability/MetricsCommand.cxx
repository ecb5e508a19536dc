// `developability metrics`: the quality metrics of a design, optionally against a reference.

#include "CommandLine.h"

#include <iostream>
#include <sstream>

namespace developability::cli
{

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
      std::cout << usageText("metrics");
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
  checkOutputFiles({ { "INPUT", meshes[0] }, { "REFERENCE", meshes.size() > 1 ? meshes[1] : "" } },
    { { "the metrics JSON (--metrics-json)", jsonFile } });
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

} // namespace developability::cli
