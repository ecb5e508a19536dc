#pragma once
/// @file EdgeGrouping.h
/// Linear grouping of a mesh's face edges by their undirected key (low, high) (private to Core):
/// the caller places the items into the buckets of a counting sort by `low`; this sorts each
/// bucket by `high`. Buckets hold a vertex's few edges, so a stable insertion sort is the fastest.

#include "developability/mesh/TriangleMesh.h"

#include <vector>

namespace developability
{

/// Sorts items[bucketStart[v] … bucketStart[v+1]) by their `high` member, stably, for every v.
/// Item: any struct with an ordered member `high`.
template <typename Item>
void sortBucketsByHigh(std::vector<Item>& items, const std::vector<Index>& bucketStart)
{
  const Index buckets = static_cast<Index>(bucketStart.size()) - 1;
  for (Index v = 0; v < buckets; ++v)
  {
    for (Index i = bucketStart[v] + 1; i < bucketStart[v + 1]; ++i)
    {
      const Item moving = items[i];
      Index j = i;
      for (; j > bucketStart[v] && items[j - 1].high > moving.high; --j)
      {
        items[j] = items[j - 1];
      }
      items[j] = moving;
    }
  }
}

} // namespace developability
