#pragma once
/// @file SeamCut.h
/// Cutting a piecewise developable design open along its seams (paper §4.4): every vertex whose
/// energy exceeds ε (or whose angle defect exceeds a second threshold) becomes a puncture, and a
/// cut graph through all punctures, all boundary loops and (for genus g > 0) a system of 2g loops
/// makes every resulting piece a topological disk, so that each piece can be flattened.
///
/// Construction (one pass over the whole mesh, components independent):
/// 1. Edge weights w(e) = |e| · (lengthWeight + rulingWeight · (1 − a_e)), a_e ∈ [0, 1] the mean
///    alignment |⟨ê, r_v⟩| of the edge with the ruling directions r_v at its two ends, so that cuts
///    prefer to follow rulings.
/// 2. Multi-source Dijkstra from the punctures and all boundary vertices (a closed component
///    without a puncture gets one root: its vertex of largest energy): a shortest-path forest T.
/// 3. Tree–cotree with greedy weights (Erickson & Whittlesey 2005, as in Erickson & Har-Peled's
///    cut graphs): a maximum spanning tree C of the dual graph over the edges not in T, by
///    σ(e) = d(u) + w(e) + d(v). Each of the 2g + h − 1 remaining edges (h: punctures and boundary
///    loops of the component) closes a path source → u – v → source through T; the union of those
///    paths is the cut. On a genus-0 component the h − 1 paths are Mehlhorn's 2-approximate
///    Steiner tree over the holes (shortest paths along a minimum spanning tree of the punctures
///    and boundary loops); for g > 0 the other 2g are a greedy shortest system of loops. Every
///    branch of the cut ends at a puncture, a boundary vertex or the root: there are no dangling
///    branches to prune.
/// 4. A closed component whose cut has fewer than two edges (genus 0 with at most two adjacent
///    punctures) is cut along the cheapest path of two edges instead, the least a vertex–face mesh
///    can represent.
/// 5. Vertices on the cut are duplicated once per wedge (maximal fan of faces between two cut or
///    boundary edges); every piece is then checked to be a disk (χ = 1, one boundary loop).
///
/// The dual tree C keeps all faces of a component connected, so each component becomes exactly
/// one piece: a disk slit along the seams (splitting it further is Flatten's business).

#include "developability/mesh/TriangleMesh.h"

#include <vector>

namespace developability
{

struct SeamCutOptions
{
  /// ε of §4.4: interior vertices with energy E_i > ε are punctures. The paper's Fig. 20 uses
  /// ε = 0.01 … 0.001.
  double energyThreshold = 1e-3;
  /// Interior vertices with |Ω_i| > this angle defect (radians) are punctures as well: a cone
  /// point cannot be flattened without distortion, and the covariance energy misses the SPIKE
  /// configurations (§4.1, Fig. 9), which have small λ but large Ω. ∞ disables the test.
  double angleDefectThreshold = 0.05;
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
SeamCutResult cutAlongSeams(const TriangleMesh& mesh, const Eigen::VectorXd& vertexEnergy,
  const Eigen::MatrixX3d& rulingDirection, const SeamCutOptions& options = {});

} // namespace developability
