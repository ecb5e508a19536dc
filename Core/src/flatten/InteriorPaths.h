#pragma once
/// @file InteriorPaths.h
/// The cheapest path from a vertex of a piece through its interior to its boundary (private to
/// Core): the path that overlap splitting cuts between two crossing boundary segments and the one
/// a distortion slit follows differ only in their edge cost and in the boundary vertices they
/// may end at.

#include "developability/mesh/HalfedgeMesh.h"
#include "developability/mesh/TriangleMesh.h"

#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

namespace developability
{
namespace flatten
{

/// Dijkstra from @p source (interior or on the boundary) through interior vertices, over
/// non-boundary edges of cost @p edgeCost(v, u) ≥ 0, to the first vertex other than the source
/// that is either a boundary vertex @p acceptsEnd(u) accepts (the others are never entered) or
/// an interior vertex @p endsInside(u) marks; the path's halfedges (from that end back to the
/// source) are appended to @p path. Returns false when there is none.
/// Neighbours are visited counter-clockwise (for a boundary vertex from the one after the
/// boundary up to the boundary halfedge), ties broken by vertex number, so the path does not
/// depend on anything else.
template <typename EdgeCost, typename AcceptsEnd, typename EndsInside>
bool cheapestPathToEnd(const HalfedgeMesh& connectivity, Index source, EdgeCost edgeCost,
  AcceptsEnd acceptsEnd, EndsInside endsInside, std::vector<Index>& path)
{
  using Entry = std::pair<double, Index>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  // Per vertex, reset after every call: only the visited ones are touched.
  static thread_local std::vector<double> distance;
  static thread_local std::vector<Index> parentHalfedge;
  if (distance.size() != static_cast<size_t>(connectivity.numberOfVertices()))
  {
    distance.assign(static_cast<size_t>(connectivity.numberOfVertices()),
      std::numeric_limits<double>::infinity());
    parentHalfedge.assign(static_cast<size_t>(connectivity.numberOfVertices()), -1);
  }
  std::vector<Index> visited{ source };
  distance[source] = 0.0;
  queue.emplace(0.0, source);
  Index end = -1;
  while (!queue.empty())
  {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > distance[v])
    {
      continue;
    }
    if (v != source && (connectivity.isBoundaryVertex(v) || endsInside(v)))
    {
      end = v; // only accepted boundary vertices are ever queued
      break;
    }
    const Index start = connectivity.vertexHalfedge(v);
    for (Index h = start; !connectivity.isBoundaryHalfedge(h);)
    {
      if (!connectivity.isBoundaryEdge(connectivity.edge(h)))
      {
        const Index u = connectivity.head(h);
        const double candidate = d + edgeCost(v, u);
        if ((!connectivity.isBoundaryVertex(u) || acceptsEnd(u)) && candidate < distance[u])
        {
          if (std::isinf(distance[u]))
          {
            visited.push_back(u);
          }
          distance[u] = candidate;
          parentHalfedge[u] = h;
          queue.emplace(candidate, u);
        }
      }
      h = connectivity.rotateCounterClockwise(h);
      if (h == start)
      {
        break;
      }
    }
  }
  if (end >= 0)
  {
    for (Index v = end; v != source; v = connectivity.tail(parentHalfedge[v]))
    {
      path.push_back(parentHalfedge[v]);
    }
  }
  for (const Index v : visited)
  {
    distance[v] = std::numeric_limits<double>::infinity();
    parentHalfedge[v] = -1;
  }
  return end >= 0;
}

/// cheapestPathToEnd ending on the boundary only.
template <typename EdgeCost, typename AcceptsEnd>
bool cheapestPathToBoundary(const HalfedgeMesh& connectivity, Index source, EdgeCost edgeCost,
  AcceptsEnd acceptsEnd, std::vector<Index>& path)
{
  return cheapestPathToEnd(
    connectivity, source, edgeCost, acceptsEnd, [](Index) { return false; }, path);
}

} // namespace flatten
} // namespace developability
