#include "cut/VertexAdjacency.h"

#include <numeric>
#include <utility>

namespace developability
{
namespace cut
{

VertexAdjacency buildVertexAdjacency(const HalfedgeMesh& connectivity)
{
  const Index nV = connectivity.numberOfVertices();
  const Index nE = connectivity.numberOfEdges();
  std::vector<Index> adjacencyOffsets(static_cast<size_t>(nV) + 1, 0);
  for (Index e = 0; e < nE; ++e)
  {
    ++adjacencyOffsets[connectivity.tail(2 * e) + 1];
    ++adjacencyOffsets[connectivity.head(2 * e) + 1];
  }
  std::partial_sum(adjacencyOffsets.begin(), adjacencyOffsets.end(), adjacencyOffsets.begin());
  std::vector<Index> adjacentEdge(static_cast<size_t>(2 * nE));
  {
    std::vector<Index> fill(adjacencyOffsets.begin(), adjacencyOffsets.end() - 1);
    for (Index e = 0; e < nE; ++e)
    {
      adjacentEdge[fill[connectivity.tail(2 * e)]++] = e;
      adjacentEdge[fill[connectivity.head(2 * e)]++] = e;
    }
  }
  return { std::move(adjacencyOffsets), std::move(adjacentEdge) };
}

} // namespace cut
} // namespace developability
