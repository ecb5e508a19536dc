#pragma once
/// @file Remeshing.h
/// Removal of small interior angles, the only remeshing of the flow (paper §4.3, Fig. 18): "small
/// interior angles can adversely affect the performance of line search — for triangles with two
/// small angles we perform edge flips; for triangles with a single small angle we simply perform
/// an edge collapse".

#include "developability/mesh/TriangleMesh.h"

#include <functional>
#include <vector>

namespace developability
{

struct RemeshingOptions
{
  /// A corner whose tip angle θ is below this (radians) is "small". Range [0, π/3); 0 disables.
  double minimumAngle = 0.01;
  /// Optional, size #V or empty: fixed vertices are never moved or removed.
  std::vector<char> fixedVertices;
  /// Repeat until a pass changes nothing or this many passes ran (≥ 0; 0 only counts).
  int maximumPasses = 5;
  /// Optional: polled before the validation and before and after every pass; when it returns
  /// true, remeshSmallAngles() throws OperationAborted (the input is never modified).
  std::function<bool()> shouldAbort;
};

struct RemeshingResult
{
  /// The remeshed mesh, compact: the vertices removed by collapses are gone (isolated vertices of
  /// the input are kept). Surviving vertices and faces keep their relative order.
  TriangleMesh mesh;
  /// For each output vertex, the input vertex it comes from (the kept endpoint of a collapse);
  /// strictly increasing.
  std::vector<Index> vertexSource;
  /// For each input vertex, the output vertex it became: itself, or the kept endpoint of the
  /// collapse (or chain of collapses) that removed it. vertexDestination[vertexSource[o]] = o.
  std::vector<Index> vertexDestination;
  Index flips = 0;
  Index collapses = 0;
  /// Small corners left in the output (refused operations, or deferred past maximumPasses).
  /// Never more than (small corners of the input) − collapses: a collapse removes at least one
  /// small corner, a flip at least one or none while raising its pair's smallest corner.
  Index remainingSmallAngles = 0;
  /// Attempted flips / collapses refused by the rules, summed over all passes (a triangle that is
  /// retried in a later pass counts again).
  Index refusedFlips = 0;
  Index refusedCollapses = 0;

  bool changed() const { return flips + collapses > 0; }
};

/// Flips or collapses the triangles of @p mesh that have a corner below options.minimumAngle
/// (paper §4.3, Fig. 18).
///
/// Each pass visits the triangles with a small corner, worst first, and repairs each one whose
/// vertices no earlier repair of the same pass touched:
/// - a cap (two small corners, or one whose opposite edge exceeds 0.1 × the sum of the other
///   two) flips its longest edge ab → cd, if ab is interior, cd is not already an edge, both new
///   triangles are non-degenerate, each new normal has a positive dot product with the
///   neighbour's normal and with the quad's normal (the sum of the two area vectors; no fold-over —
///   the cap's own normal is ill-conditioned and not used), and the two triangles lose small
///   corners or keep as many with a larger smallest corner;
/// - a needle (one small corner, at c) collapses its short edge ab, opposite c, to its midpoint,
///   or onto the endpoint that is fixed or on the boundary. Refused when both endpoints are fixed,
///   when an interior edge joins two boundary vertices, when a fixed interior endpoint meets a
///   boundary one, when the link condition fails (the endpoints' one-rings must share exactly
///   the opposite vertices c, d — only c for a boundary edge), when an opposite vertex would keep
///   fewer than 3 faces (interior) or none (boundary), or when any surviving triangle of the
///   merged star would become degenerate, turn its normal (dot with its old normal ≤ 0) or gain a
///   small corner.
/// Every operation lowers (small corners, −smallest corner of the pair) lexicographically, so the
/// passes terminate. After each pass
/// that changed something, the connectivity is rebuilt (HalfedgeMesh: manifold edges and vertices,
/// consistent orientation) and validated together with validateTriangleGeometry(), Euler
/// characteristic and boundary-loop count.
///
/// Cost: when no corner is small the call is one O(#F) scan (indices in range, tip angles) and
/// returns @p mesh unchanged with the identity vertexSource; only then is full validation skipped.
/// Otherwise O(#F log #F) per pass.
///
/// Preconditions: a valid manifold mesh (validateTriangleMesh, except that zero-area triangles
/// are allowed: an optimizer step can squash one, and they are repaired like any small corner
/// where an edit can; those left are not counted against the edits) whenever some corner is
/// small; options.minimumAngle finite in [0, π/3), options.maximumPasses ≥ 0,
/// options.fixedVertices empty or of size #V. Throws InvalidInputError for bad options, indices,
/// coordinates or repeated-vertex faces, TopologyError for a non-manifold or inconsistently oriented mesh (and, as an
/// internal-consistency guard that must never fire, when an edit broke an invariant).
RemeshingResult remeshSmallAngles(const TriangleMesh& mesh, const RemeshingOptions& options);

} // namespace developability
