// Unit tests of vtkDevelopabilityFlattenFilter in VTK's unit-test pattern: print, defaults and the
// plugin XML, no input, empty input, input unmodified, quads, lines, non-manifold input, array
// names and types; and the flattening's contract, checked independently of the Core on meshes
// built here: a developable cylinder cut along a generator flattens isometrically, a planar grid
// rigidly, a closed sphere is refused naming the piece, two disks are laid out apart, coincident
// points are never merged, and Seam Cut → Flatten on a sphere gives no flipped triangle.

#include "vtkDevelopabilityArrayNames.h"
#include "vtkDevelopabilityFlattenFilter.h"
#include "vtkDevelopabilitySeamCutFilter.h"

#include "vtkAppendPolyData.h"
#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include "FilterTestUtilities.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

using namespace FilterTest;

namespace
{

namespace names = vtkDevelopabilityArrayNames;
constexpr double Pi = 3.14159265358979323846;

std::vector<std::vector<vtkIdType>> Cells(vtkCellArray* cells)
{
  std::vector<std::vector<vtkIdType>> result;
  vtkIdType count = 0;
  const vtkIdType* ids = nullptr;
  for (cells->InitTraversal(); cells->GetNextCell(count, ids);)
  {
    result.emplace_back(ids, ids + count);
  }
  return result;
}

/// Triangles (a, b, c), (a, c, d) of the quads of an (n + 1) × (m + 1) grid of points numbered
/// id(i, j) = j (n + 1) + i, consistently oriented.
std::vector<std::vector<vtkIdType>> GridTriangles(int n, int m)
{
  std::vector<std::vector<vtkIdType>> triangles;
  auto id = [n](int i, int j) { return static_cast<vtkIdType>(j * (n + 1) + i); };
  for (int j = 0; j < m; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      triangles.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
      triangles.push_back({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
    }
  }
  return triangles;
}

/// An open cylinder (radius @p r, height @p h) cut along the generator at angle 0: n + 1 columns
/// of m + 1 points, the last column a duplicate of the first (same coordinates, separate points),
/// so that the mesh is a topological disk whose seam is the duplicated generator. Exactly
/// developable: every interior vertex star is made of planar quads.
vtkSmartPointer<vtkPolyData> MakeCutCylinder(int n = 24, int m = 6, double r = 1.0, double h = 2.0)
{
  std::vector<std::array<double, 3>> points;
  for (int j = 0; j <= m; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      const double angle = 2.0 * Pi * (i % n) / n; // column n repeats column 0 bitwise
      points.push_back({ r * std::cos(angle), r * std::sin(angle), h * j / m });
    }
  }
  return MakePolyData(points, GridTriangles(n, m));
}

/// A triangulated planar (n + 1) × (m + 1) grid of the rectangle [0, w] × [0, d], turned out of
/// the coordinate planes and moved by @p offset.
vtkSmartPointer<vtkPolyData> MakePlanarGrid(
  int n = 8, int m = 8, double w = 1.0, double d = 1.0, double offset = 0.0)
{
  // An orthonormal frame (e1, e2) of a tilted plane.
  const double e1[3] = { 2.0 / 3.0, 2.0 / 3.0, 1.0 / 3.0 };
  const double e2[3] = { -2.0 / 3.0, 1.0 / 3.0, 2.0 / 3.0 };
  std::vector<std::array<double, 3>> points;
  for (int j = 0; j <= m; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      // A slightly irregular grid, so that distances are not all equal.
      const double s = w * (i + 0.15 * std::sin(1.7 * i + j) * (i > 0 && i < n)) / n;
      const double t = d * (j + 0.15 * std::cos(1.3 * j + i) * (j > 0 && j < m)) / m;
      points.push_back(
        { offset + s * e1[0] + t * e2[0], s * e1[1] + t * e2[1], s * e1[2] + t * e2[2] });
    }
  }
  return MakePolyData(points, GridTriangles(n, m));
}

double FieldValue(vtkPolyData* data, const char* name)
{
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  return array ? array->GetComponent(0, 0) : std::numeric_limits<double>::quiet_NaN();
}

/// Runs the filter on @p input with the defaults (and @p configure), expecting success.
struct FlattenRun
{
  vtkNew<vtkDevelopabilityFlattenFilter> Filter;
  vtkPolyData* Mesh = nullptr;
  vtkPolyData* Layout = nullptr;
};

void RunFlatten(FlattenRun& run, vtkPolyData* input,
  const std::function<void(vtkDevelopabilityFlattenFilter*)>& configure = nullptr)
{
  MessageObserver messages(run.Filter);
  run.Filter->SetInputData(input);
  if (configure)
  {
    configure(run.Filter);
  }
  ASSERT_EQ(run.Filter->GetExecutive()->Update(), 1);
  ASSERT_TRUE(messages.Errors.empty()) << messages.Errors[0];
  run.Mesh = run.Filter->GetOutput(0);
  run.Layout = run.Filter->GetOutput(1);
}

/// The (u, v) of point @p p from the active texture coordinates.
std::array<double, 2> UV(vtkPolyData* data, vtkIdType p)
{
  vtkDataArray* uv = data->GetPointData()->GetTCoords();
  return { uv->GetComponent(p, 0), uv->GetComponent(p, 1) };
}

double Distance3D(vtkPolyData* data, vtkIdType a, vtkIdType b)
{
  double x[3], y[3];
  data->GetPoint(a, x);
  data->GetPoint(b, y);
  return std::sqrt(vtkMath::Distance2BetweenPoints(x, y));
}

double Distance2D(vtkPolyData* data, vtkIdType a, vtkIdType b)
{
  const std::array<double, 2> x = UV(data, a), y = UV(data, b);
  return std::hypot(x[0] - y[0], x[1] - y[1]);
}

/// The largest relative difference between an edge's length in the texture coordinates and in 3D.
double WorstEdgeLengthError(vtkPolyData* mesh)
{
  double worst = 0.0;
  for (const auto& triangle : Cells(mesh->GetPolys()))
  {
    for (size_t k = 0; k < 3; ++k)
    {
      const vtkIdType a = triangle[k], b = triangle[(k + 1) % 3];
      const double length = Distance3D(mesh, a, b);
      worst = std::max(worst, std::abs(Distance2D(mesh, a, b) - length) / length);
    }
  }
  return worst;
}

/// Array names and types of SPEC §4 on a Flatten output port, sizes matching @p data.
void ExpectFlattenArrays(vtkPolyData* data)
{
  vtkDataArray* uv = data->GetPointData()->GetTCoords();
  ASSERT_NE(uv, nullptr);
  EXPECT_STREQ(uv->GetName(), names::TextureCoordinates);
  EXPECT_STREQ(uv->GetName(), "Texture Coordinates");
  EXPECT_NE(vtkDoubleArray::SafeDownCast(uv), nullptr);
  EXPECT_EQ(uv->GetNumberOfComponents(), 2);
  EXPECT_EQ(uv->GetNumberOfTuples(), data->GetNumberOfPoints());
  vtkDoubleArray* logFactor =
    vtkDoubleArray::SafeDownCast(data->GetPointData()->GetArray(names::LogConformalFactor));
  ASSERT_NE(logFactor, nullptr);
  EXPECT_EQ(logFactor->GetNumberOfTuples(), data->GetNumberOfPoints());
  for (const char* name : { names::QuasiConformalDistortion, names::AreaDistortion })
  {
    vtkDoubleArray* array = vtkDoubleArray::SafeDownCast(data->GetCellData()->GetArray(name));
    ASSERT_NE(array, nullptr) << name;
    EXPECT_EQ(array->GetNumberOfTuples(), data->GetNumberOfCells()) << name;
  }
  vtkIntArray* patchId = vtkIntArray::SafeDownCast(data->GetCellData()->GetArray(names::PatchId));
  ASSERT_NE(patchId, nullptr);
  EXPECT_EQ(patchId->GetNumberOfTuples(), data->GetNumberOfCells());
  for (const char* name : { names::MeanAbsLogConformalFactor, names::MaxAbsLogConformalFactor,
         names::MaxQuasiConformalDistortion })
  {
    vtkDoubleArray* array = vtkDoubleArray::SafeDownCast(data->GetFieldData()->GetArray(name));
    ASSERT_NE(array, nullptr) << name;
    EXPECT_EQ(array->GetNumberOfTuples(), 1) << name;
  }
  for (const char* name : { names::FlippedTriangles, names::NumberOfPieces,
         names::OverlappingPieces, names::OverlapSplits })
  {
    vtkIntArray* array = vtkIntArray::SafeDownCast(data->GetFieldData()->GetArray(name));
    ASSERT_NE(array, nullptr) << name;
    EXPECT_EQ(array->GetNumberOfTuples(), 1) << name;
  }
}

/// Port 1 is port 0 with the points at (u, v, 0): same connectivity, same arrays.
void ExpectLayoutMatchesMesh(vtkPolyData* mesh, vtkPolyData* layout)
{
  ASSERT_EQ(layout->GetNumberOfPoints(), mesh->GetNumberOfPoints());
  EXPECT_EQ(Cells(layout->GetPolys()), Cells(mesh->GetPolys()));
  for (vtkIdType p = 0; p < layout->GetNumberOfPoints(); ++p)
  {
    double x[3];
    layout->GetPoint(p, x);
    const std::array<double, 2> uv = UV(mesh, p);
    EXPECT_TRUE(x[0] == uv[0] && x[1] == uv[1] && x[2] == 0.0) << "layout point " << p;
  }
  ExpectFlattenArrays(layout);
  for (int a = 0; a < mesh->GetPointData()->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = mesh->GetPointData()->GetArray(a);
    if (array && array != mesh->GetPointData()->GetNormals())
    {
      EXPECT_NE(layout->GetPointData()->GetArray(array->GetName()), nullptr) << array->GetName();
    }
  }
  for (int a = 0; a < mesh->GetCellData()->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = mesh->GetCellData()->GetArray(a);
    if (array && array != mesh->GetCellData()->GetNormals())
    {
      EXPECT_NE(layout->GetCellData()->GetArray(array->GetName()), nullptr) << array->GetName();
    }
  }
  EXPECT_EQ(layout->GetFieldData()->GetNumberOfArrays(), mesh->GetFieldData()->GetNumberOfArrays());
  EXPECT_EQ(layout->GetPointData()->GetNormals(), nullptr);
  EXPECT_EQ(layout->GetCellData()->GetNormals(), nullptr);
}

/// Bounding box (umin, umax, vmin, vmax) of the layout of the triangles with PatchId @p piece.
std::array<double, 4> PieceBox(vtkPolyData* mesh, int piece)
{
  std::array<double, 4> box = { std::numeric_limits<double>::infinity(),
    -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
    -std::numeric_limits<double>::infinity() };
  vtkDataArray* patchId = mesh->GetCellData()->GetArray(names::PatchId);
  const auto triangles = Cells(mesh->GetPolys());
  for (size_t f = 0; f < triangles.size(); ++f)
  {
    if (patchId->GetComponent(static_cast<vtkIdType>(f), 0) != piece)
    {
      continue;
    }
    for (const vtkIdType p : triangles[f])
    {
      const std::array<double, 2> uv = UV(mesh, p);
      box[0] = std::min(box[0], uv[0]);
      box[1] = std::max(box[1], uv[0]);
      box[2] = std::min(box[2], uv[1]);
      box[3] = std::max(box[3], uv[1]);
    }
  }
  return box;
}

/// The gap between two boxes (negative when they overlap).
double BoxGap(const std::array<double, 4>& a, const std::array<double, 4>& b)
{
  const double gapU = std::max(b[0] - a[1], a[0] - b[1]);
  const double gapV = std::max(b[2] - a[3], a[2] - b[3]);
  return std::max(gapU, gapV);
}

std::string ProxyXml(const std::string& proxyName)
{
  std::ifstream file(DEVELOPABILITY_PLUGIN_XML);
  EXPECT_TRUE(file.good()) << DEVELOPABILITY_PLUGIN_XML;
  const std::string xml((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  const size_t begin = xml.find("<SourceProxy name=\"" + proxyName + "\"");
  EXPECT_NE(begin, std::string::npos) << proxyName;
  if (begin == std::string::npos)
  {
    return std::string();
  }
  const size_t end = xml.find("</SourceProxy>", begin);
  return xml.substr(begin, end - begin);
}

} // namespace

TEST(DevelopabilityFlattenFilter, PrintSelfMentionsEveryParameter)
{
  vtkNew<vtkDevelopabilityFlattenFilter> filter;
  std::ostringstream out;
  filter->Print(out);
  EXPECT_NE(out.str().find("PieceMargin: 0.05"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("ResolveOverlaps: On"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("BoundaryMode: 0 (BoundaryLengths)"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("GlueCracks: On"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("CrackTolerance: 0.02"), std::string::npos) << out.str();
}

TEST(DevelopabilityFlattenFilter, DefaultsAreTheDocumentedOnes)
{
  vtkNew<vtkDevelopabilityFlattenFilter> filter;
  EXPECT_EQ(filter->GetNumberOfInputPorts(), 1);
  EXPECT_EQ(filter->GetNumberOfOutputPorts(), 2);
  EXPECT_DOUBLE_EQ(filter->GetPieceMargin(), 0.05);
  // Clamp range [0, 10].
  filter->SetPieceMargin(-1.0);
  EXPECT_EQ(filter->GetPieceMargin(), 0.0);
  filter->SetPieceMargin(1e3);
  EXPECT_EQ(filter->GetPieceMargin(), 10.0);
  filter->SetPieceMargin(0.25);
  EXPECT_EQ(filter->GetPieceMargin(), 0.25);
  EXPECT_TRUE(filter->GetResolveOverlaps());
  filter->ResolveOverlapsOff();
  EXPECT_FALSE(filter->GetResolveOverlaps());
  EXPECT_TRUE(filter->GetGlueCracks());
  EXPECT_DOUBLE_EQ(filter->GetCrackTolerance(), 0.02);
  filter->SetCrackTolerance(-1.0);
  EXPECT_EQ(filter->GetCrackTolerance(), 0.0);
  filter->SetCrackTolerance(5.0);
  EXPECT_EQ(filter->GetCrackTolerance(), 1.0);
  EXPECT_DOUBLE_EQ(filter->GetDistortionTolerance(), 0.001);
  filter->SetDistortionTolerance(-1.0);
  EXPECT_EQ(filter->GetDistortionTolerance(), 0.0);
  filter->SetDistortionTolerance(5.0);
  EXPECT_EQ(filter->GetDistortionTolerance(), 1.0);
  EXPECT_EQ(filter->GetBoundaryMode(), vtkDevelopabilityFlattenFilter::BOUNDARY_LENGTHS);
  filter->SetBoundaryMode(9);
  EXPECT_EQ(filter->GetBoundaryMode(), vtkDevelopabilityFlattenFilter::BOUNDARY_ANGLES);
  filter->SetBoundaryModeToBoundaryLengths();
  EXPECT_EQ(filter->GetBoundaryMode(), 0);
  EXPECT_STREQ(vtkDevelopabilityFlattenFilter::GetBoundaryModeName(1), "BoundaryAngles");
  EXPECT_EQ(vtkDevelopabilityFlattenFilter::GetBoundaryModeFromName("BoundaryLengths"), 0);
  EXPECT_EQ(vtkDevelopabilityFlattenFilter::GetBoundaryModeFromName("Lengths"), -1);
  EXPECT_EQ(vtkDevelopabilityFlattenFilter::GetBoundaryModeFromName(nullptr), -1);
}

TEST(DevelopabilityFlattenFilter, PluginXmlDefaultsAndRangesEqualTheCxxOnes)
{
  const std::string xml = ProxyXml("DevelopabilityFlatten");
  ASSERT_FALSE(xml.empty());
  const std::regex pattern("<DoubleVectorProperty name=\"PieceMargin\" "
                           "command=\"SetPieceMargin\"[^>]*default_values=\"([^\"]*)\"[^>]*>"
                           "([\\s\\S]*?)</DoubleVectorProperty>");
  std::smatch match;
  ASSERT_TRUE(std::regex_search(xml, match, pattern));
  vtkNew<vtkDevelopabilityFlattenFilter> filter;
  EXPECT_DOUBLE_EQ(std::stod(match[1].str()), filter->GetPieceMargin());
  const std::string body = match[2].str();
  EXPECT_NE(body.find("<DoubleRangeDomain name=\"range\" min=\"0\"/>"), std::string::npos);
  EXPECT_NE(body.find("Default 0.05; range [0, 10]"), std::string::npos);
  const std::regex resolve("<IntVectorProperty name=\"ResolveOverlaps\" "
                           "command=\"SetResolveOverlaps\"[^>]*default_values=\"([^\"]*)\"[^>]*>"
                           "([\\s\\S]*?)</IntVectorProperty>");
  ASSERT_TRUE(std::regex_search(xml, match, resolve));
  EXPECT_EQ(std::stoi(match[1].str()) != 0, filter->GetResolveOverlaps());
  EXPECT_NE(match[2].str().find("<BooleanDomain name=\"bool\"/>"), std::string::npos);
  EXPECT_NE(match[2].str().find("Default on."), std::string::npos);
  // No MergeCoincidentPoints: Flatten never merges (SPEC §3).
  const std::regex glue("<IntVectorProperty name=\"GlueCracks\" "
                        "command=\"SetGlueCracks\"[^>]*default_values=\"([^\"]*)\"[^>]*>"
                        "([\\s\\S]*?)</IntVectorProperty>");
  ASSERT_TRUE(std::regex_search(xml, match, glue));
  EXPECT_EQ(std::stoi(match[1].str()), filter->GetGlueCracks() ? 1 : 0);
  EXPECT_NE(match[2].str().find("Default on."), std::string::npos);
  const std::regex tolerance("<DoubleVectorProperty name=\"CrackTolerance\" "
                             "command=\"SetCrackTolerance\"[^>]*default_values=\"([^\"]*)\""
                             "[^>]*>([\\s\\S]*?)</DoubleVectorProperty>");
  ASSERT_TRUE(std::regex_search(xml, match, tolerance));
  EXPECT_DOUBLE_EQ(std::stod(match[1].str()), filter->GetCrackTolerance());
  EXPECT_NE(
    match[2].str().find("<DoubleRangeDomain name=\"range\" min=\"0\"/>"), std::string::npos);
  EXPECT_NE(match[2].str().find("Default 0.02; range [0, 1]"), std::string::npos);
  const std::regex mode("<IntVectorProperty name=\"BoundaryMode\" "
                        "command=\"SetBoundaryMode\"[^>]*default_values=\"([^\"]*)\"[^>]*>"
                        "([\\s\\S]*?)</IntVectorProperty>");
  ASSERT_TRUE(std::regex_search(xml, match, mode));
  EXPECT_EQ(std::stoi(match[1].str()), filter->GetBoundaryMode());
  for (const int value : { vtkDevelopabilityFlattenFilter::BOUNDARY_LENGTHS,
         vtkDevelopabilityFlattenFilter::BOUNDARY_ANGLES })
  {
    const std::string entry = "<Entry value=\"" + std::to_string(value) + "\" text=\"" +
      vtkDevelopabilityFlattenFilter::GetBoundaryModeName(value) + "\"/>";
    EXPECT_NE(match[2].str().find(entry), std::string::npos) << entry;
  }
  EXPECT_EQ(xml.find("MergeCoincidentPoints"), std::string::npos);
  EXPECT_NE(xml.find("class=\"vtkDevelopabilityFlattenFilter\""), std::string::npos);
  EXPECT_NE(xml.find("label=\"Developability Flatten\""), std::string::npos);
  EXPECT_NE(xml.find("<ShowInMenu category=\"Developability\"/>"), std::string::npos);
  EXPECT_NE(xml.find("<OutputPort name=\"Flattened Mesh\" index=\"0\"/>"), std::string::npos);
  EXPECT_NE(xml.find("<OutputPort name=\"Layout\" index=\"1\"/>"), std::string::npos);
}

TEST(DevelopabilityFlattenFilter, NoInputIsAnErrorNotACrash)
{
  vtkNew<vtkDevelopabilityFlattenFilter> filter;
  MessageObserver messages(filter);
  MessageObserver executiveMessages(filter->GetExecutive());
  filter->Update();
  EXPECT_FALSE(messages.Errors.empty() && executiveMessages.Errors.empty());
}

TEST(DevelopabilityFlattenFilter, EmptyInputGivesEmptyOutputs)
{
  vtkNew<vtkPolyData> empty;
  vtkNew<vtkDevelopabilityFlattenFilter> filter;
  MessageObserver messages(filter);
  filter->SetInputData(empty);
  EXPECT_EQ(filter->GetExecutive()->Update(), 1);
  EXPECT_TRUE(messages.Errors.empty());
  EXPECT_TRUE(messages.Warnings.empty());
  for (int port = 0; port < 2; ++port)
  {
    EXPECT_EQ(filter->GetOutput(port)->GetNumberOfPoints(), 0);
    EXPECT_EQ(filter->GetOutput(port)->GetNumberOfCells(), 0);
  }
  // Points without cells: empty too.
  vtkNew<vtkPolyData> pointsOnly;
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  pointsOnly->SetPoints(points);
  filter->SetInputData(pointsOnly);
  EXPECT_EQ(filter->GetExecutive()->Update(), 1);
  EXPECT_TRUE(messages.Errors.empty());
  EXPECT_EQ(filter->GetOutput(0)->GetNumberOfPoints(), 0);
}

TEST(DevelopabilityFlattenFilter, InputIsNotModified)
{
  vtkSmartPointer<vtkPolyData> cylinder = MakeCutCylinder();
  vtkNew<vtkIntArray> patchId; // an input PatchId: replaced in the output, kept in the input
  patchId->SetName(names::PatchId);
  patchId->SetNumberOfTuples(cylinder->GetNumberOfCells());
  patchId->Fill(7);
  cylinder->GetCellData()->AddArray(patchId);
  vtkNew<vtkPolyData> copy;
  copy->DeepCopy(cylinder);
  const vtkMTimeType mtime = cylinder->GetMTime();
  FlattenRun run;
  RunFlatten(run, cylinder);
  EXPECT_EQ(cylinder->GetMTime(), mtime);
  ExpectSamePoints(cylinder, copy);
  EXPECT_EQ(Cells(cylinder->GetPolys()), Cells(copy->GetPolys()));
  EXPECT_EQ(
    cylinder->GetPointData()->GetNumberOfArrays(), copy->GetPointData()->GetNumberOfArrays());
  EXPECT_EQ(cylinder->GetCellData()->GetNumberOfArrays(), 1);
  EXPECT_EQ(cylinder->GetFieldData()->GetNumberOfArrays(), 0);
  EXPECT_EQ(cylinder->GetPointData()->GetTCoords(), nullptr);
  for (vtkIdType c = 0; c < cylinder->GetNumberOfCells(); ++c)
  {
    EXPECT_EQ(patchId->GetValue(c), 7);
  }
  // The output's PatchId is Flatten's.
  vtkDataArray* outputPatchId = run.Mesh->GetCellData()->GetArray(names::PatchId);
  ASSERT_NE(outputPatchId, nullptr);
  EXPECT_EQ(outputPatchId->GetRange()[1], 0.0);
}

TEST(DevelopabilityFlattenFilter, CutCylinderFlattensIsometrically)
{
  vtkSmartPointer<vtkPolyData> cylinder = MakeCutCylinder();
  FlattenRun run;
  RunFlatten(run, cylinder);
  vtkPolyData* mesh = run.Mesh;
  ExpectFlattenArrays(mesh);
  ExpectLayoutMatchesMesh(mesh, run.Layout);
  // Port 0: the input points and triangles, nothing merged (the seam stays open).
  ExpectSamePoints(mesh, cylinder);
  EXPECT_EQ(Cells(mesh->GetPolys()), Cells(cylinder->GetPolys()));
  EXPECT_EQ(FieldValue(mesh, names::NumberOfPieces), 1);
  EXPECT_EQ(FieldValue(mesh, names::FlippedTriangles), 0);
  // An isometry: every edge keeps its length, no scale change, conformal.
  const double edgeError = WorstEdgeLengthError(mesh);
  EXPECT_LT(edgeError, 1e-6) << "worst relative edge-length error " << edgeError;
  vtkDataArray* logFactor = mesh->GetPointData()->GetArray(names::LogConformalFactor);
  double worstLog = 0.0;
  for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
  {
    worstLog = std::max(worstLog, std::abs(logFactor->GetComponent(p, 0)));
  }
  EXPECT_LT(worstLog, 1e-6);
  vtkDataArray* qc = mesh->GetCellData()->GetArray(names::QuasiConformalDistortion);
  vtkDataArray* area = mesh->GetCellData()->GetArray(names::AreaDistortion);
  double worstQC = 0.0, worstArea = 0.0;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    worstQC = std::max(worstQC, std::abs(qc->GetComponent(c, 0) - 1.0));
    worstArea = std::max(worstArea, std::abs(area->GetComponent(c, 0) - 1.0));
  }
  EXPECT_LT(worstQC, 1e-6);
  EXPECT_LT(worstArea, 1e-6);
  EXPECT_LT(FieldValue(mesh, names::MeanAbsLogConformalFactor), 1e-6);
  EXPECT_LT(FieldValue(mesh, names::MaxAbsLogConformalFactor), 1e-6);
  EXPECT_LT(std::abs(FieldValue(mesh, names::MaxQuasiConformalDistortion) - 1.0), 1e-6);
  // True scale, not mirrored: the signed layout area equals the 3D area.
  double area2D = 0.0, area3D = 0.0;
  for (const auto& t : Cells(mesh->GetPolys()))
  {
    const std::array<double, 2> a = UV(mesh, t[0]), b = UV(mesh, t[1]), c = UV(mesh, t[2]);
    area2D += 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
    double x[3], y[3], z[3], u[3], v[3], n[3];
    mesh->GetPoint(t[0], x);
    mesh->GetPoint(t[1], y);
    mesh->GetPoint(t[2], z);
    vtkMath::Subtract(y, x, u);
    vtkMath::Subtract(z, x, v);
    vtkMath::Cross(u, v, n);
    area3D += 0.5 * vtkMath::Norm(n);
  }
  EXPECT_NEAR(area2D, area3D, 1e-6 * area3D);
  // The two copies of the seam's generator land on the two opposite sides of the rectangle:
  // their layout distance is the strip's width, the perimeter of the 24-gon, 48 sin(π/24).
  const double width = 48.0 * std::sin(Pi / 24.0);
  for (int j = 0; j <= 6; ++j)
  {
    EXPECT_NEAR(Distance2D(mesh, j * 25, j * 25 + 24), width, 1e-6 * width) << "row " << j;
  }
}

TEST(DevelopabilityFlattenFilter, PlanarGridMapsRigidly)
{
  vtkSmartPointer<vtkPolyData> grid = MakePlanarGrid(8, 6, 1.5, 1.0);
  FlattenRun run;
  RunFlatten(run, grid);
  vtkPolyData* mesh = run.Mesh;
  ExpectFlattenArrays(mesh);
  ExpectLayoutMatchesMesh(mesh, run.Layout);
  EXPECT_EQ(FieldValue(mesh, names::FlippedTriangles), 0);
  // Pairwise distances of all points preserved (a rigid motion of the plane, not a reflection).
  double worst = 0.0;
  for (vtkIdType a = 0; a < mesh->GetNumberOfPoints(); ++a)
  {
    for (vtkIdType b = a + 1; b < mesh->GetNumberOfPoints(); ++b)
    {
      const double length = Distance3D(mesh, a, b);
      worst = std::max(worst, std::abs(Distance2D(mesh, a, b) - length) / length);
    }
  }
  EXPECT_LT(worst, 1e-6) << "worst relative pairwise-distance error " << worst;
  for (const auto& t : Cells(mesh->GetPolys()))
  {
    const std::array<double, 2> a = UV(mesh, t[0]), b = UV(mesh, t[1]), c = UV(mesh, t[2]);
    EXPECT_GT((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]), 0.0)
      << "the layout is mirrored or flipped";
  }
}

TEST(DevelopabilityFlattenFilter, ClosedSphereIsAnErrorNamingThePiece)
{
  vtkSmartPointer<vtkPolyData> sphere = MakeSphere(10);
  vtkNew<vtkDevelopabilityFlattenFilter> filter;
  MessageObserver messages(filter);
  filter->SetInputData(sphere);
  EXPECT_EQ(filter->GetExecutive()->Update(), 0);
  ASSERT_FALSE(messages.Errors.empty());
  EXPECT_TRUE(messages.ErrorContains("piece 0")) << messages.Errors[0];
  EXPECT_TRUE(messages.ErrorContains("not a topological disk")) << messages.Errors[0];
  EXPECT_TRUE(messages.ErrorContains("Euler characteristic 2")) << messages.Errors[0];
  EXPECT_EQ(filter->GetOutput(0)->GetNumberOfPoints(), 0);
  EXPECT_EQ(filter->GetOutput(1)->GetNumberOfPoints(), 0);

  // A disk next to the sphere: the sphere is the second piece, and the message says so.
  vtkNew<vtkAppendPolyData> append;
  append->AddInputData(MakePlanarGrid(3, 3, 1.0, 1.0, -5.0));
  append->AddInputData(sphere);
  append->Update();
  messages.Errors.clear();
  filter->SetInputData(append->GetOutput());
  EXPECT_EQ(filter->GetExecutive()->Update(), 0);
  EXPECT_TRUE(messages.ErrorContains("piece 1"))
    << (messages.Errors.empty() ? "" : messages.Errors[0]);
  EXPECT_EQ(filter->GetOutput(0)->GetNumberOfPoints(), 0);
}

TEST(DevelopabilityFlattenFilter, TwoDisksAreLaidOutApart)
{
  vtkNew<vtkAppendPolyData> append;
  append->AddInputData(MakePlanarGrid(6, 3, 2.0, 1.0));
  append->AddInputData(MakeCutCylinder(12, 3, 0.3, 1.0));
  append->Update();
  vtkPolyData* both = append->GetOutput();
  const int firstTriangles = 6 * 3 * 2;
  FlattenRun run;
  RunFlatten(run, both);
  vtkPolyData* mesh = run.Mesh;
  ExpectFlattenArrays(mesh);
  ExpectLayoutMatchesMesh(mesh, run.Layout);
  EXPECT_EQ(FieldValue(mesh, names::NumberOfPieces), 2);
  EXPECT_EQ(FieldValue(run.Layout, names::NumberOfPieces), 2);
  EXPECT_EQ(FieldValue(mesh, names::FlippedTriangles), 0);
  vtkDataArray* patchId = mesh->GetCellData()->GetArray(names::PatchId);
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    EXPECT_EQ(patchId->GetComponent(c, 0), c < firstTriangles ? 0.0 : 1.0) << "triangle " << c;
  }
  // Port 1 is flat.
  const double* bounds = run.Layout->GetBounds();
  EXPECT_EQ(bounds[4], 0.0);
  EXPECT_EQ(bounds[5], 0.0);
  // The pieces do not overlap: at least the margin (0.05 of the largest extent) apart.
  const std::array<double, 4> first = PieceBox(mesh, 0), second = PieceBox(mesh, 1);
  const double largestExtent = std::max(
    { first[1] - first[0], first[3] - first[2], second[1] - second[0], second[3] - second[2] });
  EXPECT_GE(BoxGap(first, second), 0.05 * largestExtent * (1.0 - 1e-9));
  // A larger margin moves them further apart.
  FlattenRun wide;
  RunFlatten(wide, both, [](vtkDevelopabilityFlattenFilter* f) { f->SetPieceMargin(0.5); });
  EXPECT_GE(
    BoxGap(PieceBox(wide.Mesh, 0), PieceBox(wide.Mesh, 1)), 0.5 * largestExtent * (1.0 - 1e-9));
  // Both pieces are developable: isometric.
  EXPECT_LT(WorstEdgeLengthError(mesh), 1e-6);
}

TEST(DevelopabilityFlattenFilter, CoincidentPointsAreNeverMerged)
{
  // Two triangles whose shared diagonal has duplicated points: without piece merging two
  // pieces, six points.
  auto split =
    MakePolyData({ { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 } },
      { { 0, 1, 2 }, { 3, 4, 5 } });
  FlattenRun run;
  RunFlatten(run, split, [](vtkDevelopabilityFlattenFilter* f) { f->MergePiecesOff(); });
  EXPECT_EQ(run.Mesh->GetNumberOfPoints(), 6);
  EXPECT_EQ(run.Layout->GetNumberOfPoints(), 6);
  EXPECT_EQ(FieldValue(run.Mesh, names::NumberOfPieces), 2);
  EXPECT_EQ(FieldValue(run.Mesh, names::MergedPieces), 0);
  // The copies of a seam point are apart in the layout.
  EXPECT_GT(Distance2D(run.Mesh, 0, 3), 0.0);
}

TEST(DevelopabilityFlattenFilter, ATriangleSoupIsLaidOutWithAWarningThatSuggestsSeamCut)
{
  // A sphere whose triangles share no points (as an STL, or an OBJ with texture seams, reads):
  // every triangle is a piece of its own (piece merging joins many again). The layout is made,
  // with one warning that counts the pieces and suggests Seam Cut; Seam Cut's output of the same
  // sphere (which cuts it into many single triangles on purpose) gets none.
  vtkSmartPointer<vtkPolyData> sphere = MakeSphere(8);
  std::vector<std::array<double, 3>> points;
  std::vector<std::vector<vtkIdType>> triangles;
  const vtkIdType* ids = nullptr;
  vtkIdType count = 0;
  vtkCellArray* polys = sphere->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(count, ids);)
  {
    std::vector<vtkIdType> triangle(3);
    for (int k = 0; k < 3; ++k)
    {
      std::array<double, 3> x;
      sphere->GetPoint(ids[k], x.data());
      triangle[k] = static_cast<vtkIdType>(points.size());
      points.push_back(x);
    }
    triangles.push_back(triangle);
  }
  auto soup = MakePolyData(points, triangles);
  vtkNew<vtkDevelopabilityFlattenFilter> flatten;
  flatten->SetInputData(soup);
  MessageObserver messages(flatten);
  ASSERT_EQ(flatten->GetExecutive()->Update(), 1);
  ASSERT_TRUE(messages.Errors.empty()) << messages.Errors[0];
  const std::string pieces = std::to_string(triangles.size());
  ASSERT_EQ(messages.Warnings.size(), 1u);
  EXPECT_NE(messages.Warnings[0].find(
              "falls apart into " + pieces + " pieces, " + pieces + " of them a single triangle"),
    std::string::npos)
    << messages.Warnings[0];
  EXPECT_NE(messages.Warnings[0].find("Seam Cut"), std::string::npos) << messages.Warnings[0];

  vtkNew<vtkDevelopabilitySeamCutFilter> cut;
  cut->SetInputData(sphere);
  vtkNew<vtkDevelopabilityFlattenFilter> flattenCut;
  flattenCut->SetInputConnection(cut->GetOutputPort(0));
  MessageObserver cutMessages(flattenCut);
  ASSERT_EQ(flattenCut->GetExecutive()->Update(), 1);
  for (const std::string& warning : cutMessages.Warnings)
  {
    EXPECT_EQ(warning.find("single triangle"), std::string::npos) << warning;
  }
}

TEST(DevelopabilityFlattenFilter, MergePiecesJoinsASeamWhoseLayoutsFit)
{
  // The same two triangles with piece merging (the default): their layouts fit along the
  // diagonal, so they become one piece over four points, isometric; the input is untouched.
  auto split =
    MakePolyData({ { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 } },
      { { 0, 1, 2 }, { 3, 4, 5 } });
  FlattenRun run;
  RunFlatten(run, split);
  EXPECT_TRUE(run.Filter->GetMergePieces());
  EXPECT_EQ(split->GetNumberOfPoints(), 6);
  EXPECT_EQ(run.Mesh->GetNumberOfPoints(), 4);
  EXPECT_EQ(run.Layout->GetNumberOfPoints(), 4);
  EXPECT_EQ(run.Mesh->GetNumberOfCells(), 2);
  EXPECT_EQ(FieldValue(run.Mesh, names::NumberOfPieces), 1);
  EXPECT_EQ(FieldValue(run.Mesh, names::MergedPieces), 1);
  EXPECT_EQ(FieldValue(run.Mesh, names::FlippedTriangles), 0);
  EXPECT_LT(WorstEdgeLengthError(run.Mesh), 1e-9);
}

/// A planar (n + 1) × (n + 1) grid (n even) slit from the middle of its bottom side up to row
/// @p tipRow: the slit points below the tip are duplicated (the copies appended, used by the
/// triangles right of the slit), as Seam Cut leaves a seam branch ending inside a piece. With
/// @p withIds, vtkOriginalPointIds names the point each copy copies (@p idOffset added to the
/// copies' ids: non-zero claims they are other points).
vtkSmartPointer<vtkPolyData> MakeSlitGrid(int n, int tipRow, bool withIds, vtkIdType idOffset = 0)
{
  std::vector<std::array<double, 3>> points;
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      points.push_back({ static_cast<double>(i) / n, static_cast<double>(j) / n, 0.0 });
    }
  }
  const int column = n / 2;
  std::vector<vtkIdType> copyOf;
  std::map<vtkIdType, vtkIdType> copy;
  for (int j = 0; j < tipRow; ++j)
  {
    const vtkIdType original = j * (n + 1) + column;
    copy[original] = static_cast<vtkIdType>(points.size());
    copyOf.push_back(original);
    points.push_back(points[original]);
  }
  std::vector<std::vector<vtkIdType>> triangles = GridTriangles(n, n);
  for (auto& t : triangles)
  {
    double x = 0.0;
    for (const vtkIdType p : t)
    {
      x += points[p][0] / 3.0;
    }
    for (vtkIdType& p : t)
    {
      if (x > points[column][0] && copy.count(p))
      {
        p = copy[p];
      }
    }
  }
  vtkSmartPointer<vtkPolyData> grid = MakePolyData(points, triangles);
  if (withIds)
  {
    vtkNew<vtkIdTypeArray> ids;
    ids->SetName(names::vtkOriginalPointIds);
    for (vtkIdType p = 0; p < static_cast<vtkIdType>(points.size()); ++p)
    {
      const vtkIdType first = static_cast<vtkIdType>((n + 1) * (n + 1));
      ids->InsertNextValue(p < first ? p : copyOf[p - first] + idOffset);
    }
    grid->GetPointData()->AddArray(ids);
  }
  return grid;
}

TEST(DevelopabilityFlattenFilter, CracksAreGluedByOriginalPointIds)
{
  const int n = 10, tipRow = 6;
  const vtkIdType uncut = (n + 1) * (n + 1);
  vtkSmartPointer<vtkPolyData> slit = MakeSlitGrid(n, tipRow, true);
  ASSERT_EQ(slit->GetNumberOfPoints(), uncut + tipRow);
  FlattenRun run;
  RunFlatten(run, slit);
  ExpectFlattenArrays(run.Mesh);
  ExpectLayoutMatchesMesh(run.Mesh, run.Layout);
  EXPECT_EQ(FieldValue(run.Mesh, names::GluedCrackEdges), tipRow);
  EXPECT_NEAR(FieldValue(run.Mesh, names::GluedCrackLength), static_cast<double>(tipRow) / n,
    1e-6); // float points
  EXPECT_EQ(FieldValue(run.Mesh, names::NumberOfPieces), 1);
  EXPECT_EQ(FieldValue(run.Mesh, names::FlippedTriangles), 0);
  // The copies became their original points: the uncut grid's points, in order, ids kept.
  ASSERT_EQ(run.Mesh->GetNumberOfPoints(), uncut);
  ASSERT_EQ(run.Layout->GetNumberOfPoints(), uncut);
  vtkDataArray* ids = run.Mesh->GetPointData()->GetArray(names::vtkOriginalPointIds);
  ASSERT_NE(ids, nullptr);
  for (vtkIdType p = 0; p < uncut; ++p)
  {
    EXPECT_EQ(ids->GetComponent(p, 0), static_cast<double>(p));
    double x[3], y[3];
    run.Mesh->GetPoint(p, x);
    slit->GetPoint(p, y);
    EXPECT_TRUE(x[0] == y[0] && x[1] == y[1] && x[2] == y[2]) << "point " << p;
  }
  const auto outputTriangles = Cells(run.Mesh->GetPolys());
  const auto uncutTriangles = GridTriangles(n, n);
  ASSERT_EQ(outputTriangles.size(), uncutTriangles.size());
  for (size_t t = 0; t < uncutTriangles.size(); ++t)
  {
    for (size_t k = 0; k < 3; ++k)
    {
      EXPECT_EQ(outputTriangles[t][k], uncutTriangles[t][k]) << "triangle " << t;
    }
  }
  EXPECT_LT(WorstEdgeLengthError(run.Mesh), 1e-9);
  // The input is not modified.
  EXPECT_EQ(slit->GetNumberOfPoints(), uncut + tipRow);

  // Ids that call the copies other points win over the equal coordinates: nothing is glued.
  FlattenRun otherIds;
  RunFlatten(otherIds, MakeSlitGrid(n, tipRow, true, 1000));
  EXPECT_EQ(FieldValue(otherIds.Mesh, names::GluedCrackEdges), 0);
  EXPECT_EQ(otherIds.Mesh->GetNumberOfPoints(), uncut + tipRow);
  // Without ids, equal coordinates mark the copies.
  FlattenRun byCoordinates;
  RunFlatten(byCoordinates, MakeSlitGrid(n, tipRow, false));
  EXPECT_EQ(FieldValue(byCoordinates.Mesh, names::GluedCrackEdges), tipRow);
  EXPECT_EQ(byCoordinates.Mesh->GetNumberOfPoints(), uncut);
  // GlueCracks off keeps the slit.
  FlattenRun open;
  RunFlatten(open, slit, [](vtkDevelopabilityFlattenFilter* f) { f->GlueCracksOff(); });
  EXPECT_EQ(FieldValue(open.Mesh, names::GluedCrackEdges), 0);
  EXPECT_EQ(open.Mesh->GetNumberOfPoints(), uncut + tipRow);
}

TEST(DevelopabilityFlattenFilter, BoundaryAnglesModeIsRigidOnAPlanarPiece)
{
  FlattenRun run;
  RunFlatten(run, MakePlanarGrid(7, 5, 1.5, 1.0),
    [](vtkDevelopabilityFlattenFilter* f) { f->SetBoundaryModeToBoundaryAngles(); });
  ExpectFlattenArrays(run.Mesh);
  EXPECT_EQ(FieldValue(run.Mesh, names::FlippedTriangles), 0);
  EXPECT_LT(WorstEdgeLengthError(run.Mesh), 1e-9);
}

TEST(DevelopabilityFlattenFilter, QuadsAreTriangulatedAndLinesIgnored)
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetResolution(4, 3);
  plane->Update();
  vtkNew<vtkPolyData> withLine;
  withLine->DeepCopy(plane->GetOutput());
  vtkNew<vtkCellArray> lines;
  const vtkIdType line[2] = { 0, 1 };
  lines->InsertNextCell(2, line);
  withLine->SetLines(lines);
  vtkNew<vtkDevelopabilityFlattenFilter> filter;
  MessageObserver messages(filter);
  filter->SetInputData(withLine);
  ASSERT_EQ(filter->GetExecutive()->Update(), 1);
  EXPECT_TRUE(messages.Errors.empty());
  ASSERT_EQ(messages.Warnings.size(), 1u);
  EXPECT_NE(messages.Warnings[0].find("1 line cells"), std::string::npos) << messages.Warnings[0];
  vtkPolyData* mesh = filter->GetOutput(0);
  EXPECT_EQ(mesh->GetNumberOfPoints(), 20);
  EXPECT_EQ(mesh->GetNumberOfPolys(), 24);
  EXPECT_EQ(mesh->GetNumberOfLines(), 0);
  for (const auto& cell : Cells(mesh->GetPolys()))
  {
    EXPECT_EQ(cell.size(), 3u);
  }
  ExpectFlattenArrays(mesh);
  ExpectLayoutMatchesMesh(mesh, filter->GetOutput(1));
  EXPECT_LT(WorstEdgeLengthError(mesh), 1e-6);
}

TEST(DevelopabilityFlattenFilter, NonManifoldInputIsAnError)
{
  // Three triangles on edge (0, 1).
  auto fin = MakePolyData({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 } },
    { { 0, 1, 2 }, { 1, 0, 3 }, { 0, 1, 4 } });
  vtkNew<vtkDevelopabilityFlattenFilter> filter;
  MessageObserver messages(filter);
  filter->SetInputData(fin);
  EXPECT_EQ(filter->GetExecutive()->Update(), 0);
  EXPECT_TRUE(messages.ErrorContains("1 non-manifold edge"))
    << (messages.Errors.empty() ? "" : messages.Errors[0]);
  EXPECT_EQ(filter->GetOutput(0)->GetNumberOfPoints(), 0);
  EXPECT_EQ(filter->GetOutput(1)->GetNumberOfPoints(), 0);

  // A zero-area triangle.
  auto degenerate = MakePolyData(
    { { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 }, { 0, 1, 0 } }, { { 0, 1, 2 }, { 1, 0, 3 } });
  messages.Errors.clear();
  filter->SetInputData(degenerate);
  EXPECT_EQ(filter->GetExecutive()->Update(), 0);
  EXPECT_TRUE(messages.ErrorContains("1 degenerate (zero-area) triangle"))
    << (messages.Errors.empty() ? "" : messages.Errors[0]);
}

/// Per PatchId, the number of pairs of boundary edges of its layout (texture coordinates) that
/// properly cross (segments sharing a point id, or touching only at an end, do not count).
std::map<int, int> BoundaryCrossings(vtkPolyData* mesh)
{
  vtkDataArray* patchId = mesh->GetCellData()->GetArray(names::PatchId);
  std::map<std::pair<vtkIdType, vtkIdType>, int> directed; // edge -> face
  const auto triangles = Cells(mesh->GetPolys());
  for (size_t f = 0; f < triangles.size(); ++f)
  {
    for (size_t k = 0; k < 3; ++k)
    {
      directed[{ triangles[f][k], triangles[f][(k + 1) % 3] }] = static_cast<int>(f);
    }
  }
  std::map<int, std::vector<std::pair<vtkIdType, vtkIdType>>> boundary;
  for (const auto& edge : directed)
  {
    if (!directed.count({ edge.first.second, edge.first.first }))
    {
      boundary[static_cast<int>(patchId->GetComponent(edge.second, 0))].push_back(edge.first);
    }
  }
  auto orientation = [](const std::array<double, 2>& o, const std::array<double, 2>& a,
                       const std::array<double, 2>& b)
  { return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]); };
  std::map<int, int> crossings;
  for (const auto& piece : boundary)
  {
    int count = 0;
    const auto& edges = piece.second;
    for (size_t i = 0; i < edges.size(); ++i)
    {
      for (size_t j = i + 1; j < edges.size(); ++j)
      {
        const auto [a, b] = edges[i];
        const auto [c, d] = edges[j];
        if (a == c || a == d || b == c || b == d)
        {
          continue;
        }
        const auto pa = UV(mesh, a), pb = UV(mesh, b), pc = UV(mesh, c), pd = UV(mesh, d);
        const double o1 = orientation(pa, pb, pc), o2 = orientation(pa, pb, pd);
        const double o3 = orientation(pc, pd, pa), o4 = orientation(pc, pd, pb);
        count += (o1 * o2 < 0.0 && o3 * o4 < 0.0) ? 1 : 0;
      }
    }
    crossings[piece.first] = count;
  }
  return crossings;
}

/// The points of @p mesh on no boundary edge (interior points of the pieces).
vtkIdType InteriorPointCount(vtkPolyData* mesh)
{
  std::map<std::pair<vtkIdType, vtkIdType>, int> edgeFaces;
  std::set<vtkIdType> used;
  for (const auto& t : Cells(mesh->GetPolys()))
  {
    for (size_t k = 0; k < 3; ++k)
    {
      used.insert(t[k]);
      ++edgeFaces[std::minmax(t[k], t[(k + 1) % 3])];
    }
  }
  std::set<vtkIdType> boundary;
  for (const auto& edge : edgeFaces)
  {
    if (edge.second == 1)
    {
      boundary.insert(edge.first.first);
      boundary.insert(edge.first.second);
    }
  }
  return static_cast<vtkIdType>(used.size() - boundary.size());
}

/// Triangle c of @p actual has the corner positions of triangle c of @p expected, in order.
void ExpectSameTrianglePositions(vtkPolyData* actual, vtkPolyData* expected)
{
  const auto a = Cells(actual->GetPolys());
  const auto b = Cells(expected->GetPolys());
  ASSERT_EQ(a.size(), b.size());
  for (size_t f = 0; f < a.size(); ++f)
  {
    for (size_t k = 0; k < 3; ++k)
    {
      double x[3], y[3];
      actual->GetPoint(a[f][k], x);
      expected->GetPoint(b[f][k], y);
      ASSERT_TRUE(x[0] == y[0] && x[1] == y[1] && x[2] == y[2]) << "triangle " << f;
    }
  }
}

TEST(DevelopabilityFlattenFilter, SeamCutThenFlattenOnASphere)
{
  // Default threshold: every vertex of the coarse sphere is a puncture, so the cut runs through
  // all of them. Threshold 2: no puncture, the closed sphere is only slit open (a strongly
  // non-developable disk). Each with and without overlap splitting.
  for (const double threshold : { 1e-3, 2.0 })
  {
    for (const bool resolve : { true, false })
    {
      SCOPED_TRACE("EnergyThreshold " + std::to_string(threshold) + ", ResolveOverlaps " +
        std::to_string(resolve));
      vtkSmartPointer<vtkPolyData> sphere = MakeSphere(12);
      vtkNew<vtkDevelopabilitySeamCutFilter> cut;
      cut->SetInputData(sphere);
      cut->SetEnergyThreshold(threshold);
      vtkNew<vtkDevelopabilityFlattenFilter> flatten;
      flatten->SetInputConnection(cut->GetOutputPort(0));
      flatten->SetResolveOverlaps(resolve);
      MessageObserver cutMessages(cut);
      MessageObserver messages(flatten);
      ASSERT_EQ(flatten->GetExecutive()->Update(), 1);
      ASSERT_TRUE(cutMessages.Errors.empty()) << cutMessages.Errors[0];
      ASSERT_TRUE(messages.Errors.empty()) << messages.Errors[0];
      vtkPolyData* cutMesh = cut->GetOutput(0);
      vtkPolyData* mesh = flatten->GetOutput(0);
      ExpectFlattenArrays(mesh);
      ExpectLayoutMatchesMesh(mesh, flatten->GetOutput(1));
      EXPECT_EQ(FieldValue(mesh, names::FlippedTriangles), 0);
      const double splits = FieldValue(mesh, names::OverlapSplits);
      const double overlapping = FieldValue(mesh, names::OverlappingPieces);
      // Pieces: the cut's, plus one per split (a path across a disk makes two disks), minus one
      // per merge.
      const double merged = FieldValue(mesh, names::MergedPieces);
      EXPECT_EQ(FieldValue(mesh, names::NumberOfPieces),
        FieldValue(cutMesh, names::NumberOfPieces) + splits - merged);
      // The same triangles at the same positions, the cut's arrays carried over.
      ExpectSameTrianglePositions(mesh, cutMesh);
      if (splits == 0 && merged == 0)
      {
        ExpectSamePoints(mesh, cutMesh);
        EXPECT_EQ(Cells(mesh->GetPolys()), Cells(cutMesh->GetPolys()));
      }
      else if (merged == 0)
      {
        EXPECT_GT(mesh->GetNumberOfPoints(), cutMesh->GetNumberOfPoints());
      }
      ASSERT_NE(mesh->GetPointData()->GetArray(names::vtkOriginalPointIds), nullptr);
      ASSERT_NE(mesh->GetPointData()->GetArray(names::DevelopabilityEnergy), nullptr);
      EXPECT_EQ(FieldValue(mesh, names::SeamLength), FieldValue(cutMesh, names::SeamLength));
      for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
      {
        const std::array<double, 2> uv = UV(mesh, p);
        ASSERT_TRUE(std::isfinite(uv[0]) && std::isfinite(uv[1])) << "point " << p;
      }
      EXPECT_TRUE(std::isfinite(FieldValue(mesh, names::MaxQuasiConformalDistortion)));
      // Overlaps, checked here from the layout: none after splitting; without splitting, a
      // piece whose boundary crosses itself is reported (with a warning).
      int crossingPieces = 0;
      for (const auto& piece : BoundaryCrossings(mesh))
      {
        crossingPieces += piece.second > 0 ? 1 : 0;
      }
      if (resolve)
      {
        EXPECT_EQ(overlapping, 0);
        EXPECT_EQ(crossingPieces, 0);
      }
      else
      {
        EXPECT_EQ(splits, 0);
        EXPECT_GE(overlapping, crossingPieces);
        EXPECT_EQ(messages.Warnings.size(), overlapping > 0 ? 1u : 0u);
      }
      const vtkIdType interior = InteriorPointCount(mesh);
      if (interior == 0)
      {
        // No interior point: the pieces are intrinsically flat (trees of triangles) and unfold
        // isometrically.
        EXPECT_LT(WorstEdgeLengthError(mesh), 1e-6);
        EXPECT_LT(FieldValue(mesh, names::MaxAbsLogConformalFactor), 1e-6);
      }
      std::cout << "Seam Cut (EnergyThreshold " << threshold << ") -> Flatten (ResolveOverlaps "
                << resolve << ") on a sphere: " << FieldValue(cutMesh, names::NumberOfPieces)
                << " -> " << FieldValue(mesh, names::NumberOfPieces) << " pieces, " << splits
                << " splits, " << overlapping << " overlapping, " << interior
                << " interior points, mean |log sigma| "
                << FieldValue(mesh, names::MeanAbsLogConformalFactor) << ", max |log sigma| "
                << FieldValue(mesh, names::MaxAbsLogConformalFactor) << ", max QC "
                << FieldValue(mesh, names::MaxQuasiConformalDistortion) << "\n";
    }
  }
}

TEST(DevelopabilityFlattenFilter, OverlapSplitCopiesMapBackToTheInput)
{
  // A shallow helical ramp of 1.5 turns: nearly flat, so its flattening is nearly the planar
  // annular sector of angle 3π, which overlaps itself. No vtkOriginalPointIds in the input.
  const int n = 72, m = 2;
  std::vector<std::array<double, 3>> points;
  for (int j = 0; j <= m; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      const double angle = 3.0 * Pi * i / n;
      const double radius = 1.0 + 0.3 * j / m;
      points.push_back({ radius * std::cos(angle), radius * std::sin(angle), 0.02 * angle });
    }
  }
  const std::vector<std::vector<vtkIdType>> triangles = GridTriangles(n, m);
  vtkSmartPointer<vtkPolyData> disk = MakePolyData(points, triangles);
  vtkNew<vtkFloatArray> label;
  label->SetName("Label");
  for (vtkIdType p = 0; p < disk->GetNumberOfPoints(); ++p)
  {
    label->InsertNextValue(static_cast<float>(p));
  }
  disk->GetPointData()->AddArray(label);

  FlattenRun run;
  RunFlatten(run, disk);
  vtkPolyData* mesh = run.Mesh;
  ExpectFlattenArrays(mesh);
  ExpectLayoutMatchesMesh(mesh, run.Layout);
  ExpectSameTrianglePositions(mesh, disk);
  const double splits = FieldValue(mesh, names::OverlapSplits);
  std::cout << "helical ramp: " << splits << " overlap splits, "
            << FieldValue(mesh, names::NumberOfPieces) << " pieces, max |log sigma| "
            << FieldValue(mesh, names::MaxAbsLogConformalFactor) << "\n";
  ASSERT_GT(splits, 0) << "the test mesh no longer overlaps: it tests nothing";
  EXPECT_EQ(FieldValue(mesh, names::NumberOfPieces), 1 + splits);
  EXPECT_EQ(FieldValue(mesh, names::OverlappingPieces), 0);
  EXPECT_EQ(FieldValue(mesh, names::FlippedTriangles), 0);
  for (const auto& piece : BoundaryCrossings(mesh))
  {
    EXPECT_EQ(piece.second, 0) << "piece " << piece.first << " still overlaps itself";
  }
  // The split copies: vtkOriginalPointIds (added: the input had none) names the input point each
  // point copies; position and point data are that point's.
  EXPECT_GT(mesh->GetNumberOfPoints(), disk->GetNumberOfPoints());
  vtkIdTypeArray* original =
    vtkIdTypeArray::SafeDownCast(mesh->GetPointData()->GetArray(names::vtkOriginalPointIds));
  ASSERT_NE(original, nullptr);
  vtkDataArray* mapped = mesh->GetPointData()->GetArray("Label");
  ASSERT_NE(mapped, nullptr);
  std::set<vtkIdType> seen;
  for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
  {
    const vtkIdType q = original->GetValue(p);
    ASSERT_GE(q, 0);
    ASSERT_LT(q, disk->GetNumberOfPoints());
    seen.insert(q);
    double x[3], y[3];
    mesh->GetPoint(p, x);
    disk->GetPoint(q, y);
    EXPECT_TRUE(x[0] == y[0] && x[1] == y[1] && x[2] == y[2]) << "point " << p;
    EXPECT_EQ(mapped->GetComponent(p, 0), static_cast<double>(q)) << "point " << p;
  }
  EXPECT_EQ(static_cast<vtkIdType>(seen.size()), disk->GetNumberOfPoints());
  const auto outputTriangles = Cells(mesh->GetPolys());
  for (size_t f = 0; f < triangles.size(); ++f)
  {
    for (size_t k = 0; k < 3; ++k)
    {
      EXPECT_EQ(original->GetValue(outputTriangles[f][k]), triangles[f][k]) << "triangle " << f;
    }
  }

  // Without splitting: one piece, reported as overlapping, with a warning.
  vtkNew<vtkDevelopabilityFlattenFilter> whole;
  whole->ResolveOverlapsOff();
  MessageObserver messages(whole);
  whole->SetInputData(disk);
  ASSERT_EQ(whole->GetExecutive()->Update(), 1);
  EXPECT_TRUE(messages.Errors.empty());
  EXPECT_EQ(FieldValue(whole->GetOutput(0), names::NumberOfPieces), 1);
  EXPECT_EQ(FieldValue(whole->GetOutput(0), names::OverlappingPieces), 1);
  EXPECT_EQ(FieldValue(whole->GetOutput(0), names::OverlapSplits), 0);
  EXPECT_EQ(whole->GetOutput(0)->GetNumberOfPoints(), disk->GetNumberOfPoints());
  EXPECT_EQ(whole->GetOutput(0)->GetPointData()->GetArray(names::vtkOriginalPointIds), nullptr);
  ASSERT_EQ(messages.Warnings.size(), 1u);
  EXPECT_NE(
    messages.Warnings[0].find("1 piece overlaps itself in the layout (ResolveOverlaps is off)"),
    std::string::npos)
    << messages.Warnings[0];
}

TEST(DevelopabilityFlattenFilter, InputArraysAreCarriedOverToBothPorts)
{
  vtkSmartPointer<vtkPolyData> grid = MakePlanarGrid(5, 4, 1.0, 0.8);
  const vtkIdType nPoints = grid->GetNumberOfPoints();
  const vtkIdType nCells = grid->GetNumberOfCells();
  vtkNew<vtkFloatArray> label;
  label->SetName("Label");
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  vtkNew<vtkFloatArray> oldUV;
  oldUV->SetName("OldUV");
  oldUV->SetNumberOfComponents(2);
  for (vtkIdType p = 0; p < nPoints; ++p)
  {
    label->InsertNextValue(static_cast<float>(p));
    normals->InsertNextTuple3(0.0, 0.0, 1.0);
    oldUV->InsertNextTuple2(0.5, 0.5);
  }
  grid->GetPointData()->AddArray(label);
  grid->GetPointData()->SetNormals(normals);
  grid->GetPointData()->SetTCoords(oldUV);
  vtkNew<vtkIntArray> cellLabel;
  cellLabel->SetName("CellLabel");
  for (vtkIdType c = 0; c < nCells; ++c)
  {
    cellLabel->InsertNextValue(static_cast<int>(1000 + c));
  }
  grid->GetCellData()->AddArray(cellLabel);
  vtkNew<vtkStringArray> note;
  note->SetName("Note");
  note->InsertNextValue("kept");
  grid->GetFieldData()->AddArray(note);
  vtkNew<vtkIntArray> staleCount; // an input NumberOfPieces is replaced
  staleCount->SetName(names::NumberOfPieces);
  staleCount->InsertNextValue(42);
  grid->GetFieldData()->AddArray(staleCount);

  FlattenRun run;
  RunFlatten(run, grid);
  for (vtkPolyData* port : { run.Mesh, run.Layout })
  {
    vtkDataArray* mapped = port->GetPointData()->GetArray("Label");
    ASSERT_NE(mapped, nullptr);
    ASSERT_EQ(mapped->GetNumberOfTuples(), nPoints);
    for (vtkIdType p = 0; p < nPoints; ++p)
    {
      EXPECT_EQ(mapped->GetComponent(p, 0), static_cast<double>(p));
    }
    vtkDataArray* cellMapped = port->GetCellData()->GetArray("CellLabel");
    ASSERT_NE(cellMapped, nullptr);
    ASSERT_EQ(cellMapped->GetNumberOfTuples(), nCells);
    for (vtkIdType c = 0; c < nCells; ++c)
    {
      EXPECT_EQ(cellMapped->GetComponent(c, 0), 1000.0 + c);
    }
    vtkStringArray* passed =
      vtkStringArray::SafeDownCast(port->GetFieldData()->GetAbstractArray("Note"));
    ASSERT_NE(passed, nullptr);
    EXPECT_EQ(passed->GetValue(0), "kept");
    EXPECT_EQ(FieldValue(port, names::NumberOfPieces), 1);
    // The new texture coordinates are the active ones (the input's are replaced).
    ASSERT_NE(port->GetPointData()->GetTCoords(), nullptr);
    EXPECT_STREQ(port->GetPointData()->GetTCoords()->GetName(), names::TextureCoordinates);
  }
  // Nothing moved in 3D: port 0 keeps the normals; on the layout they would be stale.
  ASSERT_NE(run.Mesh->GetPointData()->GetNormals(), nullptr);
  EXPECT_EQ(run.Mesh->GetPointData()->GetNormals()->GetComponent(3, 2), 1.0);
  EXPECT_EQ(run.Layout->GetPointData()->GetNormals(), nullptr);
}

TEST(DevelopabilityFlattenFilter, ProgressAndAbort)
{
  vtkSmartPointer<vtkPolyData> cylinder = MakeCutCylinder();
  std::vector<double> fractions;
  vtkNew<vtkCallbackCommand> record;
  record->SetClientData(&fractions);
  record->SetCallback([](vtkObject*, unsigned long, void* clientData, void* callData)
    { static_cast<std::vector<double>*>(clientData)->push_back(*static_cast<double*>(callData)); });
  FlattenRun run;
  run.Filter->AddObserver(vtkCommand::ProgressEvent, record);
  RunFlatten(run, cylinder);
  ASSERT_FALSE(fractions.empty());
  EXPECT_EQ(fractions.front(), 0.0);
  EXPECT_EQ(fractions.back(), 1.0);
  EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));

  // Aborting (here at the first progress event) gives empty outputs and a warning, no error.
  vtkNew<vtkDevelopabilityFlattenFilter> filter;
  vtkNew<vtkCallbackCommand> abort;
  abort->SetCallback([](vtkObject* caller, unsigned long, void*, void*)
    { static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1); });
  filter->AddObserver(vtkCommand::ProgressEvent, abort);
  MessageObserver messages(filter);
  filter->SetInputData(cylinder);
  filter->Update();
  EXPECT_TRUE(messages.Errors.empty());
  ASSERT_EQ(messages.Warnings.size(), 1u);
  EXPECT_NE(messages.Warnings[0].find("aborted before flattening"), std::string::npos);
  EXPECT_EQ(filter->GetOutput(0)->GetNumberOfCells(), 0);
  EXPECT_EQ(filter->GetOutput(1)->GetNumberOfCells(), 0);
}

// Abort during the flattening (after the first of two pieces): a warning, empty outputs.
TEST(DevelopabilityFlattenFilter, AbortDuringFlatteningEmptiesTheOutputs)
{
  std::vector<std::array<double, 3>> points;
  std::vector<std::vector<vtkIdType>> cells;
  for (int piece = 0; piece < 2; ++piece)
  {
    const vtkIdType first = static_cast<vtkIdType>(points.size());
    const int n = 6;
    for (int j = 0; j <= n; ++j)
    {
      for (int i = 0; i <= n; ++i)
      {
        const double s = double(i) / n, t = double(j) / n;
        points.push_back({ s + 3.0 * piece, t, 0.2 * s * t });
      }
    }
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        const vtkIdType a = first + j * (n + 1) + i;
        cells.push_back({ a, a + 1, a + n + 2 });
        cells.push_back({ a, a + n + 2, a + n + 1 });
      }
    }
  }
  vtkNew<vtkDevelopabilityFlattenFilter> flatten;
  FilterTest::MessageObserver messages(flatten);
  vtkNew<vtkCallbackCommand> abortAfterOnePiece;
  abortAfterOnePiece->SetCallback(
    [](vtkObject* caller, unsigned long, void*, void* callData)
    {
      if (*static_cast<double*>(callData) > 0.2)
      {
        static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
      }
    });
  flatten->AddObserver(vtkCommand::ProgressEvent, abortAfterOnePiece);
  flatten->SetInputData(FilterTest::MakePolyData(points, cells));
  flatten->Update();
  EXPECT_TRUE(messages.Errors.empty());
  ASSERT_EQ(messages.Warnings.size(), 1u);
  EXPECT_NE(messages.Warnings[0].find("Developability Flatten aborted: the outputs are empty."),
    std::string::npos)
    << messages.Warnings[0];
  EXPECT_EQ(flatten->GetOutput(0)->GetNumberOfPoints(), 0);
  EXPECT_EQ(flatten->GetOutput(1)->GetNumberOfPoints(), 0);
}
