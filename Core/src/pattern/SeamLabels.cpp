#include "pattern/SeamLabels.h"

#include <algorithm>
#include <cmath>

namespace developability
{
namespace pattern
{

std::vector<int> labelSeamRuns(const std::vector<BoundaryEdge>& edges,
  const std::vector<std::vector<int>>& runs, CuttingPatternSummary& summary)
{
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
  return labelOfRun;
}

std::vector<SeamLabel> placeSeamLabels(const std::vector<Point>& uv,
  const std::vector<BoundaryEdge>& edges, const std::vector<std::vector<int>>& runs,
  const std::vector<int>& labelOfRun, const std::vector<double>& area, double diagonal)
{
  std::vector<SeamLabel> labels;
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
    labels.push_back({ labelOfRun[r], at, size, angle });
  }
  return labels;
}

} // namespace pattern
} // namespace developability
