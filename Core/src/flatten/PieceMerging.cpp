#include "flatten/PieceMerging.h"
#include "flatten/Distortion.h"
#include "flatten/LayoutChecks.h"
#include "flatten/PieceMerger.h"
#include "flatten/Pieces.h"

#include "developability/mesh/HalfedgeMesh.h"
#include "developability/mesh/MeshGeometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <utility>
#include <vector>

namespace developability
{
namespace flatten
{
namespace merging
{

/// The angle of face @p f of @p mesh at its vertex @p v in @p layout.
double layoutAngle(const TriangleMesh& mesh, const Eigen::MatrixX2d& layout, Index f, Index v)
{
  int c = 0;
  while (mesh.faces(f, c) != v)
  {
    ++c;
  }
  const Eigen::RowVector2d a = layout.row(mesh.faces(f, (c + 1) % 3)) - layout.row(v);
  const Eigen::RowVector2d b = layout.row(mesh.faces(f, (c + 2) % 3)) - layout.row(v);
  return std::atan2(std::abs(a.x() * b.y() - a.y() * b.x()), a.dot(b));
}

PieceMerger::PieceMerger(
  const std::vector<Index>& identity, double tolerance, FlattenResult& result)
  : identity_(identity)
  , tolerance_(tolerance)
  , result_(result)
{
  const TriangleMesh& mesh = result.mesh;
  const Index nV = mesh.numberOfVertices();
  const HalfedgeMesh connectivity(mesh.faces, nV);
  const PieceSet set = findPieces(mesh, connectivity);
  const FaceGeometry geometry = computeFaceGeometry(mesh.vertices, mesh.faces);
  normals_ = geometry.normals;
  groups_.resize(set.pieces.size());
  for (size_t p = 0; p < set.pieces.size(); ++p)
  {
    Group& group = groups_[p];
    group.faces = set.pieces[p].faces;
    group.loop = set.pieces[p].boundary;
    group.smallestFace = *std::min_element(group.faces.begin(), group.faces.end());
    const Index piece = result.patchId[group.smallestFace];
    group.closingCorrection = result.closingCorrection[piece];
    group.crossings = result.boundaryCrossings[piece];
    for (const Index f : group.faces)
    {
      group.area += geometry.areas[f];
      const TriangleMap map = measureTriangleMap(mesh, result.layout, f);
      if (map.areaRatio > 0.0) // a flipped triangle sets no bound
      {
        group.worstLogArea = std::max(group.worstLogArea, std::abs(0.5 * std::log(map.areaRatio)));
        group.worstQuasiConformal = std::max(group.worstQuasiConformal, map.quasiConformal);
      }
    }
  }
  facesAt_.resize(static_cast<size_t>(nV));
  for (Index f = 0; f < mesh.numberOfFaces(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      facesAt_[mesh.faces(f, c)].push_back(f);
    }
  }
  removed_.assign(static_cast<size_t>(nV), 0);
}

std::vector<Arc> PieceMerger::arcsOf(Index s) const
{
  const Group& group = groups_[s];
  const Index n = static_cast<Index>(group.loop.size());
  const auto larger = [&](Index g)
  {
    return std::make_pair(groups_[g].area, groups_[g].smallestFace) >
      std::make_pair(group.area, group.smallestFace);
  };
  // Per loop edge j (loop[j] → loop[j+1]): the edge of another piece it is a copy of.
  std::vector<std::pair<Index, Index>> match(static_cast<size_t>(n), { -1, -1 });
  for (Index j = 0; j < n; ++j)
  {
    const Index a = identityOf(loopVertex(group, j)), b = identityOf(loopVertex(group, j + 1));
    const auto found = loopEdges_.find({ b, a });
    if (a == b || found == loopEdges_.end() || found->second.size() != 1)
    {
      continue; // none, or ambiguous
    }
    const auto [g, m] = found->second.front();
    if (g != s && groups_[g].alive && !touched_[g] && groups_[g].crossings == 0 && larger(g))
    {
      match[j] = { g, m };
    }
  }
  const auto continues = [&](Index j)
  { // does edge j+1 continue the run of edge j?
    const auto& here = match[j];
    const auto& next = match[(j + 1) % n];
    const Index nB = static_cast<Index>(groups_[std::max<Index>(here.first, 0)].loop.size());
    return here.first >= 0 && next.first == here.first &&
      next.second == ((here.second - 1) % nB + nB) % nB;
  };
  std::vector<Arc> best; // per partner, the longest arc
  for (Index j = 0; j < n; ++j)
  {
    if (match[j].first < 0 || continues((j - 1 + n) % n))
    {
      continue; // not the start of a run
    }
    Arc arc{ match[j].first, j, match[j].second, 0, 0.0 };
    for (Index k = j; arc.edges < n; k = (k + 1) % n)
    {
      const Index u = loopVertex(group, k), w = loopVertex(group, k + 1);
      arc.length += (result_.mesh.vertices.row(u) - result_.mesh.vertices.row(w)).norm();
      ++arc.edges;
      if (!continues(k))
      {
        break;
      }
    }
    const auto same = std::find_if(
      best.begin(), best.end(), [&](const Arc& other) { return other.partner == arc.partner; });
    if (same == best.end())
    {
      best.push_back(arc);
    }
    else if (arc.length > same->length)
    {
      *same = arc;
    }
  }
  std::sort(best.begin(), best.end(),
    [](const Arc& a, const Arc& b)
    { return a.length != b.length ? a.length > b.length : a.partner < b.partner; });
  return best;
}

Index PieceMerger::faceWithEdge(Index a, Index b) const
{
  for (const Index f : facesAt_[a])
  {
    for (int c = 0; c < 3; ++c)
    {
      if (result_.mesh.faces(f, c) == b)
      {
        return f;
      }
    }
  }
  return -1;
}

double PieceMerger::angleSum(Index v) const
{
  double sum = 0.0;
  for (const Index f : facesAt_[v])
  {
    sum += layoutAngle(result_.mesh, result_.layout, f, v);
  }
  return sum;
}

std::vector<Arc> PieceMerger::partsOf(Index s, const Arc& arc) const
{
  constexpr size_t maximumParts = 3;
  const Group& small = groups_[s];
  const Group& large = groups_[arc.partner];
  const Index k = std::min<Index>(arc.edges,
    std::min(static_cast<Index>(small.loop.size()), static_cast<Index>(large.loop.size())) - 1);
  // Arc positions 0 … k (edge i from position i to i + 1). A run ends at an inner vertex that
  // misfits and before an edge across which the two pieces' faces fold onto each other.
  std::vector<Arc> parts;
  Index start = 0;
  const auto close = [&](Index end)
  {
    if (end > start)
    {
      Arc part = arc;
      part.sStart = arc.sStart + start;
      part.bStart = arc.bStart - start;
      part.edges = end - start;
      part.length = 0.0;
      for (Index i = start; i < end; ++i)
      {
        part.length += (result_.mesh.vertices.row(loopVertex(small, arc.sStart + i)) -
          result_.mesh.vertices.row(loopVertex(small, arc.sStart + i + 1)))
                         .norm();
      }
      parts.push_back(part);
    }
  };
  for (Index i = 0; i < k; ++i)
  {
    if (foldsAcross(small, large, arc, i))
    {
      close(i);
      start = i + 1;
      continue;
    }
    if (i + 1 < k)
    {
      const double misfit = twoPi - angleSum(loopVertex(small, arc.sStart + i + 1)) -
        angleSum(loopVertex(large, arc.bStart - i));
      if (!(std::abs(misfit) <= tolerance_))
      {
        close(i + 1);
        start = i + 1;
      }
    }
  }
  close(k);
  std::stable_sort(
    parts.begin(), parts.end(), [](const Arc& a, const Arc& b) { return a.length > b.length; });
  if (parts.size() > maximumParts)
  {
    parts.resize(maximumParts);
  }
  return parts;
}

bool PieceMerger::tryMerge(Index s, const Arc& arc)
{
  Group& small = groups_[s];
  Group& large = groups_[arc.partner];
  const Index nS = static_cast<Index>(small.loop.size());
  const Index nB = static_cast<Index>(large.loop.size());
  const Index k = arc.edges;
  if (k >= nS || k >= nB || nS + nB - 2 * k < 3)
  {
    return false; // the arc is a whole loop: gluing would not leave a disk
  }
  // The arc's vertices: sArc[i] (small piece) is a copy of bArc[i] (large piece), i = 0 … k.
  std::vector<Index> sArc(static_cast<size_t>(k + 1)), bArc(static_cast<size_t>(k + 1));
  for (Index i = 0; i <= k; ++i)
  {
    sArc[i] = loopVertex(small, arc.sStart + i);
    bArc[i] = loopVertex(large, arc.bStart + 1 - i);
  }
  Eigen::MatrixX2d& layout = result_.layout;
  // The rigid motion that fits the small piece's arc onto the large one's (least squares).
  Eigen::RowVector2d sCentre = Eigen::RowVector2d::Zero(), bCentre = Eigen::RowVector2d::Zero();
  for (Index i = 0; i <= k; ++i)
  {
    sCentre += layout.row(sArc[i]);
    bCentre += layout.row(bArc[i]);
  }
  sCentre /= static_cast<double>(k + 1);
  bCentre /= static_cast<double>(k + 1);
  double dotSum = 0.0, crossSum = 0.0;
  for (Index i = 0; i <= k; ++i)
  {
    const Eigen::RowVector2d p = layout.row(sArc[i]) - sCentre;
    const Eigen::RowVector2d q = layout.row(bArc[i]) - bCentre;
    dotSum += p.dot(q);
    crossSum += p.x() * q.y() - p.y() * q.x();
  }
  const double angle = std::atan2(crossSum, dotSum);
  Eigen::Matrix2d rotation; // applied to row vectors: p ↦ p Rᵀ
  rotation << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);

  // The trial: the small piece moved, its arc faces pointing to the large piece's vertices.
  TriangleMesh& mesh = result_.mesh;
  std::vector<Index> sVertices;
  for (const Index f : small.faces)
  {
    for (int c = 0; c < 3; ++c)
    {
      sVertices.push_back(mesh.faces(f, c));
    }
  }
  std::sort(sVertices.begin(), sVertices.end());
  sVertices.erase(std::unique(sVertices.begin(), sVertices.end()), sVertices.end());
  Eigen::MatrixX2d savedPositions(static_cast<Index>(sVertices.size()), 2);
  for (size_t i = 0; i < sVertices.size(); ++i)
  {
    savedPositions.row(static_cast<Index>(i)) = layout.row(sVertices[i]);
    layout.row(sVertices[i]) = (layout.row(sVertices[i]) - sCentre) * rotation.transpose() + bCentre;
  }
  struct Rewiring
  {
    Index face;
    int corner;
    Index vertex; // the small piece's
  };
  std::vector<Rewiring> rewired; // corners moved to the large piece's vertex
  std::vector<Index> changedFaces;
  for (Index i = 0; i <= k; ++i)
  {
    for (const Index f : facesAt_[sArc[i]])
    {
      for (int c = 0; c < 3; ++c)
      {
        if (mesh.faces(f, c) == sArc[i])
        {
          mesh.faces(f, c) = bArc[i];
          rewired.push_back({ f, c, sArc[i] });
        }
      }
      changedFaces.push_back(f);
    }
  }
  std::sort(changedFaces.begin(), changedFaces.end());
  changedFaces.erase(std::unique(changedFaces.begin(), changedFaces.end()), changedFaces.end());
  const auto undo = [&]()
  {
    for (const Rewiring& r : rewired)
    {
      mesh.faces(r.face, r.corner) = r.vertex;
    }
    for (size_t i = 0; i < sVertices.size(); ++i)
    {
      layout.row(sVertices[i]) = savedPositions.row(static_cast<Index>(i));
    }
  };

  // The triangles next to the arc: no flip, no distortion beyond the worse piece's or tolerance.
  const double logAreaBound = std::max({ small.worstLogArea, large.worstLogArea, tolerance_ });
  const double quasiConformalBound = std::max(
    { small.worstQuasiConformal, large.worstQuasiConformal, std::exp(2.0 * tolerance_) });
  double worstLogArea = 0.0, worstQuasiConformal = 1.0;
  for (const Index f : changedFaces)
  {
    const TriangleMap map = measureTriangleMap(mesh, layout, f);
    const double logArea = map.areaRatio > 0.0 ? std::abs(0.5 * std::log(map.areaRatio))
                                               : std::numeric_limits<double>::infinity();
    if (!(logArea <= logAreaBound) || !(map.quasiConformal <= quasiConformalBound))
    {
      undo();
      return false;
    }
    worstLogArea = std::max(worstLogArea, logArea);
    worstQuasiConformal = std::max(worstQuasiConformal, map.quasiConformal);
  }
  // The angles around the welded vertices: 2π inside the arc, less at its ends.
  for (Index i = 0; i <= k; ++i)
  {
    double sum = 0.0;
    for (const Index f : facesAt_[bArc[i]])
    {
      sum += layoutAngle(mesh, layout, f, bArc[i]);
    }
    for (const Index f : facesAt_[sArc[i]])
    {
      sum += layoutAngle(mesh, layout, f, bArc[i]);
    }
    const bool inside = i > 0 && i < k;
    if (inside ? std::abs(sum - twoPi) > 1e-6 : !(sum < twoPi - 1e-9))
    {
      undo();
      return false;
    }
  }
  // The merged boundary: the large loop from bArc[0] to bArc[k], then the small loop from
  // after sArc[k] to before sArc[0].
  std::vector<Index> loop;
  loop.reserve(static_cast<size_t>(nS + nB - 2 * k));
  for (Index m = 0; m <= nB - k; ++m)
  {
    loop.push_back(loopVertex(large, arc.bStart + 1 + m));
  }
  for (Index m = k + 1; m < nS; ++m)
  {
    loop.push_back(loopVertex(small, arc.sStart + m));
  }
  if (!boundaryCrossings(loop, layout).empty())
  {
    undo();
    return false;
  }

  // Kept.
  for (Index i = 0; i <= k; ++i)
  {
    weldVertex(sArc[i], bArc[i]);
  }
  large.faces.insert(large.faces.end(), small.faces.begin(), small.faces.end());
  large.loop = std::move(loop);
  large.area += small.area;
  large.smallestFace = std::min(large.smallestFace, small.smallestFace);
  large.worstLogArea = std::max({ large.worstLogArea, small.worstLogArea, worstLogArea });
  large.worstQuasiConformal =
    std::max({ large.worstQuasiConformal, small.worstQuasiConformal, worstQuasiConformal });
  large.closingCorrection = std::max(large.closingCorrection, small.closingCorrection);
  retire(s, arc.partner);
  return true;
}

std::vector<Index> PieceMerger::indexLoopEdges()
{
  const Index numberOfGroups = static_cast<Index>(groups_.size());
  loopEdges_.clear();
  std::vector<Index> order;
  for (Index g = 0; g < numberOfGroups; ++g)
  {
    const Group& group = groups_[g];
    if (!group.alive || group.crossings > 0)
    {
      continue;
    }
    order.push_back(g);
    for (Index m = 0; m < static_cast<Index>(group.loop.size()); ++m)
    {
      loopEdges_[{ identityOf(loopVertex(group, m)), identityOf(loopVertex(group, m + 1)) }]
        .emplace_back(g, m);
    }
  }
  std::sort(order.begin(), order.end(),
    [&](Index a, Index b)
    {
      return std::make_pair(groups_[a].area, groups_[a].smallestFace) <
        std::make_pair(groups_[b].area, groups_[b].smallestFace);
    });
  touched_.assign(static_cast<size_t>(numberOfGroups), 0);
  return order;
}

Index PieceMerger::mergePass()
{
  const std::vector<Index> order = indexLoopEdges();
  Index merges = 0;
  for (const Index s : order)
  {
    if (touched_[s])
    {
      continue;
    }
    bool merged = false;
    for (const Arc& arc : arcsOf(s))
    {
      for (const Arc& part : partsOf(s, arc))
      {
        if (tryMerge(s, part))
        {
          merged = true;
          break;
        }
      }
      if (merged)
      {
        ++merges;
        break;
      }
    }
  }
  return merges;
}

void PieceMerger::finish()
{
  TriangleMesh& mesh = result_.mesh;
  const Index nV = mesh.numberOfVertices();
  std::vector<Index> newIndex(static_cast<size_t>(nV), -1);
  Index kept = 0;
  for (Index v = 0; v < nV; ++v)
  {
    if (!removed_[v])
    {
      newIndex[v] = kept++;
    }
  }
  Eigen::MatrixX3d vertices(kept, 3);
  Eigen::MatrixX2d layout(kept, 2);
  std::vector<Index> originalVertex(static_cast<size_t>(kept));
  for (Index v = 0; v < nV; ++v)
  {
    if (newIndex[v] >= 0)
    {
      vertices.row(newIndex[v]) = mesh.vertices.row(v);
      layout.row(newIndex[v]) = result_.layout.row(v);
      originalVertex[newIndex[v]] = result_.originalVertex[v];
    }
  }
  for (Index f = 0; f < mesh.numberOfFaces(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      mesh.faces(f, c) = newIndex[mesh.faces(f, c)];
    }
  }
  mesh.vertices = std::move(vertices);
  result_.layout = std::move(layout);
  result_.originalVertex = std::move(originalVertex);

  std::vector<Index> alive;
  for (Index g = 0; g < static_cast<Index>(groups_.size()); ++g)
  {
    if (groups_[g].alive)
    {
      alive.push_back(g);
    }
  }
  std::sort(alive.begin(), alive.end(),
    [&](Index a, Index b) { return groups_[a].smallestFace < groups_[b].smallestFace; });
  result_.numberOfPieces = static_cast<Index>(alive.size());
  result_.closingCorrection.assign(alive.size(), 0.0);
  result_.boundaryCrossings.assign(alive.size(), 0);
  result_.overlappingPieces = 0;
  for (Index p = 0; p < result_.numberOfPieces; ++p)
  {
    const Group& group = groups_[alive[p]];
    for (const Index f : group.faces)
    {
      result_.patchId[f] = p;
    }
    result_.closingCorrection[p] = group.closingCorrection;
    result_.boundaryCrossings[p] = group.crossings;
    result_.overlappingPieces += group.crossings > 0 ? 1 : 0;
  }
}
} // namespace merging


Index mergeNeighbouringPieces(const std::vector<Index>& identity, double tolerance,
  double reflattenBudget, BoundaryMode mode, FlattenResult& result)
{
  if (result.numberOfPieces < 2)
  {
    return 0;
  }
  merging::PieceMerger merger(identity, tolerance, result);
  Index merges = 0;
  const auto rigidPasses = [&]()
  {
    for (Index pass = merger.mergePass(); pass > 0; pass = merger.mergePass())
    {
      merges += pass;
    }
  };
  rigidPasses();
  if (reflattenBudget > 0.0)
  {
    for (Index pass = merger.reflattenPass(reflattenBudget, mode); pass > 0;
         pass = merger.reflattenPass(reflattenBudget, mode))
    {
      merges += pass;
      rigidPasses();
    }
  }
  merger.finish();
  return merges;
}

} // namespace flatten
} // namespace developability
