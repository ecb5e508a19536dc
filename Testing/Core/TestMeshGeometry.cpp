#include "developability/mesh/HalfedgeMesh.h"
#include "developability/mesh/MeshGeometry.h"
#include "developability/mesh/ProceduralMeshes.h"

#include "TestUtilities.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace developability;
using developability::testing::finiteDifferenceGradient;
using developability::testing::relativeError;

namespace
{
/// Random well-shaped triangles.
std::vector<Eigen::Matrix3d> randomTriangles(int count, unsigned seed)
{
  std::mt19937 generator(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::vector<Eigen::Matrix3d> triangles;
  while (static_cast<int>(triangles.size()) < count)
  {
    Eigen::Matrix3d t;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        t(r, c) = uniform(generator);
    if (computeTriangleGeometry(t.row(0), t.row(1), t.row(2)).angles.minCoeff() > 0.1)
    {
      triangles.push_back(t);
    }
  }
  return triangles;
}

/// The three rows of a triangle as a #V×3 matrix function argument.
double areaOf(const Eigen::MatrixX3d& p)
{
  return computeTriangleGeometry(p.row(0), p.row(1), p.row(2)).area;
}
} // namespace

TEST(MeshGeometry, TriangleBasics)
{
  const TriangleGeometry g = computeTriangleGeometry(
    Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(2, 0, 0), Eigen::Vector3d(0, 1, 0));
  EXPECT_DOUBLE_EQ(g.area, 1.0);
  EXPECT_TRUE(g.normal.isApprox(Eigen::Vector3d(0, 0, 1)));
  EXPECT_NEAR(g.angles[0], M_PI / 2, 1e-15);
  EXPECT_NEAR(g.angles.sum(), M_PI, 1e-14);
  EXPECT_NEAR(g.angles[1], std::atan(0.5), 1e-15);
}

TEST(MeshGeometry, AreaGradientMatchesFiniteDifferences)
{
  for (const Eigen::Matrix3d& t : randomTriangles(20, 1))
  {
    const Eigen::MatrixX3d x = t;
    const Eigen::MatrixX3d fd = finiteDifferenceGradient(areaOf, x);
    const TriangleGeometry g = computeTriangleGeometry(t.row(0), t.row(1), t.row(2));
    Eigen::MatrixX3d analytic(3, 3);
    for (int p = 0; p < 3; ++p)
    {
      // eq. 7 at corner p with the next two corners counter-clockwise.
      analytic.row(p) =
        triangleAreaGradient(t.row((p + 1) % 3), t.row((p + 2) % 3), g.normal).transpose();
    }
    EXPECT_LT(relativeError(analytic, fd), 1e-7);
  }
}

TEST(MeshGeometry, NormalJacobianMatchesFiniteDifferences)
{
  for (const Eigen::Matrix3d& t : randomTriangles(20, 2))
  {
    const TriangleGeometry g = computeTriangleGeometry(t.row(0), t.row(1), t.row(2));
    for (int p = 0; p < 3; ++p)
    {
      const Eigen::Matrix3d J =
        triangleNormalJacobian(t.row((p + 1) % 3), t.row((p + 2) % 3), g.normal, g.area);
      for (int r = 0; r < 3; ++r)
      {
        const Eigen::MatrixX3d fd = finiteDifferenceGradient([r](const Eigen::MatrixX3d& q)
          { return computeTriangleGeometry(q.row(0), q.row(1), q.row(2)).normal[r]; },
          t);
        EXPECT_LT(relativeError(Eigen::RowVector3d(J.row(r)), Eigen::RowVector3d(fd.row(p))), 1e-6)
          << "corner " << p << " component " << r;
      }
    }
  }
}

TEST(MeshGeometry, TipAngleGradientsMatchFiniteDifferences)
{
  for (const Eigen::Matrix3d& t : randomTriangles(20, 3))
  {
    const TriangleGeometry g = computeTriangleGeometry(t.row(0), t.row(1), t.row(2));
    for (int corner = 0; corner < 3; ++corner)
    {
      const Eigen::MatrixX3d fd = finiteDifferenceGradient([corner](const Eigen::MatrixX3d& q)
        { return computeTriangleGeometry(q.row(0), q.row(1), q.row(2)).angles[corner]; },
        t);
      Eigen::Vector3d gi, gj, gk;
      tipAngleGradients(
        t.row(corner), t.row((corner + 1) % 3), t.row((corner + 2) % 3), g.normal, gi, gj, gk);
      Eigen::MatrixX3d analytic(3, 3);
      analytic.row(corner) = gi.transpose();
      analytic.row((corner + 1) % 3) = gj.transpose();
      analytic.row((corner + 2) % 3) = gk.transpose();
      EXPECT_LT(relativeError(analytic, fd), 1e-7);
    }
  }
}

TEST(MeshGeometry, AngleDefectsSatisfyGaussBonnet)
{
  // Closed surfaces: Σ Ω_i = 2π χ.
  for (const auto& [mesh, chi] : { std::make_pair(makeIcosphere(2), 2),
         std::make_pair(makeTorus(16, 9), 0), std::make_pair(makeCube(3), 2) })
  {
    const HalfedgeMesh hm(mesh.faces, mesh.numberOfVertices());
    const Eigen::VectorXd defects =
      computeAngleDefects(computeFaceGeometry(mesh.vertices, mesh.faces), buildVertexStars(hm));
    EXPECT_NEAR(defects.sum(), 2.0 * M_PI * chi, 1e-10);
  }
  // A cube's corners carry π/2 each, everything else is flat.
  const TriangleMesh cube = makeCube(2);
  const HalfedgeMesh hm(cube.faces, cube.numberOfVertices());
  const Eigen::VectorXd defects =
    computeAngleDefects(computeFaceGeometry(cube.vertices, cube.faces), buildVertexStars(hm));
  int corners = 0;
  for (Index v = 0; v < cube.numberOfVertices(); ++v)
  {
    if (std::abs(defects[v]) > 1e-9)
    {
      EXPECT_NEAR(defects[v], M_PI / 2, 1e-12);
      ++corners;
    }
  }
  EXPECT_EQ(corners, 8);
}

TEST(MeshGeometry, AngleDefectIsZeroOnBoundaryAndOnDevelopables)
{
  const TriangleMesh cylinder = makeOpenCylinder(12, 4);
  const HalfedgeMesh hm(cylinder.faces, cylinder.numberOfVertices());
  const Eigen::VectorXd defects = computeAngleDefects(
    computeFaceGeometry(cylinder.vertices, cylinder.faces), buildVertexStars(hm));
  EXPECT_LT(defects.cwiseAbs().maxCoeff(), 1e-12);
}

TEST(MeshGeometry, AngleDefectGradientMatchesFiniteDifferences)
{
  const TriangleMesh mesh = perturbVertices(makeIcosphere(1), 0.05, 11);
  const HalfedgeMesh hm(mesh.faces, mesh.numberOfVertices());
  const VertexStars stars = buildVertexStars(hm);
  for (Index v : { 0, 5, 17, 30 })
  {
    const Eigen::MatrixX3d analytic = angleDefectGradient(mesh.vertices, mesh.faces, stars, v);
    const Eigen::MatrixX3d fd = finiteDifferenceGradient([&](const Eigen::MatrixX3d& x)
      { return computeAngleDefects(computeFaceGeometry(x, mesh.faces), stars)[v]; },
      mesh.vertices);
    EXPECT_LT(relativeError(analytic, fd), 1e-6) << "vertex " << v;
  }
}

TEST(MeshGeometry, NormalsAndAreasAloneEqualTheFullGeometryBitForBit)
{
  // The energies without tip angles use updateFaceNormalsAndAreas(): the same normals and areas as
  // updateFaceGeometry() (so their results cannot change), zero normal for a zero-area face.
  TriangleMesh mesh = perturbVertices(makeIcosphere(3), 0.02, 5);
  mesh.vertices.row(mesh.faces(7, 1)) = mesh.vertices.row(mesh.faces(7, 0)); // two degenerate faces
  FaceGeometry full;
  updateFaceGeometry(mesh.vertices, mesh.faces, full);
  FaceGeometry partial;
  updateFaceNormalsAndAreas(mesh.vertices, mesh.faces, partial);
  ASSERT_EQ(partial.areas.size(), mesh.faces.rows());
  EXPECT_EQ(partial.angles.rows(), 0);
  int zeroAreaFaces = 0;
  for (Index f = 0; f < static_cast<Index>(mesh.faces.rows()); ++f)
  {
    EXPECT_EQ(partial.areas[f], full.areas[f]);
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_EQ(partial.normals(f, c), full.normals(f, c));
    }
    if (full.areas[f] == 0.0)
    {
      ++zeroAreaFaces;
      EXPECT_EQ(partial.normals.row(f).squaredNorm(), 0.0);
    }
  }
  EXPECT_EQ(zeroAreaFaces, 2);
  // Reused buffers: a second call after the full geometry leaves no stale angles behind.
  updateFaceNormalsAndAreas(mesh.vertices, mesh.faces, full);
  EXPECT_EQ(full.angles.rows(), 0);
}
