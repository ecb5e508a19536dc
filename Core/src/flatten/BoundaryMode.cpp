#include "developability/flatten/Flatten.h"

#include "NameTable.h"

#include <array>

namespace developability
{
namespace
{
/// The one name table of BoundaryMode, indexed by value.
constexpr std::array<const char*, 2> kBoundaryModeNames = { "BoundaryLengths", "BoundaryAngles" };
}

const char* boundaryModeName(BoundaryMode mode)
{
  return nameOf(kBoundaryModeNames, mode);
}

bool parseBoundaryMode(const std::string& text, BoundaryMode& mode)
{
  return parseName(kBoundaryModeNames, text, mode);
}

} // namespace developability
