#pragma once
/// @file PieceMerger.h
/// The state of piece merging (PieceMerging.h), private to Core: the pieces being merged with
/// their boundary loops, and the passes of its two stages. PieceMerging.cpp holds the rigid
/// stage and the driver, PieceReflattening.cpp the second stage (a piece flattened again
/// together with a neighbour).

#include "developability/flatten/Flatten.h"
#include "developability/mesh/MeshGeometry.h"

#include <cstdint>
#include <functional>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace developability
{
namespace flatten
{
namespace merging
{

constexpr double twoPi = 6.283185307179586;

/// A piece while merging: its faces, its counter-clockwise boundary loop (vertices of the mesh
/// as it is being welded), and what the acceptance of a merge compares with.
struct Group
{
  std::vector<Index> faces;
  std::vector<Index> loop;
  double area = 0.0;
  Index smallestFace = 0;
  double worstLogArea = 0.0;         ///< max |½ log area ratio| over its triangles
  double worstQuasiConformal = 1.0;  ///< max σ₁/σ₂ over its triangles
  double closingCorrection = 0.0;
  Index crossings = 0;               ///< boundary crossings (such a piece is left alone)
  bool alive = true;
};

/// An arc shared by piece S (the smaller) and piece B: S's loop edges at positions sStart …
/// sStart+edges−1 are copies of B's loop edges at positions bStart, bStart−1, …, reversed
/// (consistently oriented disks run along a common seam in opposite directions).
struct Arc
{
  Index partner = -1;
  Index sStart = 0;
  Index bStart = 0;
  Index edges = 0;
  double length = 0.0;
};

struct EdgeKeyHash
{
  size_t operator()(const std::pair<Index, Index>& key) const
  {
    return std::hash<std::uint64_t>()(
      (static_cast<std::uint64_t>(static_cast<std::uint32_t>(key.first)) << 32) |
      static_cast<std::uint32_t>(key.second));
  }
};

/// The angle of face @p f of @p mesh at its vertex @p v in @p layout.
double layoutAngle(const TriangleMesh& mesh, const Eigen::MatrixX2d& layout, Index f, Index v);

/// Piece merging over result (see mergeNeighbouringPieces).
class PieceMerger
{
public:
  PieceMerger(const std::vector<Index>& identity, double tolerance, FlattenResult& result);
  /// One pass over the pieces, smallest first; returns the merges made.
  Index mergePass();
  /// One pass of the second stage over the pieces, smallest first: each is flattened again together with a neighbour (see
  /// mergeNeighbouringPieces); returns the merges made.
  Index reflattenPass(double budget, BoundaryMode mode);
  /// result's vertices without the welded ones, its pieces renumbered by their smallest face.
  void finish();

private:
  Index identityOf(Index v) const { return identity_[result_.originalVertex[v]]; }
  Index loopVertex(const Group& g, Index position) const
  {
    const Index n = static_cast<Index>(g.loop.size());
    return g.loop[((position % n) + n) % n];
  }
  /// The longest arc that piece @p s shares with each larger neighbour, longest first.
  std::vector<Arc> arcsOf(Index s) const;
  /// The sub-arcs of @p arc (of piece @p s) to try, longest first: the whole arc when the layout
  /// angles of the two pieces add up to 2π (within tolerance) at each of its inner vertices,
  /// otherwise the runs between the vertices where they do not (gluing there would bend the
  /// pattern), at most maximumParts; never the whole loop of either piece.
  std::vector<Arc> partsOf(Index s, const Arc& arc) const;
  /// The layout angles of the faces around @p v.
  double angleSum(Index v) const;
  /// The face with the (boundary) edge from @p a to @p b, −1 when there is none.
  Index faceWithEdge(Index a, Index b) const;
  /// Do the faces of @p small and @p large fold onto each other (N·N < foldNormalCosine) across
  /// edge @p i of @p arc (or is one of them missing)?
  bool foldsAcross(const Group& small, const Group& large, const Arc& arc, Index i) const
  {
    const Index sFace =
      faceWithEdge(loopVertex(small, arc.sStart + i), loopVertex(small, arc.sStart + i + 1));
    const Index bFace =
      faceWithEdge(loopVertex(large, arc.bStart + 1 - i), loopVertex(large, arc.bStart - i));
    return sFace < 0 || bFace < 0 ||
      normals_.row(sFace).dot(normals_.row(bFace)) < foldNormalCosine;
  }
  /// Vertex @p from (of a piece being merged) becomes @p to: removed, its faces now around @p to.
  void weldVertex(Index from, Index to)
  {
    removed_[from] = 1;
    facesAt_[to].insert(facesAt_[to].end(), facesAt_[from].begin(), facesAt_[from].end());
    facesAt_[from].clear();
  }
  /// Piece @p s is now part of piece @p partner: both done for this pass.
  void retire(Index s, Index partner)
  {
    groups_[s].alive = false;
    groups_[s].faces.clear();
    groups_[s].loop.clear();
    touched_[s] = 1;
    touched_[partner] = 1;
  }
  /// Moves piece @p s onto arc.partner, welds the arc and keeps it when acceptable.
  bool tryMerge(Index s, const Arc& arc);
  /// Welds piece @p s to arc.partner along the whole arc, flattens the union again and keeps it
  /// when it stays within @p budget (mean |log σ|; max 10 × budget) without crossing or flip;
  /// a union rejected before (rejectedUnions_) is not flattened again.
  bool tryReflatten(Index s, const Arc& arc, double budget, BoundaryMode mode);
  /// The loop edges of the live pieces that do not overlap, by the identities of their ends;
  /// returns those pieces, smallest first.
  std::vector<Index> indexLoopEdges();

  const std::vector<Index>& identity_;
  const double tolerance_;
  FlattenResult& result_;
  std::vector<Group> groups_;
  std::vector<std::vector<Index>> facesAt_; ///< per vertex, the faces around it
  std::vector<char> removed_;               ///< per vertex: welded to another copy
  std::vector<char> touched_;               ///< per group: merged in this pass
  Eigen::MatrixX3d normals_;                ///< per face, its unit normal in 3D
  std::unordered_map<std::pair<Index, Index>, std::vector<std::pair<Index, Index>>, EdgeKeyHash>
    loopEdges_; ///< (identity of tail, of head) → (group, loop position)
  /// The unions tryReflatten rejected, by a hash of their welded faces (the vertices of each, in
  /// order): the same union comes back in a later pass when neither piece changed.
  std::unordered_set<std::uint64_t> rejectedUnions_;
};

} // namespace merging
} // namespace flatten
} // namespace developability
