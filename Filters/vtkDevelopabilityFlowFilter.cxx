#include "vtkDevelopabilityFlowFilter.h"

#include "vtkDevelopabilityArrayNames.h"
#include "vtkDevelopabilityMeshConversion.h"

#include "developability/DevelopabilityFlow.h"
#include "developability/Errors.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include <exception>

vtkStandardNewMacro(vtkDevelopabilityFlowFilter);

//------------------------------------------------------------------------------
vtkDevelopabilityFlowFilter::vtkDevelopabilityFlowFilter() = default;

//------------------------------------------------------------------------------
const char* vtkDevelopabilityFlowFilter::GetEnergyTypeName(int energyType)
{
  return developability::energyTypeName(static_cast<developability::EnergyType>(energyType));
}

//------------------------------------------------------------------------------
int vtkDevelopabilityFlowFilter::GetEnergyTypeFromName(const char* name)
{
  developability::EnergyType type;
  if (!name || !developability::parseEnergyType(name, type) ||
    !developability::isEnergyTypeImplemented(type))
  {
    return -1;
  }
  return static_cast<int>(type);
}

//------------------------------------------------------------------------------
const char* vtkDevelopabilityFlowFilter::GetOptimizerName(int optimizer)
{
  return developability::optimizerTypeName(static_cast<developability::OptimizerType>(optimizer));
}

//------------------------------------------------------------------------------
int vtkDevelopabilityFlowFilter::GetOptimizerFromName(const char* name)
{
  developability::OptimizerType type;
  if (!name || !developability::parseOptimizerType(name, type))
  {
    return -1;
  }
  return static_cast<int>(type);
}

//------------------------------------------------------------------------------
void vtkDevelopabilityFlowFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "EnergyType: " << this->EnergyType << " (" << GetEnergyTypeName(this->EnergyType)
     << ")\n";
  os << indent << "Optimizer: " << this->Optimizer << " (" << GetOptimizerName(this->Optimizer)
     << ")\n";
  os << indent << "MaximumIterations: " << this->MaximumIterations << "\n";
  os << indent << "GradientTolerance: " << this->GradientTolerance << "\n";
  os << indent << "StepSize: " << this->StepSize << "\n";
  os << indent << "SubdivisionLevels: " << this->SubdivisionLevels << "\n";
  os << indent << "Remesh: " << (this->Remesh ? "On" : "Off") << "\n";
  os << indent << "SmallAngleThreshold: " << this->SmallAngleThreshold << " degrees\n";
  os << indent << "FidelityWeight: " << this->FidelityWeight << "\n";
  os << indent
     << "FixedPointsArray: " << (this->FixedPointsArray.empty() ? "(none)" : this->FixedPointsArray)
     << "\n";
  os << indent << "MergeCoincidentPoints: " << (this->MergeCoincidentPoints ? "On" : "Off") << "\n";
}

//------------------------------------------------------------------------------
int vtkDevelopabilityFlowFilter::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!input || !output)
  {
    vtkErrorMacro("Missing input or output vtkPolyData.");
    return 0;
  }
  if (input->GetNumberOfPoints() == 0 || input->GetNumberOfCells() == 0)
  {
    return 1; // empty input gives empty output
  }

  try
  {
    namespace conversion = vtkDevelopabilityMeshConversion;
    const conversion::TriangleMeshInput source =
      conversion::extractTriangleMesh(input, this->MergeCoincidentPoints);
    if (source.ignoredVertexCells > 0 || source.ignoredLineCells > 0)
    {
      vtkWarningMacro("Ignoring " << source.ignoredVertexCells << " vertex cells and "
                                  << source.ignoredLineCells << " line cells: only surfaces flow.");
    }
    if (source.mesh.empty())
    {
      return 1; // no surface cells: empty output
    }
    const developability::MeshValidationReport report =
      developability::validateTriangleMesh(source.mesh);
    if (!report.isValid())
    {
      vtkErrorMacro("Cannot run Developability Flow on this mesh: "
        << report.describe()
        << (this->MergeCoincidentPoints ? "" : " (MergeCoincidentPoints is off)") << ".");
      return 0;
    }

    developability::DevelopabilityFlowOptions options;
    options.energyType = static_cast<developability::EnergyType>(this->EnergyType);
    options.optimizer = static_cast<developability::OptimizerType>(this->Optimizer);
    options.maximumIterations = this->MaximumIterations;
    options.gradientTolerance = this->GradientTolerance;
    options.stepSize = this->StepSize;
    options.subdivisionLevels = this->SubdivisionLevels;
    options.remesh = this->Remesh;
    options.remeshMinimumAngle = vtkMath::RadiansFromDegrees(this->SmallAngleThreshold);
    options.fidelityWeight = this->FidelityWeight;
    if (!this->FixedPointsArray.empty())
    {
      options.fixedVertices = conversion::markedVertices(source, this->FixedPointsArray);
    }
    developability::Progress progress;
    progress.report = [this](double fraction) { this->UpdateProgress(fraction); };
    progress.shouldAbort = [this]() { return this->GetAbortExecute() != 0; };

    const developability::DevelopabilityFlowResult result =
      developability::runDevelopabilityFlow(source.mesh, options, progress);

    vtkSmartPointer<vtkPolyData> flowed = conversion::buildOutput(source, result.mesh.vertices,
      result.mesh.faces, input, result.connectivityChanged ? &result.vertexOrigin : nullptr,
      result.connectivityChanged ? &result.faceOrigin : nullptr);
    conversion::setPointArray(
      flowed, vtkDevelopabilityArrayNames::DevelopabilityEnergy, result.vertexEnergy);
    conversion::setPointArray(
      flowed, vtkDevelopabilityArrayNames::GaussianCurvature, result.gaussianCurvature);
    conversion::setPointArray(
      flowed, vtkDevelopabilityArrayNames::RulingDirection, result.rulingDirection);
    conversion::setFieldArray(
      flowed, vtkDevelopabilityArrayNames::TotalEnergy, std::vector<double>{ result.totalEnergy });
    conversion::setFieldArray(
      flowed, vtkDevelopabilityArrayNames::EnergyHistory, result.energyHistory);
    conversion::setFieldArray(flowed, vtkDevelopabilityArrayNames::Iterations, result.iterations);
    output->ShallowCopy(flowed);
    if (result.aborted)
    {
      vtkWarningMacro("Developability Flow aborted after "
        << result.iterations << " iterations; returning the best mesh so far.");
    }
  }
  catch (const std::exception& error)
  {
    vtkErrorMacro("Developability Flow failed: " << error.what());
    output->Initialize();
    return 0;
  }
  return 1;
}
