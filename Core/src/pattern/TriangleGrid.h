#pragma once
/// @file TriangleGrid.h
/// A uniform grid over the layout's triangles, for the glue tabs' and score lines' point queries.

#include "pattern/PlanarGeometry.h"

#include <array>
#include <utility>
#include <vector>

namespace developability
{
namespace pattern
{

/// The layout's triangles bucketed in a uniform grid of square cells (each triangle in every cell
/// its bounding box touches), so that finding the triangles at a point costs a few tests.
class TriangleGrid
{
public:
  /// Buckets @p triangles (point ids into @p uv).
  TriangleGrid(
    const std::vector<Point>& uv, const std::vector<std::array<long long, 3>>& triangles);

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
  /// The cell (column, row) of @p p, clamped to the grid.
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

} // namespace pattern
} // namespace developability
