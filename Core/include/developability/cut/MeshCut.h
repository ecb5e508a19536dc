#pragma once
/// @file MeshCut.h
/// Cutting a manifold triangle mesh open along marked edges: every vertex on a marked edge is
/// duplicated once per wedge (maximal fan of its faces between two marked or boundary edges), so
/// that the marked edges become boundary edges. Used by Seam Cut (§4.4) and by Flatten's overlap
/// splitting.

#include "developability/mesh/HalfedgeMesh.h"
#include "developability/mesh/TriangleMesh.h"

#include <vector>

namespace developability
{

struct EdgeCutResult
{
  /// Face f is face f of the input with its corners renumbered. Output vertices are ordered by
  /// input vertex and, for the copies of one vertex, counter-clockwise from its first wedge (for a
  /// boundary vertex: the wedge after the boundary).
  TriangleMesh mesh;
  std::vector<Index> originalVertex; ///< for each output vertex, the input vertex it copies
};

/// Cuts @p mesh (whose connectivity is @p connectivity) along the edges e with
/// @p cutEdges[e] != 0 (#E entries, in the numbering of @p connectivity; marks on boundary edges
/// change nothing). A marked edge whose two ends are both interior vertices of cut degree 1 cannot
/// be represented with vertex indices alone and stays closed; callers avoid it. Isolated vertices
/// are kept. Throws InvalidInputError for a wrong number of marks.
EdgeCutResult cutAlongEdges(
  const TriangleMesh& mesh, const HalfedgeMesh& connectivity, const std::vector<char>& cutEdges);

} // namespace developability
