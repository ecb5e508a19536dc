#include "pattern/SvgWriter.h"
#include "pattern/Units.h"

#include <cmath>
#include <iomanip>
#include <locale>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace developability
{
namespace pattern
{

namespace
{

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

/// The page: SVG user units are the drawing's physical unit (PatternUnit::svgUnit), so that text
/// and line widths have ordinary sizes (renderers lay text out badly at tiny font sizes).
struct Page
{
  double scale = 1.0; ///< SVG user units per layout unit

  /// The SVG x of layout point @p p.
  std::string x(const Point& p) const { return number(p[0] * scale); }
  /// The SVG y of layout point @p p: SVG's y points down, so (u, −v) keeps the pattern unmirrored.
  std::string y(const Point& p) const { return number(-p[1] * scale); }
  /// A length of the layout on the page.
  std::string length(double value) const { return number(value * scale); }
};

/// The XML declaration, the <svg> element (pattern.scale options.units per input unit), title and
/// description.
void writeHeader(const CuttingPattern& pattern, const CuttingPatternOptions& options,
  const Page& page, std::ostream& out)
{
  const Point& from = pattern.drawingLo;
  const Point& to = pattern.drawingHi;
  const double width = to[0] - from[0];
  const double height = to[1] - from[1];
  const std::string unit = findPatternUnit(options.units)->svgUnit;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << page.length(width)
      << unit << "\" height=\"" << page.length(height) << unit << "\" viewBox=\""
      << page.length(from[0]) << " " << page.length(-to[1]) << " " << page.length(width) << " "
      << page.length(height) << "\">\n";
  out << "  <title>Developability cutting pattern</title>\n";
  out << "  <desc>" << pattern.pieces << " pieces, 1 input unit = " << number(pattern.scale) << " "
      << options.units << " (pieces " << number(pattern.summary.width) << " x "
      << number(pattern.summary.height) << " " << options.units
      << "). Cut along the outlines; glue the sides with equal labels (a1 to a1, ...)."
      << (pattern.tabs.empty() ? "" : " Glue tabs: cut around them, fold them along the outline.")
      << (pattern.lines.empty() ? ""
                                : " Dashed score lines: score them, bend (do not fold) along them.")
      << "</desc>\n";
}

/// Glue tabs under the outlines: each a closed path starting with its fold line.
void writeGlueTabs(const CuttingPattern& pattern, const Page& page, std::ostream& out)
{
  if (!pattern.tabs.empty())
  {
    out << "  <g id=\"glue-tabs\" fill=\"#e4e4e4\" stroke=\"#000000\" stroke-width=\""
        << page.length(0.0007 * pattern.diagonal) << "\" stroke-linejoin=\"round\">\n";
    std::map<int, int> tabsOfLabel; // more than one only where the two sides split differently
    for (const GlueTab& tab : pattern.tabs)
    {
      const std::vector<Point> polygon = tab.polygon();
      const int copy = ++tabsOfLabel[tab.label];
      out << "    <path class=\"glue-tab\" id=\"tab-a" << tab.label
          << (copy > 1 ? "-" + std::to_string(copy) : std::string()) << "\" d=\"M"
          << page.x(polygon.front()) << "," << page.y(polygon.front());
      for (size_t k = 1; k < polygon.size(); ++k)
      {
        out << " L" << page.x(polygon[k]) << "," << page.y(polygon[k]);
      }
      out << " Z\"/>\n";
    }
    out << "  </g>\n";
  }
}

/// Outlines: one path per piece, one closed subpath per boundary loop (counted in @p summary).
void writeOutlines(const CuttingPattern& pattern, const std::vector<Point>& uv, const Page& page,
  std::ostream& out, CuttingPatternSummary& summary)
{
  out << "  <g id=\"outlines\" fill=\"none\" stroke=\"#000000\" stroke-width=\""
      << page.length(0.001 * pattern.diagonal) << "\" stroke-linejoin=\"round\">\n";
  for (int piece = 0; piece < pattern.pieces; ++piece)
  {
    if (pattern.loopsOfPiece[piece].empty())
    {
      continue;
    }
    out << "    <path class=\"outline\" id=\"P" << piece << "\" fill-rule=\"evenodd\" d=\"";
    for (const int l : pattern.loopsOfPiece[piece])
    {
      const std::vector<int>& loop = pattern.loops[l];
      out << "M" << page.x(uv[pattern.edges[loop.front()].tail]) << ","
          << page.y(uv[pattern.edges[loop.front()].tail]);
      for (const int e : loop)
      {
        out << " L" << page.x(uv[pattern.edges[e].head]) << ","
            << page.y(uv[pattern.edges[e].head]);
      }
      out << " Z ";
      ++summary.boundaryLoops;
    }
    out << "\"/>\n";
    ++summary.outlines;
  }
  out << "  </g>\n";
}

/// Score lines, numbered per piece.
void writeScoreLines(const CuttingPattern& pattern, const Page& page, std::ostream& out)
{
  if (!pattern.lines.empty())
  {
    const std::string dashes =
      page.length(0.006 * pattern.diagonal) + " " + page.length(0.004 * pattern.diagonal);
    out << "  <g id=\"score-lines\" fill=\"none\" stroke=\"#2b8a3e\" stroke-width=\""
        << page.length(0.0007 * pattern.diagonal) << "\">\n";
    std::vector<int> linesOfPiece(pattern.pieces, 0);
    for (const ScoreLine& line : pattern.lines)
    {
      out << "    <path class=\"score-line\" id=\"P" << line.piece << "-s"
          << ++linesOfPiece[line.piece] << "\" stroke-dasharray=\"" << dashes << "\" d=\"";
      for (size_t k = 0; k < line.points.size(); ++k)
      {
        out << (k == 0 ? "M" : " L") << page.x(line.points[k]) << "," << page.y(line.points[k]);
      }
      out << "\"/>\n";
    }
    out << "  </g>\n";
  }
}

/// Piece labels "P<k>".
void writePieceLabels(const CuttingPattern& pattern, const Page& page, std::ostream& out)
{
  out << "  <g id=\"piece-labels\" font-family=\"sans-serif\" font-weight=\"bold\" "
         "text-anchor=\"middle\" dominant-baseline=\"central\" fill=\"#b00000\">\n";
  for (int piece = 0; piece < pattern.pieces; ++piece)
  {
    if (pattern.loopsOfPiece[piece].empty())
    {
      continue;
    }
    const double size = pattern.labelSize[piece];
    out << "    <text class=\"piece-label" << (pattern.labelOutside[piece] ? " outside" : "")
        << "\" x=\"" << page.x(pattern.labelPoint[piece]) << "\" y=\""
        << page.y(pattern.labelPoint[piece]) << "\" font-size=\"" << page.length(size) << "\">P"
        << piece << "</text>\n";
  }
  out << "  </g>\n";
}

/// Seam labels "a<n>", placed halfway along each side, inside its piece, along the edge (kept
/// upright).
void writeSeamLabels(const CuttingPattern& pattern, const Page& page, std::ostream& out)
{
  out << "  <g id=\"seam-labels\" font-family=\"sans-serif\" text-anchor=\"middle\" "
         "dominant-baseline=\"central\" fill=\"#1f4e9c\">\n";
  for (const SeamLabel& label : pattern.seamLabels)
  {
    const Point& at = label.at;
    out << "    <text class=\"seam-label" << (label.outside ? " outside" : "") << "\" x=\""
        << page.x(at) << "\" y=\"" << page.y(at) << "\" font-size=\"" << page.length(label.size)
        << "\" transform=\"rotate(" << number(label.angle) << " " << page.x(at) << " " << page.y(at)
        << ")\">a" << label.label << "</text>\n";
  }
  out << "  </g>\n";
}

/// @p text with the XML special characters escaped.
std::string escaped(const std::string& text)
{
  std::string out;
  for (const char c : text)
  {
    out += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  }
  return out;
}

/// The legend: the scale bar with its end ticks and length, and the lines saying what is drawn.
void writeLegend(const CuttingPattern& pattern, const Page& page, std::ostream& out)
{
  if (!pattern.hasLegend)
  {
    return;
  }
  const Legend& legend = pattern.legend;
  const Point up = { 0.0, legend.tick };
  const auto shifted = [](const Point& p, const Point& d, double s) {
    return Point{ p[0] + s * d[0], p[1] + s * d[1] };
  };
  out << "  <g id=\"legend\" font-family=\"sans-serif\" fill=\"#000000\" "
         "dominant-baseline=\"central\" font-size=\""
      << page.length(legend.textSize) << "\">\n";
  out << "    <path class=\"scale-bar\" fill=\"none\" stroke=\"#000000\" stroke-width=\""
      << page.length(0.15 * legend.textSize) << "\" d=\"M"
      << page.x(shifted(legend.barFrom, up, 1.0)) << "," << page.y(shifted(legend.barFrom, up, 1.0))
      << " L" << page.x(legend.barFrom) << "," << page.y(legend.barFrom) << " L"
      << page.x(legend.barTo) << "," << page.y(legend.barTo) << " L"
      << page.x(shifted(legend.barTo, up, 1.0)) << "," << page.y(shifted(legend.barTo, up, 1.0))
      << "\"/>\n";
  out << "    <text class=\"scale-bar-label\" x=\"" << page.x(legend.barTextAt) << "\" y=\""
      << page.y(legend.barTextAt) << "\">" << escaped(legend.barText) << "</text>\n";
  for (size_t k = 0; k < legend.lines.size(); ++k)
  {
    const Point at = { legend.firstLine[0],
      legend.firstLine[1] - static_cast<double>(k) * legend.lineSpacing };
    out << "    <text class=\"legend\" x=\"" << page.x(at) << "\" y=\"" << page.y(at) << "\">"
        << escaped(legend.lines[k]) << "</text>\n";
  }
  out << "  </g>\n";
}

} // namespace

CuttingPatternSummary writeSvg(const CuttingPattern& pattern, const std::vector<Point>& uv,
  const CuttingPatternOptions& options, std::ostream& out)
{
  CuttingPatternSummary summary = pattern.summary;
  Page page;
  page.scale = pattern.scale * findPatternUnit(options.units)->svgUnitsPerUnit;
  writeHeader(pattern, options, page, out);
  writeGlueTabs(pattern, page, out);
  writeOutlines(pattern, uv, page, out, summary);
  writeScoreLines(pattern, page, out);
  if (options.labels)
  {
    writePieceLabels(pattern, page, out);
    writeSeamLabels(pattern, page, out);
    writeLegend(pattern, page, out);
  }
  out << "</svg>\n";
  if (!out)
  {
    throw std::runtime_error("writing the cutting pattern failed");
  }
  return summary;
}

} // namespace pattern
} // namespace developability
