#include "pattern/LabelPlacement.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>

namespace developability
{
namespace pattern
{

namespace
{

constexpr double pi = 3.14159265358979323846;

Point normalOf(const LabelBox& box)
{
  return { -box.axis[1], box.axis[0] };
}

/// Half the extent of @p box along the unit vector @p n.
double radiusAlong(const LabelBox& box, const Point& n)
{
  return box.halfWidth * std::abs(dot(box.axis, n)) +
    box.halfHeight * std::abs(dot(normalOf(box), n));
}

/// A point of a seam run at a share of its length, with the edge it lies on.
struct RunPoint
{
  int edge = -1;
  Point at = { 0.0, 0.0 };
  Point inward = { 0.0, 0.0 }; ///< unit normal of the edge towards its triangle
  double pageAngle = 0.0;      ///< the edge's direction on the page (y down), kept upright
};

/// The point at @p share (0 … 1) of the layout length of @p run; edge −1 for a run of no length.
RunPoint pointAlongRun(const std::vector<Point>& uv, const std::vector<BoundaryEdge>& edges,
  const std::vector<int>& run, double share)
{
  double total = 0.0;
  for (const int e : run)
  {
    total += distance(uv[edges[e].tail], uv[edges[e].head]);
  }
  RunPoint point;
  if (!(total > 0.0))
  {
    return point;
  }
  double before = 0.0;
  size_t k = 0;
  double length = 0.0;
  for (; k < run.size(); ++k)
  {
    length = distance(uv[edges[run[k]].tail], uv[edges[run[k]].head]);
    if (before + length >= share * total || k + 1 == run.size())
    {
      break;
    }
    before += length;
  }
  if (!(length > 0.0))
  {
    return point;
  }
  const BoundaryEdge& edge = edges[run[k]];
  const Point& a = uv[edge.tail];
  const Point& b = uv[edge.head];
  const Point& c = uv[edge.opposite];
  point.edge = run[k];
  point.at = lerp(a, b, std::clamp((share * total - before) / length, 0.0, 1.0));
  point.inward = { -(b[1] - a[1]) / length, (b[0] - a[0]) / length };
  if (dot(point.inward, { c[0] - point.at[0], c[1] - point.at[1] }) < 0.0)
  {
    point.inward = { -point.inward[0], -point.inward[1] };
  }
  double angle = -std::atan2(b[1] - a[1], b[0] - a[0]) * 180.0 / pi;
  if (angle > 90.0)
  {
    angle -= 180.0;
  }
  else if (angle < -90.0)
  {
    angle += 180.0;
  }
  point.pageAngle = angle;
  return point;
}

} // namespace

LabelBox textBox(const Point& at, double size, double pageAngle, int characters, bool bold)
{
  const double theta = -pageAngle * pi / 180.0;
  LabelBox box;
  box.centre = at;
  box.axis = { std::cos(theta), std::sin(theta) };
  box.halfWidth = 0.5 * characters * (bold ? 0.72 : 0.64) * size;
  box.halfHeight = 0.45 * size;
  return box;
}

bool boxesOverlap(const LabelBox& a, const LabelBox& b)
{
  const Point d = { b.centre[0] - a.centre[0], b.centre[1] - a.centre[1] };
  for (const Point& n : { a.axis, normalOf(a), b.axis, normalOf(b) })
  {
    if (std::abs(dot(d, n)) > radiusAlong(a, n) + radiusAlong(b, n))
    {
      return false;
    }
  }
  return true;
}

bool boxMeetsSegment(const LabelBox& box, const Point& a, const Point& b)
{
  const Point da = { a[0] - box.centre[0], a[1] - box.centre[1] };
  const Point db = { b[0] - box.centre[0], b[1] - box.centre[1] };
  const std::pair<Point, double> sides[2] = { { box.axis, box.halfWidth },
    { normalOf(box), box.halfHeight } };
  for (const auto& [n, half] : sides)
  {
    const double pa = dot(da, n), pb = dot(db, n);
    if (std::min(pa, pb) > half || std::max(pa, pb) < -half)
    {
      return false;
    }
  }
  const double length = distance(a, b);
  if (length > 0.0)
  {
    const Point n = { -(b[1] - a[1]) / length, (b[0] - a[0]) / length };
    if (std::abs(dot(da, n)) > radiusAlong(box, n))
    {
      return false;
    }
  }
  return true;
}

int countOverlaps(const std::vector<LabelBox>& boxes)
{
  int overlaps = 0;
  for (size_t i = 0; i < boxes.size(); ++i)
  {
    for (size_t j = i + 1; j < boxes.size(); ++j)
    {
      overlaps += boxesOverlap(boxes[i], boxes[j]) ? 1 : 0;
    }
  }
  return overlaps;
}

LabelPlacer::LabelPlacer(const std::vector<Point>& uv, const CuttingPatternInput& input,
  const std::vector<BoundaryEdge>& edges, const TriangleGrid& grid)
  : uv_(uv)
  , input_(input)
  , edges_(edges)
  , grid_(grid)
{
  for (const BoundaryEdge& e : edges)
  {
    bounds_.add(uv[e.tail]);
    bounds_.add(uv[e.head]);
  }
  if (edges.empty())
  {
    return;
  }
  const double side = std::max(bounds_.extent(), 1e-300);
  const int cells =
    std::clamp(static_cast<int>(std::sqrt(static_cast<double>(edges.size()))), 1, 1024);
  cell_ = std::max(side / cells, 1e-300);
  columns_ = std::clamp(static_cast<int>((bounds_.hi[0] - bounds_.lo[0]) / cell_) + 1, 1, 1025);
  rows_ = std::clamp(static_cast<int>((bounds_.hi[1] - bounds_.lo[1]) / cell_) + 1, 1, 1025);
  edgesInCell_.resize(static_cast<size_t>(columns_) * rows_);
  for (size_t e = 0; e < edges.size(); ++e)
  {
    Box box;
    box.add(uv[edges[e].tail]);
    box.add(uv[edges[e].head]);
    const int i0 =
      std::clamp(static_cast<int>((box.lo[0] - bounds_.lo[0]) / cell_), 0, columns_ - 1);
    const int i1 =
      std::clamp(static_cast<int>((box.hi[0] - bounds_.lo[0]) / cell_), 0, columns_ - 1);
    const int j0 = std::clamp(static_cast<int>((box.lo[1] - bounds_.lo[1]) / cell_), 0, rows_ - 1);
    const int j1 = std::clamp(static_cast<int>((box.hi[1] - bounds_.lo[1]) / cell_), 0, rows_ - 1);
    for (int j = j0; j <= j1; ++j)
    {
      for (int i = i0; i <= i1; ++i)
      {
        edgesInCell_[static_cast<size_t>(j) * columns_ + i].push_back(static_cast<int>(e));
      }
    }
  }
}

int LabelPlacer::pieceAt(const Point& p) const
{
  int piece = -1;
  grid_.anyNear(p,
    [&](int t)
    {
      const auto& triangle = input_.triangles[t];
      if (insideTriangle(p, uv_[triangle[0]], uv_[triangle[1]], uv_[triangle[2]]))
      {
        piece = input_.patchId[t];
        return true;
      }
      return false;
    });
  return piece;
}

bool LabelPlacer::fits(const LabelBox& box, int piece) const
{
  const Point u = box.axis;
  const Point v = normalOf(box);
  // The centre and the corners inside the piece …
  for (const auto& [s, t] : { std::pair<double, double>{ 0.0, 0.0 }, { 1.0, 1.0 }, { 1.0, -1.0 },
         { -1.0, 1.0 }, { -1.0, -1.0 } })
  {
    const Point p = { box.centre[0] + s * box.halfWidth * u[0] + t * box.halfHeight * v[0],
      box.centre[1] + s * box.halfWidth * u[1] + t * box.halfHeight * v[1] };
    if (pieceAt(p) != piece)
    {
      return false;
    }
  }
  // … no outline edge through the box (slits, holes) …
  if (!edgesInCell_.empty())
  {
    const double ex = radiusAlong(box, { 1.0, 0.0 });
    const double ey = radiusAlong(box, { 0.0, 1.0 });
    const int i0 =
      std::clamp(static_cast<int>((box.centre[0] - ex - bounds_.lo[0]) / cell_), 0, columns_ - 1);
    const int i1 =
      std::clamp(static_cast<int>((box.centre[0] + ex - bounds_.lo[0]) / cell_), 0, columns_ - 1);
    const int j0 =
      std::clamp(static_cast<int>((box.centre[1] - ey - bounds_.lo[1]) / cell_), 0, rows_ - 1);
    const int j1 =
      std::clamp(static_cast<int>((box.centre[1] + ey - bounds_.lo[1]) / cell_), 0, rows_ - 1);
    for (int j = j0; j <= j1; ++j)
    {
      for (int i = i0; i <= i1; ++i)
      {
        for (const int e : edgesInCell_[static_cast<size_t>(j) * columns_ + i])
        {
          if (boxMeetsSegment(box, uv_[edges_[e].tail], uv_[edges_[e].head]))
          {
            return false;
          }
        }
      }
    }
  }
  // … and no other label on it.
  return std::none_of(placed_.begin(), placed_.end(),
    [&](const LabelBox& other) { return boxesOverlap(box, other); });
}

namespace
{

/// True when @p box lies inside @p page.
bool withinPage(const LabelBox& box, const Box& page)
{
  const double ex = radiusAlong(box, { 1.0, 0.0 });
  const double ey = radiusAlong(box, { 0.0, 1.0 });
  return box.centre[0] - ex >= page.lo[0] && box.centre[0] + ex <= page.hi[0] &&
    box.centre[1] - ey >= page.lo[1] && box.centre[1] + ey <= page.hi[1];
}

} // namespace

void LabelPlacer::placePieceLabels(std::vector<Point>& labelPoint, std::vector<double>& labelSize,
  std::vector<char>& outside, const std::vector<double>& area, double readableSize, const Box& page,
  CuttingPatternSummary& summary)
{
  outside.assign(area.size(), 0);
  const int pieces = static_cast<int>(area.size());
  std::vector<std::vector<int>> trianglesOf(static_cast<size_t>(pieces));
  for (size_t t = 0; t < input_.triangles.size(); ++t)
  {
    trianglesOf[input_.patchId[t]].push_back(static_cast<int>(t));
  }
  std::vector<int> order;
  for (int piece = 0; piece < pieces; ++piece)
  {
    if (area[piece] > 0.0)
    {
      order.push_back(piece);
    }
  }
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return area[a] > area[b]; });
  constexpr size_t maximumCandidates = 400;
  for (const int piece : order)
  {
    // The label point, then the triangle centres nearest to it.
    std::vector<std::pair<double, Point>> centres;
    for (const int t : trianglesOf[piece])
    {
      const auto& triangle = input_.triangles[t];
      const Point c = { (uv_[triangle[0]][0] + uv_[triangle[1]][0] + uv_[triangle[2]][0]) / 3.0,
        (uv_[triangle[0]][1] + uv_[triangle[1]][1] + uv_[triangle[2]][1]) / 3.0 };
      centres.push_back({ distance(c, labelPoint[piece]), c });
    }
    const size_t kept = std::min(centres.size(), maximumCandidates);
    std::partial_sort(centres.begin(), centres.begin() + kept, centres.end(),
      [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<Point> candidates = { labelPoint[piece] };
    for (size_t k = 0; k < kept; ++k)
    {
      candidates.push_back(centres[k].second);
    }
    const int characters = 1 + static_cast<int>(std::to_string(piece).size());
    bool placed = false;
    for (const double factor : { 1.0, 0.7, 0.5, 0.35 })
    {
      if (factor * labelSize[piece] < 0.5 * readableSize)
      {
        break; // smaller would not be read: beside the piece instead
      }
      for (const Point& at : candidates)
      {
        const LabelBox box = textBox(at, factor * labelSize[piece], 0.0, characters, true);
        if (fits(box, piece))
        {
          labelPoint[piece] = at;
          labelSize[piece] *= factor;
          placed_.push_back(box);
          placed = true;
          break;
        }
      }
      if (placed)
      {
        break;
      }
    }
    if (!placed)
    {
      // Too small for its label: beside it, at a readable size, off every piece and tab.
      Box box;
      for (const int t : trianglesOf[piece])
      {
        for (const long long id : input_.triangles[t])
        {
          box.add(uv_[id]);
        }
      }
      const double size = std::max(labelSize[piece], readableSize);
      const LabelBox shape = textBox({ 0.0, 0.0 }, size, 0.0, characters, true);
      const Point centre = { 0.5 * (box.lo[0] + box.hi[0]), 0.5 * (box.lo[1] + box.hi[1]) };
      for (const double gap : { 0.4 * size, 1.2 * size, 2.5 * size })
      {
        const double right = box.hi[0] + gap + shape.halfWidth;
        const double left = box.lo[0] - gap - shape.halfWidth;
        const double above = box.hi[1] + gap + shape.halfHeight;
        const double below = box.lo[1] - gap - shape.halfHeight;
        for (const Point& at : { Point{ right, centre[1] }, Point{ left, centre[1] },
               Point{ centre[0], above }, Point{ centre[0], below }, Point{ right, above },
               Point{ left, above }, Point{ right, below }, Point{ left, below } })
        {
          const LabelBox candidate = textBox(at, size, 0.0, characters, true);
          if (withinPage(candidate, page) && fits(candidate, -1) && !coversObstacle(candidate))
          {
            labelPoint[piece] = at;
            labelSize[piece] = size;
            outside[piece] = 1;
            placed_.push_back(candidate);
            placed = true;
            ++summary.pieceLabelsOutside;
            break;
          }
        }
        if (placed)
        {
          break;
        }
      }
    }
    if (!placed)
    {
      labelSize[piece] *= 0.35;
      placed_.push_back(textBox(labelPoint[piece], labelSize[piece], 0.0, characters, true));
      ++summary.pieceLabelsSqueezed;
    }
  }
}

void LabelPlacer::setObstacles(std::vector<std::vector<Point>> polygons)
{
  obstacles_ = std::move(polygons);
}

bool LabelPlacer::coversObstacle(const LabelBox& box) const
{
  for (const std::vector<Point>& polygon : obstacles_)
  {
    for (size_t k = 0; k < polygon.size(); ++k)
    {
      if (boxMeetsSegment(box, polygon[k], polygon[(k + 1) % polygon.size()]))
      {
        return true;
      }
    }
    if (!polygon.empty() && insidePolygon(box.centre, polygon))
    {
      return true;
    }
  }
  return false;
}

std::vector<SeamLabel> LabelPlacer::placeSeamLabels(const std::vector<std::vector<int>>& runs,
  const std::vector<int>& labelOfRun, const std::vector<double>& sizeOfPiece, const Box& page,
  CuttingPatternSummary& summary)
{
  std::map<int, std::vector<int>> runsOfLabel;
  for (size_t r = 0; r < runs.size(); ++r)
  {
    runsOfLabel[labelOfRun[r]].push_back(static_cast<int>(r));
  }
  std::vector<SeamLabel> labels;
  int drawn = 0;
  for (const auto& entry : runsOfLabel)
  {
    const int label = entry.first; // a plain variable: the placing lambda captures it
    const std::vector<int>& sides = entry.second;
    const int characters = 1 + static_cast<int>(std::to_string(label).size());
    const size_t labelsBefore = labels.size();
    const size_t placedBefore = placed_.size();
    bool allPlaced = true;
    for (const int r : sides)
    {
      if (pointAlongRun(uv_, edges_, runs[r], 0.5).edge < 0)
      {
        continue; // a run of no length gets no label
      }
      // Inside the piece first; else just outside it, off every piece, tab and label.
      const auto tryPlaces = [&](std::initializer_list<double> factors,
                               std::initializer_list<double> offsets, bool besideIt)
      {
        for (const double factor : factors)
        {
          for (const double share : { 0.5, 0.4, 0.6, 0.3, 0.7, 0.2, 0.8, 0.1, 0.9 })
          {
            const RunPoint point = pointAlongRun(uv_, edges_, runs[r], share);
            if (point.edge < 0)
            {
              continue;
            }
            const int piece = edges_[point.edge].piece;
            const double size = factor * sizeOfPiece[piece];
            for (const double offset : offsets)
            {
              const Point at = { point.at[0] + offset * size * point.inward[0],
                point.at[1] + offset * size * point.inward[1] };
              const LabelBox box = textBox(at, size, point.pageAngle, characters, false);
              if (besideIt ? withinPage(box, page) && fits(box, -1) && !coversObstacle(box)
                           : fits(box, piece))
              {
                labels.push_back({ label, at, size, point.pageAngle, besideIt });
                placed_.push_back(box);
                return true;
              }
            }
          }
        }
        return false;
      };
      const bool placed = tryPlaces({ 1.0, 0.75, 0.55, 0.4 }, { 0.7, 1.1, 1.6 }, false) ||
        tryPlaces({ 0.75, 0.55 }, { -0.7, -1.1 }, true);
      if (!placed)
      {
        allPlaced = false;
        break;
      }
    }
    if (!allPlaced)
    {
      labels.resize(labelsBefore);
      placed_.resize(placedBefore);
      ++summary.seamLabelPairsLeftOut;
    }
    else if (labels.size() > labelsBefore)
    {
      ++drawn;
      for (size_t k = labelsBefore; k < labels.size(); ++k)
      {
        summary.seamLabelsOutside += labels[k].outside ? 1 : 0;
      }
    }
  }
  summary.seamLabelPairs = drawn;
  summary.labelOverlaps = countOverlaps(placed_);
  return labels;
}

} // namespace pattern
} // namespace developability
