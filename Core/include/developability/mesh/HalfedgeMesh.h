#pragma once
/// @file HalfedgeMesh.h
/// Halfedge connectivity of a manifold, consistently oriented triangle mesh (with or without
/// boundary), laid out for the topology edits to come (flips, collapses, splits): halfedges come in
/// twin pairs (2e, 2e+1), boundary loops carry explicit boundary halfedges (face −1), and
/// validate() checks every invariant after a mutation.

#include "developability/mesh/TriangleMesh.h"

#include <vector>

namespace developability
{

class HalfedgeMesh
{
public:
  /// Builds the connectivity of @p faces over @p numberOfVertices vertices (isolated vertices
  /// allowed). Throws InvalidInputError for out-of-range or repeated indices and TopologyError for
  /// non-manifold edges/vertices or inconsistent orientation.
  HalfedgeMesh(const Eigen::MatrixX3i& faces, Index numberOfVertices);

  Index numberOfVertices() const { return static_cast<Index>(vertexHalfedge_.size()); }
  Index numberOfFaces() const { return static_cast<Index>(faceHalfedge_.size()); }
  Index numberOfEdges() const { return static_cast<Index>(halfedgeTail_.size() / 2); }
  Index numberOfHalfedges() const { return static_cast<Index>(halfedgeTail_.size()); }

  // --- halfedge navigation ------------------------------------------------------------------
  Index twin(Index h) const { return h ^ 1; }
  Index edge(Index h) const { return h >> 1; }
  Index next(Index h) const { return halfedgeNext_[h]; }
  /// Previous halfedge in the same face or boundary loop (O(face degree)).
  Index previous(Index h) const;
  Index tail(Index h) const { return halfedgeTail_[h]; }
  Index head(Index h) const { return halfedgeTail_[twin(h)]; }
  /// Face to the left of @p h, or −1 for a boundary halfedge.
  Index face(Index h) const { return halfedgeFace_[h]; }
  bool isBoundaryHalfedge(Index h) const { return halfedgeFace_[h] < 0; }
  bool isBoundaryEdge(Index e) const
  {
    return isBoundaryHalfedge(2 * e) || isBoundaryHalfedge(2 * e + 1);
  }

  // --- element access -----------------------------------------------------------------------
  /// An outgoing halfedge of @p v: for a boundary vertex the interior halfedge whose twin is a
  /// boundary halfedge (so that rotating counter-clockwise visits every face once); −1 if isolated.
  Index vertexHalfedge(Index v) const { return vertexHalfedge_[v]; }
  /// The halfedge of @p f whose tail is faces(f, 0).
  Index faceHalfedge(Index f) const { return faceHalfedge_[f]; }

  bool isIsolatedVertex(Index v) const { return vertexHalfedge_[v] < 0; }
  bool isBoundaryVertex(Index v) const;
  /// Number of edges incident to @p v.
  Index valence(Index v) const;
  /// Number of faces incident to @p v.
  Index faceDegree(Index v) const;
  /// Next outgoing halfedge counter-clockwise around its tail: twin(previous(h)).
  Index rotateCounterClockwise(Index h) const { return twin(previous(h)); }

  /// Faces around @p v in counter-clockwise order (for a boundary vertex: from one boundary edge to
  /// the other).
  std::vector<Index> vertexStarFaces(Index v) const;
  /// The three vertices of @p f in counter-clockwise order, starting at faces(f, 0).
  Eigen::Vector3i faceVertices(Index f) const;
  /// #F×3 face matrix equal to the one the mesh was built from (until edited).
  Eigen::MatrixX3i faceMatrix() const;

  Index numberOfBoundaryLoops() const;
  /// V − E + F over non-isolated vertices.
  Index eulerCharacteristic() const;

  /// Checks every connectivity invariant (twins, next cycles of length 3 for faces, consistent
  /// tails, face and vertex halfedges, manifold vertex fans). Throws TopologyError naming the first
  /// broken invariant.
  void validate() const;

private:
  std::vector<Index> halfedgeNext_;
  std::vector<Index> halfedgeTail_;
  std::vector<Index> halfedgeFace_;
  std::vector<Index> vertexHalfedge_;
  std::vector<Index> faceHalfedge_;
};

/// Compressed vertex stars, the form energies iterate over: for vertex v, the faces
/// faces[offsets[v] .. offsets[v+1]) in counter-clockwise order and the corner (0..2) that v
/// occupies in each. Built once per topology.
struct VertexStars
{
  std::vector<Index> offsets;          ///< #V+1
  std::vector<Index> faces;            ///< incident faces, counter-clockwise around each vertex
  std::vector<unsigned char> corner;   ///< corner of the vertex in each incident face
  std::vector<unsigned char> boundary; ///< 1 for boundary vertices

  Index numberOfVertices() const { return static_cast<Index>(offsets.size()) - 1; }
  Index faceDegree(Index v) const { return offsets[v + 1] - offsets[v]; }
  bool isBoundary(Index v) const { return boundary[v] != 0; }
};

/// Builds the stars of every vertex from @p mesh (whose face order must match faceMatrix()).
VertexStars buildVertexStars(const HalfedgeMesh& mesh);

} // namespace developability
