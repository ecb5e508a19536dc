#pragma once
/// @file CutGraph.h
/// The cut graph of the seam cut (§4.4, steps 1–4 of SeamCut.h): edge weights that prefer the
/// rulings, the multi-source shortest-path forest, the tree–cotree closure of its cut paths and
/// the completion of closed components whose cut has fewer than two edges.

#include "cut/Punctures.h"
#include "cut/VertexAdjacency.h"

#include "developability/cut/SeamCut.h"
#include "developability/mesh/HalfedgeMesh.h"

#include <vector>

namespace developability
{
namespace cut
{

/// Per edge: its length |e| and its weight w(e).
struct EdgeWeights
{
  std::vector<double> length;
  std::vector<double> weight;
};

/// The shortest-path forest T from the sources.
struct ShortestPathForest
{
  std::vector<double> distance;  ///< per vertex d(v) to the nearest source
  std::vector<Index> parentEdge; ///< per vertex its edge towards the source, −1 at a source
  std::vector<char> inTree;      ///< per edge: in T
};

/// Step 1: w(e) = |e| (lengthWeight + rulingWeight (1 − a_e)) for every edge (§4.4).
EdgeWeights computeEdgeWeights(const TriangleMesh& mesh, const HalfedgeMesh& connectivity,
  const Eigen::MatrixX3d& rulingDirection, const SeamCutOptions& options);

/// Step 2: multi-source Dijkstra from @p isSource by @p weight, the forest T (§4.4).
ShortestPathForest shortestPathForest(const HalfedgeMesh& connectivity,
  const VertexAdjacency& adjacency, const std::vector<double>& weight,
  const std::vector<char>& isSource);

/// Step 3: tree–cotree; the edges not in T nor in the maximum spanning dual tree by σ(e), with
/// their paths through T to the sources, are the cut (per edge: on the cut) (§4.4). The edges
/// marked in @p seamCurves (step 0; both ends sources) are cut from the start and take no part.
std::vector<char> treeCotreeCut(const HalfedgeMesh& connectivity, const ShortestPathForest& forest,
  const std::vector<double>& weight, const std::vector<char>& seamCurves);

/// Step 4: cuts every closed component whose cut has fewer than two edges along its cheapest
/// path of two edges instead (§4.4).
void completeSmallCuts(const HalfedgeMesh& connectivity, const VertexAdjacency& adjacency,
  const std::vector<double>& weight, const MeshComponents& components,
  const std::vector<char>& isSource, std::vector<char>& onCut);

} // namespace cut
} // namespace developability
