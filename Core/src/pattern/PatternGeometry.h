#pragma once
/// @file PatternGeometry.h
/// Everything a cutting pattern draws, computed once from a CuttingPatternInput: the outlines
/// (boundary loops) of the pieces, their labels, the seam runs and their labels, the glue tabs and
/// the score lines, and the scale of the drawing. The writers (SvgWriter.h, DxfWriter.h) only draw
/// it.

#include "pattern/BoundaryLoops.h"
#include "pattern/GlueTabs.h"
#include "pattern/PlanarGeometry.h"
#include "pattern/ScoreLines.h"
#include "pattern/SeamLabels.h"

#include "developability/pattern/CuttingPattern.h"

#include <string>
#include <vector>

namespace developability
{
namespace pattern
{

/// The legend under the pieces (with labels): a scale bar of a round length and what the line
/// styles mean, in layout coordinates like everything else.
struct Legend
{
  Point barFrom = { 0.0, 0.0 };   ///< the scale bar, left end
  Point barTo = { 0.0, 0.0 };     ///< its right end
  double tick = 0.0;              ///< the height of its end ticks
  std::string barText;            ///< its length: "50 mm"
  Point barTextAt = { 0.0, 0.0 }; ///< where that text starts (left, vertically centred)
  std::vector<std::string> lines; ///< the legend's lines, top to bottom
  Point firstLine = { 0.0, 0.0 }; ///< where the first line starts (left, vertically centred)
  double lineSpacing = 0.0;
  double textSize = 0.0;
};

/// The geometry of a cutting pattern, in layout coordinates (y up).
struct CuttingPattern
{
  /// Extent of the used points (isolated points do not count); (0, 0) – (1, 1) without triangles.
  Point lo = { 0.0, 0.0 };
  Point hi = { 0.0, 0.0 };
  double diagonal = 0.0; ///< |hi − lo|, at least 1e-12
  double scale = 1.0;    ///< drawing units (options.units) per layout unit
  /// The drawing's extent: the pieces' with a margin of 2 % of the diagonal, and the legend.
  Point drawingLo = { 0.0, 0.0 };
  Point drawingHi = { 0.0, 0.0 };
  bool hasLegend = false;
  Legend legend;
  int pieces = 0; ///< 1 + the largest PatchId

  std::vector<BoundaryEdge> edges;            ///< the boundary edges
  std::vector<std::vector<int>> loops;        ///< per boundary loop, its edges in order
  std::vector<std::vector<int>> loopsOfPiece; ///< per piece, its boundary loops
  std::vector<double> area;                   ///< per piece, its layout area
  std::vector<Point> labelPoint;              ///< per piece, where its label "P<k>" goes
  std::vector<double> labelSize;              ///< per piece, the font size of its label
  std::vector<char> labelOutside; ///< per piece, 1 when its label is beside it (too small)

  std::vector<std::vector<int>> runs; ///< per seam run, its boundary edges in loop order
  std::vector<int> labelOfRun;        ///< per seam run, its label n of "a<n>"
  std::vector<SeamLabel> seamLabels;
  std::vector<GlueTab> tabs;
  std::vector<ScoreLine> lines;

  /// scale, width, height, smallPieces, seamLabelPairs, glueTabs, glueTabsHalved, glueTabsDropped
  /// and scoreLines (the outlines and boundary loops are counted by the writer that draws them).
  CuttingPatternSummary summary;
};

/// The cutting pattern of @p input (see writeCuttingPatternSvg()); throws InvalidInputError for
/// input or options that function rejects.
CuttingPattern computeCuttingPattern(
  const CuttingPatternInput& input, const CuttingPatternOptions& options);

} // namespace pattern
} // namespace developability
