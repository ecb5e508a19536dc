#pragma once
/// @file CuttingPattern.h
/// The SVG cutting pattern of a flattened, cut mesh (the layout of Developability Flatten): one
/// closed outline per piece at true scale, a label "P<k>" per piece and matching labels "a<n>" on
/// the two sides of every seam, so that the printed pieces can be cut out and glued back together.
/// No VTK: the CLI passes plain arrays.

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
};

struct CuttingPatternOptions
{
  /// What one input length unit is on paper: "mm" (default), "cm", "m", "in" or "px". Sets the
  /// SVG's width and height; the viewBox stays in input units.
  std::string units = "mm";
};

/// What was drawn.
struct CuttingPatternSummary
{
  int outlines = 0;       ///< one <path> per piece that has triangles
  int boundaryLoops = 0;  ///< subpaths of the outlines (a disk has one)
  int seamLabelPairs = 0; ///< pairs of matching seam labels a1, a2, …
};

/// True for the units writeCuttingPatternSvg() accepts.
bool isCuttingPatternUnit(const std::string& units);

/// Writes the cutting pattern of @p input to @p out as a standalone SVG 1.1 document
/// (xmlns="http://www.w3.org/2000/svg"), y pointing up as in the layout (not mirrored):
/// - per piece a <path class="outline" id="P<k>"> holding its boundary loops (the boundary edges
///   of its triangles, chained; fill-rule evenodd);
/// - per piece a <text class="piece-label"> "P<k>" at its area centroid (or, when that falls
///   outside the piece, at the centroid of its triangle nearest to it);
/// - per seam run (a maximal chain of boundary edges whose partner edges, the other side of the
///   same 3D edges by originalPointIds, form a chain too, split at seam ends and branch points)
///   the same <text class="seam-label"> "a<n>" next to both sides, inside the piece, along the
///   edge.
/// Pre-conditions: patchId has one entry per triangle, ids in range, originalPointIds empty or one
/// per point, units accepted by isCuttingPatternUnit(); otherwise throws std::invalid_argument.
CuttingPatternSummary writeCuttingPatternSvg(
  const CuttingPatternInput& input, const CuttingPatternOptions& options, std::ostream& out);

} // namespace developability
