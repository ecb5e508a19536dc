#pragma once
/// @file VertexAdjacency.h
/// The edges around every vertex of a halfedge mesh in compressed rows, as the seam cut (§4.4)
/// walks them: the shortest-path forest, the completion of small cuts and the seam polylines.

#include "developability/mesh/HalfedgeMesh.h"

#include <vector>

namespace developability
{
namespace cut
{

/// Vertex → incident edges (CSR: the edges of v are edge[offsets[v]] … edge[offsets[v + 1] − 1],
/// in increasing order).
struct VertexAdjacency
{
  std::vector<Index> offsets; ///< #V + 1 entries
  std::vector<Index> edge;    ///< 2 #E entries
};

/// The incident edges of every vertex of @p connectivity (§4.4).
VertexAdjacency buildVertexAdjacency(const HalfedgeMesh& connectivity);

/// The end of edge @p e that is not @p v (§4.4).
inline Index otherEnd(const HalfedgeMesh& connectivity, Index e, Index v)
{
  const Index a = connectivity.tail(2 * e);
  return a == v ? connectivity.head(2 * e) : a;
}

} // namespace cut
} // namespace developability
