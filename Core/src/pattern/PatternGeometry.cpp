#include "pattern/PatternGeometry.h"
#include "pattern/LabelPlacement.h"
#include "pattern/SeamRuns.h"
#include "pattern/TriangleGrid.h"

#include "developability/Errors.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <locale>
#include <optional>
#include <sstream>
#include <string>

namespace developability
{
namespace pattern
{

namespace
{

/// Throws InvalidInputError for input or options writeCuttingPatternSvg() rejects.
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
  if (!std::isfinite(options.scale) || options.scale < 0.0)
  {
    throw InvalidInputError("the cutting pattern's scale must be a finite number >= 0");
  }
  if (!std::isfinite(options.targetSize) || options.targetSize < 0.0)
  {
    throw InvalidInputError("the cutting pattern's target size must be a finite number >= 0");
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
    if (!input.energy.empty() && input.energy.size() != input.layout.size())
    {
      throw InvalidInputError("score lines need no energy or one per point");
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

/// The extent @p lo – @p hi of the points used by triangles; (0, 0) – (1, 1) without triangles.
void usedExtent(const CuttingPatternInput& input, Point& lo, Point& hi)
{
  const std::vector<Point>& uv = input.layout;
  lo = { std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity() };
  hi = { -lo[0], -lo[1] };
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
}

/// Per piece of @p pattern (whose boundary loops are known): its area, bounding box (returned)
/// and boundary loops, and the point of its label.
std::vector<Box> measurePieces(const CuttingPatternInput& input, CuttingPattern& pattern)
{
  const std::vector<Point>& uv = input.layout;
  const std::vector<BoundaryEdge>& edges = pattern.edges;
  const std::vector<std::vector<int>>& loops = pattern.loops;
  // Per piece: area, area centroid, and its loops.
  int nPieces = 0;
  for (const int piece : input.patchId)
  {
    nPieces = std::max(nPieces, piece + 1);
  }
  pattern.pieces = nPieces;
  std::vector<double>& area = pattern.area;
  area.assign(nPieces, 0.0);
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
  std::vector<std::vector<int>>& loopsOfPiece = pattern.loopsOfPiece;
  loopsOfPiece.resize(nPieces);
  for (size_t l = 0; l < loops.size(); ++l)
  {
    loopsOfPiece[edges[loops[l].front()].piece].push_back(static_cast<int>(l));
  }
  // The label point: the area centroid, or the centroid of the piece's triangle nearest to it
  // when it falls outside the piece (a bent strip).
  std::vector<Point>& labelPoint = pattern.labelPoint;
  labelPoint.resize(nPieces);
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
  return pieceBox;
}

/// @p value with at most 4 significant digits, without trailing zeros.
std::string shortNumber(double value)
{
  std::ostringstream text;
  text.imbue(std::locale::classic());
  text << std::setprecision(4) << value;
  return text.str();
}

/// The legend under the pieces of @p pattern (whose scale is known): a scale bar about a quarter
/// of the pieces' width long, of a round length (1, 2 or 5 × 10^k units), and three lines saying
/// what is drawn; the drawing's extent grows down to hold it.
void addLegend(CuttingPattern& pattern, const CuttingPatternOptions& options)
{
  Legend& legend = pattern.legend;
  const double width = pattern.hi[0] - pattern.lo[0];
  const double wanted = std::max(0.25 * width * pattern.scale, 1e-300); // in units
  const double decade = std::pow(10.0, std::floor(std::log10(wanted)));
  double bar = decade;
  for (const double multiple : { 5.0, 2.0, 1.0 })
  {
    if (multiple * decade <= wanted)
    {
      bar = multiple * decade;
      break;
    }
  }
  legend.textSize = 0.012 * pattern.diagonal;
  legend.lineSpacing = 1.5 * legend.textSize;
  legend.tick = 0.6 * legend.textSize;
  const double top = pattern.drawingLo[1] - legend.textSize;
  legend.barFrom = { pattern.lo[0], top - legend.tick };
  legend.barTo = { pattern.lo[0] + bar / pattern.scale, top - legend.tick };
  legend.barText = shortNumber(bar) + " " + options.units;
  legend.barTextAt = { legend.barTo[0] + legend.textSize, legend.barTo[1] };
  std::ostringstream first;
  first << pattern.pieces << (pattern.pieces == 1 ? " piece" : " pieces")
        << ", 1 input unit = " << shortNumber(pattern.scale) << " " << options.units << " (pieces "
        << shortNumber(pattern.summary.width) << " x " << shortNumber(pattern.summary.height) << " "
        << options.units << ")";
  legend.lines.push_back(first.str());
  legend.lines.push_back("Cut along the black outlines; glue each side labelled a<n> to the other "
                         "side with the same label.");
  std::string drawn;
  if (!pattern.tabs.empty())
  {
    drawn += "Grey: glue tabs, fold them along the outline. ";
  }
  if (!pattern.lines.empty())
  {
    drawn += "Dashed green: score lines, bend (do not fold) along them.";
  }
  if (pattern.summary.pieceLabelsOutside > 0)
  {
    drawn += std::string(drawn.empty() ? "" : " ") +
      "A label beside a piece: the piece is too small for it.";
  }
  if (!drawn.empty())
  {
    legend.lines.push_back(drawn);
  }
  legend.firstLine = { pattern.lo[0], legend.barFrom[1] - 2.0 * legend.tick - legend.textSize };
  const double bottom = legend.firstLine[1] -
    static_cast<double>(legend.lines.size() - 1) * legend.lineSpacing - legend.textSize;
  pattern.drawingLo[1] = bottom;
  size_t longest = legend.barText.size() + 4;
  for (const std::string& line : legend.lines)
  {
    longest = std::max(longest, line.size());
  }
  pattern.drawingHi[0] = std::max(pattern.drawingHi[0],
    pattern.lo[0] + 0.62 * legend.textSize * static_cast<double>(longest) + legend.textSize);
  pattern.hasLegend = true;
}

} // namespace

CuttingPattern computeCuttingPattern(
  const CuttingPatternInput& input, const CuttingPatternOptions& options)
{
  checkInput(input, options);
  const std::vector<Point>& uv = input.layout;
  CuttingPattern pattern;
  usedExtent(input, pattern.lo, pattern.hi);
  const Point& lo = pattern.lo;
  const Point& hi = pattern.hi;
  pattern.diagonal = std::max(std::hypot(hi[0] - lo[0], hi[1] - lo[1]), 1e-12);

  pattern.edges = boundaryEdges(input, pattern.loops);
  pattern.runs = seamRuns(input, pattern.edges, pattern.loops);
  const std::vector<Box> pieceBox = measurePieces(input, pattern);
  pattern.labelOfRun = labelSeamRuns(pattern.edges, pattern.runs, pattern.summary);

  // Where tabs and labels look for the triangles at a point.
  std::optional<TriangleGrid> grid;
  if (options.glueTabs || options.labels)
  {
    grid.emplace(uv, input.triangles);
  }

  // Glue tabs, run by run: at full width, else at half width, else none.
  if (options.glueTabs && !pattern.runs.empty())
  {
    pattern.tabs = placeGlueTabs(uv, input.triangles, pattern.edges, pattern.runs,
      pattern.labelOfRun, pieceBox, options, *grid, pattern.diagonal, pattern.summary);
  }

  if (options.scoreLines)
  {
    pattern.lines = scoreLines(input, options, 2e-4 * pattern.diagonal);
    pattern.summary.scoreLines = static_cast<int>(pattern.lines.size());
  }

  for (int piece = 0; piece < pattern.pieces; ++piece)
  {
    pattern.labelSize.push_back(
      std::min(0.04 * pattern.diagonal, 0.3 * std::sqrt(pattern.area[piece])));
  }
  // The labels, piece labels first: each inside its piece, off the outline, off the others.
  if (options.labels)
  {
    LabelPlacer placer(uv, input, pattern.edges, *grid);
    std::vector<std::vector<Point>> tabs;
    for (const GlueTab& tab : pattern.tabs)
    {
      tabs.push_back(tab.polygon());
    }
    placer.setObstacles(std::move(tabs));
    Box page;
    page.add({ lo[0] - 0.02 * pattern.diagonal, lo[1] - 0.02 * pattern.diagonal });
    page.add({ hi[0] + 0.02 * pattern.diagonal, hi[1] + 0.02 * pattern.diagonal });
    placer.placePieceLabels(pattern.labelPoint, pattern.labelSize, pattern.labelOutside,
      pattern.area, 0.012 * pattern.diagonal, page, pattern.summary);
    std::vector<double> seamLabelSize;
    for (int piece = 0; piece < pattern.pieces; ++piece)
    {
      seamLabelSize.push_back(
        std::min(0.012 * pattern.diagonal, 0.25 * std::sqrt(pattern.area[piece])));
    }
    pattern.seamLabels = placer.placeSeamLabels(
      pattern.runs, pattern.labelOfRun, seamLabelSize, page, pattern.summary);
  }
  else
  {
    pattern.summary.seamLabelPairs = 0;
  }

  // The drawing's scale: the given one, or the one that makes the longest side targetSize.
  const double longestSide = std::max(hi[0] - lo[0], hi[1] - lo[1]);
  const double targetSize = options.targetSize > 0.0
    ? options.targetSize
    : defaultPatternSizeMillimetres / millimetresPerUnit(options.units);
  pattern.scale = options.scale > 0.0 ? options.scale
    : longestSide > 0.0               ? targetSize / longestSide
                                      : 1.0;
  pattern.summary.scale = pattern.scale;
  pattern.summary.width = (hi[0] - lo[0]) * pattern.scale;
  pattern.summary.height = (hi[1] - lo[1]) * pattern.scale;
  const double largest =
    pattern.area.empty() ? 0.0 : *std::max_element(pattern.area.begin(), pattern.area.end());
  pattern.summary.smallPieces = static_cast<int>(std::count_if(pattern.area.begin(),
    pattern.area.end(), [&](double a) { return a > 0.0 && a < 0.01 * largest; }));

  const double margin = 0.02 * pattern.diagonal;
  pattern.drawingLo = { lo[0] - margin, lo[1] - margin };
  pattern.drawingHi = { hi[0] + margin, hi[1] + margin };
  if (options.labels)
  {
    addLegend(pattern, options);
  }
  return pattern;
}

} // namespace pattern
} // namespace developability
