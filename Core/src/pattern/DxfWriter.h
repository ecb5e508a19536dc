#pragma once
/// @file DxfWriter.h
/// The DXF document of a cutting pattern (ASCII, AutoCAD R2000): outlines, score lines, glue tabs
/// and labels on the layers CUT, SCORE, TAB and LABEL, drawn from the computed geometry
/// (PatternGeometry.h).

#include "pattern/PatternGeometry.h"

#include "developability/pattern/CuttingPattern.h"

#include <ostream>
#include <vector>

namespace developability
{
namespace pattern
{

/// Writes @p pattern, whose layout is @p uv, to @p out as the DXF document
/// writeCuttingPatternDxf() describes; returns pattern.summary with the outlines and boundary
/// loops drawn. A failing stream throws std::runtime_error.
CuttingPatternSummary writeDxf(const CuttingPattern& pattern, const std::vector<Point>& uv,
  const CuttingPatternOptions& options, std::ostream& out);

} // namespace pattern
} // namespace developability
