#pragma once
/// @file CuttingPattern.h
/// The cutting pattern of a flattened, cut mesh (the layout of Developability Flatten), as SVG or
/// DXF at a chosen physical size: one closed outline per piece, a label "P<k>" per piece and
/// matching labels "a<n>" on the two sides of every seam, so that the printed pieces can be cut
/// out and glued back together. Optionally a glue tab on one side of every seam and score lines
/// along the rulings of the bent parts (where the sheet is to be rolled, not folded). No VTK: the
/// pattern writer and the CLI pass plain arrays.

#include "developability/rulings/Rulings.h"

#include <array>
#include <ostream>
#include <string>
#include <vector>

namespace developability
{

/// A flat layout as plain arrays.
struct CuttingPatternInput
{
  /// Per point: its layout position (u, v), in the input's length units.
  std::vector<std::array<double, 2>> layout;
  /// Per triangle: its three point ids (consistently oriented).
  std::vector<std::array<long long, 3>> triangles;
  /// Per triangle: its piece 0 … K−1.
  std::vector<int> patchId;
  /// Optional, per point: the id of the 3D point it is a copy of (Seam Cut's vtkOriginalPointIds).
  /// Two boundary edges whose ends have the same two original ids are the two sides of a seam.
  /// Empty: each point is its own original (then no seam labels).
  std::vector<long long> originalPointIds;
  /// Needed for score lines only, per point: its 3D position (the surface the layout flattens).
  std::vector<std::array<double, 3>> surfacePoints;
  /// Needed for score lines only, per point: the unit ruling direction of the flow
  /// (RulingDirection, sign arbitrary; (0, 0, 0) where there is none, as at boundary points).
  std::vector<std::array<double, 3>> rulingDirection;
  /// Optional, for score lines, per point: the flow's DevelopabilityEnergy (a ruling stops where
  /// it exceeds rulings.energyThreshold); empty: 0 everywhere.
  std::vector<double> energy;
};

/// The longest side of a pattern drawn at the default size (neither scale nor targetSize set):
/// 300 mm, a sheet of paper or plywood, whatever the units.
constexpr double defaultPatternSizeMillimetres = 300.0;

struct CuttingPatternOptions
{
  /// The physical length unit of the drawing: "mm" (default), "cm", "m", "in" or "px" (1/96 in,
  /// as CSS). The SVG's width and height and all DXF coordinates are in it (the DXF's $INSUNITS;
  /// px is written unitless); the SVG's user units are this unit too (mm for "m", which SVG
  /// lacks), so its viewBox has the same numbers as its width and height.
  std::string units = "mm";
  /// Drawing units per input length unit (1: one input unit is drawn as one unit, true scale);
  /// > 0 overrides targetSize; 0: use targetSize. ≥ 0.
  double scale = 0.0;
  /// When scale is 0: the longest side of the pieces' extent (the bounding box of all pieces),
  /// in units; 0: defaultPatternSizeMillimetres converted to units. ≥ 0.
  double targetSize = 0.0;
  /// Draw the piece labels "P<k>", the seam labels "a<n>" and the legend (a scale bar and what
  /// the line styles mean) under the pieces.
  bool labels = true;

  /// Draw a glue tab on one side of every seam run: the side of the piece with the smaller number
  /// (within one piece: the run found first).
  bool glueTabs = false;
  /// Width of the glue tabs in input length units; <= 0: 2 % of the largest piece's extent (the
  /// larger side of its bounding box), less than Flatten's default gap of 5 % between pieces.
  double tabWidth = 0.0;

  /// Draw dashed score lines along the rulings of the bent parts; needs surfacePoints and
  /// rulingDirection.
  bool scoreLines = false;
  /// How the score lines are traced on the surface: the options of traceRulings() (Rulings.h),
  /// whose defaults are those of Developability Rulings, so that the score lines are that
  /// filter's lines of the same (flattened) mesh, mapped into the layout.
  RulingsOptions rulings;
};

/// What was drawn.
struct CuttingPatternSummary
{
  double scale = 0.0; ///< drawing units per input length unit (options.units)
  double width = 0.0; ///< the pieces' extent in units (without the drawing's margin)
  double height = 0.0;
  int smallPieces = 0;           ///< pieces whose layout area is under 1 % of the largest piece's
  int outlines = 0;              ///< one <path> per piece that has triangles
  int boundaryLoops = 0;         ///< subpaths of the outlines (a disk has one)
  int seamLabelPairs = 0;        ///< pairs of matching seam labels a1, a2, … drawn
  int seamLabelPairsLeftOut = 0; ///< seams whose labels fit nowhere (see labels)
  int seamLabelsOutside = 0;     ///< seam labels beside their side, outside the piece
  int pieceLabelsOutside = 0;    ///< piece labels beside their piece (too small for them)
  int pieceLabelsSqueezed = 0;   ///< piece labels that fit nowhere, drawn small at their point
  int labelOverlaps = 0;         ///< pairs of drawn labels whose boxes overlap
  int glueTabs = 0;              ///< glue tabs drawn (at full or half width)
  int glueTabsHalved = 0;        ///< of these, drawn at half width (the full one covered something)
  int glueTabsDropped = 0; ///< seam runs left without a tab (even the half one covered something)
  int scoreLines = 0;      ///< dashed score lines drawn
};

/// True for the units writeCuttingPatternSvg() accepts.
bool isCuttingPatternUnit(const std::string& units);

/// The length of one @p units in millimetres (px: 25.4 / 96); throws InvalidInputError for a
/// unit isCuttingPatternUnit() rejects.
double millimetresPerUnit(const std::string& units);

/// Writes the cutting pattern of @p input to @p out as a standalone SVG 1.1 document
/// (xmlns="http://www.w3.org/2000/svg"), y pointing up as in the layout (not mirrored):
/// - per piece a <path class="outline" id="P<k>"> holding its boundary loops (the boundary edges
///   of its triangles, chained; fill-rule evenodd);
/// - per piece a <text class="piece-label"> "P<k>" at its area centroid (or, when that falls
///   outside the piece, at the centroid of its triangle nearest to it) or, where the text does not
///   fit there, at the nearest triangle centre where it fits, shrunk down to 0.35 of its size
///   (LabelPlacement.h; a text fits where its box — 0.64 size per character, 0.72 bold, 0.9 size
///   high — lies inside its piece, crosses no outline and overlaps no label placed before);
/// - per seam run (a maximal chain of boundary edges whose partner edges, the other side of the
///   same 3D edges by originalPointIds, form a chain too, split at seam ends and branch points)
///   the same <text class="seam-label"> "a<n>" next to both sides, inside the piece, along the
///   edge, halfway along the run or, where it does not fit there, nearer an end, further in or
///   smaller (down to 0.4 of its size); a seam whose labels fit nowhere on either side gets none
///   (summary.seamLabelPairsLeftOut);
/// - a legend under the pieces (<g id="legend">): a scale bar (class scale-bar, a round length
///   about a quarter of the pieces' width, with its length as text) and lines saying the scale
///   and what the line styles mean;
/// - with glueTabs, per pair of seam runs one <path class="glue-tab" id="tab-a<n>"> outside the
///   piece on one side (see glueTabs): it starts with the run's outline points (its fold line,
///   exactly on the outline edges), then goes back along the run offset outward by the tab width,
///   its ends slanted at about 45° (shortened on short runs, so that the outer side keeps at least
///   half the run's length). Tested by sampling points of the tab against the triangles of all
///   pieces (a uniform grid) and against the tabs placed before it: a tab that covers something,
///   or whose outer side folds back on itself, is tried at half width, then dropped;
/// - with scoreLines, <path class="score-line" id="P<k>-s<n>" stroke-dasharray="…"> lines: the
///   rulings that traceRulings() (with options.rulings) traces on the surface (surfacePoints, the
///   triangles, patchId, rulingDirection, energy; a line ends at its piece's boundary), each
///   point mapped into the layout by the affine map of its triangle, then simplified to the
///   fewest points within 0.02 % of the pattern's diagonal of the mapped line (on a developable
///   piece a ruling flattens to a straight line: two points). Each line lies inside its piece.
/// Without labels no <text> and no legend are written. The drawing is summary.scale units per
/// input unit (see scale and targetSize): the <svg>'s width and height are the pieces' extent
/// plus a margin of 2 % of its diagonal on each side (and the legend below), times that scale,
/// and every coordinate and length of the document is in those units.
/// Pre-conditions: patchId has one entry per triangle, ids in range, originalPointIds empty or one
/// per point, units accepted by isCuttingPatternUnit(), scale, targetSize finite and ≥ 0, with
/// scoreLines surfacePoints and rulingDirection one per point; otherwise throws
/// InvalidInputError. A failing stream throws std::runtime_error.
CuttingPatternSummary writeCuttingPatternSvg(
  const CuttingPatternInput& input, const CuttingPatternOptions& options, std::ostream& out);

/// Writes the same cutting pattern to @p out as an ASCII DXF (AutoCAD R2000, AC1015), in
/// options.units ($INSUNITS) at summary.scale units per input unit, y up as in the layout, on four
/// layers:
/// - CUT: per boundary loop of every piece a closed LWPOLYLINE (its points are the loop's layout
///   points, in order);
/// - SCORE: per segment of every score line a LINE (one per line where it is straight);
/// - TAB: per glue tab a closed LWPOLYLINE (its first points are its fold line, on the outline);
/// - LABEL: per piece and seam label a TEXT, centred on the label's point, turned as in the SVG.
/// The same pre-conditions and errors as writeCuttingPatternSvg().
CuttingPatternSummary writeCuttingPatternDxf(
  const CuttingPatternInput& input, const CuttingPatternOptions& options, std::ostream& out);

} // namespace developability
