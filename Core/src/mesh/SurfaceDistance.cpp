#include "developability/mesh/SurfaceDistance.h"

#include "developability/Errors.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace developability
{

namespace
{

/// The point of segment [a, b] closest to p (a for a zero-length segment).
Eigen::Vector3d closestPointOnSegment(
  const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  const Eigen::Vector3d ab = b - a;
  const double length2 = ab.squaredNorm();
  if (!(length2 > 0.0))
  {
    return a;
  }
  const double t = std::clamp((p - a).dot(ab) / length2, 0.0, 1.0);
  return a + t * ab;
}

/// Squared distance from p to the axis-aligned box [lower, upper] (0 inside).
double squaredDistanceToBox(
  const Eigen::Vector3d& p, const Eigen::Vector3d& lower, const Eigen::Vector3d& upper)
{
  double d2 = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    const double below = lower[k] - p[k];
    const double above = p[k] - upper[k];
    const double outside = std::max(std::max(below, above), 0.0);
    d2 += outside * outside;
  }
  return d2;
}

constexpr int kLeafSize = 4;

} // namespace

Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
  const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
  // Barycentric region test: with ab = b − a, ac = c − a and the dot products d1 … d6 of the
  // edges with p − a, p − b, p − c, the signs tell which vertex, edge or the interior is
  // nearest; the edge and interior cases project onto it.
  const Eigen::Vector3d ab = b - a;
  const Eigen::Vector3d ac = c - a;
  const Eigen::Vector3d ap = p - a;
  const double d1 = ab.dot(ap);
  const double d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0)
  {
    return a;
  }
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp);
  const double d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3)
  {
    return b;
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 && d1 - d3 > 0.0)
  {
    return a + (d1 / (d1 - d3)) * ab; // edge ab
  }
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp);
  const double d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6)
  {
    return c;
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 && d2 - d6 > 0.0)
  {
    return a + (d2 / (d2 - d6)) * ac; // edge ac
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0 && (d4 - d3) + (d5 - d6) > 0.0)
  {
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b); // edge bc
  }
  const double sum = va + vb + vc; // |ab × ac|² for a proper triangle
  if (sum > 0.0 && std::isfinite(sum) && va >= 0.0 && vb >= 0.0 && vc >= 0.0)
  {
    return a + (vb / sum) * ab + (vc / sum) * ac; // interior
  }
  // Degenerate (or a rounding case at the border of the regions): the nearest of the edges.
  const Eigen::Vector3d onEdge[3] = { closestPointOnSegment(p, a, b),
    closestPointOnSegment(p, b, c), closestPointOnSegment(p, c, a) };
  int best = 0;
  for (int k = 1; k < 3; ++k)
  {
    if ((onEdge[k] - p).squaredNorm() < (onEdge[best] - p).squaredNorm())
    {
      best = k;
    }
  }
  return onEdge[best];
}

SurfaceDistanceQuery::SurfaceDistanceQuery(
  const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& faces)
{
  const Index nF = static_cast<Index>(faces.rows());
  const Index nV = static_cast<Index>(vertices.rows());
  for (Index f = 0; f < nF; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      if (faces(f, c) < 0 || faces(f, c) >= nV)
      {
        throw InvalidInputError("SurfaceDistanceQuery: face " + std::to_string(f) +
          " refers to vertex " + std::to_string(faces(f, c)) + " of " + std::to_string(nV));
      }
    }
  }
  if (nF == 0)
  {
    return;
  }
  std::vector<Eigen::Vector3d> centroids(static_cast<size_t>(nF));
  triangles_.resize(static_cast<size_t>(nF));
  for (Index f = 0; f < nF; ++f)
  {
    triangles_[f] = static_cast<int>(f);
    centroids[f] = (vertices.row(faces(f, 0)) + vertices.row(faces(f, 1)) +
                     vertices.row(faces(f, 2)))
                     .transpose() /
      3.0;
  }
  // The corners by face for the build, then in the leaves' order (near in memory when near in
  // space) for the queries.
  corners_.resize(static_cast<size_t>(3 * nF));
  for (Index f = 0; f < nF; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      corners_[3 * f + c] = vertices.row(faces(f, c)).transpose();
    }
  }
  nodes_.reserve(static_cast<size_t>(2 * (nF / kLeafSize + 1)));
  build(0, static_cast<int>(nF), centroids);
  std::vector<Eigen::Vector3d> inLeafOrder(corners_.size());
  for (Index t = 0; t < nF; ++t)
  {
    for (int c = 0; c < 3; ++c)
    {
      inLeafOrder[3 * t + c] = corners_[3 * static_cast<size_t>(triangles_[t]) + c];
    }
  }
  corners_.swap(inLeafOrder);
}

int SurfaceDistanceQuery::build(int begin, int end, std::vector<Eigen::Vector3d>& centroids)
{
  const int index = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Eigen::Vector3d lower = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d upper = -lower;
  Eigen::Vector3d centroidLower = lower;
  Eigen::Vector3d centroidUpper = upper;
  for (int t = begin; t < end; ++t)
  {
    const int f = triangles_[t];
    for (int c = 0; c < 3; ++c)
    {
      lower = lower.cwiseMin(corners_[3 * static_cast<size_t>(f) + c]);
      upper = upper.cwiseMax(corners_[3 * static_cast<size_t>(f) + c]);
    }
    centroidLower = centroidLower.cwiseMin(centroids[f]);
    centroidUpper = centroidUpper.cwiseMax(centroids[f]);
  }
  nodes_[index].lower = lower;
  nodes_[index].upper = upper;
  if (end - begin <= kLeafSize)
  {
    nodes_[index].first = begin;
    nodes_[index].count = end - begin;
    return index;
  }
  int axis = 0;
  const Eigen::Vector3d extent = centroidUpper - centroidLower;
  if (extent[1] > extent[axis])
  {
    axis = 1;
  }
  if (extent[2] > extent[axis])
  {
    axis = 2;
  }
  const int middle = begin + (end - begin) / 2;
  std::nth_element(triangles_.begin() + begin, triangles_.begin() + middle,
    triangles_.begin() + end,
    [&](int f, int g)
    {
      return centroids[f][axis] < centroids[g][axis] ||
        (centroids[f][axis] == centroids[g][axis] && f < g);
    });
  build(begin, middle, centroids);
  const int second = build(middle, end, centroids);
  nodes_[index].first = second;
  nodes_[index].count = 0;
  return index;
}

double SurfaceDistanceQuery::distance(const Eigen::Vector3d& point) const
{
  double best2 = std::numeric_limits<double>::infinity();
  if (nodes_.empty())
  {
    return best2;
  }
  int stack[128]; // a balanced tree: depth ≈ log2(#F / 4), far below
  int size = 0;
  stack[size++] = 0;
  while (size > 0)
  {
    const int index = stack[--size];
    const Node& node = nodes_[static_cast<size_t>(index)];
    if (squaredDistanceToBox(point, node.lower, node.upper) >= best2)
    {
      continue;
    }
    if (node.count > 0)
    {
      for (int t = node.first; t < node.first + node.count; ++t)
      {
        const size_t base = 3 * static_cast<size_t>(t);
        const Eigen::Vector3d closest =
          closestPointOnTriangle(point, corners_[base], corners_[base + 1], corners_[base + 2]);
        best2 = std::min(best2, (closest - point).squaredNorm());
      }
      continue;
    }
    // The nearer child is searched first (pushed last).
    const Node& first = nodes_[static_cast<size_t>(index) + 1];
    const Node& second = nodes_[static_cast<size_t>(node.first)];
    const bool firstNearer = squaredDistanceToBox(point, first.lower, first.upper) <=
      squaredDistanceToBox(point, second.lower, second.upper);
    stack[size++] = firstNearer ? node.first : index + 1;
    stack[size++] = firstNearer ? index + 1 : node.first;
  }
  return std::sqrt(best2);
}

Eigen::VectorXd SurfaceDistanceQuery::distances(const Eigen::MatrixX3d& points) const
{
  const Index n = static_cast<Index>(points.rows());
  Eigen::VectorXd result(n);
#pragma omp parallel for schedule(dynamic, 1024)
  for (Index p = 0; p < n; ++p)
  {
    result[p] = distance(points.row(p).transpose());
  }
  return result;
}

} // namespace developability
