#pragma once
/// @file DistortionSlits.h
/// Distortion slits (step 5a of the file comment of Flatten.h), private to Core: the realized
/// scale of one flattened piece and the slit that relieves it, a path from the interior vertex of
/// largest |log scale| to the boundary through the most curved vertices.

#include "flatten/Pieces.h"

#include "developability/mesh/HalfedgeMesh.h"
#include "developability/mesh/MeshGeometry.h"

#include <vector>

namespace developability
{
namespace flatten
{

/// The realized log scale factor of a flattened piece.
struct PieceScale
{
  /// Per vertex of the mesh: ½ log(Σ area₂D / Σ area₃D) over its faces in the piece (as
  /// FlattenResult::logConformalFactor), 0 off the piece.
  Eigen::VectorXd logScale;
  double meanAbs = 0.0; ///< mean |log scale| over the piece's vertices
};

/// The log scale of @p piece of @p mesh (3D areas from @p geometry) in @p layout.
PieceScale measurePieceScale(const TriangleMesh& mesh, const FaceGeometry& geometry,
  const Piece& piece, const Eigen::MatrixX2d& layout);

/// The interior vertex of @p connectivity of largest |log scale|, the scale and the vertices
/// to pass over (@p excluded) given per vertex of the unslit piece
/// (@p originalVertex maps each vertex to it); −1 when there is none.
Index worstScaleVertex(const HalfedgeMesh& connectivity, const std::vector<Index>& originalVertex,
  const std::vector<double>& absLogScale, const std::vector<char>& excluded);

/// The slit from @p source (an interior vertex of @p mesh, whose connectivity is
/// @p connectivity): the halfedges (into @p path, from its end back to the source) of the
/// cheapest path from it through interior vertices to the boundary or to an interior vertex
/// @p onEarlierSlit marks (a slit of the same round, not cut yet), an edge ab costing
/// |ab| / (½ (|Ω_a| + |Ω_b|) + 1e-5) (Ω: @p angleDefect), so that the slit follows the curvature
/// the piece's flattening has to absorb. Returns false when there is no such path.
bool findDistortionSlit(const TriangleMesh& mesh, const HalfedgeMesh& connectivity, Index source,
  const Eigen::VectorXd& angleDefect, const std::vector<char>& onEarlierSlit,
  std::vector<Index>& path);

/// The region a slit relieves, to keep the next slit of the same round out of it: marks in
/// @p marked (per vertex of the unslit piece, through @p originalVertex) every vertex within
/// 3D path length r of a vertex of @p path (halfedges of @p connectivity, as findDistortionSlit
/// gives), r being the 3D path length from the slit's source (the tail of its last halfedge) to
/// the nearest boundary vertex or vertex @p onEarlierSlit marks: how deep in the piece the slit
/// starts.
void markRelievedRegion(const TriangleMesh& mesh, const HalfedgeMesh& connectivity,
  const std::vector<Index>& path, const std::vector<char>& onEarlierSlit,
  const std::vector<Index>& originalVertex, std::vector<char>& marked);

} // namespace flatten
} // namespace developability
