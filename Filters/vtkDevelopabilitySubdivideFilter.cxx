#include "vtkDevelopabilitySubdivideFilter.h"

#include "vtkDevelopabilityCheckedSetter.h"

#include "vtkDevelopabilityAlgorithmInternals.h"
#include "vtkDevelopabilityMeshConversion.h"

#include "developability/flow/Subdivision.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkFieldData.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <utility>

vtkStandardNewMacro(vtkDevelopabilitySubdivideFilter);

// Numeric properties: clamped to their range, with a warning for values outside it (or NaN).
vtkDevelopabilityCheckedSetterMacro(
  vtkDevelopabilitySubdivideFilter, NumberOfSubdivisions, int, 0, 8);

namespace
{

/// The mesh of @p step with the attributes of @p coarse (the parent level, whose points and
/// triangles are those @p step was computed from): point data copied at the original points and
/// interpolated halfway along the parent edge at the new ones, cell data copied to the children,
/// field data passed.
vtkSmartPointer<vtkPolyData> carryAttributes(
  vtkPolyData* coarse, const developability::SubdivisionStep& step)
{
  vtkSmartPointer<vtkPolyData> fine =
    vtkDevelopabilityMeshConversion::makeTriangleSurface(step.mesh.vertices, step.mesh.faces);

  // Point data: original points first, then the midpoints m = ½(a + b).
  vtkPointData* coarsePD = coarse->GetPointData();
  vtkPointData* finePD = fine->GetPointData();
  const vtkIdType nCoarse = coarse->GetNumberOfPoints();
  const vtkIdType nMidpoints = static_cast<vtkIdType>(step.edgeVertexParents.size());
  finePD->InterpolateAllocate(coarsePD, nCoarse + nMidpoints);
  for (vtkIdType v = 0; v < nCoarse; ++v)
  {
    finePD->CopyData(coarsePD, v, v);
  }
  for (vtkIdType k = 0; k < nMidpoints; ++k)
  {
    const auto& parents = step.edgeVertexParents[k];
    finePD->InterpolateEdge(coarsePD, nCoarse + k, parents[0], parents[1], 0.5);
  }

  // Cell data: each child takes its parent's tuple.
  vtkCellData* coarseCD = coarse->GetCellData();
  vtkCellData* fineCD = fine->GetCellData();
  const vtkIdType nChildren = static_cast<vtkIdType>(step.faceParent.size());
  fineCD->CopyAllocate(coarseCD, nChildren);
  for (vtkIdType c = 0; c < nChildren; ++c)
  {
    fineCD->CopyData(coarseCD, step.faceParent[c], c);
  }

  fine->GetFieldData()->PassData(coarse->GetFieldData());
  return fine;
}

} // namespace

//------------------------------------------------------------------------------
vtkDevelopabilitySubdivideFilter::vtkDevelopabilitySubdivideFilter()
{
  // Every property starts at the default of the Core's parameter table.
  auto parameterDefault = [](const char* name) {
    return vtkDevelopabilityAlgorithmInternals::ParameterDefault("DevelopabilitySubdivide", name);
  };
  this->NumberOfSubdivisions = static_cast<int>(parameterDefault("NumberOfSubdivisions"));
  this->MergeCoincidentPoints = parameterDefault("MergeCoincidentPoints") != 0.0;
  this->FilterLabel = "Developability Subdivide";
  this->InvalidMeshMessage = "Cannot subdivide this mesh";
  this->SurfacesOnlyMessage = "only surfaces are subdivided";
  this->GathersWholeSurface = false;      // local: each piece is subdivided as it is
  this->TopologyErrorsAreInternal = true; // the input's topology is validated before Core runs
}

//------------------------------------------------------------------------------
void vtkDevelopabilitySubdivideFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfSubdivisions: " << this->NumberOfSubdivisions << "\n";
  os << indent << "MergeCoincidentPoints: " << (this->MergeCoincidentPoints ? "On" : "Off") << "\n";
}

//------------------------------------------------------------------------------
int vtkDevelopabilitySubdivideFilter::RequestSurfaceData(vtkPolyData* input,
  vtkInformationVector** vtkNotUsed(inputVector), vtkInformationVector* outputVector)
{
  using Internals = vtkDevelopabilityAlgorithmInternals;
  const vtkDevelopabilityMeshConversion::TriangleMeshInput source =
    Internals::ExtractSurface(this, input, this->MergeCoincidentPoints);
  if (source.mesh.empty())
  {
    return 1; // no surface cells: empty output
  }
  // Subdivision is combinatorial: zero-area triangles are allowed (their children are too).
  if (!Internals::ValidateSurface(
        this, source, this->MergeCoincidentPoints, /*allowZeroAreaTriangles=*/true))
  {
    return 0;
  }

  // Level 0: the triangulated, merged input with the attribute policy of every filter.
  vtkSmartPointer<vtkPolyData> current = vtkDevelopabilityMeshConversion::buildOutput(
    source, source.mesh.vertices, source.mesh.faces, input);
  developability::TriangleMesh mesh = source.mesh;
  const int levels = this->NumberOfSubdivisions;
  // Refused before any work when the result would not fit in memory: the mesh, the VTK output
  // with its interpolated arrays and the previous level, about 128 bytes per final triangle
  // (measured: 743 MB for the 6.8 million triangles of a 5-level bunny).
  developability::requireMemoryForSubdivision(std::to_string(levels) + " levels of subdivision",
    developability::subdivisionCounts(mesh, levels), 128.0);
  for (int level = 0; level < levels; ++level)
  {
    developability::SubdivisionStep step = developability::subdivideMidpointOnce(mesh);
    current = carryAttributes(current, step);
    mesh = std::move(step.mesh);
    if (this->UpdateProgressAndCheckAbort(static_cast<double>(level + 1) / levels) &&
      level + 1 < levels)
    {
      vtkWarningMacro("Developability Subdivide aborted after "
        << level + 1 << " of " << levels << " levels; returning the last completed level.");
      break;
    }
  }
  vtkPolyData::GetData(outputVector, 0)->ShallowCopy(current);
  return 1;
}
