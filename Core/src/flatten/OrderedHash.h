#pragma once
/// @file OrderedHash.h
/// A 64-bit hash of a sequence of integers (private to Core): Flatten remembers the pieces it has
/// seen overlap (or fail to merge) by it, so as not to flatten the same piece again.

#include <cstdint>

namespace developability
{
namespace flatten
{

/// Folds values in order (splitmix64 of each, chained): equal sequences give equal hashes, and two
/// different ones the same hash with probability about 2⁻⁶⁴.
class OrderedHash
{
public:
  void add(std::uint64_t value)
  {
    std::uint64_t z = value + 0x9e3779b97f4a7c15ULL + (hash_ << 6) + (hash_ >> 2);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    hash_ ^= z ^ (z >> 31);
  }
  std::uint64_t value() const { return hash_; }

private:
  std::uint64_t hash_ = 0x9e3779b97f4a7c15ULL;
};

} // namespace flatten
} // namespace developability
