#pragma once
/// @file Subdivision.h
/// Regular 4-1 (midpoint) subdivision without smoothing (paper §4.2): every triangle is split into
/// four by its edge midpoints, so the surface keeps its shape while the seams the flow forms can
/// become finer. The parent maps let callers carry attributes over (interpolate at the new
/// vertices, copy to the child faces).

#include "developability/mesh/TriangleMesh.h"

#include <array>
#include <string>
#include <vector>

namespace developability
{

/// One level of 4-1 subdivision and its parent maps.
struct SubdivisionStep
{
  /// The subdivided mesh: the #V original vertices first, unchanged and in order, then one new
  /// vertex per edge at its exact midpoint ½(f_a + f_b), so #V' = #V + #E and #F' = 4 #F.
  /// New vertices are numbered in the order their edges are first met when walking the faces
  /// f = 0, 1, ... and in each face the edges (corner 0 → 1), (1 → 2), (2 → 0).
  TriangleMesh mesh;
  /// For new vertex #V + k: its two parent vertices (the ends of the split edge), ascending.
  std::vector<std::array<Index, 2>> edgeVertexParents;
  /// For each face of mesh: its parent face. The children of face f are 4f .. 4f+3.
  std::vector<Index> faceParent;
};

/// Splits every triangle of @p mesh into four (paper §4.2, regular 4-1 subdivision, no
/// smoothing). For parent face (i, j, k) with edge midpoints m_ij, m_jk, m_ki the children are,
/// at 4f .. 4f+3: (i, m_ij, m_ki), (m_ij, j, m_jk), (m_ki, m_jk, k), (m_ij, m_jk, m_ki); all keep
/// the parent's orientation and lie in its plane. Boundary edges get a midpoint too; isolated
/// vertices are kept (and stay isolated). Euler characteristic and boundary loops are preserved,
/// boundary vertices double.
///
/// Preconditions: finite coordinates and a manifold, consistently oriented triangle mesh (face
/// indices in range, no repeated index; isolated vertices and zero-area faces are allowed, the
/// latter give zero-area children). Throws InvalidInputError for non-finite coordinates, bad
/// indices or a result too large for Index, and TopologyError for non-manifold edges or vertices
/// and inconsistent orientation. A mesh without faces comes back unchanged.
SubdivisionStep subdivideMidpointOnce(const TriangleMesh& mesh);

/// The vertex, edge and face counts of a mesh after @p levels 4-1 subdivisions, from its counts:
/// V' = V + E, E' = 2E + 3F, F' = 4F per level (exact for any mesh the subdivision accepts).
struct SubdivisionCounts
{
  long long vertices = 0;
  long long edges = 0;
  long long faces = 0;
};
SubdivisionCounts subdivisionCounts(const TriangleMesh& mesh, int levels);

/// The memory this machine can give a process now, in bytes (MemAvailable of /proc/meminfo, else
/// the free physical pages); 0 when unknown.
unsigned long long availableMemoryBytes();

/// Refuses (InvalidInputError) to make @p counts when they do not fit the mesh index range or
/// their estimated memory, @p bytesPerTriangle per face, exceeds availableMemoryBytes() (no check
/// where it is unknown); the message names @p what, the counts, the estimate and the memory.
void requireMemoryForSubdivision(
  const std::string& what, const SubdivisionCounts& counts, double bytesPerTriangle);

/// Applies subdivideMidpointOnce() @p levels times: #F·4^levels faces. @p levels = 0 returns a copy
/// of @p mesh (after the same validation). Throws InvalidInputError for @p levels < 0, for a
/// result beyond the index range or the available memory (requireMemoryForSubdivision(), checked
/// before any work), and the errors of subdivideMidpointOnce() for invalid input.
TriangleMesh subdivideMidpoint(const TriangleMesh& mesh, int levels);

} // namespace developability
