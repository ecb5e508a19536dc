#include "developability/pattern/CuttingPattern.h"
#include "pattern/DxfWriter.h"
#include "pattern/PatternGeometry.h"
#include "pattern/SvgWriter.h"
#include "pattern/Units.h"

#include "developability/Errors.h"

namespace developability
{

bool isCuttingPatternUnit(const std::string& units)
{
  return pattern::findPatternUnit(units) != nullptr;
}

double millimetresPerUnit(const std::string& units)
{
  const pattern::PatternUnit* unit = pattern::findPatternUnit(units);
  if (!unit)
  {
    throw InvalidInputError(
      "unknown cutting-pattern unit '" + units + "' (available: mm, cm, m, in, px)");
  }
  return unit->millimetres;
}

CuttingPatternSummary writeCuttingPatternSvg(
  const CuttingPatternInput& input, const CuttingPatternOptions& options, std::ostream& out)
{
  const pattern::CuttingPattern pattern = pattern::computeCuttingPattern(input, options);
  return pattern::writeSvg(pattern, input.layout, options, out);
}

CuttingPatternSummary writeCuttingPatternDxf(
  const CuttingPatternInput& input, const CuttingPatternOptions& options, std::ostream& out)
{
  const pattern::CuttingPattern pattern = pattern::computeCuttingPattern(input, options);
  return pattern::writeDxf(pattern, input.layout, options, out);
}

} // namespace developability
