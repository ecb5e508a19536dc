/// @file TestSurfaceDistance.cpp
/// closestPointOnTriangle() against an independent minimization, and SurfaceDistanceQuery against
/// the brute-force minimum over every triangle.

#include "developability/Errors.h"
#include "developability/mesh/ProceduralMeshes.h"
#include "developability/mesh/SurfaceDistance.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

using namespace developability;

namespace
{

/// The closest point by an independent route: the projection onto the plane when its
/// barycentric coordinates are all ≥ 0, else the nearest point of the three edges.
Eigen::Vector3d closestByProjection(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
  const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
  const Eigen::Vector3d n = (b - a).cross(c - a);
  if (n.squaredNorm() > 0.0)
  {
    const Eigen::Vector3d q = p - ((p - a).dot(n) / n.squaredNorm()) * n;
    const double alpha = (c - b).cross(q - b).dot(n) / n.squaredNorm();
    const double beta = (a - c).cross(q - c).dot(n) / n.squaredNorm();
    const double gamma = 1.0 - alpha - beta;
    if (alpha >= 0.0 && beta >= 0.0 && gamma >= 0.0)
    {
      return q;
    }
  }
  const auto onSegment = [&p](const Eigen::Vector3d& u, const Eigen::Vector3d& v)
  {
    const double l2 = (v - u).squaredNorm();
    const double t = l2 > 0.0 ? std::clamp((p - u).dot(v - u) / l2, 0.0, 1.0) : 0.0;
    return Eigen::Vector3d(u + t * (v - u));
  };
  Eigen::Vector3d best = onSegment(a, b);
  for (const Eigen::Vector3d& candidate : { onSegment(b, c), onSegment(c, a) })
  {
    if ((candidate - p).squaredNorm() < (best - p).squaredNorm())
    {
      best = candidate;
    }
  }
  return best;
}

Eigen::Vector3d randomPoint(std::mt19937& random, double scale)
{
  std::uniform_real_distribution<double> uniform(-scale, scale);
  return Eigen::Vector3d(uniform(random), uniform(random), uniform(random));
}

} // namespace

TEST(SurfaceDistance, ClosestPointMatchesProjectionInEveryRegion)
{
  std::mt19937 random(7);
  for (int trial = 0; trial < 20000; ++trial)
  {
    const Eigen::Vector3d a = randomPoint(random, 1.0);
    const Eigen::Vector3d b = randomPoint(random, 1.0);
    const Eigen::Vector3d c = randomPoint(random, 1.0);
    const Eigen::Vector3d p = randomPoint(random, 2.0);
    const Eigen::Vector3d expected = closestByProjection(p, a, b, c);
    const Eigen::Vector3d actual = closestPointOnTriangle(p, a, b, c);
    EXPECT_NEAR((actual - p).norm(), (expected - p).norm(), 1e-12) << "trial " << trial;
    EXPECT_LT((actual - expected).norm(), 1e-9) << "trial " << trial;
  }
}

TEST(SurfaceDistance, DegenerateTrianglesUseTheirEdges)
{
  const Eigen::Vector3d a(0, 0, 0), b(1, 0, 0), m(0.5, 0, 0);
  const Eigen::Vector3d p(0.25, 1, 0);
  // Collinear corners, a repeated corner, all three equal.
  EXPECT_NEAR((closestPointOnTriangle(p, a, b, m) - Eigen::Vector3d(0.25, 0, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((closestPointOnTriangle(p, a, a, b) - Eigen::Vector3d(0.25, 0, 0)).norm(), 0.0, 1e-15);
  EXPECT_EQ(closestPointOnTriangle(p, a, a, a), a);
  EXPECT_TRUE(closestPointOnTriangle(p, a, b, m).allFinite());
}

TEST(SurfaceDistance, HierarchyEqualsBruteForce)
{
  const TriangleMesh mesh = perturbVertices(makeIcosphere(3), 0.05, 11);
  const SurfaceDistanceQuery query(mesh.vertices, mesh.faces);
  std::mt19937 random(3);
  Eigen::MatrixX3d points(600, 3);
  for (Index k = 0; k < points.rows(); ++k)
  {
    // Inside, on and far outside the sphere, and the mesh's own vertices.
    const Eigen::Vector3d point = k < 100 ? Eigen::Vector3d(mesh.vertices.row(k).transpose())
                                          : randomPoint(random, k < 400 ? 1.3 : 30.0);
    points.row(k) = point.transpose();
  }
  const Eigen::VectorXd distances = query.distances(points);
  for (Index k = 0; k < points.rows(); ++k)
  {
    double best = std::numeric_limits<double>::infinity();
    for (Index f = 0; f < mesh.numberOfFaces(); ++f)
    {
      const Eigen::Vector3d closest = closestPointOnTriangle(points.row(k).transpose(),
        mesh.vertices.row(mesh.faces(f, 0)).transpose(),
        mesh.vertices.row(mesh.faces(f, 1)).transpose(),
        mesh.vertices.row(mesh.faces(f, 2)).transpose());
      best = std::min(best, (closest - points.row(k).transpose()).squaredNorm());
    }
    // Equal to rounding (the compiler may fuse multiply-adds differently where it inlines).
    EXPECT_NEAR(distances[k], std::sqrt(best), 1e-15 * (1.0 + std::sqrt(best))) << "point " << k;
    EXPECT_EQ(query.distance(points.row(k).transpose()), distances[k]);
  }
  for (Index k = 0; k < 100; ++k)
  {
    EXPECT_EQ(distances[k], 0.0); // a vertex lies on its own triangles
  }
}

TEST(SurfaceDistance, EmptyAndInvalidInput)
{
  const SurfaceDistanceQuery empty(Eigen::MatrixX3d(0, 3), Eigen::MatrixX3i(0, 3));
  EXPECT_EQ(empty.distance(Eigen::Vector3d::Zero()), std::numeric_limits<double>::infinity());
  Eigen::MatrixX3i faces(1, 3);
  faces << 0, 1, 3;
  EXPECT_THROW(SurfaceDistanceQuery(Eigen::MatrixX3d::Zero(3, 3), faces), InvalidInputError);
}
