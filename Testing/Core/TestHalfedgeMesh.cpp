#include "developability/Errors.h"
#include "developability/mesh/HalfedgeMesh.h"
#include "developability/mesh/ProceduralMeshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

using namespace developability;

TEST(HalfedgeMesh, IcosphereCountsAndInvariants)
{
  const TriangleMesh mesh = makeIcosphere(2);
  const HalfedgeMesh hm(mesh.faces, mesh.numberOfVertices());
  EXPECT_NO_THROW(hm.validate());
  EXPECT_EQ(hm.numberOfVertices(), 162);
  EXPECT_EQ(hm.numberOfFaces(), 320);
  EXPECT_EQ(hm.numberOfEdges(), 480);
  EXPECT_EQ(hm.numberOfHalfedges(), 960);
  EXPECT_EQ(hm.eulerCharacteristic(), 2);
  EXPECT_EQ(hm.numberOfBoundaryLoops(), 0);
  EXPECT_EQ(hm.faceMatrix(), mesh.faces);
  Index valence5 = 0;
  for (Index v = 0; v < hm.numberOfVertices(); ++v)
  {
    EXPECT_FALSE(hm.isBoundaryVertex(v));
    EXPECT_EQ(hm.valence(v), hm.faceDegree(v));
    valence5 += hm.valence(v) == 5 ? 1 : 0;
  }
  EXPECT_EQ(valence5, 12);
}

TEST(HalfedgeMesh, BoundaryVertices)
{
  const TriangleMesh sheet = makeFoldedSheet(4, 0.5); // 5×5 grid
  const HalfedgeMesh hm(sheet.faces, sheet.numberOfVertices());
  EXPECT_NO_THROW(hm.validate());
  Index boundary = 0;
  for (Index v = 0; v < hm.numberOfVertices(); ++v)
  {
    if (hm.isBoundaryVertex(v))
    {
      ++boundary;
      EXPECT_EQ(hm.valence(v), hm.faceDegree(v) + 1);
      EXPECT_TRUE(hm.isBoundaryHalfedge(hm.twin(hm.vertexHalfedge(v))));
    }
  }
  EXPECT_EQ(boundary, 16);
  EXPECT_EQ(hm.numberOfBoundaryLoops(), 1);
  EXPECT_EQ(hm.eulerCharacteristic(), 1);
}

TEST(HalfedgeMesh, StarsAreCyclicallyOrdered)
{
  for (const TriangleMesh& mesh :
    { makeIcosphere(2), makeOpenCylinder(9, 3), makeFoldedSheet(6, 1.0) })
  {
    const HalfedgeMesh hm(mesh.faces, mesh.numberOfVertices());
    const VertexStars stars = buildVertexStars(hm);
    ASSERT_EQ(stars.numberOfVertices(), mesh.numberOfVertices());
    for (Index v = 0; v < mesh.numberOfVertices(); ++v)
    {
      const Index begin = stars.offsets[v];
      const Index count = stars.faceDegree(v);
      ASSERT_GT(count, 0);
      std::set<Index> distinct;
      for (Index s = 0; s < count; ++s)
      {
        const Index f = stars.faces[begin + s];
        distinct.insert(f);
        EXPECT_EQ(mesh.faces(f, stars.corner[begin + s]), v);
        // Counter-clockwise: the vertex before v in face s is the vertex after v in face s+1.
        if (s + 1 < count || !stars.isBoundary(v))
        {
          const Index g = stars.faces[begin + (s + 1) % count];
          const int cf = stars.corner[begin + s];
          const int cg = stars.corner[begin + (s + 1) % count];
          EXPECT_EQ(mesh.faces(f, (cf + 2) % 3), mesh.faces(g, (cg + 1) % 3));
        }
      }
      EXPECT_EQ(static_cast<Index>(distinct.size()), count);
    }
  }
}

TEST(HalfedgeMesh, IsolatedVerticesAreAllowed)
{
  TriangleMesh mesh = makeIcosphere(0);
  mesh.vertices.conservativeResize(13, 3);
  mesh.vertices.row(12).setZero();
  const HalfedgeMesh hm(mesh.faces, mesh.numberOfVertices());
  EXPECT_NO_THROW(hm.validate());
  EXPECT_TRUE(hm.isIsolatedVertex(12));
  EXPECT_EQ(hm.valence(12), 0);
  EXPECT_EQ(hm.eulerCharacteristic(), 2);
  EXPECT_EQ(buildVertexStars(hm).faceDegree(12), 0);
}

TEST(HalfedgeMesh, RejectsBadConnectivity)
{
  Eigen::MatrixX3i nonManifoldEdge(3, 3);
  nonManifoldEdge << 0, 1, 2, 1, 0, 3, 0, 1, 4;
  EXPECT_THROW(HalfedgeMesh(nonManifoldEdge, 5), TopologyError);

  Eigen::MatrixX3i bowTie(2, 3);
  bowTie << 0, 1, 2, 0, 3, 4;
  EXPECT_THROW(HalfedgeMesh(bowTie, 5), TopologyError);

  Eigen::MatrixX3i flipped = makeIcosphere(0).faces;
  std::swap(flipped(0, 1), flipped(0, 2));
  EXPECT_THROW(HalfedgeMesh(flipped, 12), TopologyError);

  Eigen::MatrixX3i outOfRange(1, 3);
  outOfRange << 0, 1, 5;
  EXPECT_THROW(HalfedgeMesh(outOfRange, 3), InvalidInputError);

  Eigen::MatrixX3i repeated(1, 3);
  repeated << 0, 1, 1;
  EXPECT_THROW(HalfedgeMesh(repeated, 3), InvalidInputError);
}

TEST(HalfedgeMesh, TwoClosedFansAtOneVertexAreNonManifold)
{
  // Two cones glued at their apex 0 only: every edge is manifold, vertex 0 is not.
  Eigen::MatrixX3i faces(6, 3);
  faces << 0, 1, 2, 0, 2, 3, 0, 3, 1, // closed fan around 0 with rim 1-2-3
    0, 4, 5, 0, 5, 6, 0, 6, 4;        // second closed fan around 0 with rim 4-5-6
  EXPECT_THROW(HalfedgeMesh(faces, 7), TopologyError);
}
