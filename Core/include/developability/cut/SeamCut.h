#pragma once
/// @file SeamCut.h
/// Cutting a piecewise developable design open along its seams (paper §4.4): every vertex whose
/// energy exceeds ε (or whose angle defect exceeds a second threshold) becomes a puncture, and a
/// cut graph through all punctures, all boundary loops and (for genus g > 0) a system of 2g loops
/// makes every resulting piece a topological disk, so that each piece can be flattened.
///
/// Construction (one pass over the whole mesh, components independent):
/// 0. Seams mode (the default, CutMode): the seam curves, where the flow has gathered the
///    curvature, are extracted (CutMode::Seams) and marked as cut, and so is every interior edge
///    across which the surface folds back onto itself (N·N < foldNormalCosine: a fold no sheet
///    can make inside a piece); their vertices are sources of step 2 and their edges are never
///    tree, cotree or candidate edges, so that steps 2–4 work on the surface cut open along them
///    (each region between seam curves its own piece, a fold a slit in it).
/// 1. Edge weights w(e) = |e| · (lengthWeight + rulingWeight · (1 − a_e)), a_e ∈ [0, 1] the mean
///    alignment |⟨ê, r_v⟩| of the edge with the ruling directions r_v at its two ends, so that cuts
///    prefer to follow rulings.
/// 2. Multi-source Dijkstra from the punctures, the seam curves' vertices and all boundary
///    vertices (a closed component without any gets one root: its vertex of largest energy): a
///    shortest-path forest T.
/// 3. Tree–cotree with greedy weights (Erickson & Whittlesey 2005, as in Erickson & Har-Peled's
///    cut graphs): a maximum spanning tree C of the dual graph over the edges not in T nor on a
///    seam curve, by σ(e) = d(u) + w(e) + d(v). Each of the 2g + h − 1 remaining edges of a region
///    (h: punctures, seam curves and boundary loops of the component) closes a path source → u – v
///    → source through T; the union of those paths is the cut. On a genus-0 component the h − 1
///    paths are Mehlhorn's 2-approximate Steiner tree over the holes (shortest paths along a
///    minimum spanning tree of the punctures and boundary loops); for g > 0 the other 2g are a
///    greedy shortest system of loops. Every branch of the cut ends at a puncture, a boundary
///    vertex or the root: there are no dangling branches to prune.
/// 4. A closed component whose cut has fewer than two edges (genus 0 with at most two adjacent
///    punctures) is cut along the cheapest path of two edges instead, the least a vertex–face mesh
///    can represent.
/// 5. Vertices on the cut are duplicated once per wedge (maximal fan of faces between two cut or
///    boundary edges); every piece is then checked to be a disk (χ = 1, one boundary loop).
///
/// The dual tree C keeps the faces of a region connected, so each region between seam curves (in
/// Punctures mode: each component) becomes exactly one piece, a disk slit along the remaining
/// cuts (splitting it further is Flatten's business). Every vertex with |Ω| above the threshold
/// ends on the cut, so a piece's interior holds only curvature below it (pieceCurvature).

#include "developability/Progress.h"
#include "developability/mesh/TriangleMesh.h"

#include <string>
#include <utility>
#include <vector>

namespace developability
{

/// How the cut finds its way through the curved vertices.
enum class CutMode
{
  /// Seam curves first: every edge between two curved vertices (|Ω| above angleDefectThreshold),
  /// or between a curved and a boundary vertex, is a seam candidate; the faces they enclose form
  /// regions, and a region smaller than minimumPieceAreaFraction of its component is merged into
  /// its largest neighbour by uncutting a candidate edge between them, smallest region first; candidates with one region on both sides are dropped. What remains, the
  /// one-edge-wide curves between regions, is cut in full, so that the pieces are the developable
  /// patches; the curved vertices left off those curves and the high-energy vertices are
  /// punctures, and steps 1–5 below make every piece a disk.
  Seams,
  /// The cut of steps 1–5 alone: a Steiner tree through the punctures (no closed seam curves).
  Punctures
};

/// The enumeration text ("Seams", "Punctures"; "Unknown" otherwise): the plugin's entry texts and
/// the CLI's values of CutMode.
const char* cutModeName(CutMode mode);
/// Parses an enumeration text (exact); returns false and leaves @p mode unchanged when @p text
/// names no cut mode.
bool parseCutMode(const std::string& text, CutMode& mode);

struct SeamCutOptions
{
  /// Seams (closed seam curves cut in full, then the punctures) or Punctures (a Steiner tree
  /// through the punctures only).
  CutMode cutMode = CutMode::Seams;
  /// ε of §4.4: interior vertices with energy E_i > ε are punctures. The paper's Fig. 20 uses
  /// ε = 0.01 … 0.001.
  double energyThreshold = 1e-3;
  /// Interior vertices with |Ω_i| > this angle defect (radians) are punctures as well (in Seams
  /// mode: curved vertices, the seam candidates): a vertex with Ω ≠ 0 inside a piece cannot be
  /// flattened without distortion, and the covariance energy misses the SPIKE configurations
  /// (§4.1, Fig. 9), which have small λ but large Ω. ∞ disables the test.
  /// The default is measured: on the flowed bunny, spot and fish it brings the mean |log σ| of the
  /// flattening from 0.021 / 0.0061 / 0.027 (at 0.05) to 0.0043 / 0.0025 / 0.0032, the max from
  /// 0.15 / 0.080 / 0.15 to 0.025 / 0.023 / 0.023 (0.01 leaves the bunny at 0.0073).
  double angleDefectThreshold = 0.003;
  /// Seams mode: the least area of a region between seam curves, as a fraction of its
  /// component's area (in [0, 1]); smaller regions are merged into a neighbour.
  double minimumPieceAreaFraction = 0.01;
  /// Weight of the edge length in w(e) (≥ 0).
  double lengthWeight = 1.0;
  /// Weight of the misalignment with the rulings, times the length, in w(e) (≥ 0). The two
  /// weights may not both be 0.
  double rulingWeight = 1.0;
};

struct SeamCutResult
{
  /// The cut mesh: face f is face f of the input with its corners renumbered; the vertices on
  /// the cut are duplicated once per wedge. Output vertices are ordered by input vertex and, for
  /// the copies of one vertex, counter-clockwise from its first wedge.
  TriangleMesh mesh;
  /// For each output vertex, the input vertex it is a copy of.
  std::vector<Index> originalVertex;
  /// For each face, its piece 0 … numberOfPieces−1 (pieces numbered by their smallest face).
  std::vector<Index> patchId;
  Index numberOfPieces = 0;
  /// The cut as polylines of input vertex indices, one per maximal path between branch points
  /// (cut degree ≠ 2), end points and boundary vertices, closed loops (first = last vertex)
  /// where the cut has a cycle without such a point; every cut edge lies in exactly one.
  std::vector<std::vector<Index>> seams;
  std::vector<double> seamLengths; ///< length of each polyline, in the input's units
  double seamLength = 0.0;         ///< total length of the cut edges
  Index cutEdges = 0;              ///< number of (input) edges on the cut
  /// Interior input vertices with E_i > ε or |Ω_i| > angleDefectThreshold, ascending; every one
  /// lies on the cut. (The root a closed
  /// component without punctures gets is not listed.)
  std::vector<Index> punctures;
  /// Seams mode: the input edges of the closed seam curves, as (low, high) vertex pairs (a subset
  /// of the cut); empty in Punctures mode.
  std::vector<std::pair<Index, Index>> seamCurveEdges;
  /// Seams mode: the interior edges cut because the surface folds back across them (unit
  /// normals N·N < foldNormalCosine), not on a seam curve; 0 in Punctures mode.
  Index foldEdges = 0;
  /// Per piece: Σ|Ω_i| over the input vertices inside it (on neither the cut nor the boundary),
  /// the curvature its flattening must absorb (0 for a piece whose interior is flat, which then
  /// flattens isometrically).
  std::vector<double> pieceCurvature;
};

/// Cuts @p mesh open along its seams (paper §4.4; construction in the file comment).
/// @p vertexEnergy: #V energies E_i (the flow's DevelopabilityEnergy; boundary vertices are
/// never punctures). @p rulingDirection: #V×3 ruling directions (any length; zero rows = none),
/// or an empty matrix to weigh by length alone.
///
/// Throws InvalidInputError for bad indices, non-finite coordinates, energies or rulings, wrong
/// array sizes and bad weights, and TopologyError for non-manifold or inconsistently oriented
/// input (requireValidTriangleMesh(), zero-area faces allowed). Isolated vertices are kept (not
/// cut, in no piece). A mesh without faces gives an empty result. Should a piece ever fail the disk
/// check, std::logic_error reports the internal error (never observed; the tests check every
/// piece independently).
///
/// @p progress: its fraction advances stage by stage (from the calling thread); its abort is
/// polled between the stages (each linear in the mesh size), and an abort throws
/// OperationAborted (no partial result).
SeamCutResult cutAlongSeams(const TriangleMesh& mesh, const Eigen::VectorXd& vertexEnergy,
  const Eigen::MatrixX3d& rulingDirection, const SeamCutOptions& options = {},
  const Progress& progress = {});

} // namespace developability
