#pragma once
/// @file GlueTabs.h
/// The glue tabs of the cutting pattern: one per pair of seam runs, outside the piece on one side,
/// shaped as a trapezoid along the run and dropped or halved where it would cover something.

#include "pattern/BoundaryLoops.h"
#include "pattern/PlanarGeometry.h"
#include "pattern/TriangleGrid.h"

#include "developability/pattern/CuttingPattern.h"

#include <array>
#include <vector>

namespace developability
{
namespace pattern
{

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

  /// The closed outline of the tab: base[0 … m], then outer[m−1 … 1].
  std::vector<Point> polygon() const
  {
    std::vector<Point> points(base);
    points.insert(points.end(), outer.rbegin() + 1, outer.rend() - 1);
    return points;
  }
};

/// The glue tabs of the seam runs (see writeCuttingPatternSvg()), run by run: at full width, else
/// at half width, else none; counts them in @p summary (glueTabs, glueTabsHalved,
/// glueTabsDropped).
std::vector<GlueTab> placeGlueTabs(const std::vector<Point>& uv,
  const std::vector<std::array<long long, 3>>& triangles, const std::vector<BoundaryEdge>& edges,
  const std::vector<std::vector<int>>& runs, const std::vector<int>& labelOfRun,
  const std::vector<Box>& pieceBox, const CuttingPatternOptions& options, const TriangleGrid& grid,
  double diagonal, CuttingPatternSummary& summary);

} // namespace pattern
} // namespace developability
