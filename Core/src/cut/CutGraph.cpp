#include "cut/CutGraph.h"
#include "mesh/DisjointSets.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

namespace developability
{
namespace cut
{

EdgeWeights computeEdgeWeights(const TriangleMesh& mesh, const HalfedgeMesh& connectivity,
  const Eigen::MatrixX3d& rulingDirection, const SeamCutOptions& options)
{
  const Index nE = connectivity.numberOfEdges();
  std::vector<double> edgeLength(static_cast<size_t>(nE));
  std::vector<double> weight(static_cast<size_t>(nE));
  for (Index e = 0; e < nE; ++e)
  {
    const Index a = connectivity.tail(2 * e);
    const Index b = connectivity.head(2 * e);
    const Eigen::Vector3d d = (mesh.vertices.row(b) - mesh.vertices.row(a)).transpose();
    const double length = d.norm();
    edgeLength[e] = length;
    // Alignment |cos| with the ruling at each end; 0.5 (a random direction's mean) where a
    // vertex has no ruling.
    double alignment = 0.0;
    for (const Index v : { a, b })
    {
      double cosine = 0.5;
      if (rulingDirection.rows() != 0 && length > 0.0)
      {
        const double rulingLength = rulingDirection.row(v).norm();
        if (rulingLength > 1e-12)
        {
          cosine = std::abs(rulingDirection.row(v).dot(d.transpose())) / (rulingLength * length);
          cosine = std::min(cosine, 1.0);
        }
      }
      alignment += 0.5 * cosine;
    }
    weight[e] = length * (options.lengthWeight + options.rulingWeight * (1.0 - alignment));
  }
  return { std::move(edgeLength), std::move(weight) };
}

ShortestPathForest shortestPathForest(const HalfedgeMesh& connectivity,
  const VertexAdjacency& adjacency, const std::vector<double>& weight,
  const std::vector<char>& isSource)
{
  const Index nV = connectivity.numberOfVertices();
  const Index nE = connectivity.numberOfEdges();
  const double infinity = std::numeric_limits<double>::infinity();
  std::vector<double> distance(static_cast<size_t>(nV), infinity);
  std::vector<Index> parentEdge(static_cast<size_t>(nV), -1);
  using Entry = std::pair<double, Index>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  for (Index v = 0; v < nV; ++v)
  {
    if (isSource[v])
    {
      distance[v] = 0.0;
      queue.emplace(0.0, v);
    }
  }
  while (!queue.empty())
  {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > distance[v])
    {
      continue;
    }
    for (Index k = adjacency.offsets[v]; k < adjacency.offsets[v + 1]; ++k)
    {
      const Index e = adjacency.edge[k];
      const Index u = otherEnd(connectivity, e, v);
      const double candidate = d + weight[e];
      if (candidate < distance[u])
      {
        distance[u] = candidate;
        parentEdge[u] = e;
        queue.emplace(candidate, u);
      }
    }
  }
  std::vector<char> inTree(static_cast<size_t>(nE), 0);
  for (Index v = 0; v < nV; ++v)
  {
    if (parentEdge[v] >= 0)
    {
      inTree[parentEdge[v]] = 1;
    }
  }
  return { std::move(distance), std::move(parentEdge), std::move(inTree) };
}

std::vector<char> treeCotreeCut(const HalfedgeMesh& connectivity, const ShortestPathForest& forest,
  const std::vector<double>& weight, const std::vector<char>& seamCurves)
{
  const Index nF = connectivity.numberOfFaces();
  const Index nE = connectivity.numberOfEdges();
  const std::vector<double>& distance = forest.distance;
  const std::vector<Index>& parentEdge = forest.parentEdge;
  std::vector<Index> candidates;
  for (Index e = 0; e < nE; ++e)
  {
    if (!forest.inTree[e] && !connectivity.isBoundaryEdge(e) && !seamCurves[e])
    {
      candidates.push_back(e);
    }
  }
  const auto sigma = [&](Index e)
  { return distance[connectivity.tail(2 * e)] + weight[e] + distance[connectivity.head(2 * e)]; };
  std::sort(candidates.begin(), candidates.end(),
    [&](Index a, Index b)
    {
      const double sa = sigma(a), sb = sigma(b);
      return sa != sb ? sa > sb : a < b;
    });
  DisjointSets dualSets(nF);
  std::vector<char> onCut = seamCurves;
  const auto markPathToSource = [&](Index v)
  {
    while (parentEdge[v] >= 0 && !onCut[parentEdge[v]])
    {
      onCut[parentEdge[v]] = 1;
      v = otherEnd(connectivity, parentEdge[v], v);
    }
  };
  for (const Index e : candidates)
  {
    if (dualSets.unite(connectivity.face(2 * e), connectivity.face(2 * e + 1)))
    {
      continue; // a dual tree edge: stays uncut
    }
    onCut[e] = 1;
    markPathToSource(connectivity.tail(2 * e));
    markPathToSource(connectivity.head(2 * e));
  }
  return onCut;
}

void completeSmallCuts(const HalfedgeMesh& connectivity, const VertexAdjacency& adjacency,
  const std::vector<double>& weight, const MeshComponents& components,
  const std::vector<char>& isSource, std::vector<char>& onCut)
{
  const Index nV = connectivity.numberOfVertices();
  const Index nF = connectivity.numberOfFaces();
  const Index nE = connectivity.numberOfEdges();
  const std::vector<Index>& vertexComponent = components.vertexComponent;
  const std::vector<char>& componentHasBoundary = components.componentHasBoundary;
  std::vector<Index> componentCutEdges(static_cast<size_t>(nF), 0);
  std::vector<Index> componentSomeCutEdge(static_cast<size_t>(nF), -1);
  for (Index e = 0; e < nE; ++e)
  {
    if (onCut[e])
    {
      const Index c = vertexComponent[connectivity.tail(2 * e)];
      ++componentCutEdges[c];
      componentSomeCutEdge[c] = e;
    }
  }
  const auto cheapestEdgeAt = [&](Index v, Index excludedVertex)
  {
    Index best = -1;
    for (Index k = adjacency.offsets[v]; k < adjacency.offsets[v + 1]; ++k)
    {
      const Index e = adjacency.edge[k];
      if (onCut[e] || otherEnd(connectivity, e, v) == excludedVertex)
      {
        continue;
      }
      if (best < 0 || weight[e] < weight[best] || (weight[e] == weight[best] && e < best))
      {
        best = e;
      }
    }
    return best;
  };
  for (Index v = 0; v < nV; ++v)
  {
    const Index c = vertexComponent[v];
    if (c < 0 || componentHasBoundary[c] || componentCutEdges[c] >= 2 || !isSource[v])
    {
      continue;
    }
    // The component's first source: a puncture or the root (no boundary here).
    if (componentCutEdges[c] == 0)
    {
      const Index first = cheapestEdgeAt(v, -1);
      onCut[first] = 1;
      const Index middle = otherEnd(connectivity, first, v);
      onCut[cheapestEdgeAt(middle, v)] = 1;
    }
    else
    {
      const Index e = componentSomeCutEdge[c];
      const Index a = connectivity.tail(2 * e), b = connectivity.head(2 * e);
      const Index atA = cheapestEdgeAt(a, b), atB = cheapestEdgeAt(b, a);
      onCut[(weight[atB] < weight[atA] || (weight[atB] == weight[atA] && atB < atA)) ? atB : atA] =
        1;
    }
    componentCutEdges[c] = 2;
  }
}

} // namespace cut
} // namespace developability
