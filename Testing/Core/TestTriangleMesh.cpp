#include "developability/Errors.h"
#include "developability/mesh/ProceduralMeshes.h"
#include "developability/mesh/TriangleMesh.h"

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

TEST(TriangleMeshValidation, CountsDoublyCoveredTriangles)
{
  // A triangle and its reverse: every edge has two consistently oriented faces, but the two faces
  // cover each other (their subdivision would give edges with four faces).
  TriangleMesh mesh;
  mesh.vertices.resize(3, 3);
  mesh.vertices << 0, 0, 0, 1, 0, 0, 0, 1, 0;
  mesh.faces.resize(2, 3);
  mesh.faces << 0, 1, 2, 2, 1, 0;
  const MeshValidationReport report = validateTriangleMesh(mesh);
  EXPECT_EQ(report.duplicateFacePairs, 1);
  EXPECT_EQ(report.nonManifoldEdges, 0);
  EXPECT_EQ(report.inconsistentEdges, 0);
  EXPECT_EQ(report.describe(),
    "1 pair of triangles on the same three vertices (a doubly covered triangle)");
  EXPECT_THROW(requireValidTriangleMesh(mesh), TopologyError);

  // Two such pillows, the second listed with its vertices rotated: counted once per pair.
  mesh.vertices.conservativeResize(6, 3);
  mesh.vertices.bottomRows(3) = mesh.vertices.topRows(3).array() + 5.0;
  mesh.faces.conservativeResize(4, 3);
  mesh.faces.bottomRows(2) << 4, 5, 3, 3, 5, 4;
  EXPECT_EQ(validateTriangleMesh(mesh).duplicateFacePairs, 2);

  // Closed meshes share edges but no vertex triple: valid.
  EXPECT_TRUE(validateTriangleMesh(makeIcosphere(0)).isValid());
  EXPECT_TRUE(validateTriangleMesh(makeCube(1)).isValid());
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

TEST(TriangleMeshValidation, GeometryValidationCountsWhatTheFullOneCountsButTopology)
{
  // Every geometric and index problem at once, plus a non-manifold edge, a flipped face and an
  // isolated vertex: the geometric validation reports the same counts except the topological ones.
  TriangleMesh mesh = makeIcosphere(1);
  std::swap(mesh.faces(5, 1), mesh.faces(5, 2));
  mesh.vertices(3, 1) = std::numeric_limits<double>::quiet_NaN();
  mesh.faces(7, 2) = mesh.faces(7, 0);
  mesh.vertices.conservativeResize(mesh.vertices.rows() + 1, 3);
  mesh.vertices.row(mesh.vertices.rows() - 1) << 5, 5, 5;
  mesh.faces(9, 0) = static_cast<Index>(mesh.vertices.rows());
  const MeshValidationReport full = validateTriangleMesh(mesh);
  const MeshValidationReport geometry = validateTriangleGeometry(mesh);
  EXPECT_GT(full.inconsistentEdges, 0);
  EXPECT_EQ(geometry.inconsistentEdges, 0);
  EXPECT_EQ(geometry.nonManifoldEdges, 0);
  EXPECT_EQ(geometry.nonManifoldVertices, 0);
  EXPECT_EQ(geometry.nonFiniteVertices, 1);
  EXPECT_EQ(geometry.repeatedIndexFaces, 1);
  EXPECT_EQ(geometry.outOfRangeIndices, 1);
  EXPECT_EQ(geometry.unreferencedVertices, full.unreferencedVertices);
  EXPECT_EQ(geometry.nonFiniteVertices, full.nonFiniteVertices);
  EXPECT_EQ(geometry.repeatedIndexFaces, full.repeatedIndexFaces);
  EXPECT_EQ(geometry.outOfRangeIndices, full.outOfRangeIndices);
  EXPECT_EQ(geometry.zeroAreaFaces, full.zeroAreaFaces);

  TriangleMesh flat = twoTriangles();
  flat.vertices.row(2) << 0.5, 0, 0;
  EXPECT_EQ(validateTriangleGeometry(flat).zeroAreaFaces, 1);
  // Topology alone is not its business: the three faces on one edge pass.
  TriangleMesh fin;
  fin.vertices.resize(5, 3);
  fin.vertices << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1;
  fin.faces.resize(3, 3);
  fin.faces << 0, 1, 2, 1, 0, 3, 0, 1, 4;
  EXPECT_TRUE(validateTriangleGeometry(fin).isValid());
  EXPECT_FALSE(validateTriangleMesh(fin).isValid());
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
