#pragma once
/// @file CrackZipper.h
/// The zipping of cracks on patches for crack gluing (CrackGluing.h), private to Core.
///
/// A crack closes like a zipper: in the layout of the piece its next pair of copies lies on each
/// other only once the pair before it is glued, so zipping that re-flattens the whole piece
/// advances each crack by one or two edges per whole-piece solve (measured on a 66k-vertex piece:
/// 50 solves, 15 of its 18 s). With BoundaryMode::BoundaryLengths the test of a pair needs only
/// the boundary curve between the two copies: the 3D lengths of its edges (u = 0 on the
/// boundary) and the target curvatures k̃ = k + A_BI u_I at its vertices, i.e. the log scale u
/// near the crack's end. Gluing changes the Poisson problem A_II u_I = −Ω_I only there, so u is
/// re-solved on the faces within a few rings of the crack's end, with the last known u as
/// Dirichlet values where the patch borders the rest of the piece.

#include "developability/mesh/TriangleMesh.h"

#include <utility>
#include <vector>

namespace developability
{
namespace flatten
{

/// One crack to zip: the copy pairs (kept vertex, merged vertex) from its tip outwards.
struct Crack
{
  Index tip = -1;
  std::vector<std::pair<Index, Index>> pairs;
  double length = 0.0; ///< 3D length of the seam edges it closes
};

/// The cracks of a disk @p piece (BoundaryMode::BoundaryLengths), each zipped from its tip (a
/// vertex of the counter-clockwise boundary @p loop whose two neighbours are copies of one point,
/// @p identity; none in @p failedTip) while the two copies of its next pair lie within
/// @p crackTolerance × the 3D length of the seam edge they end of each other on the boundary
/// curve of the flattening, and the two faces the glued edge would join do not fold onto each
/// other (unit normals with N·N < −0.9, more than about 154°: a fold no sheet can make inside a
/// piece). @p logScale: the log scale factor per vertex of the piece's last flattening. Cracks in
/// loop order, each zipped to its end before the next; the caller verifies them on the whole
/// piece.
std::vector<Crack> zipCracksOnPatches(const TriangleMesh& piece,
  const std::vector<Index>& identity, const std::vector<Index>& loop,
  const Eigen::VectorXd& logScale, const std::vector<char>& failedTip, double crackTolerance);

} // namespace flatten
} // namespace developability
