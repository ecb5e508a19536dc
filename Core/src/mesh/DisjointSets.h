#pragma once
/// @file DisjointSets.h
/// Union–find over 0 … n−1 (private to Core): path halving, and the smaller root wins, so that
/// numberings derived from it are deterministic.

#include "developability/mesh/TriangleMesh.h"

#include <algorithm>
#include <numeric>
#include <vector>

namespace developability
{

class DisjointSets
{
public:
  explicit DisjointSets(Index n)
    : parent_(static_cast<size_t>(n))
  {
    std::iota(parent_.begin(), parent_.end(), 0);
  }
  Index find(Index x)
  {
    while (parent_[x] != x)
    {
      parent_[x] = parent_[parent_[x]];
      x = parent_[x];
    }
    return x;
  }
  /// False when @p a and @p b were already in one set.
  bool unite(Index a, Index b)
  {
    a = find(a);
    b = find(b);
    if (a == b)
    {
      return false;
    }
    parent_[std::max(a, b)] = std::min(a, b);
    return true;
  }

private:
  std::vector<Index> parent_;
};

} // namespace developability
