#include "flatten/LayoutChecks.h"

#include <algorithm>
#include <cmath>

namespace developability
{
namespace flatten
{

double orientation(
  const Eigen::RowVector2d& a, const Eigen::RowVector2d& b, const Eigen::RowVector2d& c)
{
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

namespace
{

/// Whether segments ab and cd cross properly: each separates the other's ends by more than a
/// rounding-level margin. Segments that only touch or lie on each other (the two sides of a slit
/// whose layout closed up, a crack) do not count: the pattern can still be cut out.
bool segmentsCross(const Eigen::RowVector2d& a, const Eigen::RowVector2d& b,
  const Eigen::RowVector2d& c, const Eigen::RowVector2d& d)
{
  if (std::max(a.x(), b.x()) < std::min(c.x(), d.x()) ||
    std::max(c.x(), d.x()) < std::min(a.x(), b.x()) ||
    std::max(a.y(), b.y()) < std::min(c.y(), d.y()) ||
    std::max(c.y(), d.y()) < std::min(a.y(), b.y()))
  {
    return false;
  }
  const double tolerance = 1e-9 * (b - a).norm() * (d - c).norm();
  const double d1 = orientation(a, b, c), d2 = orientation(a, b, d);
  const double d3 = orientation(c, d, a), d4 = orientation(c, d, b);
  return ((d1 > tolerance && d2 < -tolerance) || (d1 < -tolerance && d2 > tolerance)) &&
    ((d3 > tolerance && d4 < -tolerance) || (d3 < -tolerance && d4 > tolerance));
}

} // namespace

std::vector<std::pair<Index, Index>> boundaryCrossings(
  const std::vector<Index>& loop, const Eigen::MatrixX2d& layout)
{
  const Index n = static_cast<Index>(loop.size());
  if (n < 4)
  {
    return {};
  }
  Eigen::RowVector2d lower = layout.row(loop[0]), upper = lower;
  double totalLength = 0.0;
  for (Index m = 0; m < n; ++m)
  {
    lower = lower.cwiseMin(layout.row(loop[m]));
    upper = upper.cwiseMax(layout.row(loop[m]));
    totalLength += (layout.row(loop[(m + 1) % n]) - layout.row(loop[m])).norm();
  }
  const double cell = std::max(totalLength / n, 1e-300);
  const Index columns = std::max<Index>(
    1, std::min<Index>(4 * n, static_cast<Index>((upper.x() - lower.x()) / cell) + 1));
  const Index rows = std::max<Index>(
    1, std::min<Index>(4 * n, static_cast<Index>((upper.y() - lower.y()) / cell) + 1));
  const double cellX = std::max((upper.x() - lower.x()) / columns, 1e-300);
  const double cellY = std::max((upper.y() - lower.y()) / rows, 1e-300);
  const auto column = [&](double x)
  { return std::clamp<Index>(static_cast<Index>((x - lower.x()) / cellX), 0, columns - 1); };
  const auto row = [&](double y)
  { return std::clamp<Index>(static_cast<Index>((y - lower.y()) / cellY), 0, rows - 1); };
  std::vector<std::vector<Index>> buckets(static_cast<size_t>(columns * rows));
  for (Index m = 0; m < n; ++m)
  {
    const Eigen::RowVector2d a = layout.row(loop[m]), b = layout.row(loop[(m + 1) % n]);
    for (Index i = column(std::min(a.x(), b.x())); i <= column(std::max(a.x(), b.x())); ++i)
    {
      for (Index j = row(std::min(a.y(), b.y())); j <= row(std::max(a.y(), b.y())); ++j)
      {
        buckets[j * columns + i].push_back(m);
      }
    }
  }
  std::vector<std::pair<Index, Index>> crossings;
  for (const std::vector<Index>& bucket : buckets)
  {
    for (size_t p = 0; p < bucket.size(); ++p)
    {
      for (size_t q = p + 1; q < bucket.size(); ++q)
      {
        const Index s = std::min(bucket[p], bucket[q]), t = std::max(bucket[p], bucket[q]);
        if (t == s + 1 || (s == 0 && t == n - 1))
        {
          continue; // consecutive segments share a vertex
        }
        if (segmentsCross(layout.row(loop[s]), layout.row(loop[(s + 1) % n]), layout.row(loop[t]),
              layout.row(loop[(t + 1) % n])))
        {
          crossings.emplace_back(s, t);
        }
      }
    }
  }
  std::sort(crossings.begin(), crossings.end());
  crossings.erase(std::unique(crossings.begin(), crossings.end()), crossings.end());
  return crossings;
}

Index countFlippedTriangles(const TriangleMesh& mesh, const Eigen::MatrixX2d& positions)
{
  Index flipped = 0;
  for (Index f = 0; f < mesh.numberOfFaces(); ++f)
  {
    if (!(orientation(positions.row(mesh.faces(f, 0)), positions.row(mesh.faces(f, 1)),
            positions.row(mesh.faces(f, 2))) > 0.0))
    {
      ++flipped;
    }
  }
  return flipped;
}

} // namespace flatten
} // namespace developability
