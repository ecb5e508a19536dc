#include "pattern/SeamRuns.h"

#include <algorithm>
#include <map>
#include <utility>

namespace developability
{
namespace pattern
{

std::vector<std::vector<int>> seamRuns(const CuttingPatternInput& input,
  std::vector<BoundaryEdge>& edges, const std::vector<std::vector<int>>& loops)
{
  if (input.originalPointIds.empty())
  {
    return {};
  }
  std::map<std::pair<long long, long long>, std::vector<int>> sides;
  for (size_t e = 0; e < edges.size(); ++e)
  {
    const long long a = input.originalPointIds[edges[e].tail];
    const long long b = input.originalPointIds[edges[e].head];
    if (a != b)
    {
      sides[std::minmax(a, b)].push_back(static_cast<int>(e));
    }
  }
  for (const auto& side : sides)
  {
    if (side.second.size() == 2)
    {
      edges[side.second[0]].partner = side.second[1];
      edges[side.second[1]].partner = side.second[0];
    }
  }

  auto previous = [&](int e)
  {
    const std::vector<int>& loop = loops[edges[e].loop];
    return loop[(edges[e].positionInLoop + loop.size() - 1) % loop.size()];
  };
  // h and its successor n continue one run when the other side runs the opposite way through the
  // same point: partner(n) is followed by partner(h). Not around a seam's end (partner(h) = n).
  auto continues = [&](int h, int n)
  {
    return edges[h].partner >= 0 && edges[n].partner >= 0 && edges[h].partner != n &&
      previous(edges[h].partner) == edges[n].partner;
  };

  std::vector<std::vector<int>> runs;
  for (const std::vector<int>& loop : loops)
  {
    const size_t n = loop.size();
    // Start where a run cannot continue from the previous edge (if anywhere).
    size_t first = 0;
    while (first < n && continues(loop[(first + n - 1) % n], loop[first]))
    {
      ++first;
    }
    first %= n;
    for (size_t k = 0; k < n; ++k)
    {
      const int e = loop[(first + k) % n];
      if (edges[e].partner < 0)
      {
        continue;
      }
      if (k == 0 || !continues(previous(e), e))
      {
        runs.emplace_back();
      }
      edges[e].run = static_cast<int>(runs.size()) - 1;
      runs.back().push_back(e);
    }
  }
  return runs;
}

} // namespace pattern
} // namespace developability
