#pragma once
/// @file SurfaceDistance.h
/// Exact distances from points to a triangle surface through a bounding-volume hierarchy: the
/// metrics' distance of a design to its reference surface and back, at any size in
/// O(n log n) (the hierarchy's build) plus about O(log n) per query.

#include "developability/mesh/TriangleMesh.h"

#include <Eigen/Core>

#include <vector>

namespace developability
{

/// The point of triangle (a, b, c) closest to @p p (the region test of the triangle's Voronoi
/// regions: a vertex, an edge or the interior). Degenerate triangles (zero area, repeated
/// corners) give the closest point of their edges.
Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
  const Eigen::Vector3d& b, const Eigen::Vector3d& c);

/// A bounding-volume hierarchy over the triangles of a mesh (median splits of the longest axis
/// of the triangles' centroids, at most four triangles per leaf) answering "how far is the
/// nearest triangle". The mesh's coordinates are copied; nothing is kept by reference.
class SurfaceDistanceQuery
{
public:
  /// Throws InvalidInputError for a face index out of range.
  SurfaceDistanceQuery(const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& faces);

  /// The distance from @p point to the nearest triangle; +∞ when there are no triangles.
  double distance(const Eigen::Vector3d& point) const;

  /// distance() of every row of @p points, in parallel (the same values for any thread count).
  Eigen::VectorXd distances(const Eigen::MatrixX3d& points) const;

private:
  struct Node
  {
    Eigen::Vector3d lower;
    Eigen::Vector3d upper;
    int first = 0;  ///< leaf: first triangle in triangles_; inner: index of the second child
    int count = 0;  ///< leaf: number of triangles (> 0); inner: 0 (the first child follows)
  };
  int build(int begin, int end, std::vector<Eigen::Vector3d>& centroids);

  std::vector<Eigen::Vector3d> corners_; ///< 3 per triangle, in triangles_' order
  std::vector<int> triangles_;           ///< the triangle order of the leaves
  std::vector<Node> nodes_;              ///< depth first; the root is node 0
};

} // namespace developability
