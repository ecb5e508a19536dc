#pragma once
/// @file TriangleMesh.h
/// The engine's mesh exchange type: vertex positions V (#V×3) and triangles F (#F×3, vertex indices
/// in counter-clockwise order), plus validation that names what is wrong and how often, and the
/// stable merge of coincident vertices that readers such as OBJ make necessary.

#include <Eigen/Core>

#include <string>
#include <vector>

namespace developability
{

/// Index type of vertices, faces, edges and halfedges.
using Index = int;

/// A triangle mesh as two dense matrices. Isolated (unreferenced) vertices are allowed.
struct TriangleMesh
{
  Eigen::MatrixX3d vertices; ///< #V×3 positions f_i.
  Eigen::MatrixX3i faces;    ///< #F×3 vertex indices ijk, counter-clockwise.

  Index numberOfVertices() const { return static_cast<Index>(vertices.rows()); }
  Index numberOfFaces() const { return static_cast<Index>(faces.rows()); }
  bool empty() const { return faces.rows() == 0; }
};

/// Counts of everything that keeps a triangle mesh from being a valid manifold input.
struct MeshValidationReport
{
  Index outOfRangeIndices = 0;    ///< face corners referencing a vertex outside [0, #V)
  Index nonFiniteVertices = 0;    ///< vertices with a NaN or Inf coordinate
  Index repeatedIndexFaces = 0;   ///< faces using one vertex twice (combinatorially degenerate)
  Index zeroAreaFaces = 0;        ///< faces with (numerically) zero area
  /// Of the zero-area faces, the needles reaching a far-away point: a longest edge over 1e6 times
  /// the median of the faces' longest edges (a stray coordinate, not a flat sliver; described so).
  Index farPointFaces = 0;
  Index outOfScaleFaces = 0;      ///< faces with edges outside [1e-75, 1e75] (geometry overflows)
  Index nonManifoldEdges = 0;     ///< undirected edges shared by more than two faces
  Index inconsistentEdges = 0;    ///< interior edges traversed twice in the same direction
  Index nonManifoldVertices = 0;  ///< vertices whose faces form more than one edge-connected fan
  Index duplicateFacePairs = 0;   ///< two faces on the same three vertices (a doubly covered triangle)
  Index unreferencedVertices = 0; ///< isolated vertices (informational, not an error)

  /// True when no error count is non-zero (unreferenced vertices are allowed).
  bool isValid() const;
  /// Human-readable list of the problems and their counts, e.g. "2 non-manifold edges; 1 vertex
  /// with NaN/Inf coordinates". Empty when valid.
  std::string describe() const;
};

/// Checks indices, coordinates, degeneracy, edge- and vertex-manifoldness, orientation and doubly
/// covered triangles (two faces on the same three vertices: a closed two-face component).
/// A face is zero-area when |(f_j − f_i) × (f_k − f_i)| ≤ 1e-14 · (longest edge)², out of scale
/// when its longest edge is outside [1e-75, 1e75] (then not tested for zero area).
/// Never throws; runs in O(#F) (edges grouped by a counting sort).
MeshValidationReport validateTriangleMesh(const TriangleMesh& mesh);

/// The checks of validateTriangleMesh() that look at indices and coordinates alone (indices out
/// of range, repeated indices, non-finite vertices, zero-area and out-of-scale faces, unreferenced
/// vertices), without the edge and vertex manifoldness and orientation counts (left 0): for a
/// caller that builds a HalfedgeMesh of the same faces, whose construction refuses those.
/// Never throws; O(#F).
MeshValidationReport validateTriangleGeometry(const TriangleMesh& mesh);

/// Throws InvalidInputError (bad indices, coordinates, degenerate or out-of-scale faces) or
/// TopologyError (non-manifold or inconsistently oriented) whose message is
/// validateTriangleMesh().describe().
void requireValidTriangleMesh(const TriangleMesh& mesh);

/// Result of mergeCoincidentVertices().
struct VertexMergeResult
{
  TriangleMesh mesh;                ///< merged mesh
  std::vector<Index> outputToInput; ///< for each output vertex, its representative input vertex
  std::vector<Index> inputToOutput; ///< for each input vertex, the output vertex it became
  Index mergedVertices = 0;         ///< #input vertices − #output vertices
};

/// Merges vertices with bitwise-equal coordinates (as readers split them at texture seams).
/// Stable: each group is represented by its smallest input index and output vertices keep the
/// input order, so a mesh without duplicates comes back unchanged, vertex for vertex.
/// Faces are remapped; no face is removed (collapsed faces are reported by validation).
/// Precondition: face indices in range (throws InvalidInputError otherwise).
VertexMergeResult mergeCoincidentVertices(const TriangleMesh& mesh);

} // namespace developability
