#include "pattern/TriangleGrid.h"

#include <algorithm>
#include <cmath>

namespace developability
{
namespace pattern
{

TriangleGrid::TriangleGrid(
  const std::vector<Point>& uv, const std::vector<std::array<long long, 3>>& triangles)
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

} // namespace pattern
} // namespace developability
