#pragma once
/// @file PieceMerging.h
/// Piece merging (step 6 of the file comment of Flatten.h), private to Core: two neighbouring
/// pieces of the finished layout are joined along their common seam when their layouts already
/// fit together there, so that the union is laid out as well as its parts were.

#include "developability/flatten/Flatten.h"

#include <vector>

namespace developability
{
namespace flatten
{

/// Merges neighbouring pieces of @p result (every field but the distortion measures, which are
/// computed afterwards, is updated; vertices welded away are removed, face f stays face f).
/// Two pieces are neighbours along an arc: consecutive boundary edges of the smaller piece whose
/// end points are copies of the same 3D points (@p identity, per input vertex) as consecutive
/// boundary edges of the larger one. Smallest pieces first, each tries its neighbours by
/// decreasing arc length: the smaller piece is moved rigidly onto the larger one (the rotation
/// and translation that best fit its arc onto the larger piece's copy of it, least squares),
/// its arc vertices are welded to the larger piece's, and the merge is kept when
/// - no triangle of the smaller piece next to the arc flips, or distorts (|½ log area ratio|,
///   σ₁/σ₂) beyond the worst triangle of the two pieces or beyond @p tolerance
///   (|½ log area ratio| ≤ tolerance, log σ₁/σ₂ ≤ 2 · tolerance), whichever is larger;
/// - the layout angles around each welded vertex add up to 2π (inside) or less (at the arc's
///   ends), and the merged boundary has no crossing segments (so the union does not overlap
///   itself, as for every piece; pieces that overlap already are left alone).
/// The union of two disks glued along one boundary arc is a disk. Repeated until nothing merges.
/// Then, when @p reflattenBudget > 0, a second stage for the pieces that found no rigid fit
/// (their seams are curved): smallest first, each is welded
/// to a neighbour along their whole common arc (unless the faces fold across one of its edges)
/// and the union is flattened again (BFF, @p mode);
/// the union is kept when it neither crosses itself nor flips a triangle and its mean |log σ|
/// stays ≤ @p reflattenBudget and its max ≤ 10 × @p reflattenBudget; after each such pass the
/// rigid passes run again. Returns the number of merges (each lowers result.numberOfPieces by
/// one).
Index mergeNeighbouringPieces(const std::vector<Index>& identity, double tolerance,
  double reflattenBudget, BoundaryMode mode, FlattenResult& result);

} // namespace flatten
} // namespace developability
