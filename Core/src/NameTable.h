#pragma once
/// @file NameTable.h
/// The enumeration texts of the Core (EnergyType, OptimizerType, BoundaryMode): one array of
/// texts per enumeration, indexed by value, read and parsed the same way.

#include <array>
#include <cstddef>
#include <string>

namespace developability
{

/// The text of @p value in @p names ("Unknown" outside the enumeration).
template <class Enumeration, std::size_t N>
const char* nameOf(const std::array<const char*, N>& names, Enumeration value)
{
  const int index = static_cast<int>(value);
  return index >= 0 && index < static_cast<int>(N) ? names[static_cast<std::size_t>(index)]
                                                   : "Unknown";
}

/// The value named @p text in @p names (exact match): true and @p value set, or false and
/// @p value unchanged.
template <class Enumeration, std::size_t N>
bool parseName(const std::array<const char*, N>& names, const std::string& text, Enumeration& value)
{
  for (std::size_t k = 0; k < N; ++k)
  {
    if (text == names[k])
    {
      value = static_cast<Enumeration>(k);
      return true;
    }
  }
  return false;
}

} // namespace developability
