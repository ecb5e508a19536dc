#pragma once
/// @file LabelPlacement.h
/// Where the labels of the cutting pattern go: every label is a box (its text's extent on the
/// page) that must lie inside its piece, cross no outline and overlap no other label; candidates
/// are tried in order and a label that fits nowhere is left out (both sides of a seam, so that
/// labels stay in pairs).

#include "pattern/BoundaryLoops.h"
#include "pattern/PlanarGeometry.h"
#include "pattern/SeamLabels.h"
#include "pattern/TriangleGrid.h"

#include "developability/pattern/CuttingPattern.h"

#include <array>
#include <vector>

namespace developability
{
namespace pattern
{

/// The box a label's text covers, in the layout: centred on @c centre, @c halfWidth along the
/// unit vector @c axis (the reading direction), @c halfHeight across it.
struct LabelBox
{
  Point centre = { 0.0, 0.0 };
  Point axis = { 1.0, 0.0 };
  double halfWidth = 0.0;
  double halfHeight = 0.0;
};

/// The box of a text of @p characters characters at font size @p size, centred on @p at and
/// turned by @p pageAngle degrees on the page (y down, as SeamLabel::angle): each character
/// 0.64 × size wide (0.72 bold; DejaVu Sans and most sans-serif fonts are narrower), 0.9 × size
/// high, centred (dominant-baseline central).
LabelBox textBox(const Point& at, double size, double pageAngle, int characters, bool bold);

/// True when the two boxes overlap (separating axes; touching counts as overlapping).
bool boxesOverlap(const LabelBox& a, const LabelBox& b);

/// True when the segment @p a – @p b meets the box (crosses it or lies in it).
bool boxMeetsSegment(const LabelBox& box, const Point& a, const Point& b);

/// Places the piece labels and the seam labels of a pattern (see writeCuttingPatternSvg()).
/// Piece labels first, largest piece first: at the label point, else at the centres of the
/// piece's triangles nearest to it, at the full size, then 0.7, 0.5 and 0.35 of it; a piece too
/// small for its label gets it beside its bounding box (right, left, above, below, then the
/// corners, further out), at a readable size, outside every piece and obstacle (the glue tabs)
/// and within the page; one that fits nowhere keeps its label point at 0.35 of its size
/// (counted as an overlap when it overlaps); inside, a piece label is never smaller than half the
/// readable size. Then the seam labels, pair by pair: each side at 0.5, 0.4, 0.6, … 0.1, 0.9 of
/// its run, 0.7, 1.1 or 1.6 of its size inside the piece from the outline, at the full size, then
/// 0.75, 0.55 and 0.4 of it; else 0.7 or 1.1 of its size outside the outline (at 0.75 or 0.55 of
/// it), off every piece and obstacle and within the page; a pair with a side that fits nowhere is
/// left out.
class LabelPlacer
{
public:
  LabelPlacer(const std::vector<Point>& uv, const CuttingPatternInput& input,
    const std::vector<BoundaryEdge>& edges, const TriangleGrid& grid);

  /// Polygons (the glue tabs) that labels beside their piece must not cover.
  void setObstacles(std::vector<std::vector<Point>> polygons);

  /// Moves and shrinks @p labelPoint / @p labelSize (per piece) where the label fits, sets
  /// @p outside (per piece) for a label beside its piece (at least @p readableSize, within
  /// @p page); @p area per piece gives the order.
  void placePieceLabels(std::vector<Point>& labelPoint, std::vector<double>& labelSize,
    std::vector<char>& outside, const std::vector<double>& area, double readableSize,
    const Box& page, CuttingPatternSummary& summary);

  /// The seam labels of @p runs (labelled by @p labelOfRun) at their largest size
  /// @p sizeOfPiece (per piece), beside the outline within @p page where there is no room
  /// inside; counts the pairs drawn and left out in @p summary.
  std::vector<SeamLabel> placeSeamLabels(const std::vector<std::vector<int>>& runs,
    const std::vector<int>& labelOfRun, const std::vector<double>& sizeOfPiece, const Box& page,
    CuttingPatternSummary& summary);

private:
  /// True when @p box lies inside piece @p piece (−1: outside every piece), crosses no outline and
  /// overlaps no placed box.
  bool fits(const LabelBox& box, int piece) const;
  /// The piece of the triangle at @p p, −1 outside every triangle.
  int pieceAt(const Point& p) const;
  /// True when @p box meets an obstacle's outline or its centre lies in one.
  bool coversObstacle(const LabelBox& box) const;

  const std::vector<Point>& uv_;
  const CuttingPatternInput& input_;
  const std::vector<BoundaryEdge>& edges_;
  const TriangleGrid& grid_;
  std::vector<LabelBox> placed_;
  std::vector<std::vector<Point>> obstacles_;
  // The boundary edges bucketed in a uniform grid of square cells.
  Box bounds_;
  double cell_ = 1.0;
  int columns_ = 1;
  int rows_ = 1;
  std::vector<std::vector<int>> edgesInCell_;
};

/// The number of pairs of overlapping boxes among @p boxes.
int countOverlaps(const std::vector<LabelBox>& boxes);

} // namespace pattern
} // namespace developability
