#include "CuttingPattern.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <locale>
#include <map>
#include <sstream>
#include <stdexcept>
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

void checkInput(const CuttingPatternInput& input, const CuttingPatternOptions& options)
{
  if (!isCuttingPatternUnit(options.units))
  {
    throw std::invalid_argument(
      "unknown cutting-pattern unit '" + options.units + "' (available: mm, cm, m, in, px)");
  }
  if (input.patchId.size() != input.triangles.size())
  {
    throw std::invalid_argument("the cutting pattern needs one PatchId per triangle");
  }
  if (!input.originalPointIds.empty() && input.originalPointIds.size() != input.layout.size())
  {
    throw std::invalid_argument("the cutting pattern needs one original point id per point");
  }
  const long long nPoints = static_cast<long long>(input.layout.size());
  for (const auto& triangle : input.triangles)
  {
    for (const long long id : triangle)
    {
      if (id < 0 || id >= nPoints)
      {
        throw std::invalid_argument("a triangle of the cutting pattern uses point " +
          std::to_string(id) + " of " + std::to_string(nPoints));
      }
    }
  }
  for (const int piece : input.patchId)
  {
    if (piece < 0)
    {
      throw std::invalid_argument("negative PatchId in the cutting pattern");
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

  const auto [unit, scale] = svgUnit(options.units);
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\""
      << number(width * scale) << unit << "\" height=\"" << number(height * scale) << unit
      << "\" viewBox=\"" << number(lo[0] - margin) << " " << number(-hi[1] - margin) << " "
      << number(width) << " " << number(height) << "\">\n";
  out << "  <title>Developability cutting pattern</title>\n";
  out << "  <desc>" << nPieces << " pieces at true scale, 1 input unit = 1 " << options.units
      << ". Cut along the outlines; glue the sides with equal labels (a1 to a1, ...).</desc>\n";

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

  // Seam labels: a run and its partner run share a label, placed halfway along each side,
  // inside its piece, along the edge (kept upright).
  std::vector<int> labelOfRun(runs.size(), -1);
  out << "  <g id=\"seam-labels\" font-family=\"sans-serif\" text-anchor=\"middle\" "
         "dominant-baseline=\"central\" fill=\"#1f4e9c\">\n";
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
