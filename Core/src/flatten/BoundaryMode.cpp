#include "developability/flatten/Flatten.h"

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
  const int index = static_cast<int>(mode);
  return index >= 0 && index < static_cast<int>(kBoundaryModeNames.size())
    ? kBoundaryModeNames[index]
    : "Unknown";
}

bool parseBoundaryMode(const std::string& text, BoundaryMode& mode)
{
  for (size_t k = 0; k < kBoundaryModeNames.size(); ++k)
  {
    if (text == kBoundaryModeNames[k])
    {
      mode = static_cast<BoundaryMode>(k);
      return true;
    }
  }
  return false;
}

} // namespace developability
