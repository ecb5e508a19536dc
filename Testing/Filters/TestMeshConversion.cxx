// The filters' own triangulation (vtkDevelopabilityMeshConversion::triangulatePolygons): closed
// polygon meshes with non-planar quads and star-shaped pentagons stay closed, every polygon gives
// n - 2 triangles, and the filters take such meshes.

#include "FilterTestUtilities.h"

#include "vtkDevelopabilityFlowFilter.h"
#include "vtkDevelopabilityMeshConversion.h"

#include "developability/Errors.h"

#include "vtkCellData.h"
#include "vtkIntArray.h"
#include "vtkOBJReader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <utility>

namespace
{

using FilterTest::MakePolyData;

/// A closed prism over a star-shaped (concave) pentagon, its caps non-planar and its side quads
/// twisted: 10 points, 2 pentagons, 5 quads.
vtkSmartPointer<vtkPolyData> MakeStarPrism()
{
  std::vector<std::array<double, 3>> points;
  const double radius[5] = { 1.0, 0.35, 1.0, 1.0, 0.35 }; // two reflex corners
  for (int level = 0; level < 2; ++level)
  {
    for (int k = 0; k < 5; ++k)
    {
      const double angle = 2.0 * 3.141592653589793 * k / 5;
      points.push_back({ radius[k] * std::cos(angle), radius[k] * std::sin(angle),
        level + 0.08 * ((k * 7 + level * 3) % 4) });
    }
  }
  std::vector<std::vector<vtkIdType>> cells;
  cells.push_back({ 4, 3, 2, 1, 0 }); // bottom, seen from outside (below)
  cells.push_back({ 5, 6, 7, 8, 9 }); // top
  for (vtkIdType k = 0; k < 5; ++k)
  {
    const vtkIdType next = (k + 1) % 5;
    cells.push_back({ k, next, next + 5, k + 5 });
  }
  return MakePolyData(points, cells);
}

/// Counts of the directed edges of the triangles of @p mesh: closed and consistently oriented when
/// every directed edge occurs once and its reverse once.
void ExpectClosedAndOriented(vtkPolyData* mesh)
{
  std::map<std::pair<vtkIdType, vtkIdType>, int> directed;
  vtkIdType count = 0;
  const vtkIdType* ids = nullptr;
  vtkCellArray* polys = mesh->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(count, ids);)
  {
    ASSERT_EQ(count, 3);
    for (int e = 0; e < 3; ++e)
    {
      ++directed[{ ids[e], ids[(e + 1) % 3] }];
    }
  }
  for (const auto& [edge, times] : directed)
  {
    EXPECT_EQ(times, 1) << "edge " << edge.first << "-" << edge.second;
    const auto reverse = directed.find({ edge.second, edge.first });
    EXPECT_TRUE(reverse != directed.end() && reverse->second == 1)
      << "edge " << edge.first << "-" << edge.second << " is on a hole or flipped";
  }
  // Euler characteristic of a sphere.
  const vtkIdType edges = static_cast<vtkIdType>(directed.size()) / 2;
  EXPECT_EQ(mesh->GetNumberOfPoints() - edges + mesh->GetNumberOfPolys(), 2);
}

} // namespace

TEST(MeshConversion, StarPrismOfNonPlanarPolygonsStaysClosed)
{
  vtkSmartPointer<vtkPolyData> prism = MakeStarPrism();
  vtkNew<vtkIntArray> tag;
  tag->SetName("Tag");
  for (int c = 0; c < 7; ++c)
  {
    tag->InsertNextValue(100 + c);
  }
  prism->GetCellData()->AddArray(tag);
  vtkDevelopabilityMeshConversion::TriangulationReport report;
  vtkSmartPointer<vtkPolyData> triangles =
    vtkDevelopabilityMeshConversion::triangulatePolygons(prism, &report);
  EXPECT_EQ(triangles->GetNumberOfPolys(), 2 * 3 + 5 * 2);
  EXPECT_EQ(report.polygons, 7);
  EXPECT_EQ(report.fans, 0);
  ExpectClosedAndOriented(triangles);
  // Each triangle carries the cell data of its polygon.
  vtkDataArray* tags = triangles->GetCellData()->GetArray("Tag");
  ASSERT_NE(tags, nullptr);
  EXPECT_EQ(tags->GetComponent(0, 0), 100);
  EXPECT_EQ(tags->GetComponent(3, 0), 101);
  EXPECT_EQ(tags->GetComponent(6, 0), 102);
  EXPECT_EQ(tags->GetComponent(15, 0), 106);
  EXPECT_EQ(prism->GetNumberOfPolys(), 7) << "the input is not modified";

  // The flow takes it as the closed surface it is.
  vtkNew<vtkDevelopabilityFlowFilter> flow;
  FilterTest::MessageObserver messages(flow);
  flow->SetInputData(prism);
  flow->SetMaximumIterations(3);
  flow->SetSubdivisionLevels(0);
  flow->RemeshOff();
  flow->Update();
  EXPECT_TRUE(messages.Errors.empty()) << messages.Errors.front();
  EXPECT_EQ(flow->GetOutput()->GetNumberOfPolys(), 16);
}

TEST(MeshConversion, RepeatedCornersAndBadPolygons)
{
  // A quad with a corner written twice in a row is a triangle; one that uses a point twice apart
  // is refused with the polygon named.
  const std::vector<std::array<double, 3>> points = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 },
    { 0, 1, 0 } };
  vtkDevelopabilityMeshConversion::TriangulationReport report;
  vtkSmartPointer<vtkPolyData> repeated = vtkDevelopabilityMeshConversion::triangulatePolygons(
    MakePolyData(points, { { 0, 1, 1, 2, 3 }, { 0, 2, 3, 0 } }), &report);
  EXPECT_EQ(repeated->GetNumberOfPolys(), 2 + 1);
  EXPECT_EQ(report.repeatedCorners, 2);
  try
  {
    vtkDevelopabilityMeshConversion::triangulatePolygons(
      MakePolyData(points, { { 0, 1, 2 }, { 0, 1, 2, 1, 3 } }));
    FAIL() << "a pentagon using point 1 twice was triangulated";
  }
  catch (const developability::InvalidInputError& error)
  {
    EXPECT_NE(std::string(error.what()).find("polygon 1 (cell 1, 5 corners)"), std::string::npos)
      << error.what();
  }
}

TEST(MeshConversion, SpotControlMeshOfQuadsAndPentagonsStaysClosed)
{
  const std::string path = DEVELOPABILITY_SOURCE_DIR "/../shared/data/spot_control_mesh.obj";
  if (!std::ifstream(path).good())
  {
    GTEST_SKIP() << "test mesh not present: " << path;
  }
  vtkNew<vtkOBJReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkDevelopabilityMeshConversion::TriangleMeshInput input =
    vtkDevelopabilityMeshConversion::extractTriangleMesh(reader->GetOutput(), true);
  // 4 triangles, 160 quads and 16 pentagons: 4 + 320 + 48 triangles.
  EXPECT_EQ(input.mesh.numberOfFaces(), 372);
  EXPECT_TRUE(developability::validateTriangleMesh(input.mesh).isValid())
    << developability::validateTriangleMesh(input.mesh).describe();
  EXPECT_EQ(input.mesh.numberOfVertices(), 188);
}

TEST(MeshConversion, PointsWithoutPolygonsAreNamed)
{
  vtkSmartPointer<vtkPolyData> points =
    MakePolyData({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } }, {});
  vtkNew<vtkDevelopabilityFlowFilter> flow;
  FilterTest::MessageObserver messages(flow);
  flow->SetInputData(points);
  flow->Update();
  ASSERT_EQ(messages.Warnings.size(), 1u);
  EXPECT_NE(messages.Warnings[0].find("has 3 points but no polygons"), std::string::npos)
    << messages.Warnings[0];
  EXPECT_EQ(flow->GetOutput()->GetNumberOfPoints(), 0);
}

TEST(MeshConversion, NonManifoldPointsMadeByTheMergeAreNamed)
{
  // Two tetrahedra whose apexes are two points at one position: merged, one non-manifold vertex.
  const std::vector<std::array<double, 3>> points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 },
    { 0, 0, 1 }, { 0, 0, 1 }, { 1, 0, 2 }, { 0, 1, 2 }, { 0, 0, 2 } };
  const std::vector<std::vector<vtkIdType>> cells = { { 0, 2, 1 }, { 0, 1, 3 }, { 0, 3, 2 },
    { 1, 2, 3 }, { 4, 5, 6 }, { 4, 7, 5 }, { 4, 6, 7 }, { 5, 7, 6 } };
  vtkNew<vtkDevelopabilityFlowFilter> flow;
  FilterTest::MessageObserver messages(flow);
  flow->SetInputData(MakePolyData(points, cells));
  flow->SetMaximumIterations(2);
  flow->Update();
  ASSERT_EQ(messages.Errors.size(), 1u);
  EXPECT_NE(messages.Errors[0].find("1 non-manifold vertex (1 of them made by merging the input's "
                                    "coincident points"),
    std::string::npos)
    << messages.Errors[0];
}
