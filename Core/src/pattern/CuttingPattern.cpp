#include "developability/pattern/CuttingPattern.h"
#include "pattern/PatternGeometry.h"
#include "pattern/SvgWriter.h"

namespace developability
{

bool isCuttingPatternUnit(const std::string& units)
{
  return units == "mm" || units == "cm" || units == "m" || units == "in" || units == "px";
}

CuttingPatternSummary writeCuttingPatternSvg(
  const CuttingPatternInput& input, const CuttingPatternOptions& options, std::ostream& out)
{
  const pattern::CuttingPattern pattern = pattern::computeCuttingPattern(input, options);
  return pattern::writeSvg(pattern, input.layout, options, out);
}

} // namespace developability
