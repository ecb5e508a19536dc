#include "vtkDevelopabilityAlgorithm.h"

#include "vtkDevelopabilityAlgorithmInternals.h"
#include "vtkDevelopabilityDistributedInput.h"

#include "developability/Errors.h"
#include "developability/Parameters.h"
#include "developability/energy/Energy.h"

#include "vtkInformationVector.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <cctype>
#include <chrono>
#include <exception>
#include <memory>
#include <mutex>
#include <set>
#include <string>

//------------------------------------------------------------------------------
vtkDevelopabilityAlgorithm::vtkDevelopabilityAlgorithm() = default;

//------------------------------------------------------------------------------
vtkDevelopabilityAlgorithm::~vtkDevelopabilityAlgorithm() = default;

//------------------------------------------------------------------------------
void vtkDevelopabilityAlgorithm::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

//------------------------------------------------------------------------------
int vtkDevelopabilityAlgorithm::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (!this->CheckInputAndOutputs(inputVector, outputVector))
  {
    return 0;
  }
  return this->ExecuteOnWholeSurface(inputVector, outputVector);
}

//------------------------------------------------------------------------------
void vtkDevelopabilityAlgorithm::RequestDataOnOtherRank(
  vtkInformationVector** vtkNotUsed(inputVector), vtkInformationVector* vtkNotUsed(outputVector))
{
}

//------------------------------------------------------------------------------
bool vtkDevelopabilityAlgorithm::CheckInputAndOutputs(
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  bool present = vtkPolyData::GetData(inputVector[0], 0) != nullptr;
  for (int port = 0; present && port < this->GetNumberOfOutputPorts(); ++port)
  {
    present = vtkPolyData::GetData(outputVector, port) != nullptr;
  }
  if (!present)
  {
    vtkErrorMacro("Missing input or output vtkPolyData.");
  }
  return present;
}

namespace
{
/// The Developability filters computing now in this process (ParaView's builtin session runs
/// them in the GUI's process).
std::mutex executingMutex;
std::set<vtkDevelopabilityAlgorithm*> executingFilters;
} // namespace

//------------------------------------------------------------------------------
vtkDevelopabilityAlgorithm::ExecutingFilter::ExecutingFilter(vtkDevelopabilityAlgorithm* filter)
  : Filter(filter)
{
  const std::lock_guard<std::mutex> lock(executingMutex);
  executingFilters.insert(filter);
}

//------------------------------------------------------------------------------
vtkDevelopabilityAlgorithm::ExecutingFilter::~ExecutingFilter()
{
  {
    const std::lock_guard<std::mutex> lock(executingMutex);
    executingFilters.erase(this->Filter);
  }
  // An abort applies to the run it stopped, not to the next one.
  this->Filter->SetAbortExecute(0);
}

//------------------------------------------------------------------------------
int vtkDevelopabilityAlgorithm::AbortExecutingFilters()
{
  const std::lock_guard<std::mutex> lock(executingMutex);
  for (vtkDevelopabilityAlgorithm* filter : executingFilters)
  {
    filter->SetAbortExecute(1);
  }
  return static_cast<int>(executingFilters.size());
}

//------------------------------------------------------------------------------
int vtkDevelopabilityAlgorithm::ExecuteOnWholeSurface(
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  int status = 0;
  try
  {
    vtkSmartPointer<vtkPolyData> surface = vtkPolyData::GetData(inputVector[0], 0);
    if (this->GathersWholeSurface)
    {
      // Under MPI the first rank computes on the whole surface and holds the result; the outputs
      // of the other ranks stay empty (vtkDevelopabilityDistributedInput.h).
      const vtkDevelopabilityDistributedInput::WholeInput whole =
        vtkDevelopabilityDistributedInput::gatherOnFirstRank(surface, this->MergesPartitionCopies);
      if (!whole.computesHere)
      {
        this->RequestDataOnOtherRank(inputVector, outputVector);
        return 1;
      }
      surface = whole.surface;
      if (whole.partitionCopies > 0 && !whole.partitionCopiesMerged)
      {
        vtkWarningMacro("The input arrives in pieces (e.g. from RedistributeDataSet) that share "
          << whole.partitionCopies
          << " points at equal positions. " << this->FilterLabel
          << " keeps coincident points apart on purpose (it cannot tell the copies a partition "
             "makes from the two sides of a seam), so the partition boundary is cut: give it the "
             "surface in one piece (e.g. not redistributed).");
      }
    }
    if (surface->GetNumberOfPoints() > 0 && surface->GetNumberOfCells() == 0)
    {
      vtkWarningMacro("The input has " << surface->GetNumberOfPoints()
                                       << " points but no polygons: the output is empty ("
                                       << this->FilterLabel
                                       << " needs a surface of triangles or polygons).");
    }
    if (surface->GetNumberOfPoints() == 0 || surface->GetNumberOfCells() == 0)
    {
      return 1; // empty input gives empty outputs
    }
    // ParaView's progress bar shows this text ("Developability Flow (40%)"; the flow adds its
    // stage).
    this->SetProgressText(this->FilterLabel);
    const ExecutingFilter executing(this);
    status = this->RequestSurfaceData(surface, inputVector, outputVector);
  }
  catch (const developability::OperationAborted&)
  {
    vtkWarningMacro(<< this->FilterLabel << " aborted: the outputs are empty.");
    this->InitializeOutputs(outputVector);
    return 1;
  }
  catch (const developability::TopologyError& error)
  {
    if (this->TopologyErrorsAreInternal)
    {
      vtkErrorMacro(<< this->FilterLabel << " failed: " << error.what());
    }
    else
    {
      vtkErrorMacro(<< this->InvalidMeshMessage << ": " << error.what() << ".");
    }
  }
  catch (const developability::InvalidInputError& error)
  {
    vtkErrorMacro(<< this->InvalidMeshMessage << ": " << error.what() << ".");
  }
  catch (const developability::SolverError& error)
  {
    vtkErrorMacro(<< this->FilterLabel << " failed: " << error.what());
  }
  catch (const std::exception& error)
  {
    vtkErrorMacro(<< this->FilterLabel << " failed: " << error.what());
  }
  if (!status)
  {
    this->InitializeOutputs(outputVector);
  }
  return status;
}

//------------------------------------------------------------------------------
bool vtkDevelopabilityAlgorithm::UpdateProgressAndCheckAbort(double fraction)
{
  this->UpdateProgress(fraction);
  return this->GetAbortExecute() != 0;
}

//------------------------------------------------------------------------------
void vtkDevelopabilityAlgorithm::InitializeOutputs(vtkInformationVector* outputVector)
{
  for (int port = 0; port < this->GetNumberOfOutputPorts(); ++port)
  {
    if (vtkPolyData* output = vtkPolyData::GetData(outputVector, port))
    {
      output->Initialize();
    }
  }
}

//------------------------------------------------------------------------------
vtkDevelopabilityMeshConversion::TriangleMeshInput
vtkDevelopabilityAlgorithmInternals::ExtractSurface(
  vtkDevelopabilityAlgorithm* self, vtkPolyData* input, bool mergeCoincidentPoints)
{
  vtkDevelopabilityMeshConversion::TriangleMeshInput source =
    vtkDevelopabilityMeshConversion::extractTriangleMesh(input, mergeCoincidentPoints);
  if (source.ignoredVertexCells > 0 || source.ignoredLineCells > 0)
  {
    vtkWarningWithObjectMacro(self,
      "Ignoring " << source.ignoredVertexCells << " vertex cells and " << source.ignoredLineCells
                  << " line cells: " << self->SurfacesOnlyMessage << ".");
  }
  if (source.mesh.empty() && source.ignoredVertexCells + source.ignoredLineCells == 0)
  {
    vtkWarningWithObjectMacro(self,
      "The input has " << input->GetNumberOfPoints()
                       << " points but no polygons: the output is empty (" << self->FilterLabel
                       << " needs a surface of triangles or polygons).");
  }
  const vtkDevelopabilityMeshConversion::TriangulationReport& triangulation = source.triangulation;
  if (triangulation.fans > 0)
  {
    vtkWarningWithObjectMacro(self,
      << triangulation.fans << " of the " << triangulation.polygons
      << " polygons triangulated cross themselves on their best-fit plane (or have collinear "
         "corners): each became a fan of triangles from its corner with the shortest diagonals.");
  }
  if (triangulation.repeatedCorners > 0)
  {
    vtkWarningWithObjectMacro(self,
      << triangulation.repeatedCorners
      << " polygons repeat a corner next to itself: each repeat was read as one corner.");
  }
  return source;
}

//------------------------------------------------------------------------------
bool vtkDevelopabilityAlgorithmInternals::ValidateSurface(vtkDevelopabilityAlgorithm* self,
  const vtkDevelopabilityMeshConversion::TriangleMeshInput& source, bool mergeCoincidentPoints,
  bool allowZeroAreaTriangles)
{
  developability::MeshValidationReport report = developability::validateTriangleMesh(source.mesh);
  if (allowZeroAreaTriangles)
  {
    report.zeroAreaFaces = 0;
  }
  if (report.isValid())
  {
    return true;
  }
  // Non-manifold points the merge of coincident points made (parts touching at a point or an
  // edge of equal positions) are named as such.
  std::string cause;
  const developability::Index mergedProblems = report.nonManifoldVertices + report.nonManifoldEdges;
  if (mergeCoincidentPoints && source.mergedPoints > 0 && mergedProblems > 0)
  {
    developability::TriangleMesh unmerged;
    vtkPolyData* triangles = source.triangles;
    unmerged.vertices.resize(triangles->GetNumberOfPoints(), 3);
    for (vtkIdType p = 0; p < triangles->GetNumberOfPoints(); ++p)
    {
      double x[3];
      triangles->GetPoint(p, x);
      unmerged.vertices.row(p) << x[0], x[1], x[2];
    }
    unmerged.faces.resize(triangles->GetNumberOfPolys(), 3);
    vtkIdType count = 0;
    const vtkIdType* ids = nullptr;
    vtkIdType f = 0;
    vtkCellArray* polys = triangles->GetPolys();
    for (polys->InitTraversal(); polys->GetNextCell(count, ids) && count == 3; ++f)
    {
      unmerged.faces.row(f) << static_cast<int>(ids[0]), static_cast<int>(ids[1]),
        static_cast<int>(ids[2]);
    }
    const developability::MeshValidationReport apart = developability::validateTriangleMesh(unmerged);
    const developability::Index apartProblems = apart.nonManifoldVertices + apart.nonManifoldEdges;
    if (f == unmerged.faces.rows() && apartProblems < mergedProblems)
    {
      cause = " (" + std::to_string(mergedProblems - apartProblems) +
        " of them made by merging the input's coincident points: parts of the surface touch "
        "there; with MergeCoincidentPoints off they stay apart)";
    }
  }
  vtkErrorWithObjectMacro(self, << self->InvalidMeshMessage << ": " << report.describe() << cause
                                << (mergeCoincidentPoints ? "" : " (MergeCoincidentPoints is off)")
                                << ".");
  return false;
}

//------------------------------------------------------------------------------
developability::Progress vtkDevelopabilityAlgorithmInternals::MakeProgress(
  vtkDevelopabilityAlgorithm* self, double start, double end)
{
  using Clock = std::chrono::steady_clock;
  const auto lastEvent = std::make_shared<Clock::time_point>(Clock::now());
  developability::Progress progress;
  progress.report = [self, start, end, lastEvent](double fraction)
  {
    self->UpdateProgress(start + (end - start) * fraction);
    *lastEvent = Clock::now();
  };
  progress.shouldAbort = [self, lastEvent]()
  {
    const Clock::time_point now = Clock::now();
    if (now - *lastEvent > std::chrono::milliseconds(100))
    {
      self->UpdateProgress(self->GetProgress()); // VTK sends the event also for an equal value
      *lastEvent = now;
    }
    return self->GetAbortExecute() != 0;
  };
  progress.stage = [self](const std::string& stage)
  { self->SetProgressText((std::string(self->FilterLabel) + ": " + stage).c_str()); };
  return progress;
}

//------------------------------------------------------------------------------
double vtkDevelopabilityAlgorithmInternals::ParameterDefault(
  const char* algorithm, const char* name)
{
  return developability::findParameter(algorithm, name).defaultValue;
}

//------------------------------------------------------------------------------
const char* vtkDevelopabilityAlgorithm::GetEnergyTypeName(int energyType)
{
  return developability::energyTypeName(static_cast<developability::EnergyType>(energyType));
}

//------------------------------------------------------------------------------
int vtkDevelopabilityAlgorithm::GetEnergyTypeFromName(const char* name)
{
  developability::EnergyType type;
  if (!name || !developability::parseEnergyType(name, type) ||
    !developability::isEnergyTypeImplemented(type))
  {
    return -1;
  }
  return static_cast<int>(type);
}
