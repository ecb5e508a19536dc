#include "pattern/ScoreLines.h"

#include "developability/mesh/TriangleMesh.h"
#include "developability/rulings/Rulings.h"

#include <Eigen/Geometry>

#include <cmath>
#include <utility>

namespace developability
{
namespace pattern
{

namespace
{

/// The layout position of the surface point @p x in triangle @p face: its barycentric
/// coordinates in the 3D triangle (in its plane) applied to the triangle's layout corners.
Point mapIntoLayout(const CuttingPatternInput& input, long long face, const Eigen::Vector3d& x)
{
  const auto& corners = input.triangles[static_cast<size_t>(face)];
  const Eigen::Vector3d a =
    Eigen::Map<const Eigen::Vector3d>(input.surfacePoints[corners[0]].data());
  const Eigen::Vector3d b =
    Eigen::Map<const Eigen::Vector3d>(input.surfacePoints[corners[1]].data());
  const Eigen::Vector3d c =
    Eigen::Map<const Eigen::Vector3d>(input.surfacePoints[corners[2]].data());
  const Eigen::Vector3d normal = (b - a).cross(c - a);
  const double area = normal.squaredNorm();
  const double wa = (b - x).cross(c - x).dot(normal) / area;
  const double wb = (c - x).cross(a - x).dot(normal) / area;
  const double wc = 1.0 - wa - wb;
  const Point& ua = input.layout[corners[0]];
  const Point& ub = input.layout[corners[1]];
  const Point& uc = input.layout[corners[2]];
  return { wa * ua[0] + wb * ub[0] + wc * uc[0], wa * ua[1] + wb * ub[1] + wc * uc[1] };
}

/// Distance from @p p to the line through a and b (to a where they coincide).
double distanceToLine(const Point& p, const Point& a, const Point& b)
{
  const Point ab = { b[0] - a[0], b[1] - a[1] };
  const double length = std::hypot(ab[0], ab[1]);
  return length > 0.0 ? std::abs(ab[0] * (p[1] - a[1]) - ab[1] * (p[0] - a[0])) / length
                      : distance(p, a);
}

/// Douglas–Peucker: marks in @p keep the points of points[first … last] that the simplified
/// polyline needs so that every point is within @p tolerance of it.
void simplify(const std::vector<Point>& points, size_t first, size_t last, double tolerance,
  std::vector<char>& keep)
{
  double farthest = -1.0;
  size_t at = first;
  for (size_t k = first + 1; k < last; ++k)
  {
    const double d = distanceToLine(points[k], points[first], points[last]);
    if (d > farthest)
    {
      farthest = d;
      at = k;
    }
  }
  if (farthest > tolerance)
  {
    keep[at] = 1;
    simplify(points, first, at, tolerance, keep);
    simplify(points, at, last, tolerance, keep);
  }
}

} // namespace

std::vector<ScoreLine> scoreLines(
  const CuttingPatternInput& input, const CuttingPatternOptions& options, double tolerance)
{
  const Index nPoints = static_cast<Index>(input.layout.size());
  TriangleMesh surface;
  surface.vertices.resize(nPoints, 3);
  Eigen::MatrixX3d rulingDirection(nPoints, 3);
  Eigen::VectorXd energy = Eigen::VectorXd::Zero(nPoints);
  for (Index p = 0; p < nPoints; ++p)
  {
    for (int c = 0; c < 3; ++c)
    {
      surface.vertices(p, c) = input.surfacePoints[p][c];
      rulingDirection(p, c) = input.rulingDirection[p][c];
    }
    if (!input.energy.empty())
    {
      energy[p] = input.energy[p];
    }
  }
  surface.faces.resize(static_cast<Index>(input.triangles.size()), 3);
  std::vector<Index> patchId(input.triangles.size());
  for (size_t t = 0; t < input.triangles.size(); ++t)
  {
    for (int c = 0; c < 3; ++c)
    {
      surface.faces(static_cast<Index>(t), c) = static_cast<Index>(input.triangles[t][c]);
    }
    patchId[t] = input.patchId[t];
  }
  const RulingsResult rulings =
    traceRulings(surface, rulingDirection, energy, &patchId, options.rulings);

  std::vector<ScoreLine> lines;
  lines.reserve(rulings.lines.size());
  for (const RulingLine& ruling : rulings.lines)
  {
    std::vector<Point> mapped(ruling.points.size());
    for (size_t k = 0; k < ruling.points.size(); ++k)
    {
      // Point k ends segment k − 1 and starts segment k: either triangle maps it to the same
      // place, as both are in its piece, whose layout is continuous.
      const Index face = ruling.faces[k < ruling.faces.size() ? k : k - 1];
      mapped[k] = mapIntoLayout(input, face, ruling.points[k]);
    }
    std::vector<char> keep(mapped.size(), 0);
    keep.front() = keep.back() = 1;
    simplify(mapped, 0, mapped.size() - 1, tolerance, keep);
    ScoreLine line;
    line.piece = static_cast<int>(ruling.piece);
    for (size_t k = 0; k < mapped.size(); ++k)
    {
      if (keep[k])
      {
        line.points.push_back(mapped[k]);
      }
    }
    lines.push_back(std::move(line));
  }
  return lines;
}

} // namespace pattern
} // namespace developability
