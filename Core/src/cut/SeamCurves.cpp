#include "cut/SeamCurves.h"
#include "mesh/DisjointSets.h"

#include "developability/Errors.h"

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
namespace
{

/// The regions between candidate edges: faces joined across every other interior edge, with
/// their areas and the candidate edges on their border, merged by uncutting candidates.
class SeamRegions
{
public:
  SeamRegions(const HalfedgeMesh& connectivity, const Eigen::VectorXd& faceArea,
    const std::vector<char>& candidate)
    : connectivity_(connectivity)
    , sets_(connectivity.numberOfFaces())
    , area_(static_cast<size_t>(connectivity.numberOfFaces()), 0.0)
    , border_(static_cast<size_t>(connectivity.numberOfFaces()))
  {
    const Index nE = connectivity.numberOfEdges();
    for (Index e = 0; e < nE; ++e)
    {
      if (!connectivity.isBoundaryEdge(e) && !candidate[e])
      {
        sets_.unite(connectivity.face(2 * e), connectivity.face(2 * e + 1));
      }
    }
    for (Index f = 0; f < connectivity.numberOfFaces(); ++f)
    {
      area_[sets_.find(f)] += faceArea[f];
    }
    for (Index e = 0; e < nE; ++e)
    {
      if (candidate[e])
      {
        border_[sets_.find(connectivity.face(2 * e))].push_back(e);
        border_[sets_.find(connectivity.face(2 * e + 1))].push_back(e);
      }
    }
  }

  Index region(Index face) { return sets_.find(face); }
  double area(Index root) const { return area_[root]; }
  /// The two regions on the sides of edge @p e.
  std::pair<Index, Index> sides(Index e)
  {
    return { region(connectivity_.face(2 * e)), region(connectivity_.face(2 * e + 1)) };
  }

  /// The border candidates of region @p root that are still cut and have another region on the
  /// other side; the others are forgotten.
  std::vector<Index>& liveBorder(Index root, const std::vector<char>& cut)
  {
    std::vector<Index>& edges = border_[root];
    edges.erase(std::remove_if(edges.begin(), edges.end(),
                  [&](Index e)
                  {
                    const auto [a, b] = sides(e);
                    return !cut[e] || a == b;
                  }),
      edges.end());
    return edges;
  }

  /// Joins the regions on the two sides of @p e; returns the root of the union.
  Index merge(Index e)
  {
    const auto [a, b] = sides(e);
    sets_.unite(a, b);
    const Index root = std::min(a, b);
    const Index other = std::max(a, b);
    area_[root] += area_[other];
    std::vector<Index>& kept = border_[root];
    std::vector<Index>& moved = border_[other];
    if (kept.size() < moved.size())
    {
      kept.swap(moved);
    }
    kept.insert(kept.end(), moved.begin(), moved.end());
    moved.clear();
    moved.shrink_to_fit();
    return root;
  }

private:
  const HalfedgeMesh& connectivity_;
  DisjointSets sets_;
  std::vector<double> area_;
  std::vector<std::vector<Index>> border_;
};

} // namespace

std::vector<char> extractSeamCurves(const HalfedgeMesh& connectivity,
  const Eigen::VectorXd& faceArea, const Eigen::VectorXd& angleDefect,
  const MeshComponents& components, const SeamCutOptions& options,
  const std::function<bool()>& shouldAbort)
{
  const Index nV = connectivity.numberOfVertices();
  const Index nF = connectivity.numberOfFaces();
  const Index nE = connectivity.numberOfEdges();
  const double infinity = std::numeric_limits<double>::infinity();

  // Curved vertices: interior, |Ω| above the threshold (those SeamCut.h's punctures include).
  std::vector<char> curved(static_cast<size_t>(nV), 0);
  for (Index v = 0; v < nV; ++v)
  {
    curved[v] = isCurvedVertex(components, angleDefect, options.angleDefectThreshold, v) ? 1 : 0;
  }
  // Candidates and their strength: the smaller |Ω| of the curved ends (a boundary end is no
  // weaker than the curved one).
  std::vector<char> cut(static_cast<size_t>(nE), 0);
  std::vector<double> strength(static_cast<size_t>(nE), 0.0);
  for (Index e = 0; e < nE; ++e)
  {
    if (connectivity.isBoundaryEdge(e))
    {
      continue;
    }
    const Index a = connectivity.tail(2 * e);
    const Index b = connectivity.head(2 * e);
    const auto usable = [&](Index v) { return curved[v] || components.isBoundary[v]; };
    if (!(curved[a] || curved[b]) || !usable(a) || !usable(b))
    {
      continue;
    }
    cut[e] = 1;
    const double sa = curved[a] ? std::abs(angleDefect[a]) : infinity;
    const double sb = curved[b] ? std::abs(angleDefect[b]) : infinity;
    strength[e] = std::min(sa, sb);
  }

  // Component areas (components are named by a face root; each face's via its first vertex).
  std::vector<double> componentArea(static_cast<size_t>(nF), 0.0);
  std::vector<Index> faceComponent(static_cast<size_t>(nF));
  for (Index f = 0; f < nF; ++f)
  {
    faceComponent[f] = components.vertexComponent[connectivity.tail(connectivity.faceHalfedge(f))];
    componentArea[faceComponent[f]] += faceArea[f];
  }

  // Merge the small regions, smallest first (ties by root), each into its largest neighbour.
  SeamRegions regions(connectivity, faceArea, cut);
  const auto isSmall = [&](Index root)
  { return regions.area(root) < options.minimumPieceAreaFraction * componentArea[faceComponent[root]]; };
  using Entry = std::pair<double, Index>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  for (Index f = 0; f < nF; ++f)
  {
    if (regions.region(f) == f && isSmall(f))
    {
      queue.emplace(regions.area(f), f);
    }
  }
  for (std::size_t popped = 1; !queue.empty(); ++popped)
  {
    if (popped % 4096 == 0 && shouldAbort && shouldAbort())
    {
      throw OperationAborted("aborted while cutting");
    }
    const auto [area, root] = queue.top();
    queue.pop();
    if (regions.region(root) != root || regions.area(root) != area)
    {
      continue; // merged since it was queued
    }
    const std::vector<Index>& border = regions.liveBorder(root, cut);
    if (border.empty())
    {
      continue; // a whole small component, or enclosed by the boundary alone
    }
    // Into the largest neighbour (so that the cells of a band of curved vertices join the
    // patches on either side rather than each other), across the weakest edge shared with it.
    Index chosen = -1;
    double chosenArea = 0.0;
    for (const Index e : border)
    {
      const auto [a, b] = regions.sides(e);
      const double neighbourArea = regions.area(a == root ? b : a);
      if (chosen < 0 || neighbourArea > chosenArea ||
        (neighbourArea == chosenArea &&
          (strength[e] < strength[chosen] || (strength[e] == strength[chosen] && e < chosen))))
      {
        chosen = e;
        chosenArea = neighbourArea;
      }
    }
    cut[chosen] = 0;
    const Index merged = regions.merge(chosen);
    if (isSmall(merged))
    {
      queue.emplace(regions.area(merged), merged);
    }
  }

  // Candidates inside one region are slits, not seams between patches: dropped (their curved
  // vertices stay punctures).
  for (Index e = 0; e < nE; ++e)
  {
    if (cut[e])
    {
      const auto [a, b] = regions.sides(e);
      cut[e] = a != b ? 1 : 0;
    }
  }
  return cut;
}

} // namespace cut
} // namespace developability
