#include "vtkDevelopabilityMeshConversion.h"

#include "vtkDevelopabilityArrayNames.h"

#include "developability/Errors.h"
#include "developability/mesh/PolygonTriangulation.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <array>
#include <cmath>
#include <map>
#include <string>

namespace vtkDevelopabilityMeshConversion
{

vtkSmartPointer<vtkPolyData> triangulatePolygons(vtkPolyData* input, TriangulationReport* report)
{
  TriangulationReport counts;
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->SetPoints(input->GetPoints());
  surface->GetPointData()->PassData(input->GetPointData());
  const vtkIdType nPoints = input->GetNumberOfPoints();
  Eigen::MatrixX3d points(nPoints, 3);
  for (vtkIdType p = 0; p < nPoints; ++p)
  {
    double x[3];
    input->GetPoint(p, x);
    points.row(p) << x[0], x[1], x[2];
  }
  vtkNew<vtkCellArray> triangles;
  // The triangles' source cells (cell data order: verts, lines, polys, strips).
  std::vector<vtkIdType> sourceCell;
  triangles->AllocateEstimate(input->GetNumberOfPolys(), 3);
  auto addTriangle = [&](vtkIdType a, vtkIdType b, vtkIdType c, vtkIdType cell)
  {
    const vtkIdType ids[3] = { a, b, c };
    triangles->InsertNextCell(3, ids);
    sourceCell.push_back(cell);
  };
  const vtkIdType firstPoly = input->GetNumberOfVerts() + input->GetNumberOfLines();
  vtkIdType count = 0;
  const vtkIdType* ids = nullptr;
  vtkIdType polygon = 0;
  vtkCellArray* polys = input->GetPolys();
  std::vector<developability::Index> corners;
  for (polys->InitTraversal(); polys->GetNextCell(count, ids); ++polygon)
  {
    const vtkIdType cell = firstPoly + polygon;
    if (count == 3)
    {
      addTriangle(ids[0], ids[1], ids[2], cell);
      continue;
    }
    corners.clear();
    for (vtkIdType k = 0; k < count; ++k)
    {
      if (ids[k] < 0 || ids[k] >= nPoints)
      {
        throw developability::InvalidInputError("polygon " + std::to_string(polygon) +
          " (cell " + std::to_string(cell) + ") names point " + std::to_string(ids[k]) + " of " +
          std::to_string(nPoints));
      }
      if (k == 0 || ids[k] != ids[k - 1])
      {
        corners.push_back(static_cast<developability::Index>(ids[k]));
      }
    }
    while (corners.size() > 1 && corners.front() == corners.back())
    {
      corners.pop_back();
    }
    if (static_cast<vtkIdType>(corners.size()) < count)
    {
      ++counts.repeatedCorners;
    }
    try
    {
      developability::PolygonTriangulationMethod method;
      for (const auto& t : developability::polygonTriangles(points, corners, &method))
      {
        addTriangle(t[0], t[1], t[2], cell);
      }
      counts.polygons += corners.size() > 3;
      counts.fans += method == developability::PolygonTriangulationMethod::Fan;
    }
    catch (const developability::InvalidInputError& error)
    {
      throw developability::InvalidInputError("polygon " + std::to_string(polygon) + " (cell " +
        std::to_string(cell) + ", " + std::to_string(count) + " corners) cannot be triangulated: " +
        error.what());
    }
  }
  const vtkIdType firstStrip = firstPoly + input->GetNumberOfPolys();
  vtkIdType strip = 0;
  vtkCellArray* strips = input->GetStrips();
  for (strips->InitTraversal(); strips->GetNextCell(count, ids); ++strip)
  {
    for (vtkIdType k = 0; k + 2 < count; ++k)
    {
      const vtkIdType a = ids[k];
      const vtkIdType b = ids[k + 1];
      const vtkIdType c = ids[k + 2];
      if (a == b || b == c || a == c)
      {
        continue;
      }
      if (k % 2 == 0)
      {
        addTriangle(a, b, c, firstStrip + strip);
      }
      else
      {
        addTriangle(b, a, c, firstStrip + strip);
      }
      ++counts.stripTriangles;
    }
  }
  surface->SetPolys(triangles);
  vtkCellData* inCD = input->GetCellData();
  vtkCellData* outCD = surface->GetCellData();
  const vtkIdType nTriangles = static_cast<vtkIdType>(sourceCell.size());
  outCD->CopyAllocate(inCD, nTriangles);
  for (vtkIdType t = 0; t < nTriangles; ++t)
  {
    outCD->CopyData(inCD, sourceCell[t], t);
  }
  if (report)
  {
    *report = counts;
  }
  return surface;
}

TriangleMeshInput extractTriangleMesh(vtkPolyData* input, bool mergeCoincidentPoints)
{
  TriangleMeshInput result;
  result.ignoredVertexCells = input->GetNumberOfVerts();
  result.ignoredLineCells = input->GetNumberOfLines();
  // Triangles only: polygons and strips triangulated, vertex and line cells left out.
  result.triangles = triangulatePolygons(input, &result.triangulation);

  vtkPolyData* triangles = result.triangles;
  const vtkIdType nPoints = triangles->GetNumberOfPoints();
  const vtkIdType nTriangles = triangles->GetNumberOfPolys();
  developability::TriangleMesh mesh;
  mesh.vertices.resize(nPoints, 3);
  for (vtkIdType p = 0; p < nPoints; ++p)
  {
    double x[3];
    triangles->GetPoint(p, x);
    mesh.vertices.row(p) << x[0], x[1], x[2];
  }
  mesh.faces.resize(nTriangles, 3);
  vtkIdType count = 0;
  const vtkIdType* ids = nullptr;
  vtkIdType f = 0;
  vtkCellArray* polys = triangles->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(count, ids); ++f)
  {
    if (count != 3)
    {
      throw developability::InvalidInputError(
        "triangulation left a cell with " + std::to_string(count) + " points");
    }
    mesh.faces.row(f) << static_cast<int>(ids[0]), static_cast<int>(ids[1]),
      static_cast<int>(ids[2]);
  }

  if (mergeCoincidentPoints)
  {
    developability::VertexMergeResult merged = developability::mergeCoincidentVertices(mesh);
    result.mesh = std::move(merged.mesh);
    result.meshToInputPoint.assign(merged.outputToInput.begin(), merged.outputToInput.end());
    result.mergedPoints = merged.mergedVertices;
  }
  else
  {
    result.mesh = std::move(mesh);
    result.meshToInputPoint.resize(static_cast<size_t>(nPoints));
    for (vtkIdType p = 0; p < nPoints; ++p)
    {
      result.meshToInputPoint[p] = p;
    }
  }
  return result;
}

vtkSmartPointer<vtkPolyData> makeTriangleSurface(
  const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& faces)
{
  auto output = vtkSmartPointer<vtkPolyData>::New();
  const vtkIdType nV = vertices.rows();
  const vtkIdType nF = faces.rows();

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(nV);
  for (vtkIdType v = 0; v < nV; ++v)
  {
    points->SetPoint(v, vertices(v, 0), vertices(v, 1), vertices(v, 2));
  }
  output->SetPoints(points);

  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(nF, 3 * nF);
  for (vtkIdType f = 0; f < nF; ++f)
  {
    const vtkIdType ids[3] = { faces(f, 0), faces(f, 1), faces(f, 2) };
    polys->InsertNextCell(3, ids);
  }
  output->SetPolys(polys);
  return output;
}

vtkSmartPointer<vtkPolyData> buildOutput(const TriangleMeshInput& source,
  const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& faces, vtkPolyData* input,
  const std::vector<developability::Index>* vertexOrigin,
  const std::vector<developability::Index>* faceOrigin)
{
  vtkSmartPointer<vtkPolyData> output = makeTriangleSurface(vertices, faces);
  const vtkIdType nV = vertices.rows();
  const vtkIdType nF = faces.rows();

  vtkPointData* inPD = source.triangles->GetPointData();
  vtkPointData* outPD = output->GetPointData();
  outPD->CopyNormalsOff();
  outPD->CopyAllocate(inPD, nV);
  for (vtkIdType v = 0; v < nV; ++v)
  {
    const vtkIdType meshVertex = vertexOrigin ? (*vertexOrigin)[v] : v;
    outPD->CopyData(inPD, source.meshToInputPoint[meshVertex], v);
  }

  vtkCellData* inCD = source.triangles->GetCellData();
  vtkCellData* outCD = output->GetCellData();
  outCD->CopyNormalsOff();
  if (faceOrigin || source.triangles->GetNumberOfPolys() == nF)
  {
    outCD->CopyAllocate(inCD, nF);
    for (vtkIdType f = 0; f < nF; ++f)
    {
      outCD->CopyData(inCD, faceOrigin ? (*faceOrigin)[f] : f, f);
    }
  }
  if (input && input->GetFieldData())
  {
    output->GetFieldData()->PassData(input->GetFieldData());
  }
  return output;
}

std::vector<char> markedVertices(const TriangleMeshInput& source, const std::string& name)
{
  vtkDataArray* array = source.triangles->GetPointData()->GetArray(name.c_str());
  if (!array)
  {
    throw developability::InvalidInputError(
      "the input has no numeric point-data array named '" + name + "'");
  }
  std::vector<char> marked(source.meshToInputPoint.size(), 0);
  for (size_t v = 0; v < marked.size(); ++v)
  {
    marked[v] = array->GetComponent(source.meshToInputPoint[v], 0) != 0.0 ? 1 : 0;
  }
  return marked;
}

void setPointArray(vtkPolyData* output, const char* name, const Eigen::VectorXd& values)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->SetNumberOfComponents(1);
  array->SetNumberOfTuples(values.size());
  for (vtkIdType v = 0; v < values.size(); ++v)
  {
    array->SetValue(v, values[v]);
  }
  output->GetPointData()->RemoveArray(name);
  output->GetPointData()->AddArray(array);
}

void setPointArray(vtkPolyData* output, const char* name, const Eigen::MatrixX3d& values)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->SetNumberOfComponents(3);
  array->SetNumberOfTuples(values.rows());
  for (vtkIdType v = 0; v < values.rows(); ++v)
  {
    const double tuple[3] = { values(v, 0), values(v, 1), values(v, 2) };
    array->SetTypedTuple(v, tuple);
  }
  output->GetPointData()->RemoveArray(name);
  output->GetPointData()->AddArray(array);
}

namespace
{
/// A one-component array of type ArrayType holding @p values, replacing any array of the same
/// name in @p attributes.
template <typename ArrayType, typename Values>
void replaceArray(vtkFieldData* attributes, const char* name, const Values& values)
{
  vtkNew<ArrayType> array;
  array->SetName(name);
  array->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
  for (size_t k = 0; k < values.size(); ++k)
  {
    array->SetValue(static_cast<vtkIdType>(k), values[k]);
  }
  attributes->RemoveArray(name);
  attributes->AddArray(array);
}
} // namespace

void setPointIdArray(vtkPolyData* output, const char* name, const std::vector<vtkIdType>& values)
{
  replaceArray<vtkIdTypeArray>(output->GetPointData(), name, values);
}

void setCellArray(
  vtkPolyData* output, const char* name, const std::vector<developability::Index>& values)
{
  replaceArray<vtkIntArray>(output->GetCellData(), name, values);
}

void setCellArray(vtkPolyData* output, const char* name, const std::vector<double>& values)
{
  replaceArray<vtkDoubleArray>(output->GetCellData(), name, values);
}

void setFieldArray(vtkPolyData* output, const char* name, const std::vector<double>& values)
{
  replaceArray<vtkDoubleArray>(output->GetFieldData(), name, values);
}

void setFieldArray(vtkPolyData* output, const char* name, int value)
{
  replaceArray<vtkIntArray>(output->GetFieldData(), name, std::vector<int>{ value });
}

developability::CuttingPatternInput extractCuttingPatternInput(
  vtkPolyData* flattened, bool scoreLines)
{
  namespace names = vtkDevelopabilityArrayNames;
  developability::CuttingPatternInput pattern;
  vtkDataArray* uv = flattened->GetPointData()->GetTCoords();
  vtkDataArray* patchId = flattened->GetCellData()->GetArray(names::PatchId);
  const vtkIdType nPoints = flattened->GetNumberOfPoints();
  if (!uv || uv->GetNumberOfComponents() != 2 || uv->GetNumberOfTuples() != nPoints)
  {
    throw developability::InvalidInputError("the cutting pattern needs the flat layout: texture "
                                            "coordinates with 2 components (the output of "
                                            "Developability Flatten)");
  }
  if (!patchId || patchId->GetNumberOfTuples() != flattened->GetNumberOfCells())
  {
    throw developability::InvalidInputError(
      std::string("the cutting pattern needs the cell data ") + names::PatchId +
      " (the output of Developability Flatten)");
  }
  pattern.layout.resize(static_cast<size_t>(nPoints));
  for (vtkIdType p = 0; p < nPoints; ++p)
  {
    pattern.layout[p] = { uv->GetComponent(p, 0), uv->GetComponent(p, 1) };
    if (!std::isfinite(pattern.layout[p][0]) || !std::isfinite(pattern.layout[p][1]))
    {
      throw developability::InvalidInputError(
        "the layout of point " + std::to_string(p) + " is not finite");
    }
  }
  // Cell ids of vtkPolyData: vertices, lines, then polygons.
  vtkIdType cell = flattened->GetNumberOfVerts() + flattened->GetNumberOfLines();
  vtkCellArray* polys = flattened->GetPolys();
  vtkIdType count = 0;
  const vtkIdType* ids = nullptr;
  for (polys->InitTraversal(); polys->GetNextCell(count, ids); ++cell)
  {
    if (count == 3)
    {
      pattern.triangles.push_back({ ids[0], ids[1], ids[2] });
      pattern.patchId.push_back(static_cast<int>(patchId->GetComponent(cell, 0)));
    }
  }
  pattern.originalPointIds.resize(static_cast<size_t>(nPoints));
  vtkDataArray* original = flattened->GetPointData()->GetArray(names::vtkOriginalPointIds);
  if (original && original->GetNumberOfTuples() == nPoints)
  {
    for (vtkIdType p = 0; p < nPoints; ++p)
    {
      pattern.originalPointIds[p] = static_cast<long long>(original->GetComponent(p, 0));
    }
  }
  else
  {
    std::map<std::array<double, 3>, long long> idOfPosition;
    for (vtkIdType p = 0; p < nPoints; ++p)
    {
      std::array<double, 3> x;
      flattened->GetPoint(p, x.data());
      pattern.originalPointIds[p] = idOfPosition.emplace(x, p).first->second;
    }
  }
  if (scoreLines)
  {
    vtkDataArray* rulings = flattened->GetPointData()->GetArray(names::RulingDirection);
    if (!rulings || rulings->GetNumberOfComponents() != 3 ||
      rulings->GetNumberOfTuples() != nPoints)
    {
      throw developability::InvalidInputError(std::string("score lines need the point data ") +
        names::RulingDirection +
        " (3 components), which the input lacks: flatten the output of Developability Flow (or "
        "of Seam Cut after it)");
    }
    pattern.surfacePoints.resize(static_cast<size_t>(nPoints));
    pattern.rulingDirection.resize(static_cast<size_t>(nPoints));
    for (vtkIdType p = 0; p < nPoints; ++p)
    {
      flattened->GetPoint(p, pattern.surfacePoints[p].data());
      rulings->GetTuple(p, pattern.rulingDirection[p].data());
    }
    // The energy ends the rulings on seams left inside a piece, as Developability Rulings does.
    vtkDataArray* energy = flattened->GetPointData()->GetArray(names::DevelopabilityEnergy);
    if (energy && energy->GetNumberOfComponents() == 1 && energy->GetNumberOfTuples() == nPoints)
    {
      pattern.energy.resize(static_cast<size_t>(nPoints));
      for (vtkIdType p = 0; p < nPoints; ++p)
      {
        pattern.energy[p] = energy->GetComponent(p, 0);
      }
    }
  }
  return pattern;
}

} // namespace vtkDevelopabilityMeshConversion
