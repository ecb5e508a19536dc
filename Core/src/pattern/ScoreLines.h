#pragma once
/// @file ScoreLines.h
/// The score lines of the cutting pattern: the rulings of the bent parts of every piece, traced
/// on the surface by traceRulings() (the lines of Developability Rulings) and mapped into the
/// layout, where a developable piece keeps them straight.

#include "pattern/PlanarGeometry.h"

#include "developability/pattern/CuttingPattern.h"

#include <vector>

namespace developability
{
namespace pattern
{

/// A dashed score line: a polyline of the layout inside piece @p piece (two points where the
/// mapped ruling is straight, as it is on a developable piece).
struct ScoreLine
{
  int piece = 0;
  std::vector<Point> points;
};

/// The score lines of every piece (see writeCuttingPatternSvg()): per traced ruling its points
/// mapped into the layout by the affine map of the triangle they lie in, then simplified
/// (Douglas–Peucker) to the fewest points within @p tolerance (layout units) of the mapped line.
std::vector<ScoreLine> scoreLines(
  const CuttingPatternInput& input, const CuttingPatternOptions& options, double tolerance);

} // namespace pattern
} // namespace developability
