#include "developability/Errors.h"
#include "developability/mesh/HalfedgeMesh.h"
#include "developability/mesh/MeshGeometry.h"
#include "developability/mesh/ProceduralMeshes.h"
#include "developability/flow/Remeshing.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <iostream>
#include <random>
#include <set>
#include <vector>

using namespace developability;

namespace
{

Eigen::Vector3d point(const TriangleMesh& mesh, Index v)
{
  return mesh.vertices.row(v).transpose();
}

Index countSmallCorners(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
  const Eigen::Vector3d& p2, double minimumAngle)
{
  const TriangleGeometry g = computeTriangleGeometry(p0, p1, p2);
  return (g.angles.array() < minimumAngle).count();
}

Index countSmallCorners(const TriangleMesh& mesh, double minimumAngle)
{
  Index count = 0;
  for (Index f = 0; f < mesh.numberOfFaces(); ++f)
  {
    count += countSmallCorners(point(mesh, mesh.faces(f, 0)), point(mesh, mesh.faces(f, 1)),
      point(mesh, mesh.faces(f, 2)), minimumAngle);
  }
  return count;
}

bool bitwiseEqual(const TriangleMesh& a, const TriangleMesh& b)
{
  return a.vertices.rows() == b.vertices.rows() && a.faces.rows() == b.faces.rows() &&
    std::memcmp(a.vertices.data(), b.vertices.data(), sizeof(double) * a.vertices.size()) == 0 &&
    std::memcmp(a.faces.data(), b.faces.data(), sizeof(int) * a.faces.size()) == 0;
}

bool samePoint(const Eigen::Vector3d& p, const Eigen::Vector3d& q)
{
  return (p.array() == q.array()).all();
}

/// Output vertex whose source is @p input, or −1 when that input vertex was removed.
Index outputOf(const RemeshingResult& result, Index input)
{
  const auto it = std::find(result.vertexSource.begin(), result.vertexSource.end(), input);
  return it == result.vertexSource.end() ? -1
                                         : static_cast<Index>(it - result.vertexSource.begin());
}

/// Every structural check a remeshed mesh must pass.
void expectValidManifold(const TriangleMesh& mesh)
{
  const MeshValidationReport report = validateTriangleMesh(mesh);
  EXPECT_TRUE(report.isValid()) << report.describe();
  EXPECT_EQ(report.unreferencedVertices, 0);
  const HalfedgeMesh connectivity(mesh.faces, mesh.numberOfVertices());
  EXPECT_NO_THROW(connectivity.validate());
}

/// A neighbour of @p v in @p mesh (the second vertex of the first face containing v).
Index someNeighbour(const TriangleMesh& mesh, Index v)
{
  for (Index f = 0; f < mesh.numberOfFaces(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      if (mesh.faces(f, c) == v)
      {
        return mesh.faces(f, (c + 1) % 3);
      }
    }
  }
  return -1;
}

/// Moves vertex @p b to a + fraction · (b − a): the faces on edge ab become needles.
TriangleMesh pushTowards(TriangleMesh mesh, Index b, Index a, double fraction)
{
  mesh.vertices.row(b) =
    mesh.vertices.row(a) + fraction * (mesh.vertices.row(b) - mesh.vertices.row(a));
  return mesh;
}

std::set<Index> boundaryVertices(const TriangleMesh& mesh)
{
  const HalfedgeMesh connectivity(mesh.faces, mesh.numberOfVertices());
  std::set<Index> boundary;
  for (Index v = 0; v < connectivity.numberOfVertices(); ++v)
  {
    if (connectivity.isBoundaryVertex(v))
    {
      boundary.insert(v);
    }
  }
  return boundary;
}

/// Plants @p count needles and caps at random faces: a needle pulls corner j next to corner i
/// (|ij| shrinks to 0.1–1 %), a cap pushes corner k next to the midpoint of ij.
TriangleMesh plantNeedlesAndCaps(TriangleMesh mesh, Index count, std::uint32_t seed)
{
  std::mt19937 generator(seed);
  auto uniform = [&generator](double low, double high)
  { return low + (high - low) * (generator() / 4294967295.0); };
  for (Index n = 0; n < count; ++n)
  {
    const Index f = static_cast<Index>(generator() % mesh.numberOfFaces());
    const int corner = static_cast<int>(generator() % 3);
    const Index i = mesh.faces(f, corner);
    const Index j = mesh.faces(f, (corner + 1) % 3);
    const Index k = mesh.faces(f, (corner + 2) % 3);
    if (generator() % 2 == 0)
    {
      mesh = pushTowards(mesh, j, i, uniform(0.001, 0.01));
    }
    else
    {
      const Eigen::RowVector3d midpoint = 0.5 * (mesh.vertices.row(i) + mesh.vertices.row(j));
      mesh.vertices.row(k) = midpoint + uniform(0.001, 0.01) * (mesh.vertices.row(k) - midpoint);
    }
  }
  return mesh;
}

TriangleMesh makeTetrahedronWithShortEdge()
{
  TriangleMesh mesh;
  mesh.vertices.resize(4, 3);
  mesh.vertices << 0, 0, 0, 0.001, 0, 0, 0, 1, 0, 0, 0, 1;
  mesh.faces.resize(4, 3);
  mesh.faces << 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3;
  return mesh;
}

} // namespace

TEST(Remeshing, CapFlipThatKeepsItsSmallCornerCountButRaisesTheSmallestIsDone)
{
  // A cap (corners 0.22°, 0.24°, 179.5°) on the edge ab of a tall triangle abd: flipping ab to cd
  // leaves two corners below 2° as well (1.36° and 1.50° at d), but far larger ones. Refusing it,
  // as a rule that demands fewer small corners would, kept caps that fold Flatten's layout.
  TriangleMesh mesh;
  mesh.vertices.resize(4, 3);
  mesh.vertices << -1, 0, 0, 1, 0, 0, 0.05, 0.004, 0, 0, -40, 0;
  mesh.faces.resize(2, 3);
  mesh.faces << 0, 1, 2, 1, 0, 3;
  RemeshingOptions options;
  options.minimumAngle = 2.0 * M_PI / 180.0;
  options.maximumPasses = 1;
  const RemeshingResult result = remeshSmallAngles(mesh, options);
  EXPECT_EQ(result.flips, 1);
  EXPECT_EQ(result.collapses, 0);
  EXPECT_EQ(result.remainingSmallAngles, 2);
  ASSERT_EQ(result.mesh.numberOfFaces(), 2);
  const FaceGeometry geometry = computeFaceGeometry(result.mesh.vertices, result.mesh.faces);
  EXPECT_GT(geometry.angles.minCoeff(), 1.3 * M_PI / 180.0);
  EXPECT_LT(geometry.angles.minCoeff(), 2.0 * M_PI / 180.0);
  HalfedgeMesh(result.mesh.faces, result.mesh.numberOfVertices()).validate();
}

TEST(Remeshing, MeshWithoutSmallAnglesIsReturnedBitwise)
{
  for (const TriangleMesh& mesh : { makeIcosphere(2), makeFoldedSheet(6, 0.7), makeTorus(12, 6) })
  {
    ASSERT_EQ(countSmallCorners(mesh, 0.01), 0);
    const RemeshingResult result = remeshSmallAngles(mesh, RemeshingOptions());
    EXPECT_TRUE(bitwiseEqual(result.mesh, mesh));
    ASSERT_EQ(static_cast<Index>(result.vertexSource.size()), mesh.numberOfVertices());
    for (Index v = 0; v < mesh.numberOfVertices(); ++v)
    {
      EXPECT_EQ(result.vertexSource[v], v);
    }
    EXPECT_EQ(result.vertexDestination, result.vertexSource);
    EXPECT_FALSE(result.changed());
    EXPECT_EQ(result.remainingSmallAngles, 0);
    EXPECT_EQ(result.refusedFlips + result.refusedCollapses, 0);
  }
}

TEST(Remeshing, IcosphereNeedleIsCollapsedOnceToTheMidpoint)
{
  const TriangleMesh sphere = makeIcosphere(2);
  const Index a = 0;
  const Index b = someNeighbour(sphere, a);
  const TriangleMesh needle = pushTowards(sphere, b, a, 0.005);
  ASSERT_EQ(countSmallCorners(needle, 0.01), 2); // the two faces on edge ab, at their tips
  const RemeshingResult result = remeshSmallAngles(needle, RemeshingOptions());
  EXPECT_EQ(result.collapses, 1);
  EXPECT_EQ(result.flips, 0);
  EXPECT_EQ(result.remainingSmallAngles, 0);
  EXPECT_EQ(result.mesh.numberOfVertices(), needle.numberOfVertices() - 1);
  EXPECT_EQ(result.mesh.numberOfFaces(), needle.numberOfFaces() - 2);
  expectValidManifold(result.mesh);
  const HalfedgeMesh connectivity(result.mesh.faces, result.mesh.numberOfVertices());
  EXPECT_EQ(connectivity.eulerCharacteristic(), 2);
  // The lower index survives at the midpoint; every other vertex is unmoved.
  EXPECT_EQ(outputOf(result, b), -1);
  EXPECT_EQ(result.vertexDestination[b], outputOf(result, a));
  for (Index o = 0; o < result.mesh.numberOfVertices(); ++o)
  {
    const Index s = result.vertexSource[o];
    const Eigen::Vector3d expected =
      s == a ? Eigen::Vector3d(0.5 * (point(needle, a) + point(needle, b))) : point(needle, s);
    EXPECT_TRUE(samePoint(point(result.mesh, o), expected)) << "vertex " << s;
  }
}

TEST(Remeshing, FlatStripCapIsFlipped)
{
  // Strip a–b along x with the cap (a, b, c), c almost on ab; d below, e above.
  TriangleMesh strip;
  strip.vertices.resize(5, 3);
  strip.vertices << 0, 0, 0, 2, 0, 0, 1, 0.005, 0, 1, -1, 0, 1, 1, 0;
  strip.faces.resize(4, 3);
  strip.faces << 0, 1, 2, 1, 0, 3, 0, 2, 4, 2, 1, 4;
  ASSERT_TRUE(validateTriangleMesh(strip).isValid());
  ASSERT_EQ(countSmallCorners(strip, 0.01), 2);
  const RemeshingResult result = remeshSmallAngles(strip, RemeshingOptions());
  EXPECT_EQ(result.flips, 1);
  EXPECT_EQ(result.collapses, 0);
  EXPECT_EQ(result.remainingSmallAngles, 0);
  EXPECT_EQ(countSmallCorners(result.mesh, 0.01), 0);
  expectValidManifold(result.mesh);
  EXPECT_TRUE(samePoint(point(result.mesh, 2), point(strip, 2)));
  // Edge ab is gone, edge cd exists; every normal still points up.
  bool hasAB = false;
  bool hasCD = false;
  for (Index f = 0; f < result.mesh.numberOfFaces(); ++f)
  {
    const std::set<Index> t = { result.mesh.faces(f, 0), result.mesh.faces(f, 1),
      result.mesh.faces(f, 2) };
    hasAB = hasAB || (t.count(0) && t.count(1));
    hasCD = hasCD || (t.count(2) && t.count(3));
    const TriangleGeometry g = computeTriangleGeometry(point(result.mesh, result.mesh.faces(f, 0)),
      point(result.mesh, result.mesh.faces(f, 1)), point(result.mesh, result.mesh.faces(f, 2)));
    EXPECT_GT(g.normal.z(), 0.99);
  }
  EXPECT_FALSE(hasAB);
  EXPECT_TRUE(hasCD);
}

TEST(Remeshing, CapOnTheBoundaryIsNotFlipped)
{
  // The cap's longest edge ab is a boundary edge: nothing to flip it with.
  TriangleMesh strip;
  strip.vertices.resize(4, 3);
  strip.vertices << 0, 0, 0, 2, 0, 0, 1, 0.005, 0, 1, 1, 0;
  strip.faces.resize(3, 3);
  strip.faces << 0, 1, 2, 0, 2, 3, 2, 1, 3;
  const RemeshingResult result = remeshSmallAngles(strip, RemeshingOptions());
  EXPECT_FALSE(result.changed());
  EXPECT_EQ(result.refusedFlips, 1);
  EXPECT_EQ(result.remainingSmallAngles, 2);
  EXPECT_TRUE(bitwiseEqual(result.mesh, strip));
}

TEST(Remeshing, BoundaryNeedleKeepsTheBoundaryVertex)
{
  // Flat 7×7 grid: boundary vertex a = (3, 0), interior neighbour b = (3, 1).
  const TriangleMesh sheet = makeFoldedSheet(6, 0.0);
  const Index a = 3;
  const Index b = 10;
  const TriangleMesh needle = pushTowards(sheet, b, a, 0.005);
  ASSERT_EQ(countSmallCorners(needle, 0.01), 2);
  const RemeshingResult result = remeshSmallAngles(needle, RemeshingOptions());
  EXPECT_EQ(result.collapses, 1);
  EXPECT_EQ(result.remainingSmallAngles, 0);
  EXPECT_EQ(result.mesh.numberOfVertices(), needle.numberOfVertices() - 1);
  EXPECT_EQ(result.mesh.numberOfFaces(), needle.numberOfFaces() - 2);
  expectValidManifold(result.mesh);
  EXPECT_EQ(outputOf(result, b), -1);
  ASSERT_GE(outputOf(result, a), 0);
  EXPECT_TRUE(samePoint(point(result.mesh, outputOf(result, a)), point(needle, a)));
  const HalfedgeMesh connectivity(result.mesh.faces, result.mesh.numberOfVertices());
  EXPECT_EQ(connectivity.numberOfBoundaryLoops(), 1);
  EXPECT_EQ(connectivity.eulerCharacteristic(), 1);
  EXPECT_TRUE(connectivity.isBoundaryVertex(outputOf(result, a)));
}

TEST(Remeshing, BoundaryEdgeNeedleCollapsesAlongTheBoundary)
{
  // Boundary vertices a = (3, 0) and b = (4, 0) on the bottom row: the needle's short edge is a
  // boundary edge, collapsed to its midpoint, which stays on the boundary.
  const TriangleMesh sheet = makeFoldedSheet(6, 0.0);
  const Index a = 3;
  const Index b = 4;
  const TriangleMesh needle = pushTowards(sheet, b, a, 0.005);
  ASSERT_GE(countSmallCorners(needle, 0.01), 1);
  const RemeshingResult result = remeshSmallAngles(needle, RemeshingOptions());
  EXPECT_EQ(result.collapses, 1);
  EXPECT_EQ(result.mesh.numberOfFaces(), needle.numberOfFaces() - 1);
  expectValidManifold(result.mesh);
  const Index kept = outputOf(result, a);
  ASSERT_GE(kept, 0);
  EXPECT_TRUE(samePoint(point(result.mesh, kept), 0.5 * (point(needle, a) + point(needle, b))));
  EXPECT_EQ(result.mesh.vertices(kept, 1), 0.0);
  const HalfedgeMesh connectivity(result.mesh.faces, result.mesh.numberOfVertices());
  EXPECT_TRUE(connectivity.isBoundaryVertex(kept));
  EXPECT_EQ(connectivity.numberOfBoundaryLoops(), 1);
}

TEST(Remeshing, FixedVertexIsNeverMovedOrRemoved)
{
  const TriangleMesh sphere = makeIcosphere(2);
  const Index a = 0;
  const Index b = someNeighbour(sphere, a);
  const TriangleMesh needle = pushTowards(sphere, b, a, 0.005);
  for (const Index fixedVertex : { a, b })
  {
    RemeshingOptions options;
    options.fixedVertices.assign(static_cast<size_t>(needle.numberOfVertices()), 0);
    options.fixedVertices[fixedVertex] = 1;
    const RemeshingResult result = remeshSmallAngles(needle, options);
    EXPECT_EQ(result.collapses, 1);
    expectValidManifold(result.mesh);
    const Index kept = outputOf(result, fixedVertex);
    ASSERT_GE(kept, 0);
    EXPECT_TRUE(samePoint(point(result.mesh, kept), point(needle, fixedVertex)));
    EXPECT_EQ(outputOf(result, fixedVertex == a ? b : a), -1);
  }
  // Both endpoints fixed: the collapse is refused and nothing changes.
  RemeshingOptions both;
  both.fixedVertices.assign(static_cast<size_t>(needle.numberOfVertices()), 0);
  both.fixedVertices[a] = 1;
  both.fixedVertices[b] = 1;
  const RemeshingResult refused = remeshSmallAngles(needle, both);
  EXPECT_FALSE(refused.changed());
  EXPECT_GE(refused.refusedCollapses, 1);
  EXPECT_EQ(refused.remainingSmallAngles, 2);
  EXPECT_TRUE(bitwiseEqual(refused.mesh, needle));
}

TEST(Remeshing, FixedInteriorVertexNextToTheBoundaryIsRefused)
{
  // The interior endpoint b is fixed and a is on the boundary: neither may move.
  const TriangleMesh needle = pushTowards(makeFoldedSheet(6, 0.0), 10, 3, 0.005);
  RemeshingOptions options;
  options.fixedVertices.assign(static_cast<size_t>(needle.numberOfVertices()), 0);
  options.fixedVertices[10] = 1;
  const RemeshingResult result = remeshSmallAngles(needle, options);
  EXPECT_FALSE(result.changed());
  EXPECT_TRUE(bitwiseEqual(result.mesh, needle));
}

TEST(Remeshing, OppositeBoundaryVertexNeverLosesItsLastFace)
{
  // A fan of two triangles (0, 1, 2), (0, 2, 3); vertex 2 is pushed next to 0, making both faces
  // needles. Collapsing 0–2 would leave the opposite vertices 1 and 3 without a face.
  TriangleMesh fan;
  fan.vertices.resize(4, 3);
  fan.vertices << 0, 0, 0, 1, -1, 0, 0.001, 0, 0, 1, 1, 0;
  fan.faces.resize(2, 3);
  fan.faces << 0, 1, 2, 0, 2, 3;
  ASSERT_TRUE(validateTriangleMesh(fan).isValid());
  ASSERT_EQ(countSmallCorners(fan, 0.01), 2);
  const RemeshingResult result = remeshSmallAngles(fan, RemeshingOptions());
  EXPECT_FALSE(result.changed());
  EXPECT_EQ(result.refusedCollapses, 2);
  EXPECT_TRUE(bitwiseEqual(result.mesh, fan));
}

TEST(Remeshing, InteriorEdgeBetweenTwoBoundaryVerticesIsRefused)
{
  // A strip one quad high: bottom row 0..4 (y = 0), top row 5..9 (y = 1), every vertex on the
  // boundary. The rung 2–7 is interior; collapsing it would pinch the strip into a bow tie.
  TriangleMesh strip;
  strip.vertices.resize(10, 3);
  strip.faces.resize(8, 3);
  for (Index i = 0; i < 5; ++i)
  {
    strip.vertices.row(i) = Eigen::RowVector3d(i, 0, 0);
    strip.vertices.row(5 + i) = Eigen::RowVector3d(i, 1, 0);
  }
  for (Index i = 0; i < 4; ++i)
  {
    strip.faces.row(2 * i) = Eigen::RowVector3i(i, i + 1, i + 6);
    strip.faces.row(2 * i + 1) = Eigen::RowVector3i(i, i + 6, i + 5);
  }
  const TriangleMesh needle = pushTowards(strip, 7, 2, 0.005);
  ASSERT_TRUE(validateTriangleMesh(needle).isValid());
  ASSERT_EQ(countSmallCorners(needle, 0.01), 2);
  const RemeshingResult result = remeshSmallAngles(needle, RemeshingOptions());
  EXPECT_FALSE(result.changed());
  EXPECT_EQ(result.refusedCollapses, 2);
  EXPECT_TRUE(bitwiseEqual(result.mesh, needle));
}

TEST(Remeshing, CollapseThatTurnsANormalIsRefused)
{
  // Interior vertex a = 0 with boundary neighbour b = 1 at distance 0.004: the needles (0, 1, 2)
  // and (0, 5, 1) ask to move a onto b, which would turn the sliver (0, 3, 4) standing across
  // the segment ab inside out.
  TriangleMesh star;
  star.vertices.resize(6, 3);
  star.vertices << 0, 0, 0, 0.004, 0, 0, 0.002, 1, 0, 0.001, 0.001, 0.5, 0.003, 0.001, -0.5, 0.002,
    -1, 0;
  star.faces.resize(5, 3);
  star.faces << 0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 5, 0, 5, 1;
  ASSERT_TRUE(validateTriangleMesh(star).isValid());
  const TriangleGeometry before =
    computeTriangleGeometry(point(star, 0), point(star, 3), point(star, 4));
  const TriangleGeometry after =
    computeTriangleGeometry(point(star, 1), point(star, 3), point(star, 4));
  ASSERT_LT(before.normal.dot(after.normal), 0.0);
  // The other rules let it pass: it keeps its (small) corners and its area.
  ASSERT_LE(countSmallCorners(point(star, 1), point(star, 3), point(star, 4), 0.01),
    countSmallCorners(point(star, 0), point(star, 3), point(star, 4), 0.01));
  const RemeshingResult result = remeshSmallAngles(star, RemeshingOptions());
  EXPECT_EQ(result.collapses, 0);
  EXPECT_GE(result.refusedCollapses, 1);
  EXPECT_TRUE(bitwiseEqual(result.mesh, star));
}

TEST(Remeshing, FlipOntoAnExistingEdgeIsRefused)
{
  // A flat tetrahedron (a pillow) with a cap (0, 1, 2): flipping 0–1 would pass every
  // geometric rule but create edge 2–3, which exists (the flipped faces would duplicate the
  // pillow's bottom faces).
  TriangleMesh tetrahedron;
  tetrahedron.vertices.resize(4, 3);
  tetrahedron.vertices << 0, 0, 0, 2, 0, 0, 1, 0.005, 0, 1, -1, -0.1;
  tetrahedron.faces.resize(4, 3);
  tetrahedron.faces << 0, 1, 2, 1, 0, 3, 0, 2, 3, 2, 1, 3;
  ASSERT_TRUE(validateTriangleMesh(tetrahedron).isValid());
  ASSERT_EQ(countSmallCorners(tetrahedron, 0.01), 2);
  const RemeshingResult result = remeshSmallAngles(tetrahedron, RemeshingOptions());
  EXPECT_FALSE(result.changed());
  EXPECT_EQ(result.refusedFlips, 1);
  EXPECT_TRUE(bitwiseEqual(result.mesh, tetrahedron));
}

TEST(Remeshing, NonConvexQuadIsNotFlipped)
{
  // A cap (0, 1, 2) over edge 0–1 whose neighbour (1, 0, 3) reaches far past vertex 1: the quad
  // (2, 0, 3, 1) is not convex, so a flip of 0–1 would give a triangle facing down. (In the plane
  // the small-corner rules already refuse it; the fold-over test on the neighbour's and the quad's
  // normals is the guard for the same situation bent out of the plane.)
  TriangleMesh strip;
  strip.vertices.resize(5, 3);
  strip.vertices << 0, 0, 0, 2, 0, 0, 1, 0.001, 0, 10, -0.001, 0, 1, 1, 0;
  strip.faces.resize(4, 3);
  strip.faces << 0, 1, 2, 1, 0, 3, 0, 2, 4, 2, 1, 4;
  ASSERT_TRUE(validateTriangleMesh(strip).isValid());
  const RemeshingResult result = remeshSmallAngles(strip, RemeshingOptions());
  EXPECT_EQ(result.flips, 0);
  EXPECT_GE(result.refusedFlips, 1);
  EXPECT_TRUE(validateTriangleMesh(result.mesh).isValid());
  // Whatever was done, no triangle turned against its neighbourhood: all normals still face up.
  const FaceGeometry g = computeFaceGeometry(result.mesh.vertices, result.mesh.faces);
  for (Index f = 0; f < result.mesh.numberOfFaces(); ++f)
  {
    EXPECT_GE(g.normals(f, 2), 0.0) << f;
  }
}

TEST(Remeshing, FlipIgnoresTheIllConditionedNormalOfTheCap)
{
  // The cap's apex lies just past edge 0–1 and out of the plane, so the cap itself faces
  // sideways; its normal says nothing about fold-over. The flip only has to agree with the
  // neighbour and the quad, which it does: it happens and the small corners go.
  TriangleMesh strip;
  strip.vertices.resize(5, 3);
  strip.vertices << 0, 0, 0, 2, 0, 0, 1, -0.001, 0.005, 1, -1, 0, 1, 1, 0;
  strip.faces.resize(4, 3);
  strip.faces << 0, 1, 2, 1, 0, 3, 0, 2, 4, 2, 1, 4;
  ASSERT_TRUE(validateTriangleMesh(strip).isValid());
  ASSERT_EQ(countSmallCorners(strip, 0.01), 2);
  const RemeshingResult result = remeshSmallAngles(strip, RemeshingOptions());
  EXPECT_EQ(result.flips, 1);
  EXPECT_EQ(countSmallCorners(result.mesh, 0.01), 0);
  EXPECT_TRUE(validateTriangleMesh(result.mesh).isValid());
}

TEST(Remeshing, TetrahedronCollapseIsRefused)
{
  // Collapsing the short edge would leave the opposite vertices with two faces each (a pillow).
  const TriangleMesh tetrahedron = makeTetrahedronWithShortEdge();
  ASSERT_TRUE(validateTriangleMesh(tetrahedron).isValid());
  ASSERT_EQ(countSmallCorners(tetrahedron, 0.01), 2);
  const RemeshingResult result = remeshSmallAngles(tetrahedron, RemeshingOptions());
  EXPECT_FALSE(result.changed());
  EXPECT_EQ(result.refusedCollapses, 2);
  EXPECT_EQ(result.remainingSmallAngles, 2);
  EXPECT_TRUE(bitwiseEqual(result.mesh, tetrahedron));
}

TEST(Remeshing, LinkConditionViolationIsRefused)
{
  // On a tube with a triangular cross-section, the ends of a ring edge share the third ring
  // vertex, which is not opposite the edge: collapsing would pinch the tube into a non-manifold
  // edge. Closed ring in the middle (interior edge) and on the open end (boundary edge).
  const TriangleMesh tube = makeOpenCylinder(3, 4);
  for (const Index ring : { 2, 0 })
  {
    const Index a = 3 * ring;
    const Index b = 3 * ring + 1;
    const TriangleMesh needle = pushTowards(tube, b, a, 0.003);
    ASSERT_TRUE(validateTriangleMesh(needle).isValid());
    // The needles on edge ab: two inside the tube, one on the open end.
    const Index needles = ring == 0 ? 1 : 2;
    ASSERT_EQ(countSmallCorners(needle, 0.01), needles);
    const RemeshingResult result = remeshSmallAngles(needle, RemeshingOptions());
    EXPECT_FALSE(result.changed()) << "ring " << ring;
    EXPECT_EQ(result.refusedCollapses, needles) << "ring " << ring;
    EXPECT_EQ(result.remainingSmallAngles, needles) << "ring " << ring;
    EXPECT_TRUE(bitwiseEqual(result.mesh, needle)) << "ring " << ring;
  }
}

TEST(Remeshing, LoneNeedleTriangleIsRefused)
{
  TriangleMesh triangle;
  triangle.vertices.resize(3, 3);
  triangle.vertices << 0, 0, 0, 0.001, 0, 0, 0, 1, 0;
  triangle.faces.resize(1, 3);
  triangle.faces << 0, 1, 2;
  const RemeshingResult result = remeshSmallAngles(triangle, RemeshingOptions());
  EXPECT_FALSE(result.changed());
  EXPECT_EQ(result.remainingSmallAngles, 1);
  EXPECT_TRUE(bitwiseEqual(result.mesh, triangle));
}

TEST(Remeshing, ZeroPassesOnlyCounts)
{
  const TriangleMesh sphere = makeIcosphere(2);
  const TriangleMesh needle = pushTowards(sphere, someNeighbour(sphere, 0), 0, 0.005);
  RemeshingOptions options;
  options.maximumPasses = 0;
  const RemeshingResult result = remeshSmallAngles(needle, options);
  EXPECT_FALSE(result.changed());
  EXPECT_EQ(result.remainingSmallAngles, 2);
  EXPECT_TRUE(bitwiseEqual(result.mesh, needle));
}

TEST(Remeshing, DocumentedErrors)
{
  const TriangleMesh sphere = makeIcosphere(1);
  RemeshingOptions badSize;
  badSize.fixedVertices.assign(3, 0);
  EXPECT_THROW(remeshSmallAngles(sphere, badSize), InvalidInputError);
  for (const double angle : { -0.1, 1.2, std::nan("") })
  {
    RemeshingOptions badAngle;
    badAngle.minimumAngle = angle;
    EXPECT_THROW(remeshSmallAngles(sphere, badAngle), InvalidInputError);
  }
  RemeshingOptions badPasses;
  badPasses.maximumPasses = -1;
  EXPECT_THROW(remeshSmallAngles(sphere, badPasses), InvalidInputError);

  TriangleMesh outOfRange = sphere;
  outOfRange.faces(0, 0) = 1000;
  EXPECT_THROW(remeshSmallAngles(outOfRange, RemeshingOptions()), InvalidInputError);
  TriangleMesh notFinite = sphere;
  notFinite.vertices(0, 0) = std::nan("");
  EXPECT_THROW(remeshSmallAngles(notFinite, RemeshingOptions()), InvalidInputError);
  TriangleMesh zeroArea = sphere;
  zeroArea.vertices.row(zeroArea.faces(0, 0)) = zeroArea.vertices.row(zeroArea.faces(0, 1));
  // A triangle squashed flat (an optimizer step can do it) is repaired like a small corner where
  // an edit can, not refused; the edits never add one.
  RemeshingResult repaired;
  ASSERT_NO_THROW(repaired = remeshSmallAngles(zeroArea, RemeshingOptions()));
  MeshValidationReport after = validateTriangleMesh(repaired.mesh);
  EXPECT_LE(after.zeroAreaFaces, validateTriangleMesh(zeroArea).zeroAreaFaces);
  after.zeroAreaFaces = 0;
  EXPECT_TRUE(after.isValid()) << after.describe();
  TriangleMesh repeated = sphere;
  repeated.faces(0, 1) = repeated.faces(0, 0);
  EXPECT_THROW(remeshSmallAngles(repeated, RemeshingOptions()), InvalidInputError);

  // A non-manifold edge (a third face on a needle's edge): the full path validates.
  TriangleMesh nonManifold = makeTetrahedronWithShortEdge();
  nonManifold.vertices.conservativeResize(5, 3);
  nonManifold.vertices.row(4) = Eigen::RowVector3d(0, -1, 1);
  nonManifold.faces.conservativeResize(5, 3);
  nonManifold.faces.row(4) = Eigen::RowVector3i(0, 1, 4);
  EXPECT_THROW(remeshSmallAngles(nonManifold, RemeshingOptions()), TopologyError);
}

TEST(Remeshing, RandomStressKeepsEveryInvariant)
{
  struct Totals
  {
    Index runs = 0, initialSmall = 0, flips = 0, collapses = 0, refusedFlips = 0,
          refusedCollapses = 0, remaining = 0;
  };
  const std::vector<double> thresholds = { 0.01, 0.1, 0.3 };
  std::vector<Totals> totals(2 * thresholds.size());
  const std::vector<TriangleMesh> bases = { makeIcosphere(1), makeIcosphere(2),
    makeFoldedSheet(8, 0.8), makeOpenCylinder(10, 4), makeTorus(14, 7) };
  for (size_t m = 0; m < bases.size(); ++m)
  {
    const TriangleMesh& base = bases[m];
    // Mean edge length sets the noise scale.
    double edgeSum = 0.0;
    for (Index f = 0; f < base.numberOfFaces(); ++f)
    {
      edgeSum += (point(base, base.faces(f, 0)) - point(base, base.faces(f, 1))).norm();
    }
    const double edge = edgeSum / base.numberOfFaces();
    const HalfedgeMesh baseConnectivity(base.faces, base.numberOfVertices());
    const std::set<Index> baseBoundary = boundaryVertices(base);
    for (std::uint32_t seed = 1; seed <= 8; ++seed)
    {
      // Two kinds of input: large noise (45 % of the mean edge), and mild noise (10 %) with
      // needles and caps planted on a tenth of the faces.
      for (int kind = 0; kind < 2; ++kind)
      {
        const TriangleMesh noisy = kind == 0
          ? perturbVertices(base, 0.45 * edge, 1000 * seed + m)
          : plantNeedlesAndCaps(
              perturbVertices(base, 0.1 * edge, 2000 * seed + m), base.numberOfFaces() / 10, seed);
        if (!validateTriangleMesh(noisy).isValid())
        {
          continue;
        }
        for (size_t t = 0; t < thresholds.size(); ++t)
        {
          const double threshold = thresholds[t];
          for (const int passes : { 1, 5 })
          {
            RemeshingOptions options;
            options.minimumAngle = threshold;
            options.maximumPasses = passes;
            std::mt19937 generator(seed);
            if (seed % 2 == 0)
            {
              options.fixedVertices.resize(static_cast<size_t>(noisy.numberOfVertices()));
              for (char& fixed : options.fixedVertices)
              {
                fixed = generator() % 5 == 0 ? 1 : 0;
              }
            }
            const Index initialSmall = countSmallCorners(noisy, threshold);
            const RemeshingResult result = remeshSmallAngles(noisy, options);
            SCOPED_TRACE(::testing::Message()
              << "mesh " << m << " seed " << seed << " kind " << kind << " threshold " << threshold
              << " passes " << passes);

            // Valid, consistently oriented manifold with the same topology.
            expectValidManifold(result.mesh);
            const HalfedgeMesh connectivity(result.mesh.faces, result.mesh.numberOfVertices());
            EXPECT_EQ(connectivity.eulerCharacteristic(), baseConnectivity.eulerCharacteristic());
            EXPECT_EQ(
              connectivity.numberOfBoundaryLoops(), baseConnectivity.numberOfBoundaryLoops());
            EXPECT_EQ(result.mesh.numberOfVertices(), noisy.numberOfVertices() - result.collapses);
            // Every input vertex has its destination: itself when it survived, else a survivor.
            ASSERT_EQ(static_cast<Index>(result.vertexDestination.size()), noisy.numberOfVertices());
            Index removed = 0;
            for (Index v = 0; v < noisy.numberOfVertices(); ++v)
            {
              const Index o = result.vertexDestination[v];
              ASSERT_GE(o, 0);
              ASSERT_LT(o, result.mesh.numberOfVertices());
              removed += result.vertexSource[o] != v ? 1 : 0;
            }
            EXPECT_EQ(removed, result.collapses);
            for (Index o = 0; o < result.mesh.numberOfVertices(); ++o)
            {
              EXPECT_EQ(result.vertexDestination[result.vertexSource[o]], o);
            }

            // Small-corner accounting: a collapse removes at least one, a flip at least one or
            // none while raising its pair's smallest corner; none is created.
            EXPECT_EQ(result.remainingSmallAngles, countSmallCorners(result.mesh, threshold));
            EXPECT_LE(result.remainingSmallAngles, initialSmall - result.collapses);

            // vertexSource: strictly increasing input indices; fixed vertices kept and unmoved;
            // boundary status preserved.
            ASSERT_EQ(
              static_cast<Index>(result.vertexSource.size()), result.mesh.numberOfVertices());
            std::vector<char> survives(static_cast<size_t>(noisy.numberOfVertices()), 0);
            for (Index o = 0; o < result.mesh.numberOfVertices(); ++o)
            {
              const Index s = result.vertexSource[o];
              ASSERT_TRUE(s >= 0 && s < noisy.numberOfVertices());
              EXPECT_TRUE(o == 0 || s > result.vertexSource[o - 1]);
              survives[s] = 1;
              EXPECT_EQ(connectivity.isBoundaryVertex(o), baseBoundary.count(s) == 1);
            }
            Index moved = 0;
            for (Index o = 0; o < result.mesh.numberOfVertices(); ++o)
            {
              const Index s = result.vertexSource[o];
              const bool unmoved = samePoint(point(result.mesh, o), point(noisy, s));
              moved += unmoved ? 0 : 1;
              if (!options.fixedVertices.empty() && options.fixedVertices[s])
              {
                EXPECT_TRUE(unmoved);
              }
              if (unmoved || passes != 1)
              {
                continue;
              }
              // One pass moves a vertex at most once: to the midpoint of an input edge to a
              // removed neighbour.
              bool isMidpoint = false;
              for (Index f = 0; f < noisy.numberOfFaces(); ++f)
              {
                for (int c = 0; c < 3; ++c)
                {
                  // Both neighbours of s in f (a boundary edge appears in one direction only).
                  for (const int shift : { 1, 2 })
                  {
                    const Index w = noisy.faces(f, (c + shift) % 3);
                    if (noisy.faces(f, c) == s && !survives[w])
                    {
                      isMidpoint = isMidpoint ||
                        samePoint(point(result.mesh, o), 0.5 * (point(noisy, s) + point(noisy, w)));
                    }
                  }
                }
              }
              EXPECT_TRUE(isMidpoint) << "vertex " << s;
            }
            EXPECT_LE(moved, result.collapses);
            if (!options.fixedVertices.empty())
            {
              for (Index v = 0; v < noisy.numberOfVertices(); ++v)
              {
                EXPECT_TRUE(!options.fixedVertices[v] || survives[v]);
              }
            }

            Totals& total = totals[kind * thresholds.size() + t];
            ++total.runs;
            total.initialSmall += initialSmall;
            total.flips += result.flips;
            total.collapses += result.collapses;
            total.refusedFlips += result.refusedFlips;
            total.refusedCollapses += result.refusedCollapses;
            total.remaining += result.remainingSmallAngles;
          }
        }
      }
    }
  }
  for (size_t k = 0; k < totals.size(); ++k)
  {
    const Totals& total = totals[k];
    EXPECT_GT(total.runs, 50);
    std::cout << "[ stress   ] " << (k < thresholds.size() ? "noise 45%  " : "planted    ")
              << " threshold " << thresholds[k % thresholds.size()] << ": runs " << total.runs
              << ", small corners " << total.initialSmall << " -> " << total.remaining << ", flips "
              << total.flips << " (refused " << total.refusedFlips << "), collapses "
              << total.collapses << " (refused " << total.refusedCollapses << ")\n";
  }
  // The planted needles and caps at the default threshold exercise both operations.
  EXPECT_GT(totals[thresholds.size()].flips, 0);
  EXPECT_GT(totals[thresholds.size()].collapses, 0);
}

// An abort polled before the validation and around every pass throws OperationAborted; without
// one the polls change nothing.
TEST(Remeshing, AbortAtAnyPollThrows)
{
  const TriangleMesh sphere = makeIcosphere(2);
  const TriangleMesh needle = pushTowards(sphere, someNeighbour(sphere, 0), 0, 0.005);
  RemeshingOptions options;
  int polls = 0;
  options.shouldAbort = [&polls]() { return ++polls < 0; };
  const RemeshingResult counted = remeshSmallAngles(needle, options);
  EXPECT_GE(polls, 3);
  const RemeshingResult plain = remeshSmallAngles(needle, RemeshingOptions());
  EXPECT_EQ(counted.collapses, plain.collapses);
  EXPECT_EQ(counted.mesh.faces, plain.mesh.faces);
  for (int stopAt = 1; stopAt <= polls; ++stopAt)
  {
    int seen = 0;
    RemeshingOptions stopping;
    stopping.shouldAbort = [&seen, stopAt]() { return ++seen >= stopAt; };
    EXPECT_THROW(remeshSmallAngles(needle, stopping), OperationAborted) << "poll " << stopAt;
  }
  // A mesh without small corners takes the cheap exit: nothing is polled.
  polls = 0;
  remeshSmallAngles(sphere, options);
  EXPECT_EQ(polls, 0);
}
