#include "developability/cut/SeamCut.h"
#include "mesh/DisjointSets.h"

#include "developability/Errors.h"
#include "developability/mesh/HalfedgeMesh.h"
#include "developability/cut/MeshCut.h"
#include "developability/mesh/MeshGeometry.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <queue>
#include <stdexcept>
#include <string>
#include <utility>

namespace developability
{
namespace
{

void validateInput(const TriangleMesh& mesh, const Eigen::VectorXd& vertexEnergy,
  const Eigen::MatrixX3d& rulingDirection, const SeamCutOptions& options)
{
  MeshValidationReport report = validateTriangleMesh(mesh);
  report.zeroAreaFaces = 0; // a flowed mesh may carry a collapsed sliver; the cut does not care
  if (!report.isValid())
  {
    const std::string message = "invalid triangle mesh: " + report.describe();
    if (report.outOfRangeIndices || report.nonFiniteVertices || report.repeatedIndexFaces ||
      report.outOfScaleFaces)
    {
      throw InvalidInputError(message);
    }
    throw TopologyError(message);
  }
  if (vertexEnergy.size() != mesh.numberOfVertices())
  {
    throw InvalidInputError("vertexEnergy has " + std::to_string(vertexEnergy.size()) +
      " entries for " + std::to_string(mesh.numberOfVertices()) + " vertices");
  }
  if (!vertexEnergy.allFinite())
  {
    throw InvalidInputError("vertexEnergy has NaN or Inf entries");
  }
  if (rulingDirection.rows() != 0 && rulingDirection.rows() != mesh.numberOfVertices())
  {
    throw InvalidInputError("rulingDirection has " + std::to_string(rulingDirection.rows()) +
      " rows for " + std::to_string(mesh.numberOfVertices()) + " vertices");
  }
  if (!rulingDirection.allFinite())
  {
    throw InvalidInputError("rulingDirection has NaN or Inf entries");
  }
  if (!std::isfinite(options.energyThreshold) || options.energyThreshold < 0.0)
  {
    throw InvalidInputError("energyThreshold must be finite and non-negative");
  }
  if (std::isnan(options.angleDefectThreshold) || options.angleDefectThreshold < 0.0)
  {
    throw InvalidInputError("angleDefectThreshold must be non-negative");
  }
  if (!std::isfinite(options.lengthWeight) || !std::isfinite(options.rulingWeight) ||
    options.lengthWeight < 0.0 || options.rulingWeight < 0.0 ||
    options.lengthWeight + options.rulingWeight <= 0.0)
  {
    throw InvalidInputError(
      "lengthWeight and rulingWeight must be finite, non-negative and not both zero");
  }
}

} // namespace

SeamCutResult cutAlongSeams(const TriangleMesh& mesh, const Eigen::VectorXd& vertexEnergy,
  const Eigen::MatrixX3d& rulingDirection, const SeamCutOptions& options)
{
  validateInput(mesh, vertexEnergy, rulingDirection, options);
  SeamCutResult result;
  const Index nV = mesh.numberOfVertices();
  const Index nF = mesh.numberOfFaces();
  if (nF == 0)
  {
    result.mesh = mesh;
    result.originalVertex.resize(static_cast<size_t>(nV));
    std::iota(result.originalVertex.begin(), result.originalVertex.end(), 0);
    return result;
  }
  const HalfedgeMesh connectivity(mesh.faces, nV);
  const Index nE = connectivity.numberOfEdges();

  // --- vertex adjacency (CSR: neighbour, edge) -----------------------------------------------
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
  const auto otherEnd = [&](Index e, Index v)
  {
    const Index a = connectivity.tail(2 * e);
    return a == v ? connectivity.head(2 * e) : a;
  };

  // --- 1. edge weights w(e) = |e| (lengthWeight + rulingWeight (1 − a_e)) ---------------------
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

  // --- components and their boundaries -------------------------------------------------------
  DisjointSets faceSets(nF);
  for (Index e = 0; e < nE; ++e)
  {
    if (!connectivity.isBoundaryEdge(e))
    {
      faceSets.unite(connectivity.face(2 * e), connectivity.face(2 * e + 1));
    }
  }
  std::vector<Index> vertexComponent(static_cast<size_t>(nV), -1);
  std::vector<char> isBoundary(static_cast<size_t>(nV), 0);
  std::vector<char> componentHasBoundary(static_cast<size_t>(nF), 0); // indexed by face root
  for (Index v = 0; v < nV; ++v)
  {
    const Index h = connectivity.vertexHalfedge(v);
    if (h < 0)
    {
      continue;
    }
    vertexComponent[v] = faceSets.find(connectivity.face(h));
    isBoundary[v] = connectivity.isBoundaryVertex(v) ? 1 : 0;
    if (isBoundary[v])
    {
      componentHasBoundary[vertexComponent[v]] = 1;
    }
  }

  // --- punctures and sources ----------------------------------------------------------------
  const Eigen::VectorXd angleDefect = computeAngleDefects(
    computeFaceGeometry(mesh.vertices, mesh.faces), buildVertexStars(connectivity));
  std::vector<char> isSource(static_cast<size_t>(nV), 0);
  std::vector<char> componentHasSource(static_cast<size_t>(nF), 0);
  for (Index v = 0; v < nV; ++v)
  {
    if (vertexComponent[v] < 0)
    {
      continue;
    }
    if (!isBoundary[v] &&
      (vertexEnergy[v] > options.energyThreshold ||
        std::abs(angleDefect[v]) > options.angleDefectThreshold))
    {
      result.punctures.push_back(v);
      isSource[v] = 1;
    }
    if (isBoundary[v])
    {
      isSource[v] = 1;
    }
    if (isSource[v])
    {
      componentHasSource[vertexComponent[v]] = 1;
    }
  }
  // A closed component without puncture: its vertex of largest energy is the root.
  std::vector<Index> componentRoot(static_cast<size_t>(nF), -1);
  for (Index v = 0; v < nV; ++v)
  {
    const Index c = vertexComponent[v];
    if (c >= 0 && !componentHasSource[c] &&
      (componentRoot[c] < 0 || vertexEnergy[v] > vertexEnergy[componentRoot[c]]))
    {
      componentRoot[c] = v;
    }
  }
  for (Index c = 0; c < nF; ++c)
  {
    if (componentRoot[c] >= 0)
    {
      isSource[componentRoot[c]] = 1;
    }
  }

  // --- 2. multi-source Dijkstra: shortest-path forest ---------------------------------------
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
    for (Index k = adjacencyOffsets[v]; k < adjacencyOffsets[v + 1]; ++k)
    {
      const Index e = adjacentEdge[k];
      const Index u = otherEnd(e, v);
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

  // --- 3. maximum spanning dual tree by σ(e); the rest closes the cut paths -------------------
  std::vector<Index> candidates;
  for (Index e = 0; e < nE; ++e)
  {
    if (!inTree[e] && !connectivity.isBoundaryEdge(e))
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
  std::vector<char> onCut(static_cast<size_t>(nE), 0);
  const auto markPathToSource = [&](Index v)
  {
    while (parentEdge[v] >= 0 && !onCut[parentEdge[v]])
    {
      onCut[parentEdge[v]] = 1;
      v = otherEnd(parentEdge[v], v);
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

  // --- 4. closed components whose cut has fewer than two edges -------------------------------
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
    for (Index k = adjacencyOffsets[v]; k < adjacencyOffsets[v + 1]; ++k)
    {
      const Index e = adjacentEdge[k];
      if (onCut[e] || otherEnd(e, v) == excludedVertex)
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
      const Index middle = otherEnd(first, v);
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

  // --- 5. duplicate the cut vertices once per wedge ------------------------------------------
  EdgeCutResult cut = cutAlongEdges(mesh, connectivity, onCut);
  result.mesh = std::move(cut.mesh);
  result.originalVertex = std::move(cut.originalVertex);
  const Index nOut = result.mesh.numberOfVertices();

  // --- pieces and the disk check -------------------------------------------------------------
  DisjointSets pieceSets(nF);
  for (Index e = 0; e < nE; ++e)
  {
    if (!onCut[e] && !connectivity.isBoundaryEdge(e))
    {
      pieceSets.unite(connectivity.face(2 * e), connectivity.face(2 * e + 1));
    }
  }
  result.patchId.assign(static_cast<size_t>(nF), -1);
  std::vector<Index> pieceOfRoot(static_cast<size_t>(nF), -1);
  for (Index f = 0; f < nF; ++f)
  {
    const Index root = pieceSets.find(f); // the smallest face of the piece: ids by first face
    if (pieceOfRoot[root] < 0)
    {
      pieceOfRoot[root] = result.numberOfPieces++;
    }
    result.patchId[f] = pieceOfRoot[root];
  }
  {
    const HalfedgeMesh cut(result.mesh.faces, nOut); // cannot fail: wedges are manifold fans
    const Index pieces = result.numberOfPieces;
    std::vector<Index> euler(static_cast<size_t>(pieces), 0), loops(static_cast<size_t>(pieces), 0);
    for (Index f = 0; f < nF; ++f)
    {
      ++euler[result.patchId[f]];
    }
    for (Index w = 0; w < nOut; ++w)
    {
      const Index h = cut.vertexHalfedge(w);
      if (h >= 0)
      {
        ++euler[result.patchId[cut.face(h)]];
      }
    }
    std::vector<char> seen(static_cast<size_t>(cut.numberOfHalfedges()), 0);
    for (Index e = 0; e < cut.numberOfEdges(); ++e)
    {
      const Index h = cut.isBoundaryHalfedge(2 * e) ? 2 * e + 1 : 2 * e;
      --euler[result.patchId[cut.face(h)]];
    }
    for (Index h = 0; h < cut.numberOfHalfedges(); ++h)
    {
      if (!cut.isBoundaryHalfedge(h) || seen[h])
      {
        continue;
      }
      ++loops[result.patchId[cut.face(cut.twin(h))]];
      for (Index b = h; !seen[b]; b = cut.next(b))
      {
        seen[b] = 1;
      }
    }
    for (Index p = 0; p < pieces; ++p)
    {
      if (euler[p] != 1 || loops[p] != 1)
      {
        throw std::logic_error("internal error: seam cut piece " + std::to_string(p) +
          " is not a disk (Euler characteristic " + std::to_string(euler[p]) + ", " +
          std::to_string(loops[p]) + " boundary loops); please report this mesh");
      }
    }
  }

  // --- the cut as polylines -------------------------------------------------------------------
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
    for (Index k = adjacencyOffsets[v]; k < adjacencyOffsets[v + 1]; ++k)
    {
      const Index e = adjacentEdge[k];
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
      v = otherEnd(e, v);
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
  return result;
}

} // namespace developability
