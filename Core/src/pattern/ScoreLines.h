#pragma once
/// @file ScoreLines.h
/// The score lines of the cutting pattern: straight dashed lines along the rulings of the bent
/// parts of every piece, traced across the layout's triangles.

#include "pattern/PlanarGeometry.h"
#include "pattern/TriangleGrid.h"

#include "developability/pattern/CuttingPattern.h"

#include <vector>

namespace developability
{
namespace pattern
{

/// A dashed score line: a straight segment of the layout inside piece @p piece.
struct ScoreLine
{
  int piece = 0;
  Point from;
  Point to;
};

/// The score lines of every piece (see writeCuttingPatternSvg()), seeded row by row on a grid of
/// the piece's bounding box.
std::vector<ScoreLine> scoreLines(const CuttingPatternInput& input,
  const CuttingPatternOptions& options, const std::vector<Box>& pieceBox, const TriangleGrid& grid);

} // namespace pattern
} // namespace developability
