// Unit tests of vtkDevelopabilitySubdivideFilter in VTK's unit-test pattern: print, defaults, no
// input, empty input, one triangle, quads, non-manifold input, input unmodified, attribute policy
// (point data interpolated, cell data copied, field data passed, normals dropped), level counts.

#include "vtkDevelopabilitySubdivideFilter.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"

#include "FilterTestUtilities.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

using namespace FilterTest;

namespace
{

/// vtkPlaneSource's 4 × 3 quads on [−0.5, 0.5]² (20 points; with normals and texture coordinates).
vtkSmartPointer<vtkPolyData> MakePlane()
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetResolution(4, 3);
  plane->Update();
  return plane->GetOutput();
}

/// Runs the filter on @p input with @p levels subdivisions and no error expected.
vtkSmartPointer<vtkPolyData> Subdivide(vtkPolyData* input, int levels)
{
  vtkNew<vtkDevelopabilitySubdivideFilter> filter;
  MessageObserver messages(filter);
  filter->SetInputData(input);
  filter->SetNumberOfSubdivisions(levels);
  filter->Update();
  EXPECT_TRUE(messages.Errors.empty()) << messages.Errors.front();
  vtkSmartPointer<vtkPolyData> output = filter->GetOutput();
  return output;
}

/// Bitwise equality of the first points of @p actual and all points of @p expected, in order.
void ExpectSameLeadingPoints(vtkPolyData* actual, vtkPolyData* expected)
{
  ASSERT_GE(actual->GetNumberOfPoints(), expected->GetNumberOfPoints());
  for (vtkIdType p = 0; p < expected->GetNumberOfPoints(); ++p)
  {
    double a[3], b[3];
    actual->GetPoint(p, a);
    expected->GetPoint(p, b);
    EXPECT_TRUE(a[0] == b[0] && a[1] == b[1] && a[2] == b[2]) << "point " << p;
  }
}

/// The triangles of @p mesh as id triples; fails for any other cell.
std::vector<std::array<vtkIdType, 3>> Triangles(vtkPolyData* mesh)
{
  std::vector<std::array<vtkIdType, 3>> triangles;
  vtkIdType count = 0;
  const vtkIdType* ids = nullptr;
  vtkCellArray* polys = mesh->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(count, ids);)
  {
    EXPECT_EQ(count, 3);
    if (count == 3)
    {
      triangles.push_back({ ids[0], ids[1], ids[2] });
    }
  }
  return triangles;
}

/// Number of undirected edges of the triangles of @p mesh.
vtkIdType CountEdges(vtkPolyData* mesh)
{
  std::set<std::pair<vtkIdType, vtkIdType>> edges;
  for (const auto& t : Triangles(mesh))
  {
    for (int c = 0; c < 3; ++c)
    {
      edges.insert(std::minmax(t[c], t[(c + 1) % 3]));
    }
  }
  return static_cast<vtkIdType>(edges.size());
}

/// Unnormalized normal (f_j − f_i) × (f_k − f_i) of a triangle.
std::array<double, 3> TriangleNormal(vtkPolyData* mesh, const std::array<vtkIdType, 3>& t)
{
  double a[3], b[3], c[3];
  mesh->GetPoint(t[0], a);
  mesh->GetPoint(t[1], b);
  mesh->GetPoint(t[2], c);
  const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  return { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0] };
}

vtkSmartPointer<vtkDoubleArray> MakePointField(
  vtkPolyData* mesh, const char* name, double (*field)(const double x[3]))
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfTuples(mesh->GetNumberOfPoints());
  for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
  {
    double x[3];
    mesh->GetPoint(p, x);
    array->SetValue(p, field(x));
  }
  return array;
}

} // namespace

TEST(DevelopabilitySubdivideFilter, PrintSelfMentionsEveryParameter)
{
  vtkNew<vtkDevelopabilitySubdivideFilter> filter;
  std::ostringstream out;
  filter->Print(out);
  for (const char* name : { "NumberOfSubdivisions", "MergeCoincidentPoints" })
  {
    EXPECT_NE(out.str().find(name), std::string::npos) << name;
  }
}

TEST(DevelopabilitySubdivideFilter, DefaultsAreTheDocumentedOnes)
{
  vtkNew<vtkDevelopabilitySubdivideFilter> filter;
  EXPECT_EQ(filter->GetNumberOfSubdivisions(), 1);
  EXPECT_TRUE(filter->GetMergeCoincidentPoints());
  filter->SetNumberOfSubdivisions(-3);
  EXPECT_EQ(filter->GetNumberOfSubdivisions(), 0);
  filter->SetNumberOfSubdivisions(9);
  EXPECT_EQ(filter->GetNumberOfSubdivisions(), 8);
  filter->MergeCoincidentPointsOff();
  EXPECT_FALSE(filter->GetMergeCoincidentPoints());
}

TEST(DevelopabilitySubdivideFilter, NoInputIsAnErrorNotACrash)
{
  vtkNew<vtkDevelopabilitySubdivideFilter> filter;
  MessageObserver messages(filter);
  MessageObserver executiveMessages(filter->GetExecutive());
  filter->Update();
  EXPECT_FALSE(messages.Errors.empty() && executiveMessages.Errors.empty());
}

TEST(DevelopabilitySubdivideFilter, EmptyInputGivesEmptyOutput)
{
  vtkNew<vtkPolyData> empty;
  vtkNew<vtkDevelopabilitySubdivideFilter> filter;
  MessageObserver messages(filter);
  filter->SetInputData(empty);
  filter->Update();
  EXPECT_TRUE(messages.Errors.empty());
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfCells(), 0);
}

TEST(DevelopabilitySubdivideFilter, OneTriangleGivesFourTrianglesAndSixPoints)
{
  auto triangle = MakePolyData({ { 0, 0, 0 }, { 2, 0, 0 }, { 0, 2, 0 } }, { { 0, 1, 2 } });
  vtkSmartPointer<vtkPolyData> out = Subdivide(triangle, 1);
  ASSERT_EQ(out->GetNumberOfPoints(), 6);
  ASSERT_EQ(out->GetNumberOfPolys(), 4);
  ExpectSameLeadingPoints(out, triangle);
  // Midpoints in the order the edges are met: (0, 1), (1, 2), (2, 0).
  const double midpoints[3][3] = { { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 } };
  for (vtkIdType k = 0; k < 3; ++k)
  {
    double x[3];
    out->GetPoint(3 + k, x);
    EXPECT_TRUE(x[0] == midpoints[k][0] && x[1] == midpoints[k][1] && x[2] == midpoints[k][2])
      << "midpoint " << k;
  }
  const std::vector<std::array<vtkIdType, 3>> expected = { { 0, 3, 5 }, { 3, 1, 4 }, { 5, 4, 2 },
    { 3, 4, 5 } };
  EXPECT_EQ(Triangles(out), expected);
  // The parent's orientation (+z) and a quarter of its area each: |normal| = 2 · area = 1.
  for (const auto& t : Triangles(out))
  {
    const std::array<double, 3> n = TriangleNormal(out, t);
    EXPECT_EQ(n[0], 0.0);
    EXPECT_EQ(n[1], 0.0);
    EXPECT_EQ(n[2], 1.0);
  }
}

TEST(DevelopabilitySubdivideFilter, QuadsAreTriangulatedThenSubdivided)
{
  vtkSmartPointer<vtkPolyData> plane = MakePlane(); // V = 20, 12 quads → F = 24, E = 43
  vtkSmartPointer<vtkPolyData> out = Subdivide(plane, 1);
  EXPECT_EQ(out->GetNumberOfPoints(), 20 + 43);
  EXPECT_EQ(out->GetNumberOfPolys(), 4 * 24);
  EXPECT_EQ(CountEdges(out), 2 * 43 + 3 * 24);
  EXPECT_EQ(Triangles(out).size(), 96u);
  ExpectSameLeadingPoints(out, plane);
}

TEST(DevelopabilitySubdivideFilter, TwoLevelsHaveTheExactCounts)
{
  // Plane: V 20 → 63 → 221, E 43 → 158 → 604, F 24 → 96 → 384 (χ = 1).
  vtkSmartPointer<vtkPolyData> plane = Subdivide(MakePlane(), 2);
  EXPECT_EQ(plane->GetNumberOfPoints(), 221);
  EXPECT_EQ(plane->GetNumberOfPolys(), 384);
  EXPECT_EQ(CountEdges(plane), 604);
  // Sphere (closed, χ = 2): V 122 → 482 → 1922, F 240 → 960 → 3840.
  vtkSmartPointer<vtkPolyData> sphereInput = MakeSphere(12);
  ASSERT_EQ(sphereInput->GetNumberOfPoints(), 122);
  vtkSmartPointer<vtkPolyData> sphere = Subdivide(sphereInput, 2);
  EXPECT_EQ(sphere->GetNumberOfPoints(), 1922);
  EXPECT_EQ(sphere->GetNumberOfPolys(), 3840);
  EXPECT_EQ(sphere->GetNumberOfPoints() - CountEdges(sphere) + sphere->GetNumberOfPolys(), 2);
  ExpectSameLeadingPoints(sphere, sphereInput);
}

TEST(DevelopabilitySubdivideFilter, ZeroSubdivisionsGiveTheTriangulatedMergedInput)
{
  vtkSmartPointer<vtkPolyData> plane = MakePlane();
  vtkSmartPointer<vtkPolyData> out = Subdivide(plane, 0);
  EXPECT_EQ(out->GetNumberOfPoints(), 20);
  EXPECT_EQ(out->GetNumberOfPolys(), 24);
  EXPECT_EQ(Triangles(out).size(), 24u);
  ExpectSameLeadingPoints(out, plane);

  // Point 2 duplicated as point 4: merged away.
  auto split = MakePolyData({ { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 1, 1, 0 } },
    { { 0, 1, 2 }, { 0, 4, 3 } });
  vtkSmartPointer<vtkPolyData> merged = Subdivide(split, 0);
  EXPECT_EQ(merged->GetNumberOfPoints(), 4);
  const std::vector<std::array<vtkIdType, 3>> expected = { { 0, 1, 2 }, { 0, 2, 3 } };
  EXPECT_EQ(Triangles(merged), expected);
}

TEST(DevelopabilitySubdivideFilter, NonManifoldInputIsAnError)
{
  // Three triangles on edge (0, 1).
  auto fin = MakePolyData({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 } },
    { { 0, 1, 2 }, { 1, 0, 3 }, { 0, 1, 4 } });
  vtkNew<vtkDevelopabilitySubdivideFilter> filter;
  MessageObserver messages(filter);
  filter->SetInputData(fin);
  filter->Update();
  EXPECT_TRUE(messages.ErrorContains("Cannot subdivide this mesh: 1 non-manifold edge"))
    << (messages.Errors.empty() ? "" : messages.Errors[0]);
  EXPECT_EQ(messages.Errors.size(), 1u); // reported by validation, before any Core call
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);
}

TEST(DevelopabilitySubdivideFilter, NonFiniteCoordinatesAreAnError)
{
  vtkSmartPointer<vtkPolyData> sphere = MakeSphere(8);
  sphere->GetPoints()->SetPoint(3, std::numeric_limits<double>::quiet_NaN(), 0, 0);
  vtkNew<vtkDevelopabilitySubdivideFilter> filter;
  MessageObserver messages(filter);
  filter->SetInputData(sphere);
  filter->Update();
  EXPECT_TRUE(messages.ErrorContains("1 vertex with NaN/Inf coordinates"));
  EXPECT_EQ(messages.Errors.size(), 1u);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);
}

TEST(DevelopabilitySubdivideFilter, ZeroAreaTrianglesAreSubdivided)
{
  // Triangle 1 is a sliver (points 1, 0, 3 collinear): subdivision is combinatorial.
  auto sliver = MakePolyData(
    { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 2, 0, 0 } }, { { 0, 1, 2 }, { 1, 0, 3 } });
  vtkSmartPointer<vtkPolyData> out = Subdivide(sliver, 1);
  EXPECT_EQ(out->GetNumberOfPolys(), 8);
  EXPECT_EQ(out->GetNumberOfPoints(), 4 + 5);
}

TEST(DevelopabilitySubdivideFilter, InputIsNotModified)
{
  vtkSmartPointer<vtkPolyData> sphere = MakeSphere(12);
  vtkNew<vtkPolyData> copy;
  copy->DeepCopy(sphere);
  const vtkMTimeType mtime = sphere->GetMTime();
  vtkNew<vtkDevelopabilitySubdivideFilter> filter;
  filter->SetInputData(sphere);
  filter->SetNumberOfSubdivisions(2);
  filter->Update();
  EXPECT_EQ(sphere->GetMTime(), mtime);
  EXPECT_EQ(sphere->GetNumberOfPoints(), copy->GetNumberOfPoints());
  ExpectSameLeadingPoints(sphere, copy);
  EXPECT_EQ(sphere->GetNumberOfPolys(), copy->GetNumberOfPolys());
  EXPECT_EQ(sphere->GetPointData()->GetNumberOfArrays(), copy->GetPointData()->GetNumberOfArrays());
  EXPECT_EQ(sphere->GetCellData()->GetNumberOfArrays(), copy->GetCellData()->GetNumberOfArrays());
  EXPECT_EQ(sphere->GetFieldData()->GetNumberOfArrays(), 0);
}

TEST(DevelopabilitySubdivideFilter, PointDataAreInterpolatedAtTheMidpoints)
{
  // A linear field stays linear under midpoint interpolation, at every level; the plane's texture
  // coordinates are linear too (t = (x + ½, y + ½)). Its normals go stale and are dropped.
  vtkSmartPointer<vtkPolyData> plane = MakePlane();
  auto linear = [](const double x[3]) { return 2.0 * x[0] - 3.0 * x[1] + 0.5 * x[2] + 1.0; };
  plane->GetPointData()->AddArray(MakePointField(plane, "Linear", linear));
  ASSERT_NE(plane->GetPointData()->GetNormals(), nullptr);
  ASSERT_NE(plane->GetPointData()->GetTCoords(), nullptr);
  vtkSmartPointer<vtkPolyData> out = Subdivide(plane, 2);
  vtkDataArray* values = out->GetPointData()->GetArray("Linear");
  vtkDataArray* tcoords = out->GetPointData()->GetTCoords();
  ASSERT_NE(values, nullptr);
  ASSERT_NE(tcoords, nullptr);
  EXPECT_EQ(values->GetNumberOfTuples(), out->GetNumberOfPoints());
  EXPECT_EQ(out->GetPointData()->GetNormals(), nullptr);
  for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
  {
    double x[3];
    out->GetPoint(p, x);
    EXPECT_NEAR(values->GetComponent(p, 0), linear(x), 1e-12) << p;
    EXPECT_NEAR(tcoords->GetComponent(p, 0), x[0] + 0.5, 1e-6) << p;
    EXPECT_NEAR(tcoords->GetComponent(p, 1), x[1] + 0.5, 1e-6) << p;
  }

  // A non-linear field: a midpoint gets the mean of its parents' values, not f(midpoint).
  auto triangle = MakePolyData({ { 0, 0, 0 }, { 2, 0, 0 }, { 0, 2, 0 } }, { { 0, 1, 2 } });
  auto square = [](const double x[3]) { return x[0] * x[0] + 10.0 * x[1]; }; // 0, 4, 20
  triangle->GetPointData()->AddArray(MakePointField(triangle, "Square", square));
  vtkSmartPointer<vtkPolyData> fine = Subdivide(triangle, 1);
  vtkDataArray* squares = fine->GetPointData()->GetArray("Square");
  ASSERT_NE(squares, nullptr);
  const double expected[6] = { 0, 4, 20, 2, 12, 10 }; // m01, m12, m20
  for (vtkIdType p = 0; p < 6; ++p)
  {
    EXPECT_EQ(squares->GetComponent(p, 0), expected[p]) << p;
  }
}

TEST(DevelopabilitySubdivideFilter, CellDataAreCopiedToTheChildren)
{
  vtkSmartPointer<vtkPolyData> sphere = MakeSphere(8);
  const vtkIdType nCells = sphere->GetNumberOfCells();
  vtkNew<vtkIntArray> ids;
  ids->SetName("ParentId");
  vtkNew<vtkFloatArray> normals;
  normals->SetName("CellNormals");
  normals->SetNumberOfComponents(3);
  for (vtkIdType c = 0; c < nCells; ++c)
  {
    ids->InsertNextValue(static_cast<int>(c));
    normals->InsertNextTuple3(0, 0, 1);
  }
  sphere->GetCellData()->AddArray(ids);
  sphere->GetCellData()->SetNormals(normals);
  vtkSmartPointer<vtkPolyData> out = Subdivide(sphere, 2);
  ASSERT_EQ(out->GetNumberOfCells(), 16 * nCells);
  vtkDataArray* copied = out->GetCellData()->GetArray("ParentId");
  ASSERT_NE(copied, nullptr);
  EXPECT_TRUE(vtkIntArray::SafeDownCast(copied) != nullptr);
  ASSERT_EQ(copied->GetNumberOfTuples(), 16 * nCells);
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    EXPECT_EQ(copied->GetComponent(c, 0), static_cast<double>(c / 16)) << c;
  }
  EXPECT_EQ(out->GetCellData()->GetNormals(), nullptr);
}

TEST(DevelopabilitySubdivideFilter, FieldDataArePassed)
{
  vtkSmartPointer<vtkPolyData> sphere = MakeSphere(8);
  vtkNew<vtkDoubleArray> note;
  note->SetName("Provenance");
  note->InsertNextValue(42.0);
  sphere->GetFieldData()->AddArray(note);
  for (int levels : { 0, 2 })
  {
    vtkSmartPointer<vtkPolyData> out = Subdivide(sphere, levels);
    vtkDataArray* passed = out->GetFieldData()->GetArray("Provenance");
    ASSERT_NE(passed, nullptr) << levels;
    EXPECT_EQ(passed->GetComponent(0, 0), 42.0);
  }
}

TEST(DevelopabilitySubdivideFilter, MergesCoincidentPointsAndMapsPointData)
{
  // Square split into two triangles with point 2 duplicated as point 4 (as OBJ readers do).
  auto split = MakePolyData({ { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 1, 1, 0 } },
    { { 0, 1, 2 }, { 0, 4, 3 } });
  vtkNew<vtkFloatArray> scalars;
  scalars->SetName("Label");
  for (int k = 0; k < 5; ++k)
  {
    scalars->InsertNextValue(10.0f * k);
  }
  split->GetPointData()->AddArray(scalars);
  vtkNew<vtkDevelopabilitySubdivideFilter> filter;
  filter->SetInputData(split);
  filter->Update();
  vtkPolyData* merged = filter->GetOutput();
  EXPECT_EQ(merged->GetNumberOfPoints(), 4 + 5);
  EXPECT_EQ(merged->GetNumberOfPolys(), 8);
  vtkDataArray* label = merged->GetPointData()->GetArray("Label");
  ASSERT_NE(label, nullptr);
  EXPECT_EQ(label->GetComponent(2, 0), 20.0);
  EXPECT_EQ(label->GetComponent(3, 0), 30.0);
  EXPECT_EQ(label->GetComponent(6, 0), 10.0); // midpoint of the diagonal (0, 2)

  // Without merging, the two triangles touch at vertex 0 only: a non-manifold vertex.
  filter->MergeCoincidentPointsOff();
  MessageObserver messages(filter);
  filter->Update();
  EXPECT_TRUE(messages.ErrorContains("1 non-manifold vertex (MergeCoincidentPoints is off)"));
}

TEST(DevelopabilitySubdivideFilter, LinesAndVerticesAreIgnoredWithAWarning)
{
  vtkSmartPointer<vtkPolyData> sphere = MakeSphere(8);
  vtkNew<vtkCellArray> lines;
  const vtkIdType line[2] = { 0, 1 };
  lines->InsertNextCell(2, line);
  sphere->SetLines(lines);
  vtkNew<vtkDevelopabilitySubdivideFilter> filter;
  MessageObserver messages(filter);
  filter->SetInputData(sphere);
  filter->Update();
  EXPECT_TRUE(messages.Errors.empty());
  EXPECT_EQ(messages.Warnings.size(), 1u);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfLines(), 0);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPolys(), 4 * sphere->GetNumberOfPolys());
}

TEST(DevelopabilitySubdivideFilter, ProgressPerLevelAndAbortReturnsTheLastCompletedLevel)
{
  vtkSmartPointer<vtkPolyData> sphere = MakeSphere(8);
  vtkNew<vtkDevelopabilitySubdivideFilter> filter;
  filter->SetInputData(sphere);
  filter->SetNumberOfSubdivisions(4);
  std::vector<double> progress;
  vtkNew<vtkCallbackCommand> record;
  record->SetClientData(&progress);
  record->SetCallback([](vtkObject*, unsigned long, void* clientData, void* callData)
    { static_cast<std::vector<double>*>(clientData)->push_back(*static_cast<double*>(callData)); });
  filter->AddObserver(vtkCommand::ProgressEvent, record);
  filter->Update();
  for (double level : { 0.25, 0.5, 0.75, 1.0 })
  {
    EXPECT_NE(std::find(progress.begin(), progress.end(), level), progress.end()) << level;
  }
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPolys(), 256 * sphere->GetNumberOfPolys());

  // Abort once the second level is done: the output is that level, complete and valid.
  filter->SetNumberOfSubdivisions(5);
  vtkNew<vtkCallbackCommand> abortAtHalf;
  abortAtHalf->SetCallback(
    [](vtkObject* caller, unsigned long, void*, void* callData)
    {
      if (*static_cast<double*>(callData) >= 0.4 && *static_cast<double*>(callData) < 1.0)
      {
        static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
      }
    });
  filter->AddObserver(vtkCommand::ProgressEvent, abortAtHalf);
  MessageObserver messages(filter);
  filter->Update();
  EXPECT_TRUE(messages.Errors.empty());
  EXPECT_EQ(messages.Warnings.size(), 1u);
  vtkPolyData* out = filter->GetOutput();
  EXPECT_EQ(out->GetNumberOfPolys(), 16 * sphere->GetNumberOfPolys());
  EXPECT_EQ(out->GetNumberOfPoints() - CountEdges(out) + out->GetNumberOfPolys(), 2);
}

TEST(DevelopabilitySubdivideFilter, PluginXmlDefaultsAndRangesEqualTheCxxOnes)
{
  std::ifstream file(DEVELOPABILITY_PLUGIN_XML);
  ASSERT_TRUE(file.good()) << DEVELOPABILITY_PLUGIN_XML;
  const std::string xml((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  // Only this filter's proxy: other proxies have properties of the same names.
  const std::regex proxyPattern(
    "<SourceProxy name=\"DevelopabilitySubdivide\" "
    "class=\"vtkDevelopabilitySubdivideFilter\"[\\s\\S]*?</SourceProxy>");
  std::smatch proxyMatch;
  ASSERT_TRUE(std::regex_search(xml, proxyMatch, proxyPattern));
  const std::string proxy = proxyMatch.str();
  auto property = [&proxy](const std::string& name)
  {
    const std::regex pattern("<IntVectorProperty name=\"" + name + "\" command=\"Set" + name +
      "\"[^>]*default_values=\"([^\"]*)\"[^>]*>([\\s\\S]*?)</IntVectorProperty>");
    std::smatch match;
    EXPECT_TRUE(std::regex_search(proxy, match, pattern)) << name;
    return std::make_pair(match.size() > 1 ? match[1].str() : std::string("-1"),
      match.size() > 2 ? match[2].str() : std::string());
  };
  vtkNew<vtkDevelopabilitySubdivideFilter> filter;
  EXPECT_EQ(std::stoi(property("NumberOfSubdivisions").first), filter->GetNumberOfSubdivisions());
  EXPECT_EQ(
    std::stoi(property("MergeCoincidentPoints").first) != 0, filter->GetMergeCoincidentPoints());
  // The range equals the clamp range of the setter.
  EXPECT_NE(property("NumberOfSubdivisions").second.find("min=\"0\" max=\"8\""), std::string::npos);
  EXPECT_NE(property("MergeCoincidentPoints").second.find("<BooleanDomain"), std::string::npos);
  filter->SetNumberOfSubdivisions(9);
  EXPECT_EQ(filter->GetNumberOfSubdivisions(), 8);
  EXPECT_NE(proxy.find("label=\"Developability Subdivide\""), std::string::npos);
  EXPECT_NE(proxy.find("<ShowInMenu category=\"Developability\"/>"), std::string::npos);
}
