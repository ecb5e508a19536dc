#include "developability/pattern/CuttingPattern.h"

#include "developability/Errors.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <locale>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <utility>

namespace developability
{

namespace
{

using Point = std::array<double, 2>;

/// A boundary edge of the layout: a triangle's directed edge tail → head whose reverse belongs
/// to no triangle.
struct BoundaryEdge
{
  long long tail = 0;
  long long head = 0;
  long long opposite = 0; ///< the third point of its triangle (the piece's side)
  int piece = 0;
  int loop = -1;
  int positionInLoop = -1;
  int partner = -1; ///< the boundary edge on the other side of the same 3D edge, or −1
  int run = -1;     ///< its seam run, or −1
};

/// SVG lengths and coordinates: '.' decimals whatever the global locale, no "-0".
std::string number(double value)
{
  if (std::abs(value) < 1e-300)
  {
    value = 0.0;
  }
  std::ostringstream text;
  text.imbue(std::locale::classic());
  text << std::setprecision(10) << value;
  return text.str();
}

/// The SVG length unit and the factor from input units to it, for an accepted --units value.
std::pair<std::string, double> svgUnit(const std::string& units)
{
  if (units == "m")
  {
    return { "mm", 1000.0 }; // SVG has no metre unit
  }
  return { units == "px" ? "px" : units, 1.0 };
}

double cross(const Point& o, const Point& a, const Point& b)
{
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

bool insideTriangle(const Point& p, const Point& a, const Point& b, const Point& c)
{
  const double d1 = cross(a, b, p), d2 = cross(b, c, p), d3 = cross(c, a, p);
  const bool negative = d1 < 0 || d2 < 0 || d3 < 0;
  const bool positive = d1 > 0 || d2 > 0 || d3 > 0;
  return !(negative && positive);
}

double distance(const Point& a, const Point& b)
{
  return std::hypot(b[0] - a[0], b[1] - a[1]);
}

double dot(const Point& a, const Point& b)
{
  return a[0] * b[0] + a[1] * b[1];
}

/// a + t (b − a).
Point lerp(const Point& a, const Point& b, double t)
{
  return { a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]) };
}

/// True when @p p lies inside triangle a b c (either orientation) at a distance of more than
/// @p margin from its three edge lines; a negative margin also accepts points up to −margin
/// outside.
bool insideTriangleBy(const Point& p, const Point& a, const Point& b, const Point& c, double margin)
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
bool insidePolygon(const Point& p, const std::vector<Point>& polygon)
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
  void add(const Point& p)
  {
    for (int c = 0; c < 2; ++c)
    {
      lo[c] = std::min(lo[c], p[c]);
      hi[c] = std::max(hi[c], p[c]);
    }
  }
  bool contains(const Point& p) const
  {
    return p[0] >= lo[0] && p[0] <= hi[0] && p[1] >= lo[1] && p[1] <= hi[1];
  }
  bool overlaps(const Box& other) const
  {
    return lo[0] <= other.hi[0] && other.lo[0] <= hi[0] && lo[1] <= other.hi[1] &&
      other.lo[1] <= hi[1];
  }
  double extent() const { return std::max(hi[0] - lo[0], hi[1] - lo[1]); }
};

/// The layout's triangles bucketed in a uniform grid of square cells (each triangle in every cell
/// its bounding box touches), so that finding the triangles at a point costs a few tests.
class TriangleGrid
{
public:
  TriangleGrid(const std::vector<Point>& uv, const std::vector<std::array<long long, 3>>& triangles)
  {
    std::vector<Box> boxes(triangles.size());
    double sideSum = 0.0;
    for (size_t t = 0; t < triangles.size(); ++t)
    {
      for (const long long id : triangles[t])
      {
        boxes[t].add(uv[id]);
        bounds_.add(uv[id]);
      }
      sideSum += boxes[t].extent();
    }
    if (triangles.empty())
    {
      return;
    }
    // Cells about the size of a triangle, but not many more cells than triangles (spread-out
    // pieces leave most of the layout's box empty).
    const double width = bounds_.hi[0] - bounds_.lo[0];
    const double height = bounds_.hi[1] - bounds_.lo[1];
    cell_ = std::max(sideSum / static_cast<double>(triangles.size()), 1e-12 * bounds_.extent());
    const double cellLimit = 4.0 * static_cast<double>(triangles.size()) + 16.0;
    if ((width / cell_ + 1.0) * (height / cell_ + 1.0) > cellLimit)
    {
      cell_ = std::max(cell_, std::sqrt(width * height / cellLimit) + (width + height) / cellLimit);
    }
    columns_ = static_cast<int>(width / cell_) + 1;
    rows_ = static_cast<int>(height / cell_) + 1;
    start_.assign(static_cast<size_t>(columns_) * rows_ + 1, 0);
    // Two passes: count per cell, then fill (triangles in increasing order within each cell).
    for (int pass = 0; pass < 2; ++pass)
    {
      std::vector<int> filled;
      if (pass == 1)
      {
        for (size_t c = 1; c < start_.size(); ++c)
        {
          start_[c] += start_[c - 1];
        }
        items_.resize(static_cast<size_t>(start_.back()));
        filled.assign(start_.begin(), start_.end() - 1);
      }
      for (size_t t = 0; t < triangles.size(); ++t)
      {
        const auto [i0, j0] = cellOf(boxes[t].lo);
        const auto [i1, j1] = cellOf(boxes[t].hi);
        for (int j = j0; j <= j1; ++j)
        {
          for (int i = i0; i <= i1; ++i)
          {
            const size_t c = static_cast<size_t>(j) * columns_ + i;
            if (pass == 0)
            {
              ++start_[c + 1];
            }
            else
            {
              items_[filled[c]++] = static_cast<int>(t);
            }
          }
        }
      }
    }
  }

  /// Calls @p visit(t) for the triangles bucketed in the cell of @p p (in increasing order) until
  /// it returns true; returns whether one did.
  template <class Visit>
  bool anyNear(const Point& p, Visit visit) const
  {
    if (items_.empty() || !bounds_.contains(p))
    {
      return false;
    }
    const auto [i, j] = cellOf(p);
    const size_t c = static_cast<size_t>(j) * columns_ + i;
    for (int k = start_[c]; k < start_[c + 1]; ++k)
    {
      if (visit(items_[k]))
      {
        return true;
      }
    }
    return false;
  }

private:
  std::pair<int, int> cellOf(const Point& p) const
  {
    const int i = static_cast<int>((p[0] - bounds_.lo[0]) / cell_);
    const int j = static_cast<int>((p[1] - bounds_.lo[1]) / cell_);
    return { std::clamp(i, 0, columns_ - 1), std::clamp(j, 0, rows_ - 1) };
  }
  Box bounds_;
  double cell_ = 1.0;
  int columns_ = 0;
  int rows_ = 0;
  std::vector<int> start_; ///< per cell, where its triangles begin in items_ (CSR)
  std::vector<int> items_;
};

void checkInput(const CuttingPatternInput& input, const CuttingPatternOptions& options)
{
  if (!isCuttingPatternUnit(options.units))
  {
    throw InvalidInputError(
      "unknown cutting-pattern unit '" + options.units + "' (available: mm, cm, m, in, px)");
  }
  if (input.patchId.size() != input.triangles.size())
  {
    throw InvalidInputError("the cutting pattern needs one PatchId per triangle");
  }
  if (!input.originalPointIds.empty() && input.originalPointIds.size() != input.layout.size())
  {
    throw InvalidInputError("the cutting pattern needs one original point id per point");
  }
  if (!std::isfinite(options.tabWidth))
  {
    throw InvalidInputError("the glue tab width is not a number");
  }
  if (options.scoreLines)
  {
    if (input.rulingDirection.size() != input.layout.size())
    {
      throw InvalidInputError(
        "score lines need the point data RulingDirection (one 3-vector per point)");
    }
    if (input.surfacePoints.size() != input.layout.size())
    {
      throw InvalidInputError("score lines need the 3D position of every point");
    }
  }
  const long long nPoints = static_cast<long long>(input.layout.size());
  for (const auto& triangle : input.triangles)
  {
    for (const long long id : triangle)
    {
      if (id < 0 || id >= nPoints)
      {
        throw InvalidInputError("a triangle of the cutting pattern uses point " +
          std::to_string(id) + " of " + std::to_string(nPoints));
      }
    }
  }
  for (const int piece : input.patchId)
  {
    if (piece < 0)
    {
      throw InvalidInputError("negative PatchId in the cutting pattern");
    }
  }
}

/// The boundary edges of the layout, chained into loops (each loop: its edges in order).
std::vector<BoundaryEdge> boundaryEdges(
  const CuttingPatternInput& input, std::vector<std::vector<int>>& loops)
{
  std::map<std::pair<long long, long long>, size_t> directed; // tail, head -> triangle
  for (size_t t = 0; t < input.triangles.size(); ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      directed.emplace(std::make_pair(input.triangles[t][k], input.triangles[t][(k + 1) % 3]), t);
    }
  }
  std::vector<BoundaryEdge> edges;
  std::multimap<long long, int> outgoing; // tail -> boundary edge
  for (size_t t = 0; t < input.triangles.size(); ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const long long a = input.triangles[t][k];
      const long long b = input.triangles[t][(k + 1) % 3];
      if (a == b || directed.count(std::make_pair(b, a)) > 0 ||
        directed.at(std::make_pair(a, b)) != t)
      {
        continue; // interior (or repeated) edge
      }
      BoundaryEdge edge;
      edge.tail = a;
      edge.head = b;
      edge.opposite = input.triangles[t][(k + 2) % 3];
      edge.piece = input.patchId[t];
      outgoing.emplace(a, static_cast<int>(edges.size()));
      edges.push_back(edge);
    }
  }

  // Chain: from an edge tail → head, continue with an unused boundary edge leaving head (of the
  // same piece when there is a choice, as at a vertex where a piece touches itself).
  for (size_t start = 0; start < edges.size(); ++start)
  {
    if (edges[start].loop >= 0)
    {
      continue;
    }
    const int loop = static_cast<int>(loops.size());
    loops.emplace_back();
    int current = static_cast<int>(start);
    while (current >= 0 && edges[current].loop < 0)
    {
      edges[current].loop = loop;
      edges[current].positionInLoop = static_cast<int>(loops[loop].size());
      loops[loop].push_back(current);
      int next = -1;
      const auto range = outgoing.equal_range(edges[current].head);
      for (auto it = range.first; it != range.second; ++it)
      {
        if (edges[it->second].loop < 0 &&
          (next < 0 || edges[it->second].piece == edges[current].piece))
        {
          next = it->second;
        }
      }
      current = next;
    }
  }
  return edges;
}

/// Pairs every boundary edge with the other side of its 3D edge (when exactly two boundary edges
/// join the same two original points) and groups paired edges into seam runs. Returns, per run,
/// its edges in loop order.
std::vector<std::vector<int>> seamRuns(const CuttingPatternInput& input,
  std::vector<BoundaryEdge>& edges, const std::vector<std::vector<int>>& loops)
{
  if (input.originalPointIds.empty())
  {
    return {};
  }
  std::map<std::pair<long long, long long>, std::vector<int>> sides;
  for (size_t e = 0; e < edges.size(); ++e)
  {
    const long long a = input.originalPointIds[edges[e].tail];
    const long long b = input.originalPointIds[edges[e].head];
    if (a != b)
    {
      sides[std::minmax(a, b)].push_back(static_cast<int>(e));
    }
  }
  for (const auto& side : sides)
  {
    if (side.second.size() == 2)
    {
      edges[side.second[0]].partner = side.second[1];
      edges[side.second[1]].partner = side.second[0];
    }
  }

  auto previous = [&](int e)
  {
    const std::vector<int>& loop = loops[edges[e].loop];
    return loop[(edges[e].positionInLoop + loop.size() - 1) % loop.size()];
  };
  // h and its successor n continue one run when the other side runs the opposite way through the
  // same point: partner(n) is followed by partner(h). Not around a seam's end (partner(h) = n).
  auto continues = [&](int h, int n)
  {
    return edges[h].partner >= 0 && edges[n].partner >= 0 && edges[h].partner != n &&
      previous(edges[h].partner) == edges[n].partner;
  };

  std::vector<std::vector<int>> runs;
  for (const std::vector<int>& loop : loops)
  {
    const size_t n = loop.size();
    // Start where a run cannot continue from the previous edge (if anywhere).
    size_t first = 0;
    while (first < n && continues(loop[(first + n - 1) % n], loop[first]))
    {
      ++first;
    }
    first %= n;
    for (size_t k = 0; k < n; ++k)
    {
      const int e = loop[(first + k) % n];
      if (edges[e].partner < 0)
      {
        continue;
      }
      if (k == 0 || !continues(previous(e), e))
      {
        runs.emplace_back();
      }
      edges[e].run = static_cast<int>(runs.size()) - 1;
      runs.back().push_back(e);
    }
  }
  return runs;
}

/// The side of a seam that gets the glue tab: run @p r gets it when its piece number is smaller
/// than its partner run's, or, both sides in one piece, when it comes first.
bool carriesGlueTab(
  int r, const std::vector<BoundaryEdge>& edges, const std::vector<std::vector<int>>& runs)
{
  const BoundaryEdge& front = edges[runs[r].front()];
  const int partnerRun = edges[front.partner].run;
  if (partnerRun < 0)
  {
    return false;
  }
  const int partnerPiece = edges[runs[partnerRun].front()].piece;
  return front.piece < partnerPiece || (front.piece == partnerPiece && r <= partnerRun);
}

/// A glue tab along a seam run: base[k] walks along the run's outline points (with the two points
/// where the slanted ends meet the outer side inserted), outer[k] is base[k] moved outward by the
/// tab's local width (0 at both ends). The polygon is base[0 … m], outer[m−1 … 1].
struct GlueTab
{
  std::vector<Point> base;
  std::vector<Point> outer;
  Box box;
  std::vector<Point> samples; ///< points inside it, tested against what it may cover
  int label = 0;

  std::vector<Point> polygon() const
  {
    std::vector<Point> points(base);
    points.insert(points.end(), outer.rbegin() + 1, outer.rend() - 1);
    return points;
  }
};

/// The tab of @p width along @p run, outside its piece. Trapezoid profile: the width rises from 0
/// to h over an inset at each end, inset = min(width, L/4) and h = min(width, 2 inset) for a run of
/// layout length L (45° ends when L ≥ 4 width, steeper, at most atan 2, on shorter runs). Returns
/// false when the run has no length or the outer side folds back (a bend tighter than the width).
bool shapeGlueTab(const std::vector<Point>& uv, const std::vector<BoundaryEdge>& edges,
  const std::vector<int>& run, double width, GlueTab& tab)
{
  // Outline points b_i, arc lengths s_i and per edge the outward unit normal (away from its
  // triangle).
  std::vector<Point> points = { uv[edges[run.front()].tail] };
  std::vector<double> arc = { 0.0 };
  std::vector<Point> edgeNormal;
  for (const int e : run)
  {
    const Point& a = uv[edges[e].tail];
    const Point& b = uv[edges[e].head];
    const double length = distance(a, b);
    Point normal = { 0.0, 0.0 };
    if (length > 0.0)
    {
      normal = { (b[1] - a[1]) / length, -(b[0] - a[0]) / length };
      if (dot(normal, { uv[edges[e].opposite][0] - a[0], uv[edges[e].opposite][1] - a[1] }) > 0.0)
      {
        normal = { -normal[0], -normal[1] };
      }
    }
    edgeNormal.push_back(normal);
    points.push_back(b);
    arc.push_back(arc.back() + length);
  }
  const double total = arc.back();
  if (!(total > 0.0))
  {
    return false;
  }
  const double inset = std::min(width, total / 4.0);
  const double height = std::min(width, 2.0 * inset);
  auto localWidth = [&](double s)
  { return height * std::clamp(std::min(s, total - s) / inset, 0.0, 1.0); };

  // The outward direction at arc length s: the edge normals weighted by their length and a hat
  // of half-width `width` around s. Smoothing over the tab's width keeps the outer side from
  // folding at the edge-scale zigzags of the outline; where the normals cancel, @p fallback.
  // Queried at increasing s, so the window of edges slides along the run.
  size_t windowStart = 0;
  auto outwardAt = [&](double s, const Point& fallback)
  {
    while (windowStart + 1 < edgeNormal.size() && arc[windowStart + 1] < s - width)
    {
      ++windowStart;
    }
    Point sum = { 0.0, 0.0 };
    for (size_t e = windowStart; e < edgeNormal.size() && arc[e] <= s + width; ++e)
    {
      const double gap = std::max({ 0.0, arc[e] - s, s - arc[e + 1] });
      const double weight = (arc[e + 1] - arc[e]) * std::max(0.0, 1.0 - gap / width);
      sum = { sum[0] + weight * edgeNormal[e][0], sum[1] + weight * edgeNormal[e][1] };
    }
    const double length = std::hypot(sum[0], sum[1]);
    return length > 1e-6 * total ? Point{ sum[0] / length, sum[1] / length } : fallback;
  };

  // Walk the points, inserting the two ends of the outer side where they fall inside an edge.
  tab.base.clear();
  tab.outer.clear();
  const double insertAt[2] = { inset, total - inset };
  const double tolerance = 1e-9 * total;
  for (size_t i = 0; i < points.size(); ++i)
  {
    const double w = localWidth(arc[i]);
    const Point normal = outwardAt(arc[i], i == 0 ? edgeNormal.front() : edgeNormal[i - 1]);
    tab.base.push_back(points[i]);
    tab.outer.push_back({ points[i][0] + w * normal[0], points[i][1] + w * normal[1] });
    if (i + 1 == points.size())
    {
      break;
    }
    for (const double s : insertAt)
    {
      if (s > arc[i] + tolerance && s < arc[i + 1] - tolerance)
      {
        const Point p = lerp(points[i], points[i + 1], (s - arc[i]) / (arc[i + 1] - arc[i]));
        const double ws = localWidth(s);
        const Point n = outwardAt(s, edgeNormal[i]);
        tab.base.push_back(p);
        tab.outer.push_back({ p[0] + ws * n[0], p[1] + ws * n[1] });
      }
    }
  }
  tab.outer.front() = tab.base.front();
  tab.outer.back() = tab.base.back();

  // The outer side runs the same way as the base on every segment, or the tab folds.
  for (size_t k = 0; k + 1 < tab.base.size(); ++k)
  {
    const Point along = { tab.base[k + 1][0] - tab.base[k][0],
      tab.base[k + 1][1] - tab.base[k][1] };
    const Point outerAlong = { tab.outer[k + 1][0] - tab.outer[k][0],
      tab.outer[k + 1][1] - tab.outer[k][1] };
    if (dot(along, along) > tolerance * tolerance && dot(along, outerAlong) <= 0.0)
    {
      return false;
    }
  }

  // Samples: per segment, points at a quarter, half, three quarters and all of the local width,
  // at most half a width apart along it (the ends, where the width is 0, left out).
  tab.box = Box();
  tab.samples.clear();
  for (const Point& p : tab.outer)
  {
    tab.box.add(p);
  }
  for (const Point& p : tab.base)
  {
    tab.box.add(p);
  }
  const size_t segments = tab.base.size() - 1;
  for (size_t k = 0; k < segments; ++k)
  {
    const double length =
      std::max(distance(tab.base[k], tab.base[k + 1]), distance(tab.outer[k], tab.outer[k + 1]));
    const int steps = std::max(1, static_cast<int>(std::ceil(length / (0.5 * width))));
    for (int j = (k == 0 ? 1 : 0); j < steps; ++j)
    {
      const double t = static_cast<double>(j) / steps;
      const Point onBase = lerp(tab.base[k], tab.base[k + 1], t);
      const Point onOuter = lerp(tab.outer[k], tab.outer[k + 1], t);
      for (const double f : { 0.25, 0.5, 0.75, 1.0 })
      {
        tab.samples.push_back(lerp(onBase, onOuter, f));
      }
    }
  }
  return true;
}

/// True when a sample of @p tab lies inside a triangle of the layout (by more than @p margin) or
/// inside an earlier tab, or a sample of an earlier tab lies inside @p tab.
bool glueTabCovers(const GlueTab& tab, const std::vector<GlueTab>& placed,
  const std::vector<Point>& uv, const std::vector<std::array<long long, 3>>& triangles,
  const TriangleGrid& grid, double margin)
{
  for (const Point& p : tab.samples)
  {
    const bool onPiece = grid.anyNear(p,
      [&](int t)
      {
        return insideTriangleBy(
          p, uv[triangles[t][0]], uv[triangles[t][1]], uv[triangles[t][2]], margin);
      });
    if (onPiece)
    {
      return true;
    }
  }
  const std::vector<Point> polygon = tab.polygon();
  for (const GlueTab& other : placed)
  {
    if (!other.box.overlaps(tab.box))
    {
      continue;
    }
    const std::vector<Point> otherPolygon = other.polygon();
    for (const Point& p : tab.samples)
    {
      if (other.box.contains(p) && insidePolygon(p, otherPolygon))
      {
        return true;
      }
    }
    for (const Point& p : other.samples)
    {
      if (tab.box.contains(p) && insidePolygon(p, polygon))
      {
        return true;
      }
    }
  }
  return false;
}

using Vector3 = std::array<double, 3>;

Vector3 difference3(const Vector3& a, const Vector3& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}

double dot3(const Vector3& a, const Vector3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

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

/// A dashed score line: a straight segment of the layout inside piece @p piece.
struct ScoreLine
{
  int piece = 0;
  Point from;
  Point to;
};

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

/// The score lines of every piece (see writeCuttingPatternSvg()), seeded row by row on a grid of
/// the piece's bounding box.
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

} // namespace

bool isCuttingPatternUnit(const std::string& units)
{
  return units == "mm" || units == "cm" || units == "m" || units == "in" || units == "px";
}

CuttingPatternSummary writeCuttingPatternSvg(
  const CuttingPatternInput& input, const CuttingPatternOptions& options, std::ostream& out)
{
  checkInput(input, options);
  const std::vector<Point>& uv = input.layout;
  CuttingPatternSummary summary;

  // Extent of the used points (isolated points do not count).
  double lo[2] = { std::numeric_limits<double>::infinity(),
    std::numeric_limits<double>::infinity() };
  double hi[2] = { -lo[0], -lo[1] };
  for (const auto& triangle : input.triangles)
  {
    for (const long long id : triangle)
    {
      for (int c = 0; c < 2; ++c)
      {
        lo[c] = std::min(lo[c], uv[id][c]);
        hi[c] = std::max(hi[c], uv[id][c]);
      }
    }
  }
  if (input.triangles.empty())
  {
    lo[0] = lo[1] = 0.0;
    hi[0] = hi[1] = 1.0;
  }
  const double diagonal = std::max(std::hypot(hi[0] - lo[0], hi[1] - lo[1]), 1e-12);
  const double margin = 0.02 * diagonal;
  const double width = hi[0] - lo[0] + 2.0 * margin;
  const double height = hi[1] - lo[1] + 2.0 * margin;
  // SVG's y points down: draw (u, −v) so that the pattern is not mirrored.
  auto x = [](const Point& p) { return number(p[0]); };
  auto y = [](const Point& p) { return number(-p[1]); };

  std::vector<std::vector<int>> loops;
  std::vector<BoundaryEdge> edges = boundaryEdges(input, loops);
  const std::vector<std::vector<int>> runs = seamRuns(input, edges, loops);

  // Per piece: area, area centroid, and its loops.
  int nPieces = 0;
  for (const int piece : input.patchId)
  {
    nPieces = std::max(nPieces, piece + 1);
  }
  std::vector<double> area(nPieces, 0.0);
  std::vector<Point> centroid(nPieces, Point{ 0.0, 0.0 });
  for (size_t t = 0; t < input.triangles.size(); ++t)
  {
    const Point& a = uv[input.triangles[t][0]];
    const Point& b = uv[input.triangles[t][1]];
    const Point& c = uv[input.triangles[t][2]];
    const double w = std::abs(cross(a, b, c)) / 2.0;
    const int piece = input.patchId[t];
    area[piece] += w;
    for (int k = 0; k < 2; ++k)
    {
      centroid[piece][k] += w * (a[k] + b[k] + c[k]) / 3.0;
    }
  }
  std::vector<Box> pieceBox(nPieces);
  for (size_t t = 0; t < input.triangles.size(); ++t)
  {
    for (const long long id : input.triangles[t])
    {
      pieceBox[input.patchId[t]].add(uv[id]);
    }
  }
  std::vector<std::vector<int>> loopsOfPiece(nPieces);
  for (size_t l = 0; l < loops.size(); ++l)
  {
    loopsOfPiece[edges[loops[l].front()].piece].push_back(static_cast<int>(l));
  }
  // The label point: the area centroid, or the centroid of the piece's triangle nearest to it
  // when it falls outside the piece (a bent strip).
  std::vector<Point> labelPoint(nPieces);
  std::vector<bool> inside(nPieces, false);
  std::vector<double> nearest(nPieces, std::numeric_limits<double>::infinity());
  for (int piece = 0; piece < nPieces; ++piece)
  {
    if (area[piece] > 0.0)
    {
      centroid[piece] = { centroid[piece][0] / area[piece], centroid[piece][1] / area[piece] };
    }
    labelPoint[piece] = centroid[piece];
  }
  for (size_t t = 0; t < input.triangles.size(); ++t)
  {
    const int piece = input.patchId[t];
    const Point& a = uv[input.triangles[t][0]];
    const Point& b = uv[input.triangles[t][1]];
    const Point& c = uv[input.triangles[t][2]];
    if (inside[piece] || area[piece] <= 0.0)
    {
      continue;
    }
    if (insideTriangle(centroid[piece], a, b, c))
    {
      inside[piece] = true;
      labelPoint[piece] = centroid[piece];
      continue;
    }
    const Point center = { (a[0] + b[0] + c[0]) / 3.0, (a[1] + b[1] + c[1]) / 3.0 };
    const double distance =
      std::hypot(center[0] - centroid[piece][0], center[1] - centroid[piece][1]);
    if (distance < nearest[piece])
    {
      nearest[piece] = distance;
      labelPoint[piece] = center;
    }
  }

  // A run and its partner run share a seam label a<n>.
  std::vector<int> labelOfRun(runs.size(), -1);
  for (size_t r = 0; r < runs.size(); ++r)
  {
    if (labelOfRun[r] < 0)
    {
      const int partnerRun = edges[edges[runs[r].front()].partner].run;
      labelOfRun[r] = ++summary.seamLabelPairs;
      if (partnerRun >= 0 && labelOfRun[partnerRun] < 0)
      {
        labelOfRun[partnerRun] = labelOfRun[r];
      }
    }
  }

  // Where tabs and score lines look for the triangles at a point.
  std::optional<TriangleGrid> grid;
  if (options.glueTabs || options.scoreLines)
  {
    grid.emplace(uv, input.triangles);
  }

  // Glue tabs, run by run: at full width, else at half width, else none.
  std::vector<GlueTab> tabs;
  if (options.glueTabs && !runs.empty())
  {
    double largestExtent = 0.0;
    for (const Box& box : pieceBox)
    {
      largestExtent = std::max(largestExtent, box.extent());
    }
    const double tabWidth = options.tabWidth > 0.0 ? options.tabWidth : 0.02 * largestExtent;
    for (size_t r = 0; r < runs.size(); ++r)
    {
      if (!carriesGlueTab(static_cast<int>(r), edges, runs))
      {
        continue;
      }
      GlueTab tab;
      tab.label = labelOfRun[r];
      bool placed = false;
      for (const double width : { tabWidth, 0.5 * tabWidth })
      {
        if (shapeGlueTab(uv, edges, runs[r], width, tab) &&
          !glueTabCovers(tab, tabs, uv, input.triangles, *grid, 1e-9 * diagonal))
        {
          summary.glueTabsHalved += width < tabWidth ? 1 : 0;
          placed = true;
          break;
        }
      }
      if (placed)
      {
        tabs.push_back(std::move(tab));
      }
      else
      {
        ++summary.glueTabsDropped;
      }
    }
    summary.glueTabs = static_cast<int>(tabs.size());
  }

  std::vector<ScoreLine> lines;
  if (options.scoreLines)
  {
    lines = scoreLines(input, options, pieceBox, *grid);
    summary.scoreLines = static_cast<int>(lines.size());
  }

  const auto [unit, scale] = svgUnit(options.units);
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\""
      << number(width * scale) << unit << "\" height=\"" << number(height * scale) << unit
      << "\" viewBox=\"" << number(lo[0] - margin) << " " << number(-hi[1] - margin) << " "
      << number(width) << " " << number(height) << "\">\n";
  out << "  <title>Developability cutting pattern</title>\n";
  out << "  <desc>" << nPieces << " pieces at true scale, 1 input unit = 1 " << options.units
      << ". Cut along the outlines; glue the sides with equal labels (a1 to a1, ...)."
      << (tabs.empty() ? "" : " Glue tabs: cut around them, fold them along the outline.")
      << (lines.empty() ? "" : " Dashed score lines: score them, bend (do not fold) along them.")
      << "</desc>\n";

  // Glue tabs under the outlines: each a closed path starting with its fold line.
  if (!tabs.empty())
  {
    out << "  <g id=\"glue-tabs\" fill=\"#e4e4e4\" stroke=\"#000000\" stroke-width=\""
        << number(0.0007 * diagonal) << "\" stroke-linejoin=\"round\">\n";
    std::map<int, int> tabsOfLabel; // more than one only where the two sides split differently
    for (const GlueTab& tab : tabs)
    {
      const std::vector<Point> polygon = tab.polygon();
      const int copy = ++tabsOfLabel[tab.label];
      out << "    <path class=\"glue-tab\" id=\"tab-a" << tab.label
          << (copy > 1 ? "-" + std::to_string(copy) : std::string()) << "\" d=\"M"
          << x(polygon.front()) << "," << y(polygon.front());
      for (size_t k = 1; k < polygon.size(); ++k)
      {
        out << " L" << x(polygon[k]) << "," << y(polygon[k]);
      }
      out << " Z\"/>\n";
    }
    out << "  </g>\n";
  }

  // Outlines: one path per piece, one closed subpath per boundary loop.
  out << "  <g id=\"outlines\" fill=\"none\" stroke=\"#000000\" stroke-width=\""
      << number(0.001 * diagonal) << "\" stroke-linejoin=\"round\">\n";
  for (int piece = 0; piece < nPieces; ++piece)
  {
    if (loopsOfPiece[piece].empty())
    {
      continue;
    }
    out << "    <path class=\"outline\" id=\"P" << piece << "\" fill-rule=\"evenodd\" d=\"";
    for (const int l : loopsOfPiece[piece])
    {
      const std::vector<int>& loop = loops[l];
      out << "M" << x(uv[edges[loop.front()].tail]) << "," << y(uv[edges[loop.front()].tail]);
      for (const int e : loop)
      {
        out << " L" << x(uv[edges[e].head]) << "," << y(uv[edges[e].head]);
      }
      out << " Z ";
      ++summary.boundaryLoops;
    }
    out << "\"/>\n";
    ++summary.outlines;
  }
  out << "  </g>\n";

  // Score lines, numbered per piece.
  if (!lines.empty())
  {
    const std::string dashes = number(0.006 * diagonal) + " " + number(0.004 * diagonal);
    out << "  <g id=\"score-lines\" fill=\"none\" stroke=\"#2b8a3e\" stroke-width=\""
        << number(0.0007 * diagonal) << "\">\n";
    std::vector<int> linesOfPiece(nPieces, 0);
    for (const ScoreLine& line : lines)
    {
      out << "    <path class=\"score-line\" id=\"P" << line.piece << "-s"
          << ++linesOfPiece[line.piece] << "\" stroke-dasharray=\"" << dashes << "\" d=\"M"
          << x(line.from) << "," << y(line.from) << " L" << x(line.to) << "," << y(line.to)
          << "\"/>\n";
    }
    out << "  </g>\n";
  }

  // Piece labels.
  out << "  <g id=\"piece-labels\" font-family=\"sans-serif\" font-weight=\"bold\" "
         "text-anchor=\"middle\" dominant-baseline=\"central\" fill=\"#b00000\">\n";
  for (int piece = 0; piece < nPieces; ++piece)
  {
    if (loopsOfPiece[piece].empty())
    {
      continue;
    }
    const double size = std::min(0.04 * diagonal, 0.3 * std::sqrt(area[piece]));
    out << "    <text class=\"piece-label\" x=\"" << x(labelPoint[piece]) << "\" y=\""
        << y(labelPoint[piece]) << "\" font-size=\"" << number(size) << "\">P" << piece
        << "</text>\n";
  }
  out << "  </g>\n";

  // Seam labels, placed halfway along each side, inside its piece, along the edge (kept
  // upright).
  out << "  <g id=\"seam-labels\" font-family=\"sans-serif\" text-anchor=\"middle\" "
         "dominant-baseline=\"central\" fill=\"#1f4e9c\">\n";
  for (size_t r = 0; r < runs.size(); ++r)
  {
    // The point halfway along the run (by layout length): the same 3D point on both sides.
    double total = 0.0;
    for (const int e : runs[r])
    {
      total += std::hypot(
        uv[edges[e].head][0] - uv[edges[e].tail][0], uv[edges[e].head][1] - uv[edges[e].tail][1]);
    }
    size_t middleEdge = 0;
    double before = 0.0, length = 0.0;
    for (; middleEdge < runs[r].size(); ++middleEdge)
    {
      const BoundaryEdge& e = edges[runs[r][middleEdge]];
      length = std::hypot(uv[e.head][0] - uv[e.tail][0], uv[e.head][1] - uv[e.tail][1]);
      if (before + length >= 0.5 * total || middleEdge + 1 == runs[r].size())
      {
        break;
      }
      before += length;
    }
    const BoundaryEdge& edge = edges[runs[r][middleEdge]];
    const Point& a = uv[edge.tail];
    const Point& b = uv[edge.head];
    const Point& c = uv[edge.opposite];
    if (!(length > 0.0))
    {
      continue;
    }
    const double along = std::clamp((0.5 * total - before) / length, 0.0, 1.0);
    const double size = std::min(0.012 * diagonal, 0.25 * std::sqrt(area[edge.piece]));
    // Inward: the side of the edge where its triangle lies.
    Point normal = { -(b[1] - a[1]) / length, (b[0] - a[0]) / length };
    const Point middle = { a[0] + along * (b[0] - a[0]), a[1] + along * (b[1] - a[1]) };
    if (normal[0] * (c[0] - middle[0]) + normal[1] * (c[1] - middle[1]) < 0.0)
    {
      normal = { -normal[0], -normal[1] };
    }
    const Point at = { middle[0] + 0.7 * size * normal[0], middle[1] + 0.7 * size * normal[1] };
    // The angle of the edge on the page (y down), turned by 180° where it would read upside down.
    double angle = -std::atan2(b[1] - a[1], b[0] - a[0]) * 180.0 / 3.14159265358979323846;
    if (angle > 90.0)
    {
      angle -= 180.0;
    }
    else if (angle < -90.0)
    {
      angle += 180.0;
    }
    out << "    <text class=\"seam-label\" x=\"" << x(at) << "\" y=\"" << y(at) << "\" font-size=\""
        << number(size) << "\" transform=\"rotate(" << number(angle) << " " << x(at) << " " << y(at)
        << ")\">a" << labelOfRun[r] << "</text>\n";
  }
  out << "  </g>\n";
  out << "</svg>\n";
  if (!out)
  {
    throw std::runtime_error("writing the cutting pattern failed");
  }
  return summary;
}

} // namespace developability
