#pragma once
/// @file SvgWriter.h
/// The SVG document of a cutting pattern: glue tabs, outlines, score lines, piece and seam labels,
/// drawn from the computed geometry (PatternGeometry.h).

#include "pattern/PatternGeometry.h"

#include "developability/pattern/CuttingPattern.h"

#include <ostream>
#include <vector>

namespace developability
{
namespace pattern
{

/// Writes @p pattern, whose layout is @p uv, to @p out as the standalone SVG document
/// writeCuttingPatternSvg() describes; returns pattern.summary with the outlines and boundary
/// loops drawn. A failing stream throws std::runtime_error.
CuttingPatternSummary writeSvg(const CuttingPattern& pattern, const std::vector<Point>& uv,
  const CuttingPatternOptions& options, std::ostream& out);

} // namespace pattern
} // namespace developability
