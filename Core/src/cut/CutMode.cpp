#include "developability/cut/SeamCut.h"

#include "NameTable.h"

#include <array>

namespace developability
{
namespace
{
/// The one name table of CutMode, indexed by value.
constexpr std::array<const char*, 2> kCutModeNames = { "Seams", "Punctures" };
}

const char* cutModeName(CutMode mode)
{
  return nameOf(kCutModeNames, mode);
}

bool parseCutMode(const std::string& text, CutMode& mode)
{
  return parseName(kCutModeNames, text, mode);
}

} // namespace developability
