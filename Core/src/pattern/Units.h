#pragma once
/// @file Units.h
/// The length units of a cutting pattern, in one table: their size, their SVG unit and their DXF
/// code.

#include <string>

namespace developability
{
namespace pattern
{

struct PatternUnit
{
  const char* name;       ///< as CuttingPatternOptions::units: "mm", …
  double millimetres;     ///< the length of one unit
  const char* svgUnit;    ///< the SVG length unit drawn in (SVG has no metre)
  double svgUnitsPerUnit; ///< SVG units per unit
  int dxfInsertionUnits;  ///< DXF $INSUNITS (0: unitless)
};

inline constexpr PatternUnit patternUnits[] = {
  { "mm", 1.0, "mm", 1.0, 4 }, { "cm", 10.0, "cm", 1.0, 5 }, { "m", 1000.0, "mm", 1000.0, 6 },
  { "in", 25.4, "in", 1.0, 1 }, { "px", 25.4 / 96.0, "px", 1.0, 0 }, // CSS pixels
};

/// The unit called @p name; nullptr when there is none.
inline const PatternUnit* findPatternUnit(const std::string& name)
{
  for (const PatternUnit& unit : patternUnits)
  {
    if (name == unit.name)
    {
      return &unit;
    }
  }
  return nullptr;
}

} // namespace pattern
} // namespace developability
