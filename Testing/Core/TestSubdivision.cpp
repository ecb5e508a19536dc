#include "developability/Errors.h"
#include "developability/mesh/HalfedgeMesh.h"
#include "developability/mesh/MeshGeometry.h"
#include "developability/mesh/ProceduralMeshes.h"
#include "developability/flow/Subdivision.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

using namespace developability;

namespace
{

struct NamedMesh
{
  std::string name;
  TriangleMesh mesh;
  bool open;
};

TriangleMesh makeMesh(
  const std::vector<Eigen::Vector3d>& points, const std::vector<Eigen::Vector3i>& triangles)
{
  TriangleMesh mesh;
  mesh.vertices.resize(static_cast<Index>(points.size()), 3);
  for (size_t v = 0; v < points.size(); ++v)
  {
    mesh.vertices.row(static_cast<Index>(v)) = points[v].transpose();
  }
  mesh.faces.resize(static_cast<Index>(triangles.size()), 3);
  for (size_t f = 0; f < triangles.size(); ++f)
  {
    mesh.faces.row(static_cast<Index>(f)) = triangles[f].transpose();
  }
  return mesh;
}

TriangleMesh makeSingleTriangle()
{
  return makeMesh({ { 0, 0, 0 }, { 1, 0, 0 }, { 0.25, 0.75, 0.5 } }, { { 0, 1, 2 } });
}

/// The test meshes of the brief: closed genus 0 and 1, open with one and two boundary loops.
std::vector<NamedMesh> testMeshes()
{
  return { { "icosphere", makeIcosphere(1), false },
    { "open cylinder", makeOpenCylinder(8, 3), true },
    { "folded sheet", makeFoldedSheet(4, 0.7), true }, { "torus", makeTorus(8, 5), false },
    { "single triangle", makeSingleTriangle(), true } };
}

Index countBoundaryVertices(const HalfedgeMesh& connectivity)
{
  Index count = 0;
  for (Index v = 0; v < connectivity.numberOfVertices(); ++v)
  {
    count += connectivity.isBoundaryVertex(v) ? 1 : 0;
  }
  return count;
}

std::pair<Index, Index> sortedPair(Index a, Index b)
{
  return { std::min(a, b), std::max(a, b) };
}

/// The undirected edges of @p mesh.
std::set<std::pair<Index, Index>> edgeSet(const TriangleMesh& mesh)
{
  std::set<std::pair<Index, Index>> edges;
  for (Index f = 0; f < mesh.numberOfFaces(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      edges.insert(sortedPair(mesh.faces(f, c), mesh.faces(f, (c + 1) % 3)));
    }
  }
  return edges;
}

} // namespace

TEST(Subdivision, ExactCountsAndTopologyAtEveryLevel)
{
  for (const NamedMesh& named : testMeshes())
  {
    SCOPED_TRACE(named.name);
    TriangleMesh mesh = named.mesh;
    const HalfedgeMesh original(mesh.faces, mesh.numberOfVertices());
    const Index chi = original.eulerCharacteristic();
    const Index loops = original.numberOfBoundaryLoops();
    Index boundaryVertices = countBoundaryVertices(original);
    EXPECT_EQ(boundaryVertices > 0, named.open);
    for (int level = 1; level <= 3; ++level)
    {
      SCOPED_TRACE("level " + std::to_string(level));
      const HalfedgeMesh parent(mesh.faces, mesh.numberOfVertices());
      const Index V = parent.numberOfVertices();
      const Index E = parent.numberOfEdges();
      const Index F = parent.numberOfFaces();

      const SubdivisionStep step = subdivideMidpointOnce(mesh);
      EXPECT_TRUE(validateTriangleMesh(step.mesh).isValid())
        << validateTriangleMesh(step.mesh).describe();
      const HalfedgeMesh child(step.mesh.faces, step.mesh.numberOfVertices());
      EXPECT_NO_THROW(child.validate());
      EXPECT_EQ(child.numberOfFaces(), 4 * F);
      EXPECT_EQ(child.numberOfVertices(), V + E);
      EXPECT_EQ(child.numberOfEdges(), 2 * E + 3 * F);
      EXPECT_EQ(child.eulerCharacteristic(), chi);
      EXPECT_EQ(child.numberOfBoundaryLoops(), loops);
      const Index childBoundaryVertices = countBoundaryVertices(child);
      EXPECT_EQ(childBoundaryVertices, 2 * boundaryVertices);
      EXPECT_EQ(static_cast<Index>(step.edgeVertexParents.size()), E);
      EXPECT_EQ(static_cast<Index>(step.faceParent.size()), 4 * F);
      boundaryVertices = childBoundaryVertices;
      mesh = step.mesh;
    }
  }
}

TEST(Subdivision, OriginalVerticesStayAndNewVerticesAreExactMidpoints)
{
  for (const NamedMesh& named : testMeshes())
  {
    SCOPED_TRACE(named.name);
    const TriangleMesh& mesh = named.mesh;
    const SubdivisionStep step = subdivideMidpointOnce(mesh);
    const Index V = mesh.numberOfVertices();
    // Bitwise: the original positions are copied, not recomputed.
    EXPECT_TRUE(step.mesh.vertices.topRows(V) == mesh.vertices);

    // Every edge of the parent is split exactly once, at its exact midpoint.
    const std::set<std::pair<Index, Index>> parentEdges = edgeSet(mesh);
    std::set<std::pair<Index, Index>> splitEdges;
    for (size_t k = 0; k < step.edgeVertexParents.size(); ++k)
    {
      const auto [a, b] = step.edgeVertexParents[k];
      EXPECT_LT(a, b) << "parents of new vertex " << k << " not sorted";
      EXPECT_TRUE(parentEdges.count({ a, b })) << "parents of new vertex " << k << " not an edge";
      splitEdges.insert({ a, b });
      const Eigen::RowVector3d midpoint = 0.5 * (mesh.vertices.row(a) + mesh.vertices.row(b));
      EXPECT_TRUE(step.mesh.vertices.row(V + static_cast<Index>(k)) == midpoint) << k;
    }
    EXPECT_EQ(splitEdges, parentEdges);
  }
}

TEST(Subdivision, ChildFacesFollowTheDocumentedLayout)
{
  for (const NamedMesh& named : testMeshes())
  {
    SCOPED_TRACE(named.name);
    const TriangleMesh& mesh = named.mesh;
    const SubdivisionStep step = subdivideMidpointOnce(mesh);
    const Index V = mesh.numberOfVertices();
    std::map<std::pair<Index, Index>, Index> midpointOf;
    for (size_t k = 0; k < step.edgeVertexParents.size(); ++k)
    {
      const auto [a, b] = step.edgeVertexParents[k];
      midpointOf[{ a, b }] = V + static_cast<Index>(k);
    }
    for (Index f = 0; f < mesh.numberOfFaces(); ++f)
    {
      const Index i = mesh.faces(f, 0), j = mesh.faces(f, 1), k = mesh.faces(f, 2);
      const Index mij = midpointOf.at(sortedPair(i, j));
      const Index mjk = midpointOf.at(sortedPair(j, k));
      const Index mki = midpointOf.at(sortedPair(k, i));
      EXPECT_EQ(step.mesh.faces.row(4 * f + 0), Eigen::RowVector3i(i, mij, mki)) << f;
      EXPECT_EQ(step.mesh.faces.row(4 * f + 1), Eigen::RowVector3i(mij, j, mjk)) << f;
      EXPECT_EQ(step.mesh.faces.row(4 * f + 2), Eigen::RowVector3i(mki, mjk, k)) << f;
      EXPECT_EQ(step.mesh.faces.row(4 * f + 3), Eigen::RowVector3i(mij, mjk, mki)) << f;
      for (int c = 0; c < 4; ++c)
      {
        EXPECT_EQ(step.faceParent[4 * f + c], f);
      }
    }
  }
}

TEST(Subdivision, ChildFacesKeepTheParentsPlaneAndOrientation)
{
  for (const NamedMesh& named : testMeshes())
  {
    SCOPED_TRACE(named.name);
    const TriangleMesh& mesh = named.mesh;
    const SubdivisionStep step = subdivideMidpointOnce(mesh);
    const FaceGeometry parents = computeFaceGeometry(mesh.vertices, mesh.faces);
    const FaceGeometry children = computeFaceGeometry(step.mesh.vertices, step.mesh.faces);
    for (Index c = 0; c < step.mesh.numberOfFaces(); ++c)
    {
      const Index f = step.faceParent[c];
      // Same unit normal (not its opposite): planar split, orientation kept; a quarter of the area.
      EXPECT_LT((children.normals.row(c) - parents.normals.row(f)).norm(), 1e-12) << c;
      EXPECT_NEAR(children.areas[c], 0.25 * parents.areas[f], 1e-12 * parents.areas[f]) << c;
    }
  }
}

TEST(Subdivision, NumbersNewVerticesInTheOrderEdgesAreFirstMet)
{
  // Unit square as (0, 1, 2), (0, 2, 3): edges met in the order 01, 12, 20, 23, 30.
  const TriangleMesh square =
    makeMesh({ { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 } }, { { 0, 1, 2 }, { 0, 2, 3 } });
  const SubdivisionStep step = subdivideMidpointOnce(square);
  const std::vector<std::array<Index, 2>> expected = { { 0, 1 }, { 1, 2 }, { 0, 2 }, { 2, 3 },
    { 0, 3 } };
  EXPECT_EQ(step.edgeVertexParents, expected);
  Eigen::MatrixX3i faces(8, 3);
  faces << 0, 4, 6, 4, 1, 5, 6, 5, 2, 4, 5, 6, // face 0: m01 = 4, m12 = 5, m20 = 6
    0, 6, 8, 6, 2, 7, 8, 7, 3, 6, 7, 8;        // face 1: m02 = 6, m23 = 7, m30 = 8
  EXPECT_EQ(step.mesh.faces, faces);
  EXPECT_EQ(step.faceParent, (std::vector<Index>{ 0, 0, 0, 0, 1, 1, 1, 1 }));
  EXPECT_TRUE(step.mesh.vertices.row(6) == Eigen::RowVector3d(0.5, 0.5, 0.0));
}

TEST(Subdivision, IsolatedVerticesAreKept)
{
  TriangleMesh mesh = makeMesh({ { 0, 0, 0 }, { 5, 5, 5 }, { 1, 0, 0 }, { 0, 1, 0 } },
    { { 0, 2, 3 } }); // vertex 1 is unreferenced
  const SubdivisionStep step = subdivideMidpointOnce(mesh);
  EXPECT_EQ(step.mesh.numberOfVertices(), 4 + 3);
  EXPECT_EQ(step.mesh.numberOfFaces(), 4);
  EXPECT_TRUE(step.mesh.vertices.row(1) == Eigen::RowVector3d(5, 5, 5));
  const HalfedgeMesh child(step.mesh.faces, step.mesh.numberOfVertices());
  EXPECT_NO_THROW(child.validate());
  EXPECT_TRUE(child.isIsolatedVertex(1));
  EXPECT_EQ(validateTriangleMesh(step.mesh).unreferencedVertices, 1);
}

TEST(Subdivision, MeshWithoutFacesComesBackUnchanged)
{
  TriangleMesh points;
  points.vertices = Eigen::MatrixX3d::Random(3, 3);
  points.faces.resize(0, 3);
  const SubdivisionStep step = subdivideMidpointOnce(points);
  EXPECT_TRUE(step.mesh.vertices == points.vertices);
  EXPECT_EQ(step.mesh.numberOfFaces(), 0);
  EXPECT_TRUE(step.edgeVertexParents.empty());
  EXPECT_TRUE(step.faceParent.empty());
}

TEST(Subdivision, ZeroAreaFacesAreSubdividedToo)
{
  // Subdivision is combinatorial: a sliver is allowed and gives zero-area children.
  const TriangleMesh sliver =
    makeMesh({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 2, 0, 0 } }, { { 0, 1, 2 }, { 1, 0, 3 } });
  const SubdivisionStep step = subdivideMidpointOnce(sliver);
  EXPECT_EQ(step.mesh.numberOfFaces(), 8);
  EXPECT_EQ(validateTriangleMesh(step.mesh).zeroAreaFaces, 4);
}

TEST(Subdivision, ZeroLevelsReturnTheInputAndLevelsCompose)
{
  const TriangleMesh mesh = makeOpenCylinder(6, 2);
  const TriangleMesh same = subdivideMidpoint(mesh, 0);
  EXPECT_TRUE(same.vertices == mesh.vertices);
  EXPECT_EQ(same.faces, mesh.faces);

  const TriangleMesh twice = subdivideMidpoint(mesh, 2);
  const TriangleMesh stepwise = subdivideMidpointOnce(subdivideMidpointOnce(mesh).mesh).mesh;
  EXPECT_TRUE(twice.vertices == stepwise.vertices);
  EXPECT_EQ(twice.faces, stepwise.faces);
  EXPECT_EQ(twice.numberOfFaces(), 16 * mesh.numberOfFaces());

  const TriangleMesh icosphere = makeIcosphere(0);
  const TriangleMesh fine = subdivideMidpoint(icosphere, 3);
  EXPECT_EQ(fine.numberOfFaces(), 20 * 64);
  EXPECT_EQ(fine.numberOfVertices(), 10 * 64 + 2); // V = 10·4^s + 2 on a closed genus-0 mesh
}

TEST(Subdivision, InvalidInputThrowsTypedErrors)
{
  const TriangleMesh good = makeSingleTriangle();
  EXPECT_THROW(subdivideMidpoint(good, -1), InvalidInputError);

  TriangleMesh outOfRange = good;
  outOfRange.faces(0, 2) = 3;
  TriangleMesh repeated = good;
  repeated.faces(0, 2) = 0;
  TriangleMesh nonFinite = good;
  nonFinite.vertices(1, 1) = std::numeric_limits<double>::quiet_NaN();
  // Three triangles on edge (0, 1).
  const TriangleMesh fin =
    makeMesh({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 } },
      { { 0, 1, 2 }, { 1, 0, 3 }, { 0, 1, 4 } });
  // Two triangles traversing edge (0, 1) in the same direction.
  const TriangleMesh flipped =
    makeMesh({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 } }, { { 0, 1, 2 }, { 0, 1, 3 } });
  // Two triangles sharing only vertex 0 (a bow tie).
  const TriangleMesh bowTie =
    makeMesh({ { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { -1, 0, 0 }, { -1, -1, 0 } },
      { { 0, 1, 2 }, { 0, 3, 4 } });

  for (int levels : { 0, 1, 2 })
  {
    SCOPED_TRACE("levels " + std::to_string(levels));
    EXPECT_THROW(subdivideMidpoint(outOfRange, levels), InvalidInputError);
    EXPECT_THROW(subdivideMidpoint(repeated, levels), InvalidInputError);
    EXPECT_THROW(subdivideMidpoint(nonFinite, levels), InvalidInputError);
    EXPECT_THROW(subdivideMidpoint(fin, levels), TopologyError);
    EXPECT_THROW(subdivideMidpoint(flipped, levels), TopologyError);
    EXPECT_THROW(subdivideMidpoint(bowTie, levels), TopologyError);
  }
  EXPECT_THROW(subdivideMidpointOnce(outOfRange), InvalidInputError);
  EXPECT_THROW(subdivideMidpointOnce(nonFinite), InvalidInputError);
  EXPECT_THROW(subdivideMidpointOnce(fin), TopologyError);
  EXPECT_THROW(subdivideMidpointOnce(flipped), TopologyError);
  EXPECT_THROW(subdivideMidpointOnce(bowTie), TopologyError);
}

// The counts after subdivision are known exactly before any work, and a result beyond the index
// range or the machine's memory is refused up front with the estimate.
TEST(Subdivision, CountsAreExactAndOversizedResultsAreRefusedFirst)
{
  const TriangleMesh sphere = makeIcosphere(1);
  const TriangleMesh disk = makeFoldedSheet(4, 0.3);
  for (const TriangleMesh* mesh : { &sphere, &disk })
  {
    for (int levels = 0; levels <= 3; ++levels)
    {
      const SubdivisionCounts counts = subdivisionCounts(*mesh, levels);
      const TriangleMesh fine = subdivideMidpoint(*mesh, levels);
      EXPECT_EQ(counts.vertices, fine.numberOfVertices()) << levels;
      EXPECT_EQ(counts.faces, fine.numberOfFaces()) << levels;
    }
  }
  SubdivisionCounts beyondIndex;
  beyondIndex.faces = 1LL << 40;
  beyondIndex.vertices = 1LL << 39;
  EXPECT_THROW(requireMemoryForSubdivision("test", beyondIndex, 1.0), InvalidInputError);
  SubdivisionCounts huge;
  huge.faces = 2000000000LL; // fits an Index; 800 GB at 400 bytes each
  huge.vertices = 1000000000LL;
  huge.edges = 2000000000LL;
  if (availableMemoryBytes() > 0 && availableMemoryBytes() < 800000000000ULL)
  {
    try
    {
      requireMemoryForSubdivision("the test's levels", huge, 400.0);
      FAIL() << "800 GB were not refused";
    }
    catch (const InvalidInputError& error)
    {
      EXPECT_NE(std::string(error.what()).find("the test's levels would make 2000000000 triangles"),
        std::string::npos)
        << error.what();
      EXPECT_NE(std::string(error.what()).find("GB of memory available"), std::string::npos)
        << error.what();
    }
  }
  EXPECT_NO_THROW(requireMemoryForSubdivision("small", subdivisionCounts(sphere, 2), 400.0));
}
