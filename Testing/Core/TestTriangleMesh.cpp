#include "developability/Errors.h"
#include "developability/ProceduralMeshes.h"
#include "developability/TriangleMesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace developability;

namespace
{
TriangleMesh twoTriangles()
{
  TriangleMesh mesh;
  mesh.vertices.resize(4, 3);
  mesh.vertices << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0;
  mesh.faces.resize(2, 3);
  mesh.faces << 0, 1, 2, 0, 2, 3;
  return mesh;
}
} // namespace

TEST(TriangleMeshValidation, CleanMeshesAreValid)
{
  for (const TriangleMesh& mesh : { makeIcosphere(2), makeOpenCylinder(12, 4), makeTorus(12, 8),
         makeCube(3), makeFoldedSheet(6, 1.0), twoTriangles() })
  {
    const MeshValidationReport report = validateTriangleMesh(mesh);
    EXPECT_TRUE(report.isValid()) << report.describe();
    EXPECT_EQ(report.describe(), "");
    EXPECT_NO_THROW(requireValidTriangleMesh(mesh));
  }
}

TEST(TriangleMeshValidation, CountsNonFiniteCoordinates)
{
  TriangleMesh mesh = makeIcosphere(1);
  mesh.vertices(3, 1) = std::numeric_limits<double>::quiet_NaN();
  mesh.vertices(7, 0) = std::numeric_limits<double>::infinity();
  const MeshValidationReport report = validateTriangleMesh(mesh);
  EXPECT_EQ(report.nonFiniteVertices, 2);
  EXPECT_FALSE(report.isValid());
  EXPECT_NE(report.describe().find("2 vertices with NaN/Inf coordinates"), std::string::npos);
  EXPECT_THROW(requireValidTriangleMesh(mesh), InvalidInputError);
}

TEST(TriangleMeshValidation, CountsOutOfRangeIndices)
{
  TriangleMesh mesh = twoTriangles();
  mesh.faces(1, 2) = 4;
  mesh.faces(0, 0) = -1;
  const MeshValidationReport report = validateTriangleMesh(mesh);
  EXPECT_EQ(report.outOfRangeIndices, 2);
  EXPECT_THROW(requireValidTriangleMesh(mesh), InvalidInputError);
}

TEST(TriangleMeshValidation, CountsDegenerateTriangles)
{
  TriangleMesh mesh = twoTriangles();
  mesh.faces(1, 2) = 0; // repeated vertex
  EXPECT_EQ(validateTriangleMesh(mesh).repeatedIndexFaces, 1);

  TriangleMesh flat = twoTriangles();
  flat.vertices.row(2) << 0.5, 0, 0; // vertex 2 on the segment 0-1: face 0 has zero area
  const MeshValidationReport report = validateTriangleMesh(flat);
  EXPECT_EQ(report.zeroAreaFaces, 1);
  EXPECT_NE(report.describe().find("1 degenerate (zero-area) triangle"), std::string::npos);
  EXPECT_THROW(requireValidTriangleMesh(flat), InvalidInputError);
}

TEST(TriangleMeshValidation, CountsNonManifoldEdges)
{
  TriangleMesh mesh;
  mesh.vertices.resize(5, 3);
  mesh.vertices << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1;
  mesh.faces.resize(3, 3);
  mesh.faces << 0, 1, 2, 1, 0, 3, 0, 1, 4; // edge (0, 1) has three faces
  const MeshValidationReport report = validateTriangleMesh(mesh);
  EXPECT_EQ(report.nonManifoldEdges, 1);
  EXPECT_THROW(requireValidTriangleMesh(mesh), TopologyError);
}

TEST(TriangleMeshValidation, CountsInconsistentOrientation)
{
  TriangleMesh mesh = makeIcosphere(1);
  std::swap(mesh.faces(5, 1), mesh.faces(5, 2)); // flip one face: its three edges disagree
  const MeshValidationReport report = validateTriangleMesh(mesh);
  EXPECT_EQ(report.inconsistentEdges, 3);
  EXPECT_NE(
    report.describe().find("3 edges with inconsistent face orientation"), std::string::npos);
  EXPECT_THROW(requireValidTriangleMesh(mesh), TopologyError);
}

TEST(TriangleMeshValidation, CountsNonManifoldVertices)
{
  // Two triangles touching at vertex 0 only (a bow tie).
  TriangleMesh mesh;
  mesh.vertices.resize(5, 3);
  mesh.vertices << 0, 0, 0, 1, 0, 0, 1, 1, 0, -1, 0, 0, -1, -1, 0;
  mesh.faces.resize(2, 3);
  mesh.faces << 0, 1, 2, 0, 3, 4;
  const MeshValidationReport report = validateTriangleMesh(mesh);
  EXPECT_EQ(report.nonManifoldVertices, 1);
  EXPECT_EQ(report.nonManifoldEdges, 0);
  EXPECT_THROW(requireValidTriangleMesh(mesh), TopologyError);
}

TEST(TriangleMeshValidation, UnreferencedVerticesAreAllowed)
{
  TriangleMesh mesh = twoTriangles();
  mesh.vertices.conservativeResize(5, 3);
  mesh.vertices.row(4) << 7, 7, 7;
  const MeshValidationReport report = validateTriangleMesh(mesh);
  EXPECT_EQ(report.unreferencedVertices, 1);
  EXPECT_TRUE(report.isValid());
}

TEST(MergeCoincidentVertices, IdentityOnCleanMesh)
{
  const TriangleMesh mesh = makeIcosphere(2);
  const VertexMergeResult merged = mergeCoincidentVertices(mesh);
  EXPECT_EQ(merged.mergedVertices, 0);
  EXPECT_EQ(merged.mesh.vertices, mesh.vertices);
  EXPECT_EQ(merged.mesh.faces, mesh.faces);
}

TEST(MergeCoincidentVertices, MergesSplitSeamsStably)
{
  // An "OBJ-style" split: vertex 2 duplicated as vertex 4 for the second face.
  TriangleMesh mesh;
  mesh.vertices.resize(5, 3);
  mesh.vertices << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 1, 1, 0;
  mesh.faces.resize(2, 3);
  mesh.faces << 0, 1, 2, 0, 4, 3;
  const VertexMergeResult merged = mergeCoincidentVertices(mesh);
  EXPECT_EQ(merged.mergedVertices, 1);
  ASSERT_EQ(merged.mesh.numberOfVertices(), 4);
  EXPECT_EQ(merged.mesh.faces(1, 1), 2);
  EXPECT_EQ(merged.inputToOutput[4], 2);
  EXPECT_EQ(merged.outputToInput[3], 3);
  EXPECT_TRUE(validateTriangleMesh(merged.mesh).isValid());
}

TEST(MergeCoincidentVertices, RejectsOutOfRangeIndices)
{
  TriangleMesh mesh = twoTriangles();
  mesh.faces(0, 0) = 9;
  EXPECT_THROW(mergeCoincidentVertices(mesh), InvalidInputError);
}
