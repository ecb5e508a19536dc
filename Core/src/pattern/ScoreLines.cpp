#include "pattern/ScoreLines.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <tuple>
#include <utility>

namespace developability
{
namespace pattern
{

namespace
{

using Vector3 = std::array<double, 3>;

/// a − b.
Vector3 difference3(const Vector3& a, const Vector3& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}

/// a · b.
double dot3(const Vector3& a, const Vector3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/// a × b.
Vector3 cross3(const Vector3& a, const Vector3& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}

/// @p v / |v|, or (0, 0, 0) for a (nearly) zero vector.
Vector3 normalized3(const Vector3& v)
{
  const double length = std::sqrt(dot3(v, v));
  return length > 1e-12 ? Vector3{ v[0] / length, v[1] / length, v[2] / length }
                        : Vector3{ 0.0, 0.0, 0.0 };
}

/// Distance from @p p to the segment a b.
double distanceToSegment(const Point& p, const Point& a, const Point& b)
{
  const Point ab = { b[0] - a[0], b[1] - a[1] };
  const double lengthSquared = dot(ab, ab);
  const double t = lengthSquared > 0.0
    ? std::clamp(dot({ p[0] - a[0], p[1] - a[1] }, ab) / lengthSquared, 0.0, 1.0)
    : 0.0;
  return distance(p, lerp(a, b, t));
}

/// Per triangle, the ruling mapped into the layout (a unit vector), or (0, 0) where no score line
/// may pass: the triangle is not bent (no triangle sharing a corner, across seams too, has a normal
/// more than bentAngle from its own), a corner has no ruling, the corners' rulings disagree
/// (|cos| ≤ rulingAgreement for a pair), or the ruling is not along the triangle.
std::vector<Point> layoutRulings(
  const CuttingPatternInput& input, const CuttingPatternOptions& options)
{
  const std::vector<Vector3>& X = input.surfacePoints;
  const std::vector<Point>& uv = input.layout;
  const size_t nTriangles = input.triangles.size();

  // N_t: the unit normal of each 3D triangle (0 when degenerate).
  std::vector<Vector3> normal(nTriangles);
  for (size_t t = 0; t < nTriangles; ++t)
  {
    const auto& [a, b, c] = input.triangles[t];
    normal[t] = normalized3(cross3(difference3(X[b], X[a]), difference3(X[c], X[a])));
  }
  // The triangles around each original point, as sorted (original id, triangle) pairs.
  auto originalOf = [&](long long p)
  { return input.originalPointIds.empty() ? p : input.originalPointIds[p]; };
  std::vector<std::pair<long long, int>> incidence;
  incidence.reserve(3 * nTriangles);
  for (size_t t = 0; t < nTriangles; ++t)
  {
    for (const long long p : input.triangles[t])
    {
      incidence.emplace_back(originalOf(p), static_cast<int>(t));
    }
  }
  std::sort(incidence.begin(), incidence.end());

  const double cosBent = std::cos(options.bentAngle * 3.14159265358979323846 / 180.0);
  std::vector<Point> direction(nTriangles, Point{ 0.0, 0.0 });
  for (size_t t = 0; t < nTriangles; ++t)
  {
    if (dot3(normal[t], normal[t]) == 0.0)
    {
      continue;
    }
    // Bent: some N_f of a face f at a corner with N_t · N_f < cos(bentAngle).
    bool bent = false;
    for (const long long p : input.triangles[t])
    {
      const long long original = originalOf(p);
      for (auto it =
             std::lower_bound(incidence.begin(), incidence.end(), std::make_pair(original, -1));
           !bent && it != incidence.end() && it->first == original; ++it)
      {
        const Vector3& other = normal[it->second];
        bent = dot3(other, other) > 0.0 && dot3(normal[t], other) < cosBent;
      }
    }
    if (!bent)
    {
      continue;
    }
    // The corners' rulings r_a, r_b, r_c agree pairwise; their mean r, signs aligned with r_a.
    const auto& corners = input.triangles[t];
    Vector3 r[3];
    bool agree = true;
    for (int k = 0; k < 3 && agree; ++k)
    {
      r[k] = normalized3(input.rulingDirection[corners[k]]);
      agree = dot3(r[k], r[k]) > 0.0;
    }
    for (int k = 0; k < 3 && agree; ++k)
    {
      agree = std::abs(dot3(r[k], r[(k + 1) % 3])) > options.rulingAgreement;
    }
    if (!agree)
    {
      continue;
    }
    Vector3 mean = r[0];
    for (int k = 1; k < 3; ++k)
    {
      const double sign = dot3(r[0], r[k]) < 0.0 ? -1.0 : 1.0;
      for (int c = 0; c < 3; ++c)
      {
        mean[c] += sign * r[k][c];
      }
    }
    mean = normalized3(mean);
    // The affine map X → uv of the triangle, on directions: r ≈ α E1 + β E2 (least squares, in
    // the plane of E1 = X_b − X_a, E2 = X_c − X_a) goes to α e1 + β e2 (e1 = uv_b − uv_a, …).
    const Vector3 E1 = difference3(X[corners[1]], X[corners[0]]);
    const Vector3 E2 = difference3(X[corners[2]], X[corners[0]]);
    const double g11 = dot3(E1, E1), g12 = dot3(E1, E2), g22 = dot3(E2, E2);
    const double determinant = g11 * g22 - g12 * g12;
    if (!(determinant > 1e-12 * g11 * g22))
    {
      continue;
    }
    const double rhs1 = dot3(E1, mean), rhs2 = dot3(E2, mean);
    const double alpha = (g22 * rhs1 - g12 * rhs2) / determinant;
    const double beta = (g11 * rhs2 - g12 * rhs1) / determinant;
    Vector3 inPlane;
    for (int c = 0; c < 3; ++c)
    {
      inPlane[c] = alpha * E1[c] + beta * E2[c];
    }
    if (dot3(inPlane, inPlane) < 0.25) // the ruling leaves the triangle's plane by over 60°
    {
      continue;
    }
    const Point& a = uv[corners[0]];
    const Point d = { alpha * (uv[corners[1]][0] - a[0]) + beta * (uv[corners[2]][0] - a[0]),
      alpha * (uv[corners[1]][1] - a[1]) + beta * (uv[corners[2]][1] - a[1]) };
    const double length = std::hypot(d[0], d[1]);
    if (length > 0.0)
    {
      direction[t] = { d[0] / length, d[1] / length };
    }
  }
  return direction;
}

/// Per triangle and edge k (its corners k, k+1): the triangle on the other side, or −1.
std::vector<std::array<int, 3>> triangleNeighbours(
  const std::vector<std::array<long long, 3>>& triangles)
{
  std::vector<std::tuple<long long, long long, int>> directed; // tail, head, triangle
  directed.reserve(3 * triangles.size());
  for (size_t t = 0; t < triangles.size(); ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      directed.emplace_back(triangles[t][k], triangles[t][(k + 1) % 3], static_cast<int>(t));
    }
  }
  std::sort(directed.begin(), directed.end());
  std::vector<std::array<int, 3>> neighbours(triangles.size(), { -1, -1, -1 });
  for (size_t t = 0; t < triangles.size(); ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const auto reverse = std::make_tuple(triangles[t][(k + 1) % 3], triangles[t][k], -1);
      const auto it = std::lower_bound(directed.begin(), directed.end(), reverse);
      if (it != directed.end() && std::get<0>(*it) == std::get<0>(reverse) &&
        std::get<1>(*it) == std::get<1>(reverse))
      {
        neighbours[t][k] = std::get<2>(*it);
      }
    }
  }
  return neighbours;
}

/// Where the straight line from @p start (in triangle @p t) along @p d leaves the region a score
/// line may cross: walks from triangle to triangle through the edge the line leaves by, and stops
/// on the piece's boundary or at the first triangle whose mapped ruling is absent or not parallel
/// to @p d (|cos| ≤ @p agreement).
Point traceScoreLine(int t, Point start, const Point& d, const std::vector<Point>& uv,
  const CuttingPatternInput& input, const std::vector<Point>& direction,
  const std::vector<std::array<int, 3>>& neighbours, double agreement, double tiny)
{
  Point p = start;
  for (size_t step = 0; step < input.triangles.size(); ++step)
  {
    // The exit: the farthest point along d where the line meets an edge segment.
    double exitAt = -std::numeric_limits<double>::infinity();
    int exitEdge = -1;
    for (int k = 0; k < 3; ++k)
    {
      const Point& a = uv[input.triangles[t][k]];
      const Point& b = uv[input.triangles[t][(k + 1) % 3]];
      const Point ab = { b[0] - a[0], b[1] - a[1] };
      const Point ap = { a[0] - p[0], a[1] - p[1] };
      const double denominator = d[0] * ab[1] - d[1] * ab[0];
      if (std::abs(denominator) <= 1e-14 * std::hypot(ab[0], ab[1]))
      {
        continue; // parallel to this edge
      }
      const double lambda = (ap[0] * ab[1] - ap[1] * ab[0]) / denominator;
      const double mu = (ap[0] * d[1] - ap[1] * d[0]) / denominator;
      if (mu >= -1e-9 && mu <= 1.0 + 1e-9 && lambda > exitAt)
      {
        exitAt = lambda;
        exitEdge = k;
      }
    }
    if (exitEdge < 0 || exitAt <= tiny)
    {
      return p;
    }
    const Point exit = { p[0] + exitAt * d[0], p[1] + exitAt * d[1] };
    const int next = neighbours[t][exitEdge];
    if (next < 0 || input.patchId[next] != input.patchId[t] ||
      std::abs(dot(direction[next], d)) <= agreement)
    {
      return exit;
    }
    t = next;
    p = exit;
  }
  return p;
}

} // namespace

std::vector<ScoreLine> scoreLines(const CuttingPatternInput& input,
  const CuttingPatternOptions& options, const std::vector<Box>& pieceBox, const TriangleGrid& grid)
{
  const std::vector<Point>& uv = input.layout;
  const std::vector<Point> direction = layoutRulings(input, options);
  const std::vector<std::array<int, 3>> neighbours = triangleNeighbours(input.triangles);
  std::vector<ScoreLine> lines;
  for (size_t piece = 0; piece < pieceBox.size(); ++piece)
  {
    const Box& box = pieceBox[piece];
    const double spacing = options.scoreLineSpacing * box.extent();
    if (!(spacing > 0.0))
    {
      continue;
    }
    const double tiny = 1e-12 * box.extent();
    const size_t firstOfPiece = lines.size();
    const int columns = static_cast<int>((box.hi[0] - box.lo[0]) / spacing) + 1;
    const int rows = static_cast<int>((box.hi[1] - box.lo[1]) / spacing) + 1;
    for (int j = 0; j < rows; ++j)
    {
      for (int i = 0; i < columns; ++i)
      {
        const Point seed = { box.lo[0] + (i + 0.5) * spacing, box.lo[1] + (j + 0.5) * spacing };
        bool nearLine = false;
        for (size_t l = firstOfPiece; l < lines.size() && !nearLine; ++l)
        {
          nearLine = distanceToSegment(seed, lines[l].from, lines[l].to) < 0.8 * spacing;
        }
        int seedTriangle = -1;
        if (nearLine ||
          !grid.anyNear(seed,
            [&](int t)
            {
              seedTriangle = t;
              const auto& c = input.triangles[t];
              return input.patchId[t] == static_cast<int>(piece) &&
                (direction[t][0] != 0.0 || direction[t][1] != 0.0) &&
                insideTriangleBy(seed, uv[c[0]], uv[c[1]], uv[c[2]], -tiny);
            }))
        {
          continue;
        }
        const Point& d = direction[seedTriangle];
        const Point forward = traceScoreLine(
          seedTriangle, seed, d, uv, input, direction, neighbours, options.rulingAgreement, tiny);
        const Point backward = traceScoreLine(seedTriangle, seed, { -d[0], -d[1] }, uv, input,
          direction, neighbours, options.rulingAgreement, tiny);
        if (distance(forward, backward) >= spacing)
        {
          lines.push_back({ static_cast<int>(piece), backward, forward });
        }
      }
    }
  }
  return lines;
}

} // namespace pattern
} // namespace developability
