#include "vtkDevelopabilitySeamCutFilter.h"

#include "vtkDevelopabilityCheckedSetter.h"

#include "vtkDevelopabilityAlgorithmInternals.h"
#include "vtkDevelopabilityArrayNames.h"
#include "vtkDevelopabilityMeshConversion.h"

#include "developability/Errors.h"
#include "developability/cut/SeamCut.h"
#include "developability/energy/Energy.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <string>
#include <vector>

vtkStandardNewMacro(vtkDevelopabilitySeamCutFilter);

// Numeric properties: clamped to their range, with a warning for values outside it (or NaN).
vtkDevelopabilityCheckedSetterMacro(vtkDevelopabilitySeamCutFilter, CutMode, int,
  vtkDevelopabilitySeamCutFilter::SEAMS, vtkDevelopabilitySeamCutFilter::PUNCTURES);
vtkDevelopabilityCheckedSetterMacro(
  vtkDevelopabilitySeamCutFilter, EnergyThreshold, double, 0.0, 1e9);
vtkDevelopabilityCheckedSetterMacro(
  vtkDevelopabilitySeamCutFilter, AngleDefectThreshold, double, 0.0, 1e9);
vtkDevelopabilityCheckedSetterMacro(vtkDevelopabilitySeamCutFilter, EnergyType, int,
  vtkDevelopabilitySeamCutFilter::COVARIANCE, vtkDevelopabilitySeamCutFilter::INTRINSIC_MAX_WIDTH);
vtkDevelopabilityCheckedSetterMacro(vtkDevelopabilitySeamCutFilter, LengthWeight, double, 0.0, 1e9);
vtkDevelopabilityCheckedSetterMacro(vtkDevelopabilitySeamCutFilter, RulingWeight, double, 0.0, 1e9);

static_assert(static_cast<int>(developability::EnergyType::Covariance) ==
      vtkDevelopabilitySeamCutFilter::COVARIANCE &&
    static_cast<int>(developability::EnergyType::IntrinsicMaxWidth) ==
      vtkDevelopabilitySeamCutFilter::INTRINSIC_MAX_WIDTH,
  "EnergyTypes must keep the Core's values");
static_assert(
  static_cast<int>(developability::CutMode::Seams) == vtkDevelopabilitySeamCutFilter::SEAMS &&
    static_cast<int>(developability::CutMode::Punctures) ==
      vtkDevelopabilitySeamCutFilter::PUNCTURES,
  "CutModes must number the modes as developability::CutMode does");

namespace
{

namespace conversion = vtkDevelopabilityMeshConversion;
using developability::Index;

/// The numeric point array @p name of the triangulated input, or nullptr when there is none.
/// Throws InvalidInputError when it exists with another number of components than @p components.
vtkDataArray* pointArrayWithComponents(
  const conversion::TriangleMeshInput& source, const char* name, int components)
{
  vtkDataArray* array = source.triangles->GetPointData()->GetArray(name);
  if (array && array->GetNumberOfComponents() != components)
  {
    throw developability::InvalidInputError("the input point array '" + std::string(name) +
      "' has " + std::to_string(array->GetNumberOfComponents()) + " components, expected " +
      std::to_string(components));
  }
  return array;
}

/// Per mesh vertex, the tuple of @p array at the input point the vertex represents. Throws
/// InvalidInputError naming the array when a sampled value is NaN or Inf.
Eigen::MatrixXd sampleAtMeshVertices(
  const conversion::TriangleMeshInput& source, vtkDataArray* array)
{
  const int components = array->GetNumberOfComponents();
  Eigen::MatrixXd values(static_cast<Eigen::Index>(source.meshToInputPoint.size()), components);
  for (size_t v = 0; v < source.meshToInputPoint.size(); ++v)
  {
    for (int c = 0; c < components; ++c)
    {
      values(static_cast<Eigen::Index>(v), c) = array->GetComponent(source.meshToInputPoint[v], c);
    }
  }
  const Eigen::Index nonFinite = (!values.array().isFinite()).rowwise().any().count();
  if (nonFinite > 0)
  {
    throw developability::InvalidInputError("the input point array '" +
      std::string(array->GetName()) + "' has NaN/Inf values at " + std::to_string(nonFinite) +
      (nonFinite == 1 ? " point" : " points"));
  }
  return values;
}

/// Restores on @p output the point and cell normals that buildOutput() drops: cutting moves no
/// point and changes no triangle, so the input's normals stay valid. @p pointOrigin gives, for
/// each output point, the mesh vertex of @p source it is a copy of.
void carryNormals(const conversion::TriangleMeshInput& source, vtkPolyData* output,
  const std::vector<Index>& pointOrigin)
{
  if (vtkDataArray* normals = source.triangles->GetPointData()->GetNormals())
  {
    auto copied = vtkSmartPointer<vtkDataArray>::Take(normals->NewInstance());
    copied->SetName(normals->GetName());
    copied->SetNumberOfComponents(normals->GetNumberOfComponents());
    copied->SetNumberOfTuples(static_cast<vtkIdType>(pointOrigin.size()));
    for (size_t p = 0; p < pointOrigin.size(); ++p)
    {
      copied->SetTuple(static_cast<vtkIdType>(p), source.meshToInputPoint[pointOrigin[p]], normals);
    }
    output->GetPointData()->SetNormals(copied);
  }
  vtkDataArray* cellNormals = source.triangles->GetCellData()->GetNormals();
  if (cellNormals && cellNormals->GetNumberOfTuples() == output->GetNumberOfCells())
  {
    auto copied = vtkSmartPointer<vtkDataArray>::Take(cellNormals->NewInstance());
    copied->DeepCopy(cellNormals);
    output->GetCellData()->SetNormals(copied);
  }
}

/// The per-vertex quantities the cut uses, from the input's arrays or evaluated like
/// Developability Flow with MaximumIterations = 0.
struct CutInputs
{
  Eigen::VectorXd vertexEnergy;
  Eigen::MatrixX3d rulingDirection;
  bool energyComputed = false;
  bool rulingsComputed = false;
  bool curvatureComputed = false; ///< the input lacks GaussianCurvature and it was evaluated
  Eigen::VectorXd gaussianCurvature;
};

/// Adds to @p output the arrays computed for @p inputs (those the input lacked), sampled at the
/// mesh vertex @p pointOrigin[p] of each output point p.
void addComputedArrays(
  const CutInputs& inputs, vtkPolyData* output, const std::vector<Index>& pointOrigin)
{
  const Eigen::Index n = static_cast<Eigen::Index>(pointOrigin.size());
  if (inputs.energyComputed)
  {
    Eigen::VectorXd energy(n);
    for (Eigen::Index p = 0; p < n; ++p)
    {
      energy[p] = inputs.vertexEnergy[pointOrigin[p]];
    }
    conversion::setPointArray(output, vtkDevelopabilityArrayNames::DevelopabilityEnergy, energy);
  }
  if (inputs.curvatureComputed)
  {
    Eigen::VectorXd curvature(n);
    for (Eigen::Index p = 0; p < n; ++p)
    {
      curvature[p] = inputs.gaussianCurvature[pointOrigin[p]];
    }
    conversion::setPointArray(output, vtkDevelopabilityArrayNames::GaussianCurvature, curvature);
  }
  if (inputs.rulingsComputed)
  {
    Eigen::MatrixX3d rulings(n, 3);
    for (Eigen::Index p = 0; p < n; ++p)
    {
      rulings.row(p) = inputs.rulingDirection.row(pointOrigin[p]);
    }
    conversion::setPointArray(output, vtkDevelopabilityArrayNames::RulingDirection, rulings);
  }
}

/// The summary field arrays of both ports.
void addSummary(vtkPolyData* output, const developability::SeamCutResult& result)
{
  conversion::setFieldArray(
    output, vtkDevelopabilityArrayNames::NumberOfPieces, static_cast<int>(result.numberOfPieces));
  conversion::setFieldArray(
    output, vtkDevelopabilityArrayNames::SeamLength, std::vector<double>{ result.seamLength });
  conversion::setFieldArray(output, vtkDevelopabilityArrayNames::NumberOfPunctures,
    static_cast<int>(result.punctures.size()));
  conversion::setFieldArray(
    output, vtkDevelopabilityArrayNames::PieceCurvature, result.pieceCurvature);
}

/// Port 1: one polyline per seam, over the input points it passes through (each once, in order of
/// first appearance), with the input's point data, vtkOriginalPointIds and Length.
vtkSmartPointer<vtkPolyData> buildSeams(const conversion::TriangleMeshInput& source,
  const developability::SeamCutResult& result, const CutInputs& inputs)
{
  std::vector<vtkIdType> seamPoint(source.mesh.vertices.rows(), -1);
  std::vector<Index> pointOrigin; // for each seam point, its mesh vertex
  vtkNew<vtkCellArray> lines;
  for (const std::vector<Index>& seam : result.seams)
  {
    lines->InsertNextCell(static_cast<vtkIdType>(seam.size()));
    for (const Index v : seam)
    {
      if (seamPoint[v] < 0)
      {
        seamPoint[v] = static_cast<vtkIdType>(pointOrigin.size());
        pointOrigin.push_back(v);
      }
      lines->InsertCellPoint(seamPoint[v]);
    }
  }

  auto seams = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(pointOrigin.size()));
  for (size_t p = 0; p < pointOrigin.size(); ++p)
  {
    const Eigen::Index v = pointOrigin[p];
    points->SetPoint(static_cast<vtkIdType>(p), source.mesh.vertices(v, 0),
      source.mesh.vertices(v, 1), source.mesh.vertices(v, 2));
  }
  seams->SetPoints(points);
  seams->SetLines(lines);

  // Point data: the input's, from the point each seam point is (normals are meaningless here).
  vtkPointData* inPD = source.triangles->GetPointData();
  vtkPointData* outPD = seams->GetPointData();
  outPD->CopyNormalsOff();
  outPD->CopyAllocate(inPD, static_cast<vtkIdType>(pointOrigin.size()));
  std::vector<vtkIdType> originalIds(pointOrigin.size());
  for (size_t p = 0; p < pointOrigin.size(); ++p)
  {
    originalIds[p] = source.meshToInputPoint[pointOrigin[p]];
    outPD->CopyData(inPD, originalIds[p], static_cast<vtkIdType>(p));
  }
  addComputedArrays(inputs, seams, pointOrigin);
  conversion::setPointIdArray(seams, vtkDevelopabilityArrayNames::vtkOriginalPointIds, originalIds);
  conversion::setCellArray(seams, vtkDevelopabilityArrayNames::Length, result.seamLengths);
  addSummary(seams, result);
  return seams;
}

} // namespace

//------------------------------------------------------------------------------
vtkDevelopabilitySeamCutFilter::vtkDevelopabilitySeamCutFilter()
{
  // Every property starts at the default of the Core's parameter table.
  auto parameterDefault = [](const char* name)
  { return vtkDevelopabilityAlgorithmInternals::ParameterDefault("DevelopabilitySeamCut", name); };
  this->CutMode = static_cast<int>(parameterDefault("CutMode"));
  this->EnergyThreshold = parameterDefault("EnergyThreshold");
  this->AngleDefectThreshold = parameterDefault("AngleDefectThreshold");
  this->EnergyType = static_cast<int>(parameterDefault("EnergyType"));
  this->LengthWeight = parameterDefault("LengthWeight");
  this->RulingWeight = parameterDefault("RulingWeight");
  this->MergeCoincidentPoints = parameterDefault("MergeCoincidentPoints") != 0.0;
  // Under MPI, the points a partition copies are merged on gathering, merge setting or not.
  this->MergesPartitionCopies = true;
  this->SetNumberOfOutputPorts(2);
  this->FilterLabel = "Developability Seam Cut";
  this->InvalidMeshMessage = "Cannot cut this mesh";
  this->SurfacesOnlyMessage = "only surfaces are cut";
}

//------------------------------------------------------------------------------
const char* vtkDevelopabilitySeamCutFilter::GetCutModeName(int mode)
{
  return developability::cutModeName(static_cast<developability::CutMode>(mode));
}

//------------------------------------------------------------------------------
int vtkDevelopabilitySeamCutFilter::GetCutModeFromName(const char* name)
{
  developability::CutMode mode;
  if (!name || !developability::parseCutMode(name, mode))
  {
    return -1;
  }
  return static_cast<int>(mode);
}

//------------------------------------------------------------------------------
void vtkDevelopabilitySeamCutFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "CutMode: " << this->CutMode << " (" << GetCutModeName(this->CutMode) << ")\n";
  os << indent << "EnergyThreshold: " << this->EnergyThreshold << "\n";
  os << indent << "AngleDefectThreshold: " << this->AngleDefectThreshold << "\n";
  os << indent << "EnergyType: " << this->EnergyType << " (" << GetEnergyTypeName(this->EnergyType)
     << ", used when the input has no " << vtkDevelopabilityArrayNames::DevelopabilityEnergy
     << ")\n";
  os << indent << "LengthWeight: " << this->LengthWeight << "\n";
  os << indent << "RulingWeight: " << this->RulingWeight << "\n";
  os << indent << "MergeCoincidentPoints: " << (this->MergeCoincidentPoints ? "On" : "Off") << "\n";
}

//------------------------------------------------------------------------------
int vtkDevelopabilitySeamCutFilter::RequestSurfaceData(vtkPolyData* input,
  vtkInformationVector** vtkNotUsed(inputVector), vtkInformationVector* outputVector)
{
  using Internals = vtkDevelopabilityAlgorithmInternals;
  this->UpdateProgress(0.0);
  const conversion::TriangleMeshInput source =
    Internals::ExtractSurface(this, input, this->MergeCoincidentPoints);
  if (source.mesh.empty())
  {
    return 1; // no surface cells: empty outputs
  }

  // E_i and r_i: from the input's arrays, or evaluated on the (already validated) mesh.
  CutInputs inputs;
  vtkDataArray* energyArray =
    pointArrayWithComponents(source, vtkDevelopabilityArrayNames::DevelopabilityEnergy, 1);
  vtkDataArray* rulingArray =
    pointArrayWithComponents(source, vtkDevelopabilityArrayNames::RulingDirection, 3);
  const bool evaluate = !energyArray || !rulingArray;

  // The cut itself allows zero-area triangles; evaluating the energy does not.
  if (!Internals::ValidateSurface(
        this, source, this->MergeCoincidentPoints, /*allowZeroAreaTriangles=*/!evaluate))
  {
    return 0;
  }

  if (evaluate)
  {
    const developability::DevelopabilityEvaluation evaluated =
      developability::evaluateDevelopability(
        source.mesh, static_cast<developability::EnergyType>(this->EnergyType));
    if (!energyArray)
    {
      inputs.vertexEnergy = evaluated.vertexEnergy;
      inputs.energyComputed = true;
    }
    if (!rulingArray)
    {
      inputs.rulingDirection = evaluated.rulingDirection;
      inputs.rulingsComputed = true;
    }
    if (!source.triangles->GetPointData()->GetArray(vtkDevelopabilityArrayNames::GaussianCurvature))
    {
      inputs.gaussianCurvature = evaluated.gaussianCurvature;
      inputs.curvatureComputed = true;
    }
  }
  if (energyArray)
  {
    inputs.vertexEnergy = sampleAtMeshVertices(source, energyArray).col(0);
  }
  if (rulingArray)
  {
    inputs.rulingDirection = sampleAtMeshVertices(source, rulingArray);
  }
  if (this->UpdateProgressAndCheckAbort(0.4))
  {
    vtkWarningMacro("Developability Seam Cut aborted before cutting: the outputs are empty.");
    return 1;
  }

  developability::SeamCutOptions options;
  options.cutMode = static_cast<developability::CutMode>(this->CutMode);
  options.energyThreshold = this->EnergyThreshold;
  options.angleDefectThreshold = this->AngleDefectThreshold;
  options.lengthWeight = this->LengthWeight;
  options.rulingWeight = this->RulingWeight;
  const developability::SeamCutResult result = developability::cutAlongSeams(source.mesh,
    inputs.vertexEnergy, inputs.rulingDirection, options, Internals::MakeProgress(this, 0.4, 0.9));
  this->UpdateProgress(0.9);

  // Port 0: the cut mesh, attributes copied from the point each copy comes from.
  vtkSmartPointer<vtkPolyData> cut = conversion::buildOutput(
    source, result.mesh.vertices, result.mesh.faces, input, &result.originalVertex, nullptr);
  carryNormals(source, cut, result.originalVertex);
  addComputedArrays(inputs, cut, result.originalVertex);
  std::vector<vtkIdType> originalIds(result.originalVertex.size());
  for (size_t p = 0; p < originalIds.size(); ++p)
  {
    originalIds[p] = source.meshToInputPoint[result.originalVertex[p]];
  }
  conversion::setPointIdArray(cut, vtkDevelopabilityArrayNames::vtkOriginalPointIds, originalIds);
  conversion::setCellArray(cut, vtkDevelopabilityArrayNames::PatchId, result.patchId);
  addSummary(cut, result);

  // Port 1: the seam polylines.
  vtkSmartPointer<vtkPolyData> seams = buildSeams(source, result, inputs);

  vtkPolyData::GetData(outputVector, 0)->ShallowCopy(cut);
  vtkPolyData::GetData(outputVector, 1)->ShallowCopy(seams);
  this->UpdateProgress(1.0);
  return 1;
}
