#pragma once
/// @file SeamLabels.h
/// The seam labels of the cutting pattern: matching labels "a<n>" on the two sides of every seam
/// (placed by LabelPlacement.h).

#include "pattern/BoundaryLoops.h"
#include "pattern/PlanarGeometry.h"

#include "developability/pattern/CuttingPattern.h"

#include <vector>

namespace developability
{
namespace pattern
{

/// A seam label "a<label>" next to one side of a seam run.
struct SeamLabel
{
  int label = 0;
  Point at;             ///< its centre, in the layout
  double size = 0.0;    ///< its font size, in layout units
  double angle = 0.0;   ///< its rotation on the page (y down), in degrees, kept upright
  bool outside = false; ///< beside its side, outside the piece (no room inside)
};

/// The seam label of every run, 1, 2, …: a run and its partner run share one; counts the labels
/// in summary.seamLabelPairs.
std::vector<int> labelSeamRuns(const std::vector<BoundaryEdge>& edges,
  const std::vector<std::vector<int>>& runs, CuttingPatternSummary& summary);

} // namespace pattern
} // namespace developability
