#pragma once
/// @file Flatten.h
/// Flattening of disk-shaped pieces by boundary first flattening (BFF; Sawhney & Crane, "Boundary
/// First Flattening", ACM TOG 2017), as the paper does for its cut designs (§4.4): conformal, with
/// zero log scale factor on the boundary (boundary edge lengths kept, the least area distortion
/// for a given cut), at true scale, pieces laid out side by side without touching.
///
/// Per piece (a connected component of the input: the duplicated seam points of Seam Cut's output
/// separate the pieces, nothing is merged):
/// 1. cotan Laplacian A (positive semi-definite), one sparse Cholesky factorization of its
///    interior block A_II, reused for every solve below;
/// 2. Dirichlet-to-Neumann map: with boundary data u_B = 0, solve A_II u_I = −Ω_I (Ω: angle
///    defects) so that the interior becomes flat, then the target boundary curvature
///    k̃_B = k_B + (A u)_B (k: geodesic curvature π − Σθ at boundary vertices; Σ k̃ = 2π);
/// 3. the boundary curve: tangents turned by k̃, edge lengths e^{(u_i+u_j)/2} ℓ_ij, closed by the
///    smallest change of the lengths in the norm Σ (ℓ* − ℓ̃)²/ℓ̃ (BFF §4.3);
/// 4. the interior by harmonic extension of both coordinates (A_II x_I = −A_IB x_B).
/// 5. while a piece's layout overlaps itself (two boundary segments cross), split it along the
///    shortest interior path from the middle of the shorter boundary arc between the crossing
///    segments to the other arc, and flatten the parts again (the paper split such layouts by
///    hand); afterwards every split whose two pieces, glued back, flatten without a crossing or
///    a flip is undone, smallest pieces first.
/// Then the quality measures of each triangle's map f: 3D → 2D (singular values σ₁ ≥ σ₂ of its
/// Jacobian) and a shelf packing of the pieces, each turned so that its principal axis is
/// horizontal.

#include "developability/TriangleMesh.h"

#include <vector>

namespace developability
{

struct FlattenOptions
{
  /// Gap between pieces in the layout, as a fraction of the largest piece's extent.
  double pieceMargin = 0.05;
  /// Split pieces whose layout overlaps itself (boundary segments crossing) along a short path
  /// between the crossing segments and flatten again, until none overlaps.
  bool resolveOverlaps = true;
  /// Upper bound on those splits (the pieces still overlapping are then reported).
  int maximumOverlapSplits = 10000;
};

struct FlattenResult
{
  /// The flattened mesh: the input, with vertices duplicated along the paths that split
  /// overlapping pieces (none when no piece overlapped). Face f is input face f.
  TriangleMesh mesh;
  /// For each vertex of mesh, the input vertex it is a copy of.
  std::vector<Index> originalVertex;
  /// Per vertex of mesh: its position in the flat layout (true scale, the input's units).
  /// Isolated vertices get (0, 0).
  Eigen::MatrixX2d layout;
  /// Per face: its piece 0 … numberOfPieces−1 (pieces numbered by their smallest face).
  std::vector<Index> patchId;
  Index numberOfPieces = 0;
  /// Per vertex: the realized log scale factor ½ log(Σ area₂D / Σ area₃D) over its faces
  /// (0 = no scale change; isolated vertices 0).
  Eigen::VectorXd logConformalFactor;
  /// Per face: σ₁/σ₂ of the map (1 = conformal); +∞ for a flipped or degenerate layout triangle.
  Eigen::VectorXd quasiConformalDistortion;
  /// Per face: area₂D / area₃D = σ₁σ₂, signed (negative for a flipped triangle).
  Eigen::VectorXd areaDistortion;
  Index flippedTriangles = 0;             ///< layout triangles with non-positive signed area
  double meanAbsLogConformalFactor = 0.0; ///< over non-isolated vertices
  double maxAbsLogConformalFactor = 0.0;
  double maxQuasiConformalDistortion = 1.0;
  /// Per piece: the relative change of the boundary lengths needed to close its curve
  /// (‖ℓ* − ℓ̃‖ / ‖ℓ̃‖): small when the piece is nearly developable.
  std::vector<double> closingCorrection;
  /// Per piece: pairs of boundary segments that cross in the layout (touching or lying on each
  /// other, as the two sides of a closed-up slit do, is allowed). A flip-free piece with 0 does
  /// not overlap itself (a locally injective map of a disk with a simple boundary is injective).
  std::vector<Index> boundaryCrossings;
  Index overlappingPieces = 0; ///< pieces with boundary crossings (after the splitting)
  Index overlapSplits = 0; ///< paths cut to remove overlaps and kept: pieces = input pieces + this
  Index regluedSplits = 0; ///< further paths cut and then glued back (the merged piece fits)
};

/// Flattens every piece of @p mesh (BFF with u = 0 on the boundary; construction in the file
/// comment) and lays the pieces out side by side.
///
/// Throws InvalidInputError for bad indices, non-finite coordinates or zero-area triangles and
/// TopologyError for non-manifold or inconsistently oriented input (requireValidTriangleMesh()),
/// and InvalidInputError naming the first piece that is not a topological disk (its number,
/// Euler characteristic and boundary loops). SolverError when a factorization fails. A mesh
/// without faces gives an empty result.
FlattenResult flattenPieces(const TriangleMesh& mesh, const FlattenOptions& options = {});

} // namespace developability
