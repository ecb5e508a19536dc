#include "vtkDevelopabilityMetricsFilter.h"

#include "vtkDevelopabilityDesignMetrics.h"

#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <exception>
#include <string>

vtkStandardNewMacro(vtkDevelopabilityMetricsFilter);

vtkDevelopabilityMetricsFilter::vtkDevelopabilityMetricsFilter()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(1);
}

int vtkDevelopabilityMetricsFilter::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int vtkDevelopabilityMetricsFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* design = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* reference =
    this->GetNumberOfInputConnections(1) > 0 ? vtkPolyData::GetData(inputVector[1], 0) : nullptr;
  vtkTable* output = vtkTable::GetData(outputVector, 0);
  if (!design)
  {
    vtkErrorMacro("no design: connect a mesh to input port 0");
    return 0;
  }
  std::vector<developability::MetricEntry> entries;
  try
  {
    entries =
      developability::listDesignMetrics(developability::computeDesignMetrics(design, reference));
  }
  catch (const std::exception& error)
  {
    vtkErrorMacro("cannot measure the design: " << error.what());
    return 0;
  }
  vtkNew<vtkStringArray> metric;
  metric->SetName("Metric");
  vtkNew<vtkDoubleArray> value;
  value->SetName("Value");
  vtkNew<vtkStringArray> key;
  key->SetName("Key");
  // The values as metrics.json has them; the unit after the label where the value is in it.
  for (const developability::MetricEntry& entry : entries)
  {
    std::string unit = entry.displayUnit;
    unit.erase(0, unit.find_first_not_of(' '));
    metric->InsertNextValue(
      unit.empty() || entry.displayScale != 1.0 ? entry.label : entry.label + " (" + unit + ")");
    value->InsertNextValue(entry.value);
    key->InsertNextValue(entry.key);
  }
  output->AddColumn(metric);
  output->AddColumn(value);
  output->AddColumn(key);
  return 1;
}

void vtkDevelopabilityMetricsFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Reference: " << (this->GetNumberOfInputConnections(1) > 0 ? "yes" : "no")
     << "\n";
}
