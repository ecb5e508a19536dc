// Triangulation of mesh polygons: ear clipping on the best-fit plane, a fan when that fails.

#include "developability/mesh/PolygonTriangulation.h"

#include "developability/Errors.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace developability
{

namespace
{

/// Twice the signed area of the 2D triangle abc (positive when counter-clockwise).
double orientation(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c)
{
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

/// The smallest corner angle of the 3D triangle abc (0 when it is degenerate).
double smallestAngle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
  auto angle = [](const Eigen::Vector3d& u, const Eigen::Vector3d& v)
  {
    const double nu = u.norm();
    const double nv = v.norm();
    if (nu == 0.0 || nv == 0.0)
    {
      return 0.0;
    }
    return std::atan2(u.cross(v).norm(), u.dot(v));
  };
  return std::min({ angle(b - a, c - a), angle(c - b, a - b), angle(a - c, b - c) });
}

/// A fan over the polygon @p ring (point indices, in order) from the corner whose diagonals to the
/// other corners are shortest in total, appended to @p triangles in the ring's order.
void appendFan(const Eigen::MatrixX3d& points, const std::vector<Index>& ring,
  std::vector<std::array<Index, 3>>& triangles)
{
  const size_t m = ring.size();
  size_t apex = 0;
  double shortest = std::numeric_limits<double>::infinity();
  for (size_t r = 0; r < m; ++r)
  {
    double total = 0.0;
    for (size_t k = 2; k + 1 < m; ++k)
    {
      total += (points.row(ring[r]) - points.row(ring[(r + k) % m])).norm();
    }
    if (total < shortest)
    {
      shortest = total;
      apex = r;
    }
  }
  for (size_t k = 1; k + 1 < m; ++k)
  {
    triangles.push_back({ ring[apex], ring[(apex + k) % m], ring[(apex + k + 1) % m] });
  }
}

} // namespace

std::vector<std::array<Index, 3>> polygonTriangles(const Eigen::MatrixX3d& points,
  const std::vector<Index>& corners, PolygonTriangulationMethod* method)
{
  const size_t n = corners.size();
  if (n < 3)
  {
    throw InvalidInputError("a polygon of " + std::to_string(n) + " corners (at least 3 needed)");
  }
  for (const Index corner : corners)
  {
    if (corner < 0 || corner >= points.rows())
    {
      throw InvalidInputError("a polygon corner names point " + std::to_string(corner) +
        " of " + std::to_string(points.rows()));
    }
  }
  std::vector<Index> sorted = corners;
  std::sort(sorted.begin(), sorted.end());
  const auto repeated = std::adjacent_find(sorted.begin(), sorted.end());
  if (repeated != sorted.end())
  {
    throw InvalidInputError("a polygon uses point " + std::to_string(*repeated) + " twice");
  }
  std::vector<std::array<Index, 3>> triangles;
  triangles.reserve(n - 2);
  if (n == 3)
  {
    triangles.push_back({ corners[0], corners[1], corners[2] });
    if (method)
    {
      *method = PolygonTriangulationMethod::Triangle;
    }
    return triangles;
  }

  // The best-fit plane: Newell's normal (the vector area), about the centroid for precision. The
  // projection onto it runs counter-clockwise about that normal.
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const Index corner : corners)
  {
    centroid += points.row(corner).transpose();
  }
  centroid /= static_cast<double>(n);
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  for (size_t k = 0; k < n; ++k)
  {
    const Eigen::Vector3d p = points.row(corners[k]).transpose() - centroid;
    const Eigen::Vector3d q = points.row(corners[(k + 1) % n]).transpose() - centroid;
    normal += p.cross(q);
  }
  std::vector<Index> ring = corners;
  const double normalLength = normal.norm();
  if (!(normalLength > 0.0) || !std::isfinite(normalLength))
  {
    appendFan(points, ring, triangles);
    if (method)
    {
      *method = PolygonTriangulationMethod::Fan;
    }
    return triangles;
  }
  normal /= normalLength;
  const Eigen::Vector3d u = normal.unitOrthogonal();
  const Eigen::Vector3d v = normal.cross(u);
  std::vector<Eigen::Vector2d> planar(n);
  double extent = 0.0;
  for (size_t k = 0; k < n; ++k)
  {
    const Eigen::Vector3d d = points.row(corners[k]).transpose() - centroid;
    planar[k] = Eigen::Vector2d(d.dot(u), d.dot(v));
    extent = std::max(extent, planar[k].cwiseAbs().maxCoeff());
  }
  const double convexTolerance = 1e-14 * extent * extent;

  // Ear clipping over the local corners 0..n-1; best ear for small polygons, first ear beyond.
  std::vector<size_t> local(n);
  for (size_t k = 0; k < n; ++k)
  {
    local[k] = k;
  }
  const bool chooseBest = n <= 64;
  bool stuck = false;
  while (local.size() > 3)
  {
    const size_t m = local.size();
    size_t best = m;
    double bestScore = -1.0;
    for (size_t k = 0; k < m; ++k)
    {
      const size_t a = local[(k + m - 1) % m];
      const size_t b = local[k];
      const size_t c = local[(k + 1) % m];
      if (orientation(planar[a], planar[b], planar[c]) <= convexTolerance)
      {
        continue; // reflex or flat corner
      }
      bool empty = true;
      for (size_t j = 0; j < m && empty; ++j)
      {
        const size_t other = local[j];
        if (other == a || other == b || other == c || planar[other] == planar[a] ||
          planar[other] == planar[b] || planar[other] == planar[c])
        {
          continue;
        }
        empty = !(orientation(planar[a], planar[b], planar[other]) >= 0.0 &&
          orientation(planar[b], planar[c], planar[other]) >= 0.0 &&
          orientation(planar[c], planar[a], planar[other]) >= 0.0);
      }
      if (!empty)
      {
        continue;
      }
      const double score = smallestAngle(points.row(corners[a]).transpose(),
        points.row(corners[b]).transpose(), points.row(corners[c]).transpose());
      if (score > bestScore)
      {
        bestScore = score;
        best = k;
        if (!chooseBest)
        {
          break;
        }
      }
    }
    if (best == m)
    {
      stuck = true;
      break;
    }
    triangles.push_back({ corners[local[(best + m - 1) % m]], corners[local[best]],
      corners[local[(best + 1) % m]] });
    local.erase(local.begin() + static_cast<std::ptrdiff_t>(best));
  }
  if (stuck)
  {
    std::vector<Index> rest;
    for (const size_t k : local)
    {
      rest.push_back(corners[k]);
    }
    appendFan(points, rest, triangles);
  }
  else
  {
    triangles.push_back({ corners[local[0]], corners[local[1]], corners[local[2]] });
  }
  if (method)
  {
    *method = stuck ? PolygonTriangulationMethod::Fan : PolygonTriangulationMethod::EarClipping;
  }
  return triangles;
}

} // namespace developability
