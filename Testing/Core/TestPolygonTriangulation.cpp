/// @file TestPolygonTriangulation.cpp
/// polygonTriangles(): n - 2 triangles for every polygon, in its orientation, covering it.

#include "developability/Errors.h"
#include "developability/mesh/PolygonTriangulation.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <random>

using namespace developability;

namespace
{

constexpr double kPi = 3.141592653589793;

Eigen::MatrixX3d pointsOf(const std::vector<Eigen::Vector3d>& list)
{
  Eigen::MatrixX3d points(static_cast<Index>(list.size()), 3);
  for (size_t k = 0; k < list.size(); ++k)
  {
    points.row(static_cast<Index>(k)) = list[k].transpose();
  }
  return points;
}

std::vector<Index> allCorners(Index n)
{
  std::vector<Index> corners(static_cast<size_t>(n));
  for (Index k = 0; k < n; ++k)
  {
    corners[static_cast<size_t>(k)] = k;
  }
  return corners;
}

/// The vector area of the triangles (Σ ½ (b − a) × (c − a)).
Eigen::Vector3d vectorArea(const Eigen::MatrixX3d& points,
  const std::vector<std::array<Index, 3>>& triangles)
{
  Eigen::Vector3d area = Eigen::Vector3d::Zero();
  for (const auto& t : triangles)
  {
    const Eigen::Vector3d a = points.row(t[0]).transpose();
    area += 0.5 * (points.row(t[1]).transpose() - a).cross(points.row(t[2]).transpose() - a);
  }
  return area;
}

/// Checks n − 2 triangles over the corners, each corner used, each polygon edge in exactly one
/// triangle in the polygon's direction (so the triangles keep its orientation).
void expectTriangulationOf(const std::vector<Index>& corners,
  const std::vector<std::array<Index, 3>>& triangles)
{
  const size_t n = corners.size();
  ASSERT_EQ(triangles.size(), n - 2);
  for (size_t k = 0; k < n; ++k)
  {
    const Index from = corners[k];
    const Index to = corners[(k + 1) % n];
    int forward = 0;
    int backward = 0;
    for (const auto& t : triangles)
    {
      for (int e = 0; e < 3; ++e)
      {
        forward += t[e] == from && t[(e + 1) % 3] == to;
        backward += t[e] == to && t[(e + 1) % 3] == from;
      }
    }
    EXPECT_EQ(forward, 1) << "polygon edge " << from << "-" << to;
    EXPECT_EQ(backward, 0) << "polygon edge " << from << "-" << to << " reversed";
  }
}

} // namespace

TEST(PolygonTriangulation, ConvexPlanarHexagonIsCoveredOnce)
{
  std::vector<Eigen::Vector3d> list;
  for (int k = 0; k < 6; ++k)
  {
    list.emplace_back(std::cos(k * kPi / 3), std::sin(k * kPi / 3), 0.0);
  }
  const Eigen::MatrixX3d points = pointsOf(list);
  PolygonTriangulationMethod method;
  const auto triangles = polygonTriangles(points, allCorners(6), &method);
  expectTriangulationOf(allCorners(6), triangles);
  EXPECT_EQ(method, PolygonTriangulationMethod::EarClipping);
  EXPECT_NEAR(vectorArea(points, triangles).z(), 1.5 * std::sqrt(3.0), 1e-12);
  for (const auto& t : triangles)
  {
    const Eigen::Vector3d a = points.row(t[0]).transpose();
    EXPECT_GT((points.row(t[1]).transpose() - a).cross(points.row(t[2]).transpose() - a).z(), 0.0);
  }
}

TEST(PolygonTriangulation, NonPlanarQuadTakesItsBetterDiagonal)
{
  // A saddle quad, long in x: the diagonal 1-3 gives the fatter triangles.
  const Eigen::MatrixX3d points = pointsOf({ { 0, 0, 0 }, { 4, -1, 0.5 }, { 8, 0, 0 },
    { 4, 1, 0.5 } });
  PolygonTriangulationMethod method;
  const auto triangles = polygonTriangles(points, allCorners(4), &method);
  expectTriangulationOf(allCorners(4), triangles);
  EXPECT_EQ(method, PolygonTriangulationMethod::EarClipping);
  for (const auto& t : triangles)
  {
    const bool usesDiagonal13 = (t[0] == 1 || t[1] == 1 || t[2] == 1) &&
      (t[0] == 3 || t[1] == 3 || t[2] == 3);
    EXPECT_TRUE(usesDiagonal13);
  }
}

TEST(PolygonTriangulation, ConcaveAndStarShapedPolygonsStayInside)
{
  // An arrowhead pentagon (one reflex corner) and a 10-corner star, lifted off their plane by a
  // little noise: every triangle keeps the polygon's side and the areas add up.
  const Eigen::MatrixX3d arrow =
    pointsOf({ { 0, 0, 0 }, { 2, 1, 0.01 }, { 4, 0, 0 }, { 2, 3, -0.01 }, { 0, 4, 0 } });
  std::vector<Eigen::Vector3d> starList;
  for (int k = 0; k < 10; ++k)
  {
    const double r = k % 2 == 0 ? 1.0 : 0.4;
    starList.emplace_back(r * std::cos(k * kPi / 5), r * std::sin(k * kPi / 5), 0.02 * (k % 3));
  }
  const Eigen::MatrixX3d star = pointsOf(starList);
  for (const Eigen::MatrixX3d* points : { &arrow, &star })
  {
    const std::vector<Index> corners = allCorners(static_cast<Index>(points->rows()));
    PolygonTriangulationMethod method;
    const auto triangles = polygonTriangles(*points, corners, &method);
    expectTriangulationOf(corners, triangles);
    EXPECT_EQ(method, PolygonTriangulationMethod::EarClipping);
    // Planar area by the shoelace formula on x, y against the triangles' |z| areas summed.
    double shoelace = 0.0;
    for (size_t k = 0; k < corners.size(); ++k)
    {
      const auto p = points->row(corners[k]);
      const auto q = points->row(corners[(k + 1) % corners.size()]);
      shoelace += 0.5 * (p.x() * q.y() - q.x() * p.y());
    }
    double summed = 0.0;
    for (const auto& t : triangles)
    {
      const Eigen::Vector3d a = points->row(t[0]).transpose();
      const double z =
        0.5 * (points->row(t[1]).transpose() - a).cross(points->row(t[2]).transpose() - a).z();
      EXPECT_GT(z, 0.0) << "a triangle outside the polygon";
      summed += z;
    }
    EXPECT_NEAR(summed, shoelace, 1e-12 * std::abs(shoelace));
  }
}

TEST(PolygonTriangulation, RandomSimplePolygonsAreEarClipped)
{
  std::mt19937 random(7);
  std::uniform_real_distribution<double> radius(0.2, 1.0);
  std::uniform_real_distribution<double> lift(-0.05, 0.05);
  for (int trial = 0; trial < 200; ++trial)
  {
    const int n = 4 + trial % 60;
    std::vector<Eigen::Vector3d> list;
    for (int k = 0; k < n; ++k)
    {
      const double r = radius(random);
      list.emplace_back(r * std::cos(2 * kPi * k / n), r * std::sin(2 * kPi * k / n), lift(random));
    }
    const Eigen::MatrixX3d points = pointsOf(list);
    PolygonTriangulationMethod method;
    const auto triangles = polygonTriangles(points, allCorners(n), &method);
    expectTriangulationOf(allCorners(n), triangles);
    EXPECT_EQ(method, PolygonTriangulationMethod::EarClipping) << "trial " << trial;
  }
}

TEST(PolygonTriangulation, CrossedOrCollinearPolygonsStillGiveAllTriangles)
{
  // A bow tie (its projection crosses itself: clipped while ears are left) and five collinear
  // corners (no ear at all: a fan): still n − 2 triangles.
  const Eigen::MatrixX3d bowTie = pointsOf({ { 0, 0, 0 }, { 1, 1, 0 }, { 1, 0, 0 }, { 0, 1, 0 },
    { 0.5, 2, 0 } });
  const Eigen::MatrixX3d line =
    pointsOf({ { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 }, { 3, 0, 0 }, { 4, 0, 0 } });
  for (const Eigen::MatrixX3d* points : { &bowTie, &line })
  {
    PolygonTriangulationMethod method;
    const auto triangles = polygonTriangles(*points, allCorners(5), &method);
    expectTriangulationOf(allCorners(5), triangles);
    if (points == &line)
    {
      EXPECT_EQ(method, PolygonTriangulationMethod::Fan);
    }
  }
}

TEST(PolygonTriangulation, BadPolygonsAreRefused)
{
  const Eigen::MatrixX3d points = pointsOf({ { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 } });
  EXPECT_THROW(polygonTriangles(points, { 0, 1 }), InvalidInputError);
  EXPECT_THROW(polygonTriangles(points, { 0, 1, 2, 1 }), InvalidInputError);
  EXPECT_THROW(polygonTriangles(points, { 0, 1, 2, 4 }), InvalidInputError);
  EXPECT_THROW(polygonTriangles(points, { 0, -1, 2 }), InvalidInputError);
  EXPECT_EQ(polygonTriangles(points, { 0, 1, 2 }).size(), 1u);
}
