#include "vtkDevelopabilityFlattenFilter.h"

#include "vtkDevelopabilityCheckedSetter.h"

#include "vtkDevelopabilityAlgorithmInternals.h"
#include "vtkDevelopabilityArrayNames.h"
#include "vtkDevelopabilityMeshConversion.h"

#include "developability/flatten/Flatten.h"

#include "vtkCellData.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <map>
#include <stdexcept>
#include <unordered_map>
#include <vector>

vtkStandardNewMacro(vtkDevelopabilityFlattenFilter);

// Numeric properties: clamped to their range, with a warning for values outside it (or NaN).
vtkDevelopabilityCheckedSetterMacro(vtkDevelopabilityFlattenFilter, PieceMargin, double, 0.0, 10.0);
vtkDevelopabilityCheckedSetterMacro(vtkDevelopabilityFlattenFilter, BoundaryMode, int,
  vtkDevelopabilityFlattenFilter::BOUNDARY_LENGTHS,
  vtkDevelopabilityFlattenFilter::BOUNDARY_ANGLES);
vtkDevelopabilityCheckedSetterMacro(
  vtkDevelopabilityFlattenFilter, CrackTolerance, double, 0.0, 1.0);
vtkDevelopabilityCheckedSetterMacro(
  vtkDevelopabilityFlattenFilter, DistortionTolerance, double, 0.0, 1.0);

static_assert(developability::FlattenOptions{}.pieceMargin == 0.05 &&
    developability::FlattenOptions{}.resolveOverlaps &&
    developability::FlattenOptions{}.boundaryMode ==
      developability::BoundaryMode::BoundaryLengths &&
    developability::FlattenOptions{}.glueCracks &&
    developability::FlattenOptions{}.crackTolerance == 0.02 &&
    developability::FlattenOptions{}.mergePieces,
  "the PieceMargin, ResolveOverlaps, BoundaryMode, GlueCracks, CrackTolerance and MergePieces "
  "defaults of "
  "vtkDevelopabilityFlattenFilter.h (and Developability.xml) must equal those of FlattenOptions");
static_assert(static_cast<int>(developability::BoundaryMode::BoundaryLengths) ==
      vtkDevelopabilityFlattenFilter::BOUNDARY_LENGTHS &&
    static_cast<int>(developability::BoundaryMode::BoundaryAngles) ==
      vtkDevelopabilityFlattenFilter::BOUNDARY_ANGLES,
  "BoundaryModes must number the modes as developability::BoundaryMode does");

namespace
{

namespace conversion = vtkDevelopabilityMeshConversion;
namespace names = vtkDevelopabilityArrayNames;

/// Removes the active normals of @p attributes, if any (whatever their name).
void removeNormals(vtkDataSetAttributes* attributes)
{
  vtkDataArray* normals = attributes->GetNormals();
  for (int a = 0; normals && a < attributes->GetNumberOfArrays(); ++a)
  {
    if (attributes->GetAbstractArray(a) == normals)
    {
      attributes->RemoveArray(a);
      return;
    }
  }
}

/// Port 0: the triangulated input (its points, triangles, point and cell arrays, normals
/// included: nothing moved) with the points that overlap splitting duplicated, the input's field
/// data, and the flattening's arrays.
vtkSmartPointer<vtkPolyData> buildFlattenedMesh(const conversion::TriangleMeshInput& source,
  vtkPolyData* input, const developability::FlattenResult& result)
{
  vtkSmartPointer<vtkPolyData> mesh;
  bool unchangedPoints = result.mesh.numberOfVertices() == source.mesh.numberOfVertices();
  for (size_t p = 0; unchangedPoints && p < result.originalVertex.size(); ++p)
  {
    unchangedPoints = result.originalVertex[p] == static_cast<developability::Index>(p);
  }
  if (unchangedPoints)
  {
    mesh = vtkSmartPointer<vtkPolyData>::New();
    mesh->SetPoints(source.triangles->GetPoints());
    mesh->SetPolys(source.triangles->GetPolys());
    mesh->GetPointData()->PassData(source.triangles->GetPointData());
  }
  else
  {
    // Glued or split: each point at its input point's position, with that point's data (normals
    // included).
    mesh = conversion::makeTriangleSurface(result.mesh.vertices, result.mesh.faces);
    vtkPointData* inPD = source.triangles->GetPointData();
    vtkPointData* outPD = mesh->GetPointData();
    const vtkIdType nPoints = result.mesh.vertices.rows();
    outPD->CopyAllocate(inPD, nPoints);
    std::vector<vtkIdType> originalIds(static_cast<size_t>(nPoints));
    for (vtkIdType p = 0; p < nPoints; ++p)
    {
      originalIds[p] = source.meshToInputPoint[result.originalVertex[p]];
      outPD->CopyData(inPD, originalIds[p], p);
    }
    // The copies map back to the 3D points (a cut mesh's own vtkOriginalPointIds were just
    // copied). Without that array the points of the input at one position are one 3D point (the
    // two sides of a seam of a cut read from .ply or .obj): its id is the first such input
    // point's, so that the seams of the cutting pattern are found as they would be by position.
    if (!inPD->GetArray(names::vtkOriginalPointIds))
    {
      std::map<std::array<double, 3>, vtkIdType> firstAtPosition;
      for (vtkIdType& id : originalIds)
      {
        std::array<double, 3> x;
        input->GetPoint(id, x.data());
        id = firstAtPosition.emplace(x, id).first->second;
      }
      conversion::setPointIdArray(mesh, names::vtkOriginalPointIds, originalIds);
    }
  }
  mesh->GetCellData()->PassData(source.triangles->GetCellData()); // face f = input triangle f
  mesh->GetFieldData()->PassData(input->GetFieldData());

  // (u, v) per point: the layout at true scale, the active texture coordinates.
  const vtkIdType nPoints = static_cast<vtkIdType>(result.layout.rows());
  vtkNew<vtkDoubleArray> textureCoordinates;
  textureCoordinates->SetName(names::TextureCoordinates);
  textureCoordinates->SetNumberOfComponents(2);
  textureCoordinates->SetNumberOfTuples(nPoints);
  for (vtkIdType p = 0; p < nPoints; ++p)
  {
    const double uv[2] = { result.layout(p, 0), result.layout(p, 1) };
    textureCoordinates->SetTypedTuple(p, uv);
  }
  vtkPointData* pointData = mesh->GetPointData();
  pointData->RemoveArray(names::TextureCoordinates);
  pointData->SetTCoords(textureCoordinates); // replaces the input's active texture coordinates
  conversion::setPointArray(mesh, names::LogConformalFactor, result.logConformalFactor);
  // The active scalars, so that ParaView colours a new Flatten output by the scale distortion.
  pointData->SetActiveScalars(names::LogConformalFactor);

  const auto perFace = [](const Eigen::VectorXd& values)
  { return std::vector<double>(values.data(), values.data() + values.size()); };
  conversion::setCellArray(
    mesh, names::QuasiConformalDistortion, perFace(result.quasiConformalDistortion));
  conversion::setCellArray(mesh, names::AreaDistortion, perFace(result.areaDistortion));
  conversion::setCellArray(mesh, names::PatchId, result.patchId);

  conversion::setFieldArray(mesh, names::MeanAbsLogConformalFactor,
    std::vector<double>{ result.meanAbsLogConformalFactor });
  conversion::setFieldArray(
    mesh, names::MaxAbsLogConformalFactor, std::vector<double>{ result.maxAbsLogConformalFactor });
  conversion::setFieldArray(mesh, names::MaxQuasiConformalDistortion,
    std::vector<double>{ result.maxQuasiConformalDistortion });
  conversion::setFieldArray(
    mesh, names::FlippedTriangles, static_cast<int>(result.flippedTriangles));
  conversion::setFieldArray(mesh, names::NumberOfPieces, static_cast<int>(result.numberOfPieces));
  conversion::setFieldArray(
    mesh, names::OverlappingPieces, static_cast<int>(result.overlappingPieces));
  conversion::setFieldArray(mesh, names::OverlapSplits, static_cast<int>(result.overlapSplits));
  conversion::setFieldArray(mesh, names::DistortionSlits, static_cast<int>(result.distortionSlits));
  conversion::setFieldArray(mesh, names::MergedPieces, static_cast<int>(result.mergedPieces));
  conversion::setFieldArray(mesh, names::GluedCrackEdges, static_cast<int>(result.gluedCrackEdges));
  conversion::setFieldArray(
    mesh, names::GluedCrackLength, std::vector<double>{ result.gluedCrackLength });
  return mesh;
}

/// Which mesh vertices are copies of one 3D point, for crack gluing: the input's
/// vtkOriginalPointIds when it has that array (any integer type), else empty (Core then compares
/// coordinates).
std::vector<developability::Index> crackPointIdentity(
  const conversion::TriangleMeshInput& source, vtkPolyData* input)
{
  vtkDataArray* ids = input->GetPointData()->GetArray(names::vtkOriginalPointIds);
  if (!ids || ids->GetNumberOfComponents() != 1 ||
    ids->GetNumberOfTuples() != input->GetNumberOfPoints())
  {
    return {};
  }
  // Renumber the ids densely (they may exceed the Index range).
  std::unordered_map<long long, developability::Index> dense;
  std::vector<developability::Index> identity(source.meshToInputPoint.size());
  for (size_t v = 0; v < identity.size(); ++v)
  {
    const auto id = static_cast<long long>(ids->GetComponent(source.meshToInputPoint[v], 0));
    identity[v] = dense.emplace(id, static_cast<developability::Index>(dense.size())).first->second;
  }
  return identity;
}

/// Port 1: @p mesh with its points moved to (u, v, 0) and its (now meaningless) normals dropped.
vtkSmartPointer<vtkPolyData> buildLayout(
  vtkPolyData* mesh, const developability::FlattenResult& result)
{
  auto layout = vtkSmartPointer<vtkPolyData>::New();
  layout->ShallowCopy(mesh);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(result.layout.rows()));
  for (Eigen::Index p = 0; p < result.layout.rows(); ++p)
  {
    points->SetPoint(static_cast<vtkIdType>(p), result.layout(p, 0), result.layout(p, 1), 0.0);
  }
  layout->SetPoints(points);
  removeNormals(layout->GetPointData());
  removeNormals(layout->GetCellData());
  return layout;
}

} // namespace

//------------------------------------------------------------------------------
vtkDevelopabilityFlattenFilter::vtkDevelopabilityFlattenFilter()
{
  // Every property starts at the default of the Core's parameter table.
  auto parameterDefault = [](const char* name)
  { return vtkDevelopabilityAlgorithmInternals::ParameterDefault("DevelopabilityFlatten", name); };
  this->PieceMargin = parameterDefault("PieceMargin");
  this->ResolveOverlaps = parameterDefault("ResolveOverlaps") != 0.0;
  this->GlueCracks = parameterDefault("GlueCracks") != 0.0;
  this->CrackTolerance = parameterDefault("CrackTolerance");
  this->DistortionTolerance = parameterDefault("DistortionTolerance");
  this->MergePieces = parameterDefault("MergePieces") != 0.0;
  this->BoundaryMode = static_cast<int>(parameterDefault("BoundaryMode"));
  this->SetNumberOfOutputPorts(2);
  this->FilterLabel = "Developability Flatten";
  this->InvalidMeshMessage = "Cannot flatten this mesh";
  this->SurfacesOnlyMessage = "only surfaces are flattened";
}

//------------------------------------------------------------------------------
const char* vtkDevelopabilityFlattenFilter::GetBoundaryModeName(int mode)
{
  return developability::boundaryModeName(static_cast<developability::BoundaryMode>(mode));
}

//------------------------------------------------------------------------------
int vtkDevelopabilityFlattenFilter::GetBoundaryModeFromName(const char* name)
{
  developability::BoundaryMode mode;
  if (!name || !developability::parseBoundaryMode(name, mode))
  {
    return -1;
  }
  return static_cast<int>(mode);
}

//------------------------------------------------------------------------------
void vtkDevelopabilityFlattenFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PieceMargin: " << this->PieceMargin << "\n";
  os << indent << "ResolveOverlaps: " << (this->ResolveOverlaps ? "On" : "Off") << "\n";
  os << indent << "BoundaryMode: " << this->BoundaryMode << " ("
     << GetBoundaryModeName(this->BoundaryMode) << ")\n";
  os << indent << "GlueCracks: " << (this->GlueCracks ? "On" : "Off") << "\n";
  os << indent << "CrackTolerance: " << this->CrackTolerance << "\n";
  os << indent << "DistortionTolerance: " << this->DistortionTolerance << "\n";
  os << indent << "MergePieces: " << (this->MergePieces ? "On" : "Off") << "\n";
}

//------------------------------------------------------------------------------
int vtkDevelopabilityFlattenFilter::RequestSurfaceData(vtkPolyData* input,
  vtkInformationVector** vtkNotUsed(inputVector), vtkInformationVector* outputVector)
{
  this->UpdateProgress(0.0);
  // Never merge: the duplicated seam points of a cut mesh are the cut.
  const conversion::TriangleMeshInput source =
    vtkDevelopabilityAlgorithmInternals::ExtractSurface(this, input, false);
  if (source.mesh.empty())
  {
    return 1; // no surface cells: empty outputs
  }
  if (this->UpdateProgressAndCheckAbort(0.1))
  {
    vtkWarningMacro("Developability Flatten aborted before flattening: the outputs are empty.");
    return 1;
  }

  // Core validates the mesh and checks that every piece is a disk (TopologyError otherwise).
  developability::FlattenOptions options;
  options.pieceMargin = this->PieceMargin;
  options.resolveOverlaps = this->ResolveOverlaps;
  options.boundaryMode = static_cast<developability::BoundaryMode>(this->BoundaryMode);
  options.glueCracks = this->GlueCracks;
  options.crackTolerance = this->CrackTolerance;
  options.distortionTolerance = this->DistortionTolerance;
  options.mergePieces = this->MergePieces;
  const developability::FlattenResult result =
    developability::flattenPieces(source.mesh, options, crackPointIdentity(source, input),
      vtkDevelopabilityAlgorithmInternals::MakeProgress(this));
  const Eigen::Index nV = result.mesh.vertices.rows();
  const Eigen::Index nF = source.mesh.faces.rows();
  if (result.mesh.faces.rows() != nF ||
    static_cast<Eigen::Index>(result.originalVertex.size()) != nV || result.layout.rows() != nV ||
    result.logConformalFactor.size() != nV ||
    static_cast<Eigen::Index>(result.patchId.size()) != nF ||
    result.quasiConformalDistortion.size() != nF || result.areaDistortion.size() != nF)
  {
    throw std::logic_error("the flattening result does not match the mesh's size");
  }
  if (result.overlappingPieces > 0)
  {
    vtkWarningMacro(<< result.overlappingPieces
                    << (result.overlappingPieces == 1 ? " piece overlaps" : " pieces overlap")
                    << " itself in the layout"
                    << (this->ResolveOverlaps ? " after splitting" : " (ResolveOverlaps is off)")
                    << ".");
  }
  // A mesh whose triangles share no points (an OBJ read with texture seams, an STL, a mesh never
  // cut by Seam Cut) falls apart into one-triangle pieces: a layout (piece merging may join many of
  // them again), but not a pattern anyone wants. Its pieces: the components of the input's
  // triangles by shared points.
  const developability::Index nInputVertices = source.mesh.numberOfVertices();
  std::vector<developability::Index> parent(static_cast<size_t>(nInputVertices));
  for (developability::Index v = 0; v < nInputVertices; ++v)
  {
    parent[v] = v;
  }
  const auto root = [&parent](developability::Index v)
  {
    while (parent[v] != v)
    {
      v = parent[v] = parent[parent[v]];
    }
    return v;
  };
  for (Eigen::Index f = 0; f < nF; ++f)
  {
    for (int k = 1; k < 3; ++k)
    {
      parent[root(source.mesh.faces(f, k))] = root(source.mesh.faces(f, 0));
    }
  }
  std::unordered_map<developability::Index, int> trianglesOfPiece;
  for (Eigen::Index f = 0; f < nF; ++f)
  {
    ++trianglesOfPiece[root(source.mesh.faces(f, 0))];
  }
  long singleTrianglePieces = 0;
  for (const auto& entry : trianglesOfPiece)
  {
    singleTrianglePieces += entry.second == 1 ? 1 : 0;
  }
  const long inputPieces = static_cast<long>(trianglesOfPiece.size());
  // (Seam Cut's output, with its vtkOriginalPointIds, is cut on purpose, whatever its pieces.)
  if (!input->GetPointData()->GetArray(names::vtkOriginalPointIds) && singleTrianglePieces >= 2 &&
    10 * singleTrianglePieces >= inputPieces)
  {
    vtkWarningMacro(<< "Developability Flatten: the input falls apart into " << inputPieces
                    << " pieces, " << singleTrianglePieces
                    << " of them a single triangle: its triangles share few points (Flatten "
                       "never merges coincident points, and the input is not Seam Cut's output)"
                    << "; the layout has " << result.numberOfPieces
                    << (result.numberOfPieces == 1 ? " piece" : " pieces")
                    << ". Cut the mesh into disks with Developability Seam Cut first (it merges "
                       "coincident points) and flatten its output.");
  }
  this->UpdateProgress(0.9);

  vtkSmartPointer<vtkPolyData> mesh = buildFlattenedMesh(source, input, result);
  vtkSmartPointer<vtkPolyData> layout = buildLayout(mesh, result);
  vtkPolyData::GetData(outputVector, 0)->ShallowCopy(mesh);
  vtkPolyData::GetData(outputVector, 1)->ShallowCopy(layout);
  this->UpdateProgress(1.0);
  return 1;
}
