#pragma once
/// @file PlanarGeometry.h
/// Points, triangles, polygons and bounding boxes of the flat layout, as the cutting pattern uses
/// them.

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace developability
{
namespace pattern
{

/// A point (or vector) of the layout.
using Point = std::array<double, 2>;

/// (a − o) × (b − o): twice the signed area of the triangle o a b.
inline double cross(const Point& o, const Point& a, const Point& b)
{
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

/// True when @p p lies inside triangle a b c or on its edges (either orientation).
inline bool insideTriangle(const Point& p, const Point& a, const Point& b, const Point& c)
{
  const double d1 = cross(a, b, p), d2 = cross(b, c, p), d3 = cross(c, a, p);
  const bool negative = d1 < 0 || d2 < 0 || d3 < 0;
  const bool positive = d1 > 0 || d2 > 0 || d3 > 0;
  return !(negative && positive);
}

/// The distance |b − a|.
inline double distance(const Point& a, const Point& b)
{
  return std::hypot(b[0] - a[0], b[1] - a[1]);
}

/// The dot product a · b.
inline double dot(const Point& a, const Point& b)
{
  return a[0] * b[0] + a[1] * b[1];
}

/// a + t (b − a).
inline Point lerp(const Point& a, const Point& b, double t)
{
  return { a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]) };
}

/// True when @p p lies inside triangle a b c (either orientation) at a distance of more than
/// @p margin from its three edge lines; a negative margin also accepts points up to −margin
/// outside.
inline bool insideTriangleBy(
  const Point& p, const Point& a, const Point& b, const Point& c, double margin)
{
  const double orientation = cross(a, b, c) < 0.0 ? -1.0 : 1.0;
  const Point* corners[3] = { &a, &b, &c };
  for (int k = 0; k < 3; ++k)
  {
    const Point& u = *corners[k];
    const Point& v = *corners[(k + 1) % 3];
    const double length = distance(u, v);
    if (!(length > 0.0) || orientation * cross(u, v, p) / length <= margin)
    {
      return false;
    }
  }
  return true;
}

/// Even-odd point-in-polygon (points exactly on the boundary may go either way).
inline bool insidePolygon(const Point& p, const std::vector<Point>& polygon)
{
  bool inside = false;
  for (size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++)
  {
    const Point& a = polygon[i];
    const Point& b = polygon[j];
    if ((a[1] > p[1]) != (b[1] > p[1]) &&
      p[0] < a[0] + (p[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1]))
    {
      inside = !inside;
    }
  }
  return inside;
}

/// An axis-aligned bounding box.
struct Box
{
  Point lo = { std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity() };
  Point hi = { -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity() };
  /// Grows the box to contain @p p.
  void add(const Point& p)
  {
    for (int c = 0; c < 2; ++c)
    {
      lo[c] = std::min(lo[c], p[c]);
      hi[c] = std::max(hi[c], p[c]);
    }
  }
  /// True when @p p lies in the box or on its sides.
  bool contains(const Point& p) const
  {
    return p[0] >= lo[0] && p[0] <= hi[0] && p[1] >= lo[1] && p[1] <= hi[1];
  }
  /// True when the two boxes share a point.
  bool overlaps(const Box& other) const
  {
    return lo[0] <= other.hi[0] && other.lo[0] <= hi[0] && lo[1] <= other.hi[1] &&
      other.lo[1] <= hi[1];
  }
  /// The larger side of the box.
  double extent() const { return std::max(hi[0] - lo[0], hi[1] - lo[1]); }
};

} // namespace pattern
} // namespace developability
