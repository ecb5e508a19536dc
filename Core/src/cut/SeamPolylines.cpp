#include "cut/SeamPolylines.h"

#include <utility>

namespace developability
{
namespace cut
{

void extractSeamPolylines(const HalfedgeMesh& connectivity, const VertexAdjacency& adjacency,
  const std::vector<char>& onCut, const std::vector<double>& edgeLength,
  const std::vector<char>& isBoundary, SeamCutResult& result)
{
  const Index nV = connectivity.numberOfVertices();
  const Index nE = connectivity.numberOfEdges();
  std::vector<Index> cutDegree(static_cast<size_t>(nV), 0);
  for (Index e = 0; e < nE; ++e)
  {
    if (onCut[e])
    {
      ++result.cutEdges;
      result.seamLength += edgeLength[e];
      ++cutDegree[connectivity.tail(2 * e)];
      ++cutDegree[connectivity.head(2 * e)];
    }
  }
  std::vector<char> walked(static_cast<size_t>(nE), 0);
  const auto isNode = [&](Index v) { return cutDegree[v] != 2 || isBoundary[v]; };
  const auto nextCutEdge = [&](Index v)
  {
    for (Index k = adjacency.offsets[v]; k < adjacency.offsets[v + 1]; ++k)
    {
      const Index e = adjacency.edge[k];
      if (onCut[e] && !walked[e])
      {
        return e;
      }
    }
    return Index(-1);
  };
  const auto walkFrom = [&](Index v, Index e)
  {
    std::vector<Index> polyline{ v };
    double length = 0.0;
    while (true)
    {
      walked[e] = 1;
      length += edgeLength[e];
      v = otherEnd(connectivity, e, v);
      polyline.push_back(v);
      if (isNode(v) || v == polyline.front())
      {
        break;
      }
      e = nextCutEdge(v);
      if (e < 0)
      {
        break;
      }
    }
    result.seams.push_back(std::move(polyline));
    result.seamLengths.push_back(length);
  };
  for (int pass = 0; pass < 2; ++pass) // paths between nodes first, then node-free loops
  {
    for (Index v = 0; v < nV; ++v)
    {
      if (pass == 0 && !isNode(v))
      {
        continue;
      }
      for (Index e = nextCutEdge(v); e >= 0; e = nextCutEdge(v))
      {
        walkFrom(v, e);
      }
    }
  }
}

} // namespace cut
} // namespace developability
