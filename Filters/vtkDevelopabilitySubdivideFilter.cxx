#include "vtkDevelopabilitySubdivideFilter.h"

#include "vtkDevelopabilityMeshConversion.h"

#include "developability/Errors.h"

#include "developability/flow/Subdivision.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <exception>
#include <utility>

vtkStandardNewMacro(vtkDevelopabilitySubdivideFilter);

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
vtkDevelopabilitySubdivideFilter::vtkDevelopabilitySubdivideFilter() = default;

//------------------------------------------------------------------------------
void vtkDevelopabilitySubdivideFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfSubdivisions: " << this->NumberOfSubdivisions << "\n";
  os << indent << "MergeCoincidentPoints: " << (this->MergeCoincidentPoints ? "On" : "Off") << "\n";
}

//------------------------------------------------------------------------------
int vtkDevelopabilitySubdivideFilter::RequestData(vtkInformation* vtkNotUsed(request),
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
                                  << source.ignoredLineCells
                                  << " line cells: only surfaces are subdivided.");
    }
    if (source.mesh.empty())
    {
      return 1; // no surface cells: empty output
    }
    // Subdivision is combinatorial: zero-area triangles are allowed (their children are too).
    developability::MeshValidationReport report = developability::validateTriangleMesh(source.mesh);
    report.zeroAreaFaces = 0;
    if (!report.isValid())
    {
      vtkErrorMacro("Cannot subdivide this mesh: "
        << report.describe()
        << (this->MergeCoincidentPoints ? "" : " (MergeCoincidentPoints is off)") << ".");
      return 0;
    }

    // Level 0: the triangulated, merged input with the attribute policy of every filter.
    vtkSmartPointer<vtkPolyData> current =
      conversion::buildOutput(source, source.mesh.vertices, source.mesh.faces, input);
    developability::TriangleMesh mesh = source.mesh;
    const int levels = this->NumberOfSubdivisions;
    for (int level = 0; level < levels; ++level)
    {
      developability::SubdivisionStep step = developability::subdivideMidpointOnce(mesh);
      current = carryAttributes(current, step);
      mesh = std::move(step.mesh);
      this->UpdateProgress(static_cast<double>(level + 1) / levels);
      if (this->GetAbortExecute() && level + 1 < levels)
      {
        vtkWarningMacro("Developability Subdivide aborted after "
          << level + 1 << " of " << levels << " levels; returning the last completed level.");
        break;
      }
    }
    output->ShallowCopy(current);
  }
  catch (const developability::InvalidInputError& error)
  {
    vtkErrorMacro("Cannot subdivide this mesh: " << error.what() << ".");
    output->Initialize();
    return 0;
  }
  catch (const std::exception& error)
  {
    vtkErrorMacro("Developability Subdivide failed: " << error.what());
    output->Initialize();
    return 0;
  }
  return 1;
}
