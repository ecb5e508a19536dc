#include "vtkDevelopabilityRulingsFilter.h"

#include "vtkDevelopabilityCheckedSetter.h"

#include "vtkDevelopabilityAlgorithmInternals.h"
#include "vtkDevelopabilityArrayNames.h"
#include "vtkDevelopabilityMeshConversion.h"

#include "developability/Errors.h"
#include "developability/rulings/Rulings.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <string>

vtkStandardNewMacro(vtkDevelopabilityRulingsFilter);

// Numeric properties: clamped to their range, with a warning for values outside it (or NaN).
vtkDevelopabilityCheckedSetterMacro(vtkDevelopabilityRulingsFilter, Spacing, double, 1e-4, 1.0);
vtkDevelopabilityCheckedSetterMacro(
  vtkDevelopabilityRulingsFilter, EnergyThreshold, double, 0.0, 1e9);

//------------------------------------------------------------------------------
vtkDevelopabilityRulingsFilter::vtkDevelopabilityRulingsFilter()
{
  auto parameterDefault = [](const char* name)
  { return vtkDevelopabilityAlgorithmInternals::ParameterDefault("DevelopabilityRulings", name); };
  this->Spacing = parameterDefault("Spacing");
  this->EnergyThreshold = parameterDefault("EnergyThreshold");
  this->FilterLabel = "Developability Rulings";
  this->InvalidMeshMessage = "Cannot trace the rulings of this mesh";
  this->SurfacesOnlyMessage = "rulings are traced on surfaces only";
  this->GathersWholeSurface = false; // local: each piece is traced as it is
}

//------------------------------------------------------------------------------
void vtkDevelopabilityRulingsFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Spacing: " << this->Spacing << "\n";
  os << indent << "EnergyThreshold: " << this->EnergyThreshold << "\n";
}

//------------------------------------------------------------------------------
int vtkDevelopabilityRulingsFilter::RequestSurfaceData(vtkPolyData* input,
  vtkInformationVector** vtkNotUsed(inputVector), vtkInformationVector* outputVector)
{
  using Internals = vtkDevelopabilityAlgorithmInternals;
  namespace names = vtkDevelopabilityArrayNames;
  // The seam copies of a cut mesh are its boundary: never merged.
  const vtkDevelopabilityMeshConversion::TriangleMeshInput source =
    Internals::ExtractSurface(this, input, /*mergeCoincidentPoints=*/false);
  if (source.mesh.empty())
  {
    return 1;
  }
  if (!Internals::ValidateSurface(this, source, false, /*allowZeroAreaTriangles=*/true))
  {
    return 0;
  }
  vtkPointData* pointData = source.triangles->GetPointData();
  vtkDataArray* rulings = pointData->GetArray(names::RulingDirection);
  vtkDataArray* energies = pointData->GetArray(names::DevelopabilityEnergy);
  if (!rulings || rulings->GetNumberOfComponents() != 3 || !energies)
  {
    throw developability::InvalidInputError(std::string("the input lacks the point data ") +
      (rulings && rulings->GetNumberOfComponents() == 3 ? names::DevelopabilityEnergy
                                                        : names::RulingDirection) +
      " of Developability Flow (trace the rulings of the flow's output, or of Seam Cut's or "
      "Flatten's after it)");
  }
  const developability::Index nV = source.mesh.numberOfVertices();
  Eigen::MatrixX3d direction(nV, 3);
  Eigen::VectorXd energy(nV);
  for (developability::Index v = 0; v < nV; ++v)
  {
    const vtkIdType p = source.meshToInputPoint[v];
    double r[3];
    rulings->GetTuple(p, r);
    direction.row(v) << r[0], r[1], r[2];
    energy[v] = energies->GetComponent(p, 0);
  }
  std::vector<developability::Index> patchId;
  vtkDataArray* pieces = source.triangles->GetCellData()->GetArray(names::PatchId);
  if (pieces && pieces->GetNumberOfTuples() == source.mesh.numberOfFaces())
  {
    patchId.resize(static_cast<size_t>(source.mesh.numberOfFaces()));
    for (developability::Index f = 0; f < source.mesh.numberOfFaces(); ++f)
    {
      patchId[f] = static_cast<developability::Index>(pieces->GetComponent(f, 0));
    }
  }
  developability::RulingsOptions options;
  options.spacing = this->Spacing;
  options.energyThreshold = this->EnergyThreshold;
  const developability::RulingsResult traced = developability::traceRulings(
    source.mesh, direction, energy, patchId.empty() ? nullptr : &patchId, options);

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkDoubleArray> length;
  length->SetName("Length");
  vtkNew<vtkIntArray> piece;
  piece->SetName(names::PatchId);
  for (const developability::RulingLine& line : traced.lines)
  {
    lines->InsertNextCell(static_cast<vtkIdType>(line.points.size()));
    for (const Eigen::Vector3d& p : line.points)
    {
      lines->InsertCellPoint(points->InsertNextPoint(p.x(), p.y(), p.z()));
    }
    length->InsertNextValue(line.length);
    piece->InsertNextValue(static_cast<int>(line.piece));
  }
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->SetPoints(points);
  output->SetLines(lines);
  output->GetCellData()->AddArray(length);
  if (!patchId.empty())
  {
    output->GetCellData()->AddArray(piece);
  }
  vtkDevelopabilityMeshConversion::setFieldArray(
    output, "NumberOfRulings", static_cast<int>(traced.lines.size()));
  return 1;
}
