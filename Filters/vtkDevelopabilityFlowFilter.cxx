#include "vtkDevelopabilityFlowFilter.h"

#include "vtkDevelopabilityCheckedSetter.h"

#include "vtkDevelopabilityAlgorithmInternals.h"
#include "vtkDevelopabilityArrayNames.h"
#include "vtkDevelopabilityDistributedInput.h"
#include "vtkDevelopabilityMeshConversion.h"

#include "developability/flow/DevelopabilityFlow.h"
#include "developability/optim/Optimizer.h"

#include "vtkDataObject.h"
#include "vtkInformation.h"
#include "vtkInformationDoubleVectorKey.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTimeStamp.h"
#include "vtkWeakPointer.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <vector>

vtkStandardNewMacro(vtkDevelopabilityFlowFilter);

// Numeric properties: clamped to their range, with a warning for values outside it (or NaN).
vtkDevelopabilityCheckedSetterMacro(vtkDevelopabilityFlowFilter, EnergyType, int,
  vtkDevelopabilityFlowFilter::COVARIANCE, vtkDevelopabilityFlowFilter::INTRINSIC_MAX_WIDTH);
vtkDevelopabilityCheckedSetterMacro(vtkDevelopabilityFlowFilter, MaximumIterations, int, 0, 100000);
vtkDevelopabilityCheckedSetterMacro(
  vtkDevelopabilityFlowFilter, GradientTolerance, double, 0.0, 1.0);
vtkDevelopabilityCheckedSetterMacro(vtkDevelopabilityFlowFilter, Optimizer, int,
  vtkDevelopabilityFlowFilter::LBFGS, vtkDevelopabilityFlowFilter::FIXED_STEP);
vtkDevelopabilityCheckedSetterMacro(vtkDevelopabilityFlowFilter, StepSize, double, 1e-6, 0.1);
vtkDevelopabilityCheckedSetterMacro(vtkDevelopabilityFlowFilter, SubdivisionLevels, int, 0, 4);
vtkDevelopabilityCheckedSetterMacro(
  vtkDevelopabilityFlowFilter, SmallAngleThreshold, double, 0.01, 20.0);
vtkDevelopabilityCheckedSetterMacro(vtkDevelopabilityFlowFilter, FidelityWeight, double, 0.0, 1e9);
vtkDevelopabilityCheckedSetterMacro(
  vtkDevelopabilityFlowFilter, MaximumDisplacement, double, 0.0, 1.0);
vtkDevelopabilityCheckedSetterMacro(vtkDevelopabilityFlowFilter, SnapshotInterval, int, 0, 100000);

/// The last run: the output for the result and one per snapshot, and what they were computed from.
struct vtkDevelopabilityFlowFilter::FlowCache
{
  vtkSmartPointer<vtkPolyData> result;
  /// Snapshot outputs in increasing iteration order; the last one is `result` (empty when the
  /// run had no snapshots).
  std::vector<int> iterations;
  std::vector<vtkSmartPointer<vtkPolyData>> snapshots;
  vtkWeakPointer<vtkPolyData> input;
  vtkMTimeType inputTime = 0;
  vtkTimeStamp built;   ///< after the run: a later filter MTime means a parameter changed
  bool reusable = true; ///< false after an aborted run: served once, then run again
};

namespace
{
namespace conversion = vtkDevelopabilityMeshConversion;
namespace distributed = vtkDevelopabilityDistributedInput;

/// The planned time steps for a snapshot interval @p interval: 0, N, 2N, ... up to the iteration
/// budget MaximumIterations × (levels + 1), and the budget itself (the latest possible result).
std::vector<double> plannedSnapshotTimes(int interval, int maximumIterations, int levels)
{
  const long long budget = static_cast<long long>(maximumIterations) * (levels + 1);
  std::vector<double> times;
  for (long long t = 0; t <= budget; t += interval)
  {
    times.push_back(static_cast<double>(t));
  }
  if (times.back() < static_cast<double>(budget))
  {
    times.push_back(static_cast<double>(budget));
  }
  return times;
}

/// The flow's output arrays on @p output, DevelopabilityEnergy as the active scalars (the default
/// colouring: it shows the seams).
void addFlowArrays(vtkPolyData* output, const Eigen::VectorXd& vertexEnergy,
  const Eigen::VectorXd& gaussianCurvature, const Eigen::MatrixX3d& rulingDirection,
  double totalEnergy, const std::vector<double>& energyHistory, int iterations)
{
  namespace names = vtkDevelopabilityArrayNames;
  conversion::setPointArray(output, names::DevelopabilityEnergy, vertexEnergy);
  conversion::setPointArray(output, names::GaussianCurvature, gaussianCurvature);
  conversion::setPointArray(output, names::RulingDirection, rulingDirection);
  output->GetPointData()->SetActiveScalars(names::DevelopabilityEnergy);
  conversion::setFieldArray(output, names::TotalEnergy, std::vector<double>{ totalEnergy });
  conversion::setFieldArray(output, names::EnergyHistory, energyHistory);
  conversion::setFieldArray(output, names::Iterations, iterations);
}
} // namespace

//------------------------------------------------------------------------------
vtkDevelopabilityFlowFilter::vtkDevelopabilityFlowFilter()
{
  // Every property starts at the default of the Core's parameter table.
  auto parameterDefault = [](const char* name)
  { return vtkDevelopabilityAlgorithmInternals::ParameterDefault("DevelopabilityFlow", name); };
  this->EnergyType = static_cast<int>(parameterDefault("EnergyType"));
  this->Optimizer = static_cast<int>(parameterDefault("Optimizer"));
  this->MaximumIterations = static_cast<int>(parameterDefault("MaximumIterations"));
  this->GradientTolerance = parameterDefault("GradientTolerance");
  this->StepSize = parameterDefault("StepSize");
  this->SubdivisionLevels = static_cast<int>(parameterDefault("SubdivisionLevels"));
  this->Remesh = parameterDefault("Remesh") != 0.0;
  this->SmallAngleThreshold = parameterDefault("SmallAngleThreshold");
  this->FidelityWeight = parameterDefault("FidelityWeight");
  this->MaximumDisplacement = parameterDefault("MaximumDisplacement");
  this->MergeCoincidentPoints = parameterDefault("MergeCoincidentPoints") != 0.0;
  // Under MPI, the points a partition copies are merged on gathering, merge setting or not.
  this->MergesPartitionCopies = true;
  this->SnapshotInterval = static_cast<int>(parameterDefault("SnapshotInterval"));
  this->FilterLabel = "Developability Flow";
  this->InvalidMeshMessage = "Cannot run Developability Flow on this mesh";
  this->SurfacesOnlyMessage = "only surfaces flow";
  this->TopologyErrorsAreInternal = true; // the input's topology is validated before Core runs
}

//------------------------------------------------------------------------------
vtkDevelopabilityFlowFilter::~vtkDevelopabilityFlowFilter() = default;

//------------------------------------------------------------------------------
int vtkDevelopabilityFlowFilter::GetNumberOfSnapshots() const
{
  return this->Cache ? static_cast<int>(this->Cache->iterations.size()) : 0;
}

//------------------------------------------------------------------------------
int vtkDevelopabilityFlowFilter::GetSnapshotIteration(int k) const
{
  if (k < 0 || k >= this->GetNumberOfSnapshots())
  {
    return -1;
  }
  return this->Cache->iterations[static_cast<size_t>(k)];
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
  os << indent << "MaximumDisplacement: " << this->MaximumDisplacement << "\n";
  os << indent
     << "FixedPointsArray: " << (this->FixedPointsArray.empty() ? "(none)" : this->FixedPointsArray)
     << "\n";
  os << indent << "MergeCoincidentPoints: " << (this->MergeCoincidentPoints ? "On" : "Off") << "\n";
  os << indent << "SnapshotInterval: " << this->SnapshotInterval
     << (this->SnapshotInterval > 0 ? "" : " (off)") << "\n";
  os << indent << "NumberOfFlowRuns: " << this->NumberOfFlowRuns << "\n";
  os << indent << "NumberOfSnapshots: " << this->GetNumberOfSnapshots() << "\n";
}

//------------------------------------------------------------------------------
int vtkDevelopabilityFlowFilter::RequestInformation(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  using Pipeline = vtkStreamingDemandDrivenPipeline;
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  if (this->SnapshotInterval <= 0)
  {
    // No snapshots: the input's time information passes through, and nothing else.
    vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
    for (vtkInformationDoubleVectorKey* key : { Pipeline::TIME_STEPS(), Pipeline::TIME_RANGE() })
    {
      if (inInfo && inInfo->Has(key))
      {
        outInfo->CopyEntry(inInfo, key);
      }
      else
      {
        outInfo->Remove(key);
      }
    }
    return 1;
  }
  // The snapshot count is known only after the run: advertise every multiple of the interval
  // within the iteration budget (RequestData serves the latest snapshot at or before a time).
  const std::vector<double> times =
    plannedSnapshotTimes(this->SnapshotInterval, this->MaximumIterations, this->SubdivisionLevels);
  outInfo->Set(Pipeline::TIME_STEPS(), times.data(), static_cast<int>(times.size()));
  const double range[2] = { times.front(), times.back() };
  outInfo->Set(Pipeline::TIME_RANGE(), range, 2);
  return 1;
}

//------------------------------------------------------------------------------
int vtkDevelopabilityFlowFilter::RequestUpdateExtent(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (!this->Superclass::RequestUpdateExtent(request, inputVector, outputVector))
  {
    return 0;
  }
  if (this->SnapshotInterval > 0)
  {
    // The requested time counts iterations of this flow: the input is not asked for it, so that
    // scrubbing does not re-execute (or re-time) the upstream pipeline.
    if (vtkInformation* inInfo = inputVector[0]->GetInformationObject(0))
    {
      inInfo->Remove(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
    }
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkDevelopabilityFlowFilter::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (!this->CheckInputAndOutputs(inputVector, outputVector))
  {
    return 0;
  }
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const bool timeRequested = this->SnapshotInterval > 0 && outInfo &&
    outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
  const double requestedTime =
    timeRequested ? outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()) : 0.0;
  if (timeRequested)
  {
    output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), requestedTime);
  }
  // Run the flow unless the cache holds this input and these parameters (e.g. only the requested
  // time changed). Under MPI, on every rank as soon as one rank's input or parameters changed:
  // the run gathers the pieces (vtkDevelopabilityDistributedInput.h).
  const bool cachedHere = this->Cache && this->Cache->reusable && this->Cache->input == input &&
    this->Cache->inputTime == input->GetMTime() && this->GetMTime() < this->Cache->built.GetMTime();
  bool run = !cachedHere;
  try
  {
    run = distributed::onAnyProcess(run);
  }
  catch (const std::exception& error)
  {
    vtkErrorMacro("Developability Flow failed: " << error.what());
    return 0;
  }
  if (run)
  {
    // The superclass gathers the pieces, skips an empty input (nothing cached), calls
    // RequestSurfaceData() and reports its errors (the output is then empty).
    this->Cache.reset();
    if (!this->ExecuteOnWholeSurface(inputVector, outputVector))
    {
      return 0;
    }
  }
  if (!this->Cache)
  {
    return 1; // empty input or no surface cells: empty output
  }

  vtkPolyData* served = this->Cache->result;
  if (this->SnapshotInterval > 0 && !this->Cache->snapshots.empty())
  {
    // The latest snapshot at or before the requested time (the result when no time is asked).
    size_t k = this->Cache->snapshots.size() - 1;
    if (timeRequested)
    {
      const double tolerance = 1e-6 * std::max(1.0, std::abs(requestedTime));
      const auto after = std::upper_bound(this->Cache->iterations.begin(),
        this->Cache->iterations.end(), requestedTime + tolerance,
        [](double time, int iteration) { return time < static_cast<double>(iteration); });
      k = after == this->Cache->iterations.begin()
        ? 0
        : static_cast<size_t>(after - this->Cache->iterations.begin()) - 1;
    }
    served = this->Cache->snapshots[k];
  }
  output->ShallowCopy(served);
  if (timeRequested)
  {
    output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), requestedTime);
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkDevelopabilityFlowFilter::RequestDataOnOtherRank(
  vtkInformationVector** inputVector, vtkInformationVector* vtkNotUsed(outputVector))
{
  // Under MPI the first rank runs the flow on the whole surface and holds the result; the other
  // ranks keep an empty result, keyed like the first rank's by their own piece.
  vtkPolyData* piece = vtkPolyData::GetData(inputVector[0], 0);
  auto cache = std::make_unique<FlowCache>();
  cache->result = vtkSmartPointer<vtkPolyData>::New();
  cache->input = piece;
  cache->inputTime = piece->GetMTime();
  cache->built.Modified();
  this->Cache = std::move(cache);
}

//------------------------------------------------------------------------------
int vtkDevelopabilityFlowFilter::RequestSurfaceData(vtkPolyData* input,
  vtkInformationVector** inputVector, vtkInformationVector* vtkNotUsed(outputVector))
{
  using Internals = vtkDevelopabilityAlgorithmInternals;
  vtkPolyData* piece = vtkPolyData::GetData(inputVector[0], 0); // this rank's part: the cache key
  const conversion::TriangleMeshInput source =
    Internals::ExtractSurface(this, input, this->MergeCoincidentPoints);
  if (source.mesh.empty())
  {
    return 1; // no surface cells: empty output, nothing cached
  }
  if (!Internals::ValidateSurface(
        this, source, this->MergeCoincidentPoints, /*allowZeroAreaTriangles=*/false))
  {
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
  options.maximumDisplacement = this->MaximumDisplacement;
  // "None" is the array chooser's entry for no array (unless the input has an array so named).
  const bool noFixedPoints = this->FixedPointsArray.empty() ||
    (this->FixedPointsArray == NoFixedPointsArray &&
      !input->GetPointData()->GetArray(NoFixedPointsArray));
  if (!noFixedPoints)
  {
    options.fixedVertices = conversion::markedVertices(source, this->FixedPointsArray);
  }

  // Snapshots become outputs as they arrive (their EnergyHistory is set after the run); the
  // final one is the result, built below, superseding a snapshot of the same iteration.
  auto cache = std::make_unique<FlowCache>();
  std::vector<double> snapshotEnergies;
  if (this->SnapshotInterval > 0)
  {
    options.snapshotInterval = this->SnapshotInterval;
    options.onSnapshot = [&](const developability::DevelopabilityFlowSnapshot& snapshot)
    {
      if (!cache->iterations.empty() && cache->iterations.back() == snapshot.iteration)
      {
        cache->iterations.pop_back();
        cache->snapshots.pop_back();
        snapshotEnergies.pop_back();
      }
      vtkSmartPointer<vtkPolyData> mesh;
      if (!snapshot.final)
      {
        const bool changed = snapshot.mesh.faces.rows() != source.mesh.faces.rows() ||
          snapshot.mesh.faces != source.mesh.faces;
        mesh = conversion::buildOutput(source, snapshot.mesh.vertices, snapshot.mesh.faces, input,
          changed ? &snapshot.vertexOrigin : nullptr, changed ? &snapshot.faceOrigin : nullptr);
      }
      cache->iterations.push_back(snapshot.iteration);
      cache->snapshots.push_back(mesh);
      snapshotEnergies.push_back(snapshot.totalEnergy);
      if (mesh)
      {
        addFlowArrays(mesh, snapshot.vertexEnergy, snapshot.gaussianCurvature,
          snapshot.rulingDirection, snapshot.totalEnergy, {}, snapshot.iteration);
      }
    };
  }

  ++this->NumberOfFlowRuns;
  const developability::DevelopabilityFlowResult result =
    developability::runDevelopabilityFlow(source.mesh, options, Internals::MakeProgress(this));

  cache->result = conversion::buildOutput(source, result.mesh.vertices, result.mesh.faces, input,
    result.connectivityChanged ? &result.vertexOrigin : nullptr,
    result.connectivityChanged ? &result.faceOrigin : nullptr);
  addFlowArrays(cache->result, result.vertexEnergy, result.gaussianCurvature,
    result.rulingDirection, result.totalEnergy, result.energyHistory, result.iterations);
  conversion::setFieldArray(
    cache->result, vtkDevelopabilityArrayNames::Evaluations, result.evaluations);
  for (size_t k = 0; k < cache->snapshots.size(); ++k)
  {
    if (!cache->snapshots[k])
    {
      cache->snapshots[k] = cache->result; // the final snapshot
      continue;
    }
    // The energy history up to the snapshot, ending on its own total.
    const size_t count =
      std::min(result.energyHistory.size(), static_cast<size_t>(cache->iterations[k]) + 1);
    std::vector<double> history(result.energyHistory.begin(), result.energyHistory.begin() + count);
    if (!history.empty())
    {
      history.back() = snapshotEnergies[k];
    }
    conversion::setFieldArray(
      cache->snapshots[k], vtkDevelopabilityArrayNames::EnergyHistory, history);
  }
  if (result.aborted)
  {
    vtkWarningMacro("Developability Flow aborted after "
      << result.iterations << " iterations; returning the best mesh so far.");
  }
  else if (result.iterations == 0 && this->MaximumIterations > 0 && source.mesh.numberOfFaces() > 0)
  {
    // No step at all: say why, and what usually causes it.
    const bool isMaxEnergy = this->EnergyType == COMBINATORIAL_MAX ||
      this->EnergyType == COVARIANCE_MAX || this->EnergyType == INTRINSIC_MAX_WIDTH;
    vtkWarningMacro("Developability Flow made no step (stopped by "
      << developability::stopReasonName(result.stopReason) << " at the start, after "
      << result.evaluations << " energy evaluations)"
      << (isMaxEnergy
             ? ": a mesh whose vertex stars are symmetric (e.g. a regular UV sphere) is a critical "
               "point of the max energies, where their gradient leads nowhere downhill. Perturb "
               "the mesh slightly, or flow it first with a non-max energy (e.g. Covariance)."
             : ": the mesh is already at a minimum of the energy within the gradient tolerance, "
               "or no step decreased it."));
  }
  cache->input = piece;
  cache->inputTime = piece->GetMTime();
  cache->built.Modified();
  cache->reusable = !result.aborted;
  this->Cache = std::move(cache);
  return 1;
}
