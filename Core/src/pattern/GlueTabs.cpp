#include "pattern/GlueTabs.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace developability
{
namespace pattern
{

namespace
{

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

} // namespace

std::vector<GlueTab> placeGlueTabs(const std::vector<Point>& uv,
  const std::vector<std::array<long long, 3>>& triangles, const std::vector<BoundaryEdge>& edges,
  const std::vector<std::vector<int>>& runs, const std::vector<int>& labelOfRun,
  const std::vector<Box>& pieceBox, const CuttingPatternOptions& options, const TriangleGrid& grid,
  double diagonal, CuttingPatternSummary& summary)
{
  std::vector<GlueTab> tabs;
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
        !glueTabCovers(tab, tabs, uv, triangles, grid, 1e-9 * diagonal))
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
  return tabs;
}

} // namespace pattern
} // namespace developability
