#pragma once
/// @file Flatten.h
/// Flattening of disk-shaped pieces by boundary first flattening (BFF; Sawhney & Crane, "Boundary
/// First Flattening", ACM TOG 2017), as the paper does for its cut designs (§4.4): conformal, with
/// zero log scale factor on the boundary (boundary edge lengths kept, the least area distortion
/// for a given cut), at true scale, pieces laid out side by side without touching.
///
/// Per piece (a connected component of the input: the duplicated seam points of Seam Cut's output
/// separate the pieces; only crack gluing and piece merging, below, join copies):
/// 1. cotan Laplacian A (positive semi-definite), one sparse Cholesky factorization of its
///    interior block A_II, reused for every solve below;
/// 2. Dirichlet-to-Neumann map: with boundary data u_B = 0, solve A_II u_I = −Ω_I (Ω: angle
///    defects) so that the interior becomes flat, then the target boundary curvature
///    k̃_B = k_B + (A u)_B (k: geodesic curvature π − Σθ at boundary vertices; Σ k̃ = 2π);
/// 3. the boundary curve: tangents turned by k̃, edge lengths e^{(u_i+u_j)/2} ℓ_ij, closed by the
///    smallest change of the lengths in the norm Σ (ℓ* − ℓ̃)²/ℓ̃ (BFF §4.3);
/// 4. the interior by harmonic extension of both coordinates (A_II x_I = −A_IB x_B).
/// 5a. while a piece's mean |log σ| exceeds FlattenOptions::distortionTolerance, slit it from its
///    interior vertex of largest |log σ| to the boundary along the most curved path (edge cost
///    length / |Ω|) and flatten it again, as long as the slits lower the mean (a slit keeps the
///    piece one disk: its tip vertex joins the boundary, where BFF can open the angle it lacks);
///    the slits come in rounds of 1, 3, 9, … per flattening, each next slit of a round starting
///    at the worst vertex outside the regions the ones before it relieve (within their source's
///    depth below the boundary) while it is at least half as bad as the round's first, and a
///    round of several that does not lower the mean is tried again as one slit;
/// 5. while a piece's layout overlaps itself (two boundary segments cross), split it along the
///    shortest interior path from the middle of the shorter boundary arc between the crossing
///    segments to the rest of the boundary, every crossing of the piece in one pass (widest arc
///    first; each next path may end on one before it, and a crossing already separated by one
///    is passed over), and flatten the parts again (the paper split such layouts by hand);
///    afterwards every split whose two pieces, glued back, flatten without a crossing or a flip
///    is undone, smallest pieces first (not tried when the glued piece, with the cuts inside it,
///    is one already found overlapping).
/// Before step 5, with crack gluing (§4.4, Fig. 19: "cracks" are seam branches that end inside a
/// piece, whose two sides often lie on each other in the layout), every crack is zipped closed
/// from its end while its two sides stay within CrackTolerance of each other, deciding each next
/// pair on a patch around the crack, then the piece is flattened again (below, "Crack gluing").
/// 6. piece merging: neighbouring pieces whose layouts already fit together along their common
///    seam are joined there, smallest pieces first (the smaller moved rigidly onto the larger, the
///    arc welded; kept when no triangle beside it flips or distorts beyond the worse piece or
///    distortionTolerance and the union does not overlap itself): fewer pieces and shorter seams;
///    then a piece that found no such fit is flattened again together with a neighbour, kept
///    within mergeDistortionBudget.
/// Then the quality measures of each triangle's map f: 3D → 2D (singular values σ₁ ≥ σ₂ of its
/// Jacobian) and a shelf packing of the pieces, each turned so that its principal axis is
/// horizontal.

#include "developability/Progress.h"
#include "developability/mesh/TriangleMesh.h"

#include <string>
#include <vector>

namespace developability
{

/// What BFF keeps of the 3D boundary (Sawhney & Crane 2017, §4: the two boundary problems).
enum class BoundaryMode
{
  /// Log scale factor u = 0 on the boundary: every boundary edge keeps its 3D length and the
  /// boundary curvature follows from the Dirichlet-to-Neumann map (the paper's choice, §4.4: the
  /// least area distortion for a given cut; isometric on developable pieces).
  BoundaryLengths,
  /// Target boundary curvature = the 3D geodesic curvature π − Σθ at each boundary vertex plus the
  /// total interior angle defect spread over the boundary by dual length (Gauss–Bonnet: the
  /// turning must add up to 2π), the scale factors from the Neumann-to-Dirichlet map (the Neumann
  /// problem A u = (−Ω_I, k̃_B − k_B), one vertex pinned, u shifted to zero boundary mean): the
  /// layout's corners keep the 3D boundary angles as far as Gauss–Bonnet allows, the lengths
  /// change (seams then need more care when glued).
  BoundaryAngles
};

/// The enumeration text ("BoundaryLengths", "BoundaryAngles"; "Unknown" otherwise): the plugin's
/// entry texts and the CLI's values of BoundaryMode.
const char* boundaryModeName(BoundaryMode mode);
/// Parses an enumeration text (exact); returns false and leaves @p mode unchanged when @p text
/// names no boundary mode.
bool parseBoundaryMode(const std::string& text, BoundaryMode& mode);

struct FlattenOptions
{
  /// Gap between pieces in the layout, as a fraction of the largest piece's extent.
  double pieceMargin = 0.05;
  /// Split pieces whose layout overlaps itself (boundary segments crossing) along a short path
  /// between the crossing segments and flatten again, until none overlaps.
  bool resolveOverlaps = true;
  /// Upper bound on those splits (the pieces still overlapping are then reported).
  int maximumOverlapSplits = 10000;
  /// What the boundary keeps (BoundaryMode).
  BoundaryMode boundaryMode = BoundaryMode::BoundaryLengths;
  /// Crack gluing: a crack is a seam branch ending inside a piece, seen on the piece's boundary
  /// loop as a tip vertex whose two neighbours are copies of one 3D point. Zip it closed from the
  /// tip, pair of copies after pair of copies, while the two copies lie within crackTolerance ×
  /// the length of the seam edge they end of each other in the layout and the two faces the
  /// glued edge would join do not fold onto each other (unit normals N·N < −0.9). A zipped pair
  /// can bring the next together: with BoundaryMode::BoundaryLengths the next pair is tested on
  /// the layout's boundary curve near the crack, whose log scale is solved again after each
  /// gluing on the faces within 24 rings of the crack's end (the rest of the piece keeps the last
  /// whole-piece value), at most 20 pairs per crack; with BoundaryMode::BoundaryAngles the whole
  /// piece is flattened again after each round, until nothing closes. The piece zipped so is
  /// flattened whole; if that flips a triangle, adds a boundary crossing or breaks the disk, each
  /// half of the cracks is tried in turn, down to single cracks, and a crack that fails alone is
  /// not glued. Fewer, larger pieces and fewer seams to glue by hand.
  bool glueCracks = true;
  /// See glueCracks; ≥ 0 (0 glues only copies that coincide exactly in the layout).
  double crackTolerance = 0.02;
  /// Distortion slits (step 5a): while a piece flattens with a mean |log σ| over its vertices
  /// above this, it is slit from its interior vertex of largest |log σ| to its boundary along the
  /// most curved path (the curvature below Seam Cut's threshold that the flattening has to
  /// absorb) and flattened again, in rounds of 1, 3, 9, … slits per flattening (step 5a); a slit
  /// that does not lower the mean is undone and ends it.
  /// 0 turns slitting off; ≥ 0.
  double distortionTolerance = 0.001;
  /// Upper bound on the distortion slits per piece (the piece budget); ≥ 0.
  int maximumDistortionSlits = 20;
  /// Piece merging (step 6): join neighbouring pieces whose layouts fit together along their
  /// common seam (see the file comment).
  bool mergePieces = true;
  /// Piece merging, second stage: a piece that found no rigid fit (smallest first) is welded to a neighbour along their whole common seam and the union flattened
  /// again; kept when the union's mean |log σ| stays ≤ this (its max ≤ 10 × this), without a
  /// crossing or a flip. 0 turns the stage off; ≥ 0.
  double mergeDistortionBudget = 0.003;
};

struct FlattenResult
{
  /// The flattened mesh: the input with the two copies of every glued crack point merged into
  /// one (the smaller input vertex) and with vertices duplicated along the paths that split
  /// overlapping pieces; vertices ordered by the input vertex they copy. Face f is input face f.
  TriangleMesh mesh;
  /// For each vertex of mesh, the input vertex it is a copy of (for a glued point, the smaller of
  /// the merged input vertices).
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
  /// Paths cut to remove overlaps and kept: pieces = input pieces + this − mergedPieces.
  Index overlapSplits = 0;
  Index regluedSplits = 0; ///< further paths cut and then glued back (the merged piece fits)
  Index distortionSlits = 0; ///< slits cut to bring pieces within distortionTolerance (step 5a)
  Index mergedPieces = 0;    ///< merges of neighbouring pieces (step 6)
  Index gluedCrackEdges = 0;    ///< seam edges closed by crack gluing (= input vertices merged)
  double gluedCrackLength = 0.0; ///< their total 3D length
};

/// Flattens every piece of @p mesh (BFF; construction in the file comment) and lays the pieces out
/// side by side.
///
/// @p pointIdentity, optional (empty, or one entry per vertex): equal entries mark the copies of
/// one 3D point, as Seam Cut's vtkOriginalPointIds do; crack gluing merges only such copies.
/// Empty: vertices with bitwise-equal coordinates are copies of one point.
///
/// Throws InvalidInputError for bad indices, non-finite coordinates or zero-area triangles and
/// TopologyError for non-manifold or inconsistently oriented input (requireValidTriangleMesh()),
/// and InvalidInputError naming the first piece that is not a topological disk (its number,
/// Euler characteristic and boundary loops), InvalidInputError for invalid options or a
/// pointIdentity of the wrong size. SolverError when a factorization fails. A mesh
/// without faces gives an empty result.
///
/// @p progress: its fraction advances with the pieces flattened (reported from the calling
/// thread only); its abort request is polled between the stages, before every piece and before
/// every slit and split of one, and throws OperationAborted (no partial result).
FlattenResult flattenPieces(const TriangleMesh& mesh, const FlattenOptions& options = {},
  const std::vector<Index>& pointIdentity = {}, const Progress& progress = {});

} // namespace developability
