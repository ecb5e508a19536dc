#include "pattern/BoundaryLoops.h"

#include <map>
#include <utility>

namespace developability
{
namespace pattern
{

std::vector<BoundaryEdge> boundaryEdges(
  const CuttingPatternInput& input, std::vector<std::vector<int>>& loops)
{
  std::map<std::pair<long long, long long>, size_t> directed; // tail, head -> triangle
  for (size_t t = 0; t < input.triangles.size(); ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      directed.emplace(std::make_pair(input.triangles[t][k], input.triangles[t][(k + 1) % 3]), t);
    }
  }
  std::vector<BoundaryEdge> edges;
  std::multimap<long long, int> outgoing; // tail -> boundary edge
  for (size_t t = 0; t < input.triangles.size(); ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const long long a = input.triangles[t][k];
      const long long b = input.triangles[t][(k + 1) % 3];
      if (a == b || directed.count(std::make_pair(b, a)) > 0 ||
        directed.at(std::make_pair(a, b)) != t)
      {
        continue; // interior (or repeated) edge
      }
      BoundaryEdge edge;
      edge.tail = a;
      edge.head = b;
      edge.opposite = input.triangles[t][(k + 2) % 3];
      edge.piece = input.patchId[t];
      outgoing.emplace(a, static_cast<int>(edges.size()));
      edges.push_back(edge);
    }
  }

  // Chain: from an edge tail → head, continue with an unused boundary edge leaving head (of the
  // same piece when there is a choice, as at a vertex where a piece touches itself).
  for (size_t start = 0; start < edges.size(); ++start)
  {
    if (edges[start].loop >= 0)
    {
      continue;
    }
    const int loop = static_cast<int>(loops.size());
    loops.emplace_back();
    int current = static_cast<int>(start);
    while (current >= 0 && edges[current].loop < 0)
    {
      edges[current].loop = loop;
      edges[current].positionInLoop = static_cast<int>(loops[loop].size());
      loops[loop].push_back(current);
      int next = -1;
      const auto range = outgoing.equal_range(edges[current].head);
      for (auto it = range.first; it != range.second; ++it)
      {
        if (edges[it->second].loop < 0 &&
          (next < 0 || edges[it->second].piece == edges[current].piece))
        {
          next = it->second;
        }
      }
      current = next;
    }
  }
  return edges;
}

} // namespace pattern
} // namespace developability
